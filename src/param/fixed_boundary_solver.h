// The linear system of a fixed-boundary ("Tutte-Floater") parameterization with per-halfedge
// weights (W. T. Tutte 1963; M. S. Floater, "Parametrization and smooth approximation of surface
// triangulations", CAGD 14, 1997): every interior vertex is the weighted mean of its neighbours,
//   sum_j w_ij (u_i - u_j) = 0,  i interior;   u_b fixed, b on the boundary.
// The rows are divided by sum_j w_ij (same solution, unit diagonal, better conditioning).
//
// The weights are not symmetric (mean-value weights, the stretch reweighting), so the system is
// solved by one of these backends (FixedBoundarySolverOptions::backend): Eigen::SparseLU, UMFPACK
// (T. A. Davis, "Algorithm 832: UMFPACK V4.3", ACM TOMS 30(2), 2004; through Eigen's
// UmfPackSupport, when hcut is built with SuiteSparse), or BiCGSTAB (H. A. van der Vorst 1992)
// with an incomplete-LU preconditioner or with a multigrid one (two_column_bicgstab.h,
// aggregation_multigrid.h), started from the previous solve's positions; Auto (the default)
// picks SparseLU or multigrid by size. For the direct backends the unknowns are renumbered once
// by approximate minimum degree (rows and columns alike); SparseLU takes the diagonal pivot
// (threshold 1e-3): the scaled matrix is an M-matrix, for which elimination without pivoting is
// stable. For multigrid they are numbered breadth-first from the boundary (memory locality). The
// sparsity pattern is built once in the constructor (and analysed there for the LU backends; the
// multigrid hierarchy is built at the first solve); each solve() writes the new values in place
// and solves u and v together (a two-column right-hand side). No dense matrix is formed.
//
// Vertices with no face are not part of the system; they are placed at the boundary's centroid.
#pragma once

#include <memory>
#include <vector>

#include "mesh/mesh.h"
#include "param/detail/pass_worker.h"

namespace hcut {

enum class LinearBackend {
  Auto,       // SparseLU below auto_multigrid_unknowns unknowns, Multigrid from there on (falling
              // back to SparseLU for good if multigrid has not converged in auto_multigrid_iterations)
  SparseLU,   // Eigen's supernodal LU: exact to round-off, always available
  Umfpack,    // SuiteSparse's multifrontal LU: exact to round-off; only if umfpack_available()
  BiCGSTAB,   // iterative, incomplete-LU preconditioned, warm-started: to `tolerance`
  Multigrid,  // iterative, BiCGSTAB preconditioned by smoothed-aggregation multigrid
              // (aggregation_multigrid.h) built at the first solve and kept for the later ones,
              // both columns at once, warm-started: to `tolerance`
};

struct FixedBoundarySolverOptions {
  LinearBackend backend = LinearBackend::Auto;
  // Auto only: where it switches from the direct to the multigrid backend (below it the LU is
  // faster: docs/performance.md, "bench_param --solvers"), and the multigrid iterations it allows
  // before falling back to the LU.
  int auto_multigrid_unknowns = 20000;
  int auto_multigrid_iterations = 300;
  // BiCGSTAB and Multigrid: stop when |A x - b| <= tolerance |b| (each column), or after
  // max_iterations (then hcut::AlgorithmError).
  double tolerance = 1e-14;
  int max_iterations = 2000;
  // Multigrid: the hierarchy's matrices and coarse vectors in float (aggregation_multigrid.h); the
  // BiCGSTAB iteration and its residuals stay double, so the solution meets the same tolerance.
  // Off by default: the same iterations, and no CPU time gained overall (docs/performance.md).
  bool multigrid_single_precision = false;
  // Multigrid: levels with more unknowns than this are coarsened further, the last one is solved
  // by LU (AggregationMultigridOptions::coarsest_size).
  int multigrid_coarsest_size = 800;
  // Multigrid: the threads of the solves (1 or 2). 0: two where the hardware has two or more,
  // unless the environment variable HCUT_THREADS is 1. With two, the solver keeps one worker
  // thread for its whole life (detail/pass_worker.h), and the system's assembly and every pass
  // over a system or hierarchy level of at least multigrid_threaded_rows unknowns is split
  // between the two threads; the same map either way, bit for bit.
  int threads = 0;
  long multigrid_threaded_rows = 20000;
  // For tests: with two threads, every split pass waits for the worker to run its part, none runs
  // whole on the calling thread (PassWorker's always_split), so that every split path is taken.
  bool split_every_pass = false;
  // For tests, with split_every_pass: every other pass runs whole on the calling thread instead
  // (PassWorker's alternate_whole), so that no pass may rely on the one before it having been split
  // the same way.
  bool split_every_other_pass = false;
};

// Whether this build has the UMFPACK backend.
bool umfpack_available();

// "auto", "sparselu", "umfpack", "bicgstab", "multigrid".
const char* backend_name(LinearBackend backend);

class FixedBoundarySolver {
 public:
  // fixed_vertices[k] is pinned at fixed_positions[k]. The mesh is referenced, not copied: it must
  // outlive the solver. Throws std::invalid_argument on size
  // mismatches or an out-of-range vertex, hcut::InputError when a face-connected interior vertex
  // cannot reach the boundary (the system would be singular); std::invalid_argument for the
  // UMFPACK backend in a build without it.
  FixedBoundarySolver(const Mesh& mesh, const std::vector<int>& fixed_vertices,
                      const std::vector<Vec2>& fixed_positions, const FixedBoundarySolverOptions& options = {});
  ~FixedBoundarySolver();
  FixedBoundarySolver(const FixedBoundarySolver&) = delete;
  FixedBoundarySolver& operator=(const FixedBoundarySolver&) = delete;

  // One position per vertex. halfedge_weight[h] for h = (i -> j) is w_ij (> 0; only halfedges
  // leaving an interior vertex are read). Throws hcut::AlgorithmError if the factorization fails.
  std::vector<Vec2> solve(const std::vector<double>& halfedge_weight);
  // The same, but the iterative backends stop at a relative residual of `tolerance` instead of
  // options.tolerance (a looser one, for a map that may be thrown away: the stretch reweighting
  // screens each solve this way). Solving the same weights again with solve(w) then continues from
  // there to options.tolerance (the warm start), and finish() does the same without assembling
  // the system again. The direct backends ignore `tolerance`.
  std::vector<Vec2> solve(const std::vector<double>& halfedge_weight, double tolerance);
  // Takes the last solve on to options.tolerance from where it stopped (nothing to do after a
  // direct or a full solve). halfedge_weight: the last solve's weights, read only when the Auto
  // backend falls back to the LU. std::logic_error before any solve.
  std::vector<Vec2> finish(const std::vector<double>& halfedge_weight);
  // Whether the backend that solves (backend()) stops at a tolerance (BiCGSTAB, Multigrid).
  bool iterative() const;

  int unknowns() const;
  // The backend that solves (Auto resolved; SparseLU after an Auto fallback).
  LinearBackend backend() const;
  // Iterations of the last solve (the larger of the two columns'); 0 for the direct backends.
  int last_iterations() const;
  // The solver's second thread and the passes it takes (no worker: one thread), for the other
  // passes of the same map (the stretch reweighting's).
  detail::PassThreads pass_threads() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hcut
