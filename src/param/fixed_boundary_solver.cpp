#include "param/fixed_boundary_solver.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#ifdef HCUT_HAVE_UMFPACK
#include <Eigen/UmfPackSupport>
#endif
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>

#include "mesh/errors.h"
#include "param/aggregation_multigrid.h"
#include "param/detail/pass_worker.h"
#include "param/detail/row_halves.h"
#include "param/detail/two_column_kernels.h"
#include "param/two_column_bicgstab.h"

namespace hcut {

struct FixedBoundarySolver::Impl {
  const Mesh& mesh;
  std::vector<int> unknown;            // vertex -> unknown index, -1 if fixed or isolated
  std::vector<Vec2> position;          // current result; fixed entries never change
  std::vector<int> row_vertex;         // unknown -> vertex
  std::vector<int> value_of_halfedge;  // halfedge (i->j), i and j unknown -> index in valuePtr
  std::vector<int> value_of_diagonal;  // unknown -> index in valuePtr
  // Row r's halfedges, in voh_range's order, are [row_begin[r], row_begin[r + 1]) of row_halfedge;
  // row_target is each one's entry (value_of_halfedge) or, towards a fixed vertex j, -1 - j. Read by
  // every solve's assembly in place of the mesh's circulators.
  std::vector<int> row_begin, row_halfedge, row_target;
  Eigen::SparseMatrix<double> A;       // column-major (all backends but Multigrid)
  // The unknowns are renumbered once by AMD (so the matrix is P A P^T); the LU then keeps the
  // natural order and takes the diagonal pivot (see solve()).
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::NaturalOrdering<int>> lu;
#ifdef HCUT_HAVE_UMFPACK
  Eigen::UmfPackLU<Eigen::SparseMatrix<double>> umfpack;
#endif
  Eigen::BiCGSTAB<Eigen::SparseMatrix<double>, Eigen::IncompleteLUT<double>> bicgstab;
  Eigen::SparseMatrix<double, Eigen::RowMajor> A_rows;  // Multigrid: the matrix by rows, in place of A
  AggregationMultigrid multigrid;                       // one of the two, as options.multigrid_single_precision says
  SinglePrecisionAggregationMultigrid multigrid_single;
  bool multigrid_ready = false;
  TwoColumnBicgstabWorkspace bicgstab_vectors;  // Multigrid: kept from one solve to the next
  FixedBoundarySolverOptions options;           // backend resolved (never Auto)
  bool auto_backend = false;
  std::unique_ptr<detail::PassWorker> worker;  // Multigrid with two threads
  detail::PassThreads threads;                 // which passes use it
  std::vector<int> fixed_vertices;             // kept for the Auto fallback
  std::vector<Vec2> fixed_positions;
  std::unique_ptr<FixedBoundarySolver> fallback;  // Auto: the direct solver after multigrid failed
  int last_iterations = 0;
  Impl(const Mesh& m, const FixedBoundarySolverOptions& o) : mesh(m), options(o) {}

