// Sparse products on the two columns (u and v) of a parameterization at once: each pass reads the
// matrix once for both columns, where two single-column products would read it twice (these
// passes are memory-bound, and the matrix is most of their traffic). Matrices are compressed
// row-major Eigen sparse matrices of any scalar type, columns n x 2 column-major Eigen matrices of
// any scalar type; sums are formed in double and stored in the destination's type.
#pragma once

#include <Eigen/Core>
#include <Eigen/Sparse>

namespace hcut::detail {

// y = A x (y is resized to A.rows() x 2).
template <class Matrix, class X, class Y>
void multiply_two_columns(const Matrix& A, const X& x, Y& y) {
  const Eigen::Index n = A.rows();
  y.resize(n, 2);
  const auto* outer = A.outerIndexPtr();
  const auto* inner = A.innerIndexPtr();
  const auto* value = A.valuePtr();
  const auto* x0 = x.col(0).data();
  const auto* x1 = x.col(1).data();
  auto* y0 = y.col(0).data();
  auto* y1 = y.col(1).data();
  for (Eigen::Index i = 0; i < n; ++i) {
    double s0 = 0, s1 = 0;
    for (auto k = outer[i]; k < outer[i + 1]; ++k) {
      const double a = value[k];
      s0 += a * x0[inner[k]];
      s1 += a * x1[inner[k]];
    }
    y0[i] = static_cast<typename Y::Scalar>(s0);
    y1[i] = static_cast<typename Y::Scalar>(s1);
  }
}

// y += A x (y has A.rows() rows).
template <class Matrix, class X, class Y>
void add_product_two_columns(const Matrix& A, const X& x, Y& y) {
  const Eigen::Index n = A.rows();
  const auto* outer = A.outerIndexPtr();
  const auto* inner = A.innerIndexPtr();
  const auto* value = A.valuePtr();
  const auto* x0 = x.col(0).data();
  const auto* x1 = x.col(1).data();
  auto* y0 = y.col(0).data();
  auto* y1 = y.col(1).data();
  for (Eigen::Index i = 0; i < n; ++i) {
    double s0 = 0, s1 = 0;
    for (auto k = outer[i]; k < outer[i + 1]; ++k) {
      const double a = value[k];
      s0 += a * x0[inner[k]];
      s1 += a * x1[inner[k]];
    }
    y0[i] = static_cast<typename Y::Scalar>(y0[i] + s0);
    y1[i] = static_cast<typename Y::Scalar>(y1[i] + s1);
  }
}

}  // namespace hcut::detail
