// BiCGSTAB (H. A. van der Vorst, "Bi-CGSTAB: a fast and smoothly converging variant of Bi-CG for
// the solution of nonsymmetric linear systems", SIAM J. Sci. Stat. Comput. 13(2), 1992), right
// preconditioned, on two right-hand sides at once: two independent recurrences (their own scalars)
// whose matrix products and preconditioner applications share one pass over the matrices. A
// column stops changing once its residual is small enough; the iteration restarts a column whose
// shadow residual becomes orthogonal to it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Sparse>
#include <functional>

#include "param/detail/two_column_kernels.h"

namespace hcut {

struct TwoColumnBicgstabOptions {
  double tolerance = 1e-14;  // stop a column when |b - A x| <= tolerance |b|
  int max_iterations = 2000;
  // The second thread of the passes over the vectors and the matrix (the same results:
  // detail/two_column_kernels.h); the preconditioner has its own.
  detail::PassThreads threads;
};

struct TwoColumnBicgstabResult {
  int iterations = 0;            // of the slower column
  double relative_residual = 0;  // the larger of the two, |b - A x| / |b|
  bool converged = false;
};

// The iteration's vectors, kept by a caller that solves many systems of one size (the stretch
// reweighting): large fresh vectors cost a page fault per 4 KB at every solve.
struct TwoColumnBicgstabWorkspace {
  Eigen::MatrixX2d r, shadow, p, v, y, s, z, t;
};

// Solves A x = b (x holds the start on entry, the solution on exit). `precondition(r, z)` sets
// z ~ A^{-1} r (a fixed linear operator). `workspace`: the vectors to reuse (nullptr: its own).
TwoColumnBicgstabResult two_column_bicgstab(
    const Eigen::SparseMatrix<double, Eigen::RowMajor>& A, const Eigen::MatrixX2d& b, Eigen::MatrixX2d& x,
    const std::function<void(const Eigen::MatrixX2d&, Eigen::MatrixX2d&)>& precondition,
    const TwoColumnBicgstabOptions& options = {}, TwoColumnBicgstabWorkspace* workspace = nullptr);

}  // namespace hcut