  // nullopt: multigrid did not converge in Auto mode (the caller falls back).
  Eigen::MatrixX2d rhs;  // of the last solve
  bool solved_once = false;
  bool last_full = true;  // the last solve met options.tolerance
  // Solves A x = rhs to `tolerance` (the iterative backends' stopping relative residual);
  // new_values: A's values changed since the last solve (false: finish() goes on from there).
  std::optional<Eigen::MatrixX2d> solve_system(double tolerance, bool new_values = true);
  void store(const Eigen::MatrixX2d& x);  // x into position
  Eigen::MatrixX2d warm_start() const;
  // The pattern of A (A_rows for Multigrid) in the current numbering (values 1: solve() writes
  // them), value_of_halfedge and value_of_diagonal.
  void build_pattern();
  // row_begin, row_halfedge and row_target, from value_of_halfedge.
  void build_row_halfedges();
  // The matrix solve() writes: A_rows for Multigrid, A otherwise.
  double* values() { return options.backend == LinearBackend::Multigrid ? A_rows.valuePtr() : A.valuePtr(); }
};

namespace {

int resolved_threads(int threads) {
  if (threads > 0) return threads;
  const char* env = std::getenv("HCUT_THREADS");
  if (env && std::strcmp(env, "1") == 0) return 1;
  return std::thread::hardware_concurrency() >= 2 ? 2 : 1;
}

}  // namespace

bool umfpack_available() {
#ifdef HCUT_HAVE_UMFPACK
  return true;
#else
  return false;
#endif
}

const char* backend_name(LinearBackend backend) {
  switch (backend) {
    case LinearBackend::SparseLU: return "sparselu";
    case LinearBackend::Umfpack: return "umfpack";
    case LinearBackend::BiCGSTAB: return "bicgstab";
    case LinearBackend::Multigrid: return "multigrid";
    case LinearBackend::Auto: return "auto";
  }
  return "?";
}

// Factorizes (or preconditions) the current values of A and solves A x = rhs.
std::optional<Eigen::MatrixX2d> FixedBoundarySolver::Impl::solve_system(double tolerance, bool new_values) {
  last_iterations = 0;
  switch (options.backend) {
    case LinearBackend::SparseLU: {
      lu.factorize(A);
      if (lu.info() != Eigen::Success)
        throw AlgorithmError("parameterization: sparse LU factorization failed: " + lu.lastErrorMessage());
      Eigen::MatrixX2d x = lu.solve(rhs);
      if (lu.info() != Eigen::Success) throw AlgorithmError("parameterization: sparse LU solve failed");
      return x;
    }
    case LinearBackend::Umfpack: {
#ifdef HCUT_HAVE_UMFPACK
      umfpack.factorize(A);
      if (umfpack.info() != Eigen::Success) throw AlgorithmError("parameterization: UMFPACK factorization failed");
      Eigen::MatrixX2d x = umfpack.solve(rhs);
      if (umfpack.info() != Eigen::Success) throw AlgorithmError("parameterization: UMFPACK solve failed");
      return x;
#else
      break;
#endif
    }
    case LinearBackend::BiCGSTAB: {
      bicgstab.setTolerance(tolerance);
      if (new_values) bicgstab.compute(A);
      if (bicgstab.info() != Eigen::Success)
        throw AlgorithmError("parameterization: incomplete LU preconditioner failed");
      Eigen::MatrixX2d x = warm_start();
      for (int c = 0; c < 2; ++c) {
        Eigen::VectorXd col = bicgstab.solveWithGuess(rhs.col(c), x.col(c));
        if (bicgstab.info() != Eigen::Success)
          throw AlgorithmError("parameterization: BiCGSTAB did not converge in " +
                               std::to_string(options.max_iterations) + " iterations (residual " +
                               std::to_string(bicgstab.error()) + ")");
        last_iterations = std::max(last_iterations, int(bicgstab.iterations()));
        x.col(c) = col;
      }
      return x;
    }
    case LinearBackend::Auto: break;  // resolved in the constructor
    case LinearBackend::Multigrid: {
      const bool single = options.multigrid_single_precision;
      if (!multigrid_ready) {
        AggregationMultigridOptions mo;
        mo.coarsest_size = options.multigrid_coarsest_size;
        mo.threads = threads;
        single ? multigrid_single.setup(A_rows, mo) : multigrid.setup(A_rows, mo);
        multigrid_ready = true;
      } else if (new_values) {
        single ? multigrid_single.set_fine_values(A_rows) : multigrid.set_fine_values(A_rows);
      }
      Eigen::MatrixX2d x = warm_start();
      TwoColumnBicgstabOptions o;
      o.tolerance = tolerance;
      o.threads = threads;
      o.max_iterations =
          auto_backend ? std::min(options.max_iterations, options.auto_multigrid_iterations) : options.max_iterations;
      const TwoColumnBicgstabResult r = two_column_bicgstab(
          A_rows, rhs, x,
          [&](const Eigen::MatrixX2d& b, Eigen::MatrixX2d& z) {
            single ? multigrid_single.apply(b, z) : multigrid.apply(b, z);
          },
          o, &bicgstab_vectors);
      last_iterations = r.iterations;
      if (!r.converged && auto_backend) return std::nullopt;
      if (!r.converged)
        throw AlgorithmError("parameterization: multigrid BiCGSTAB did not converge in " +
                             std::to_string(o.max_iterations) + " iterations (relative residual " +
                             std::to_string(r.relative_residual) + ")");
      return x;
    }
  }
  throw std::invalid_argument("parameterization: linear backend unavailable in this build");
}

// The previous solve's positions (before any solve: the boundary's centroid) of the unknowns.
Eigen::MatrixX2d FixedBoundarySolver::Impl::warm_start() const {
  Eigen::MatrixX2d x(row_vertex.size(), 2);
  for (int r = 0; r < int(row_vertex.size()); ++r) {
    x(r, 0) = position[row_vertex[r]][0];
    x(r, 1) = position[row_vertex[r]][1];
  }
  return x;
}

// The pattern is structurally symmetric: row r (vertex i) holds column c (vertex j) exactly when i
// has a halfedge to j, the halfedge of entry (r, c). By columns (the LU backends' storage), column
// c is then built from the halfedges leaving j, whose opposites are its entries' halfedges; by rows
// (Multigrid's), row r from the halfedges leaving i. Each row or column is sorted; a pair of
// vertices joined twice shares one entry.
void FixedBoundarySolver::Impl::build_pattern() {
  const int n = static_cast<int>(row_vertex.size());
  value_of_halfedge.assign(mesh.n_halfedges(), -1);
  value_of_diagonal.assign(n, -1);
  const bool by_rows = options.backend == LinearBackend::Multigrid;
  // The halfedge of entry (r, c) when row or column c is built from the halfedge h leaving its
  // vertex; each halfedge belongs to one row (column), so the rows' writes are disjoint.
  const auto entry_halfedge = [&](OpenMesh::SmartHalfedgeHandle h) {
    return by_rows ? h.idx() : mesh.opposite_halfedge_handle(h).idx();
  };
  // Rows (columns) [begin, end) of the pattern; their slots counted from the block's first entry.
  const auto build = [&](long begin, long end, detail::RowBlock& block) {
    block.outer.reserve(end - begin + 1);
    block.inner.reserve((end - begin) * 7);
    std::vector<std::pair<int, int>> column;  // (row or column, halfedge of the entry; -1 for the diagonal)
    for (int c = static_cast<int>(begin); c < static_cast<int>(end); ++c) {
      column.assign(1, {c, -1});
      for (auto h : mesh.voh_range(mesh.vertex_handle(row_vertex[c]))) {
        const int r = unknown[mesh.to_vertex_handle(h).idx()];
        if (r >= 0) column.emplace_back(r, entry_halfedge(h));
      }
      std::sort(column.begin(), column.end());
      for (std::size_t k = 0; k < column.size(); ++k) {
        if (k == 0 || column[k].first != column[k - 1].first) block.inner.push_back(column[k].first);
        const int slot = static_cast<int>(block.inner.size()) - 1;
        if (column[k].second < 0)
          value_of_diagonal[c] = slot;
        else
          value_of_halfedge[column[k].second] = slot;
      }
      block.outer.push_back(static_cast<int>(block.inner.size()));
    }
  };
  const auto ones = [](int, const detail::RowBlock& block, double* out) {
    std::fill(out, out + block.inner.size(), 1.0);
  };
  // The second block's slots move past the first's (on the thread that copies that block).
  const auto shift_slots = [&](int k, int first_row, int offset) {
    if (k == 0 || offset == 0) return;
    for (int c = first_row; c < n; ++c) {
      value_of_diagonal[c] += offset;
      for (auto h : mesh.voh_range(mesh.vertex_handle(row_vertex[c])))
        if (int& slot = value_of_halfedge[entry_halfedge(h)]; slot >= 0) slot += offset;
    }
  };
  // Halves of the rows on two threads when there is a worker (only with Multigrid).
  const auto fill = [&](auto& M) {
    M.resize(n, n);
    detail::build_by_row_halves(M, n, build, ones, shift_slots, threads);
  };
  if (by_rows)
    fill(A_rows);
  else
    fill(A);
}

void FixedBoundarySolver::Impl::build_row_halfedges() {
  const int n = static_cast<int>(row_vertex.size());
  row_begin.resize(n + 1);
  row_halfedge.clear();
  row_target.clear();
  row_halfedge.reserve(mesh.n_halfedges());
  row_target.reserve(mesh.n_halfedges());
  for (int r = 0; r < n; ++r) {
    row_begin[r] = static_cast<int>(row_halfedge.size());
    for (auto h : mesh.voh_range(mesh.vertex_handle(row_vertex[r]))) {
      const int k = value_of_halfedge[h.idx()];
      row_halfedge.push_back(h.idx());
      row_target.push_back(k >= 0 ? k : -1 - mesh.to_vertex_handle(h).idx());
    }
  }
  row_begin[n] = static_cast<int>(row_halfedge.size());
}

FixedBoundarySolver::FixedBoundarySolver(const Mesh& mesh, const std::vector<int>& fixed_vertices,
                                         const std::vector<Vec2>& fixed_positions,
                                         const FixedBoundarySolverOptions& options)
    : impl_(std::make_unique<Impl>(mesh, options)) {
  Impl& s = *impl_;
  if (options.backend == LinearBackend::Umfpack && !umfpack_available())
    throw std::invalid_argument("FixedBoundarySolver: this build has no UMFPACK (SuiteSparse) backend");
  const int nv = static_cast<int>(mesh.n_vertices());
  if (fixed_vertices.size() != fixed_positions.size())
    throw std::invalid_argument("FixedBoundarySolver: fixed vertices and positions differ in size");
  s.unknown.assign(nv, 0);
  s.position.assign(nv, Vec2(0, 0));
  Vec2 centroid(0, 0);
  for (size_t k = 0; k < fixed_vertices.size(); ++k) {
    const int v = fixed_vertices[k];
    if (v < 0 || v >= nv) throw std::invalid_argument("FixedBoundarySolver: bad vertex " + std::to_string(v));
    s.unknown[v] = -1;
    s.position[v] = fixed_positions[k];
    centroid += fixed_positions[k];
  }
  if (!fixed_vertices.empty()) centroid /= static_cast<double>(fixed_vertices.size());
  int n = 0;
  for (auto v : mesh.vertices()) {
    int& u = s.unknown[v.idx()];
    if (u == -1) continue;
    if (mesh.is_isolated(v)) {
      u = -1;
      s.position[v.idx()] = centroid;
      continue;
    }
    u = n++;
    s.row_vertex.push_back(v.idx());
    s.position[v.idx()] = centroid;  // where the iterative backend starts
  }
  // Every unknown must be connected to a fixed vertex, or its block is singular. The search is
  // breadth-first from the fixed vertices; `reach_order` lists the unknowns as it meets them.
  std::vector<int> reach_order;
  reach_order.reserve(n);
  {
    std::vector<char> reached(nv, 0);
    std::vector<int> queue(fixed_vertices.begin(), fixed_vertices.end());
    for (int v : fixed_vertices) reached[v] = 1;
    for (std::size_t head = 0; head < queue.size(); ++head)
      for (auto w : mesh.vv_range(mesh.vertex_handle(queue[head])))
        if (!reached[w.idx()]) {
          reached[w.idx()] = 1;
          queue.push_back(w.idx());
          if (s.unknown[w.idx()] >= 0) reach_order.push_back(w.idx());
        }
    for (int v : s.row_vertex)
      if (!reached[v])
        throw InputError("parameterization: vertex " + std::to_string(v) + " is not connected to the fixed boundary");
  }
  if (options.backend == LinearBackend::Auto) {
    s.auto_backend = true;
    s.options.backend = n >= options.auto_multigrid_unknowns ? LinearBackend::Multigrid : LinearBackend::SparseLU;
    if (s.options.backend == LinearBackend::Multigrid)
      s.fixed_vertices = fixed_vertices, s.fixed_positions = fixed_positions;
  }
  auto renumber = [&](std::vector<int> row_vertex) {
    s.row_vertex = std::move(row_vertex);
    for (int r = 0; r < n; ++r) s.unknown[s.row_vertex[r]] = r;
  };
  if (s.options.backend == LinearBackend::Multigrid) {
    // No fill to reduce: the unknowns in breadth-first order from the boundary, so that a row's
    // neighbours lie close in memory (the sweeps and products are memory-bound).
    renumber(std::move(reach_order));
  } else if (n > 0) {
    // Fill-reducing renumbering of the unknowns: approximate minimum degree on the (structurally
    // symmetric) pattern, applied to rows and columns alike. (Eigen's SparseLU with AMDOrdering
    // permutes only the columns and relies on pivoting for the rows; on these matrices that
    // gives far more fill.)
    s.build_pattern();
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> amd;
    Eigen::AMDOrdering<int>()(s.A, amd);
    const Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> inverse = amd.inverse();
    const auto& number = inverse.indices();  // new index of unknown r
    std::vector<int> row_vertex(n);
    for (int r = 0; r < n; ++r) row_vertex[number(r)] = s.row_vertex[r];
    renumber(std::move(row_vertex));
  }
  if (s.options.backend == LinearBackend::Multigrid && resolved_threads(options.threads) >= 2 &&
      n >= options.multigrid_threaded_rows) {
    try {
      s.worker = std::make_unique<detail::PassWorker>(options.split_every_pass, options.split_every_other_pass);
      s.threads = {s.worker.get(), options.multigrid_threaded_rows};
    } catch (const std::system_error&) {  // no thread to be had: one thread it is
    }
  }
  s.build_pattern();
  s.build_row_halfedges();
  // The rows are scaled to a unit diagonal and off-diagonal sum <= 1 (an M-matrix), which LU
  // factors stably without pivoting: prefer the diagonal pivot, and keep the AMD fill.
  if (n == 0) return;
  switch (s.options.backend) {
    case LinearBackend::SparseLU:
      s.lu.setPivotThreshold(1e-3);
      s.lu.analyzePattern(s.A);
      break;
    case LinearBackend::Umfpack:
#ifdef HCUT_HAVE_UMFPACK
      s.umfpack.analyzePattern(s.A);
#endif
      break;
    case LinearBackend::BiCGSTAB:
      s.bicgstab.setTolerance(options.tolerance);
      s.bicgstab.setMaxIterations(options.max_iterations);
      s.bicgstab.preconditioner().setDroptol(1e-5);
      s.bicgstab.preconditioner().setFillfactor(8);
      // No analyzePattern() here: Eigen 3.4's IncompleteLUT leaves its info unset after it, which
      // IterativeSolverBase then reads (UBSan); each solve's compute() analyses and factorizes.
      break;
    case LinearBackend::Multigrid: break;  // the hierarchy needs the first system's values: built in the first solve
    case LinearBackend::Auto: break;       // resolved above
  }
}

detail::PassThreads FixedBoundarySolver::pass_threads() const { return impl_->threads; }

int FixedBoundarySolver::last_iterations() const {
  return impl_->fallback ? impl_->fallback->last_iterations() : impl_->last_iterations;
}

LinearBackend FixedBoundarySolver::backend() const {
  return impl_->fallback ? impl_->fallback->backend() : impl_->options.backend;
}

FixedBoundarySolver::~FixedBoundarySolver() = default;

int FixedBoundarySolver::unknowns() const { return static_cast<int>(impl_->row_vertex.size()); }

bool FixedBoundarySolver::iterative() const {
  const LinearBackend b = backend();
  return b == LinearBackend::BiCGSTAB || b == LinearBackend::Multigrid;
}

std::vector<Vec2> FixedBoundarySolver::solve(const std::vector<double>& w) {
  return solve(w, impl_->options.tolerance);
}

std::vector<Vec2> FixedBoundarySolver::solve(const std::vector<double>& w, double tolerance) {
  Impl& s = *impl_;
  const Mesh& mesh = s.mesh;
  if (w.size() != mesh.n_halfedges())
    throw std::invalid_argument("FixedBoundarySolver::solve: one weight per halfedge expected");
  if (!(tolerance > 0)) throw std::invalid_argument("FixedBoundarySolver::solve: the tolerance must be > 0");
  s.solved_once = true;
  if (s.fallback) return s.fallback->solve(w);
  const int n = static_cast<int>(s.row_vertex.size());
  if (n == 0) return s.position;
  double* values = s.values();
  Eigen::MatrixX2d& rhs = s.rhs;
  rhs.setZero(n, 2);
  // Row r writes only its own entries and right-hand side; a row with bad weights is remembered
  // (the first of each half) and reported after the pass, the first one in row order.
  int bad_row[2] = {n, n};
  const auto assemble = [&](Eigen::Index begin, Eigen::Index end) {
    int& bad = bad_row[begin == 0 ? 0 : 1];
    const int* halfedge = s.row_halfedge.data();
    const int* target = s.row_target.data();
    for (int r = static_cast<int>(begin); r < static_cast<int>(end); ++r) {
      const int first = s.row_begin[r], last = s.row_begin[r + 1];
      double sum = 0;
      for (int e = first; e < last; ++e) {
        sum += w[halfedge[e]];
        if (const int k = target[e]; k >= 0) values[k] = 0;  // accumulated below
      }
      if (!(sum > 0) || !std::isfinite(sum)) {
        bad = r;
        return;
      }
      const double inv = 1 / sum;
      values[s.value_of_diagonal[r]] = 1.0;
      for (int e = first; e < last; ++e) {
        const double wij = w[halfedge[e]] * inv;
        const int k = target[e];
        if (k >= 0) {
          values[k] -= wij;  // two halfedges to the same vertex share the entry
        } else {
          const Vec2& p = s.position[-1 - k];
          rhs(r, 0) += wij * p[0];
          rhs(r, 1) += wij * p[1];
        }
      }
    }
  };
  if (s.options.backend == LinearBackend::Multigrid)
    detail::for_row_halves(s.A_rows, assemble, s.threads);
  else
    assemble(0, n);
  if (const int r = std::min(bad_row[0], bad_row[1]); r < n)
    throw AlgorithmError("parameterization: vertex " + std::to_string(s.row_vertex[r]) +
                         " has non-positive or non-finite weights");
  const std::optional<Eigen::MatrixX2d> solved = s.solve_system(tolerance);
  if (!solved) {
    FixedBoundarySolverOptions direct = s.options;
    direct.backend = LinearBackend::SparseLU;
    s.fallback = std::make_unique<FixedBoundarySolver>(mesh, s.fixed_vertices, s.fixed_positions, direct);
    return s.fallback->solve(w);
  }
  s.last_full = !iterative() || tolerance <= s.options.tolerance;
  s.store(*solved);
  return s.position;
}

void FixedBoundarySolver::Impl::store(const Eigen::MatrixX2d& x) {
  for (int r = 0; r < static_cast<int>(row_vertex.size()); ++r) position[row_vertex[r]] = Vec2(x(r, 0), x(r, 1));
}

std::vector<Vec2> FixedBoundarySolver::finish(const std::vector<double>& w) {
  Impl& s = *impl_;
  if (!s.solved_once) throw std::logic_error("FixedBoundarySolver::finish: no solve to finish");
  if (s.fallback) return s.fallback->finish(w);
  if (s.last_full || s.row_vertex.empty()) {
    s.last_iterations = 0;
    return s.position;
  }
  const std::optional<Eigen::MatrixX2d> solved = s.solve_system(s.options.tolerance, false);
  if (!solved) {
    FixedBoundarySolverOptions direct = s.options;
    direct.backend = LinearBackend::SparseLU;
    s.fallback = std::make_unique<FixedBoundarySolver>(s.mesh, s.fixed_vertices, s.fixed_positions, direct);
    return s.fallback->solve(w);
  }
  s.last_full = true;
  s.store(*solved);
  return s.position;
}

}  // namespace hcut
