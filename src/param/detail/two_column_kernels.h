// Sparse products on the two columns (u and v) of a parameterization at once: each pass reads the
// matrix once for both columns, where two single-column products would read it twice (these
// passes are memory-bound, and the matrix is most of their traffic). Matrices are compressed
// row-major Eigen sparse matrices of any scalar type, columns n x 2 column-major Eigen matrices of
// any scalar type; sums are formed in double and stored in the destination's type.
//
// From a given number of rows on (and with two hardware threads), a pass can run its two columns
// on two threads instead (each reads the matrix itself: twice the traffic, less wall time only
// when a second core is free; off by default, see kThreadedColumnRows). Each column's sums are
// formed in the same order either way, so the results are the same bits with and without the
// second thread.
#pragma once

#include <Eigen/Core>
#include <Eigen/Sparse>
#include <limits>
#include <system_error>
#include <thread>
#include <type_traits>

namespace hcut::detail {

// The default rows from which a pass over a matrix runs its two columns on two threads: never. A
// thread per pass made the 1M-face square map slower in wall and CPU time on a machine whose cores
// were all busy (docs/performance.md); FixedBoundarySolverOptions::multigrid_threaded_rows turns
// it on.
inline constexpr long kThreadedColumnRows = std::numeric_limits<long>::max();

template <int N>
using ColumnIndex = std::integral_constant<int, N>;

// pass(first, count) does the work of columns [first, first + count) (ColumnIndex constants): once
// for both columns, or, from `threaded_rows` rows on, column 1 on a second thread and column 0 on
// the caller's. The two calls must touch disjoint data and must not throw.
template <class Pass>
void for_columns(Eigen::Index rows, const Pass& pass, long threaded_rows = kThreadedColumnRows) {
  static const bool two_threads = std::thread::hardware_concurrency() >= 2;
  if (rows < threaded_rows || !two_threads) {
    pass(ColumnIndex<0>{}, ColumnIndex<2>{});
    return;
  }
  std::thread second;
  try {
    second = std::thread([&pass] { pass(ColumnIndex<1>{}, ColumnIndex<1>{}); });
  } catch (const std::system_error&) {  // no thread to be had: both columns here
    pass(ColumnIndex<0>{}, ColumnIndex<2>{});
    return;
  }
  pass(ColumnIndex<0>{}, ColumnIndex<1>{});
  second.join();
}

// y = A x (Add false) or y += A x (Add true) on columns [First, First + Count).
template <bool Add, int First, int Count, class Matrix, class X, class Y>
void product_columns(const Matrix& A, const X& x, Y& y) {
  const Eigen::Index n = A.rows();
  const auto* outer = A.outerIndexPtr();
  const auto* inner = A.innerIndexPtr();
  const auto* value = A.valuePtr();
  const typename X::Scalar* xc[Count];
  typename Y::Scalar* yc[Count];
  for (int c = 0; c < Count; ++c) xc[c] = x.col(First + c).data(), yc[c] = y.col(First + c).data();
  for (Eigen::Index i = 0; i < n; ++i) {
    double s[Count] = {};
    for (auto k = outer[i]; k < outer[i + 1]; ++k) {
      const double a = value[k];
      for (int c = 0; c < Count; ++c) s[c] += a * xc[c][inner[k]];
    }
    for (int c = 0; c < Count; ++c) yc[c][i] = static_cast<typename Y::Scalar>(Add ? yc[c][i] + s[c] : s[c]);
  }
}

// y = A x (y is resized to A.rows() x 2).
template <class Matrix, class X, class Y>
void multiply_two_columns(const Matrix& A, const X& x, Y& y, long threaded_rows = kThreadedColumnRows) {
  y.resize(A.rows(), 2);
  for_columns(
      A.rows(), [&](auto first, auto count) { product_columns<false, first(), count()>(A, x, y); }, threaded_rows);
}

// y += A x (y has A.rows() rows).
template <class Matrix, class X, class Y>
void add_product_two_columns(const Matrix& A, const X& x, Y& y, long threaded_rows = kThreadedColumnRows) {
  for_columns(
      A.rows(), [&](auto first, auto count) { product_columns<true, first(), count()>(A, x, y); }, threaded_rows);
}

}  // namespace hcut::detail
