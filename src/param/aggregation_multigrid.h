// Smoothed-aggregation algebraic multigrid (P. Vaněk, J. Mandel, M. Brezina, "Algebraic multigrid
// by smoothed aggregation for second and fourth order elliptic problems", Computing 56, 1996), as
// a preconditioner: one V-cycle with a zero start approximates A^{-1} b for two right-hand sides
// at once (the u and v columns of a parameterization share every pass over the matrices).
//
// Setup, from a square sparse matrix with a nonzero diagonal (the fixed-boundary systems are
// M-matrices with a unit diagonal):
//  - aggregates: a vertex none of whose strong neighbours (|a_ij| >= theta max_k |a_ik|) is taken
//    yet starts an aggregate with them; the rest join the aggregate of their strongest neighbour;
//  - prolongation P = (I - omega D^{-1} A) P0, P0 the aggregates' 0/1 matrix, omega = 2/3;
//    restriction R = P^T; coarse matrix R A P; until at most `coarsest_size` unknowns remain (or
//    an aggregation step stops shrinking the system), which are solved by sparse LU.
// Cycle: one forward Gauss-Seidel sweep, the coarse correction, one backward sweep: a fixed
// linear operator, as Krylov methods need.
//
// The fine level's matrix is passed to each cycle, not kept: when its values change a little (the
// stretch reweighting), the hierarchy built from earlier values still preconditions it well and
// the smoothing uses the current values.
#pragma once

#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <vector>

namespace hcut {

class AggregationMultigrid {
 public:
  using RowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

  struct Options {
    double strength_threshold = 0.08;  // theta
    int coarsest_size = 800;
  };

  // Builds the hierarchy from A (n x n, n >= 1). Throws hcut::AlgorithmError on a zero or
  // non-finite diagonal entry on any level or a singular coarsest matrix.
  void setup(const RowMatrix& A, const Options& options);
  void setup(const RowMatrix& A) { setup(A, Options{}); }

  // x = one V-cycle applied to b (n x 2), with `fine` on the finest level: the setup matrix or the
  // same pattern (compressed) with new values (std::invalid_argument otherwise), its diagonal
  // nonzero (hcut::AlgorithmError otherwise). Uses the object's work buffers: one call at a time.
  void apply(const RowMatrix& fine, const Eigen::MatrixX2d& b, Eigen::MatrixX2d& x) const;

  int levels() const { return static_cast<int>(levels_.size()) + 1; }
  // Unknowns per level, finest first (the last one is solved directly).
  std::vector<int> level_sizes() const;

 private:
  struct Level {
    RowMatrix A;  // empty on level 0 (the caller's matrix is used)
    RowMatrix P, R;
    std::vector<int> diagonal;  // slot of each row's diagonal entry in A (level 0: the setup matrix)
  };
  struct Workspace {
    Eigen::MatrixX2d residual, coarse_b, coarse_x;
  };
  void cycle(int level, const RowMatrix& fine, const Eigen::MatrixX2d& b, Eigen::MatrixX2d& x) const;

  std::vector<Level> levels_;
  mutable std::vector<Workspace> work_;  // per level, reused by every cycle
  Eigen::Index fine_nonzeros_ = 0;
  Eigen::SparseMatrix<double> coarsest_;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> coarsest_lu_;
};

}  // namespace hcut
