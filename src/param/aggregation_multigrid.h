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
//    an aggregation step stops shrinking the system), which are solved by sparse LU (in double).
// Cycle: one forward Gauss-Seidel sweep, the coarse correction, one backward sweep: a fixed
// linear operator, as Krylov methods need. Each pass over a matrix serves both columns (on large
// levels, with a second thread: the sweeps one column each, the products half the rows each).
//
// The fine level's values can be replaced (set_fine_values: the stretch reweighting keeps the
// pattern and changes the values a little): the hierarchy built from the first values still
// preconditions the new system well, and the fine level's sweeps use the new values.
//
// Scalar is the precision the hierarchy's matrices and coarse vectors are stored in. With float
// the cycle reads a third less memory (values of 4 bytes next to 4-byte indices) and the fine
// level's vectors stay double; as the preconditioner of a double Krylov iteration, whose residuals
// are computed in double, it costs no accuracy in the solution (only, at worst, iterations).
#pragma once

#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <vector>

#include "param/detail/two_column_kernels.h"

namespace hcut {

struct AggregationMultigridOptions {
  double strength_threshold = 0.08;  // theta
  int coarsest_size = 800;
  // The second thread of the cycle's passes, on levels of at least threads.min_rows rows (the
  // same results: detail/two_column_kernels.h); the worker must outlive the hierarchy's use.
  detail::PassThreads threads;
};

template <class Scalar>
class BasicAggregationMultigrid {
 public:
  using RowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;
  using Options = AggregationMultigridOptions;

  // Builds the hierarchy from A (n x n, n >= 1). Throws hcut::AlgorithmError on a zero or
  // non-finite diagonal entry on any level or a singular coarsest matrix.
  void setup(const RowMatrix& A, const Options& options);
  void setup(const RowMatrix& A) { setup(A, Options{}); }

  // New values for the fine level: A must have the setup matrix's pattern, compressed
  // (std::invalid_argument otherwise), with a nonzero finite diagonal (hcut::AlgorithmError).
  void set_fine_values(const RowMatrix& A);

  // x = one V-cycle applied to b (n x 2). Uses the object's work buffers: one call at a time.
  void apply(const Eigen::MatrixX2d& b, Eigen::MatrixX2d& x) const;

  int levels() const { return static_cast<int>(levels_.size()) + 1; }
  // Unknowns per level, finest first (the last one is solved directly).
  std::vector<int> level_sizes() const;

 private:
  using Matrix = Eigen::SparseMatrix<Scalar, Eigen::RowMajor>;
  using Columns = Eigen::Matrix<Scalar, Eigen::Dynamic, 2>;
  struct Level {
    Matrix A, P, R;
    std::vector<int> diagonal;  // slot of each row's diagonal entry in A
    Level() = default;
    // Eigen 3.4's sparse matrices have no move constructor (std::move copies them): swapped.
    Level(Level&& other) noexcept { swap(other); }
    Level& operator=(Level&& other) noexcept {
      swap(other);
      return *this;
    }
    void swap(Level& other) noexcept {
      A.swap(other.A);
      P.swap(other.P);
      R.swap(other.R);
      diagonal.swap(other.diagonal);
    }
  };
  struct Workspace {
    Columns residual, coarse_b, coarse_x;
  };
  template <class B, class X>
  void cycle(int level, const B& b, X& x) const;
  template <class B, class X>
  void solve_coarsest(const B& b, X& x) const;

  std::vector<Level> levels_;
  detail::PassThreads threads_;
  mutable std::vector<Workspace> work_;  // per level, reused by every cycle
  Eigen::Index coarsest_rows_ = 0;
  Eigen::SparseMatrix<double> coarsest_;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> coarsest_lu_;
  mutable Eigen::MatrixX2d coarsest_b_, coarsest_x_;  // the coarsest level's columns in double
};

using AggregationMultigrid = BasicAggregationMultigrid<double>;
using SinglePrecisionAggregationMultigrid = BasicAggregationMultigrid<float>;

}  // namespace hcut
