// The Gauss-Seidel sweeps of the aggregation multigrid's cycle (aggregation_multigrid.h) on the
// columns of A x = b: A a compressed row-major matrix of any scalar type (its rows sorted by
// column, as Eigen keeps them), b and x n x 2 column-major, sums formed in double.
#pragma once

#include <Eigen/Core>
#include <Eigen/Sparse>
#include <vector>

namespace hcut::detail {

// One forward Gauss-Seidel sweep on A x = b from x = 0 (columns [First, First + Count)). From zero,
// row i only sees the new values of the rows before it; Eigen's compressed rows are sorted by
// column, so those are a contiguous range. diagonal[i] is row i's diagonal slot.
template <int First, int Count, class Matrix, class B, class X>
void forward_sweep_from_zero(const Matrix& A, const std::vector<int>& diagonal, const B& b, X& x) {
  const int n = static_cast<int>(A.rows());
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const auto* value = A.valuePtr();
  using XS = typename X::Scalar;
  const typename B::Scalar* bc[Count];
  XS* xc[Count];
  for (int c = 0; c < Count; ++c) bc[c] = b.col(First + c).data(), xc[c] = x.col(First + c).data();
  for (int i = 0; i < n; ++i) {
    double s[Count];
    for (int c = 0; c < Count; ++c) s[c] = bc[c][i];
    const int d = diagonal[i];
    for (int k = outer[i]; k < d; ++k) {
      const double a = value[k];
      for (int c = 0; c < Count; ++c) s[c] -= a * xc[c][inner[k]];
    }
    const double inv = 1 / static_cast<double>(value[d]);
    for (int c = 0; c < Count; ++c) xc[c][i] = static_cast<XS>(s[c] * inv);
  }
}

// The residual b - A x after forward_sweep_from_zero, rows [begin, end), both columns: what the
// entries right of each row's diagonal contribute (the rest cancels). No row depends on another,
// so unlike the sweep it can be split by rows, each thread reading half of the matrix.
template <class Matrix, class X, class R>
void residual_after_forward_sweep(const Matrix& A, const std::vector<int>& diagonal, const X& x, R& residual,
                                  Eigen::Index begin, Eigen::Index end) {
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const auto* value = A.valuePtr();
  using RS = typename R::Scalar;
  const typename X::Scalar* xc[2] = {x.col(0).data(), x.col(1).data()};
  RS* rc[2] = {residual.col(0).data(), residual.col(1).data()};
  for (Eigen::Index i = begin; i < end; ++i) {
    double s[2] = {};
    for (int k = diagonal[i] + 1; k < outer[i + 1]; ++k) {
      const double a = value[k];
      for (int c = 0; c < 2; ++c) s[c] -= a * xc[c][inner[k]];
    }
    for (int c = 0; c < 2; ++c) rc[c][i] = static_cast<RS>(s[c]);
  }
}

// One backward Gauss-Seidel sweep on A x = b (columns [First, First + Count)); each row's entries
// left and right of its diagonal are two contiguous ranges (in column order, as one loop would
// take them).
template <int First, int Count, class Matrix, class B, class X>
void backward_sweep(const Matrix& A, const std::vector<int>& diagonal, const B& b, X& x) {
  const int n = static_cast<int>(A.rows());
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const auto* value = A.valuePtr();
  using XS = typename X::Scalar;
  const typename B::Scalar* bc[Count];
  XS* xc[Count];
  for (int c = 0; c < Count; ++c) bc[c] = b.col(First + c).data(), xc[c] = x.col(First + c).data();
  for (int i = n - 1; i >= 0; --i) {
    double s[Count];
    for (int c = 0; c < Count; ++c) s[c] = bc[c][i];
    const int d = diagonal[i];
    for (int k = outer[i]; k < d; ++k) {
      const double a = value[k];
      for (int c = 0; c < Count; ++c) s[c] -= a * xc[c][inner[k]];
    }
    for (int k = d + 1; k < outer[i + 1]; ++k) {
      const double a = value[k];
      for (int c = 0; c < Count; ++c) s[c] -= a * xc[c][inner[k]];
    }
    const double inv = 1 / static_cast<double>(value[d]);
    for (int c = 0; c < Count; ++c) xc[c][i] = static_cast<XS>(s[c] * inv);
  }
}

}  // namespace hcut::detail
