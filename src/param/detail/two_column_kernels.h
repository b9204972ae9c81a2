// Sparse products on the two columns (u and v) of a parameterization at once: each pass reads the
// matrix once for both columns, where two single-column products would read it twice (these
// passes are memory-bound, and the matrix is most of their traffic). Matrices are compressed
// row-major Eigen sparse matrices of any scalar type, columns n x 2 column-major Eigen matrices of
// any scalar type; sums are formed in double and stored in the destination's type.
//
// With a PassWorker (detail/pass_worker.h) and from PassThreads::min_rows rows on, a pass runs on
// two threads: the products each on half of the rows (both columns; every row's sum is formed as
// on one thread), the passes that must run through the rows in order (Gauss-Seidel) each on one
// column. The results are the same bits with and without the second thread.
#pragma once

#include <Eigen/Core>
#include <Eigen/Sparse>
#include <algorithm>
#include <type_traits>

#include "param/detail/pass_worker.h"

namespace hcut::detail {

template <int N>
using ColumnIndex = std::integral_constant<int, N>;

// pass(first, count) does the work of columns [first, first + count) (ColumnIndex constants): once
// for both columns, or, when `threads` splits `rows`, column 1 on the worker and column 0 on the
// caller's thread. The two calls must touch disjoint data and must not throw.
template <class Pass>
void for_columns(Eigen::Index rows, const Pass& pass, const PassThreads& threads = {}) {
  if (!threads.split(static_cast<long>(rows))) {
    pass(ColumnIndex<0>{}, ColumnIndex<2>{});
    return;
  }
  threads.worker->run(
      [&pass](int part) {
        if (part == 0)
          pass(ColumnIndex<0>{}, ColumnIndex<1>{});
        else
          pass(ColumnIndex<1>{}, ColumnIndex<1>{});
      },
      [&pass] { pass(ColumnIndex<0>{}, ColumnIndex<2>{}); });
}

// column(c) for c = 0 and 1, on two threads when `threads` splits `rows` (the same rule as
// for_columns, for passes written for one column at a time).
template <class Column>
void for_each_column(Eigen::Index rows, const Column& column, const PassThreads& threads = {}) {
  if (!threads.split(static_cast<long>(rows))) {
    column(0);
    column(1);
    return;
  }
  threads.worker->run(column, [&column] {
    column(0);
    column(1);
  });
}

// rows_pass(begin, end) over rows [0, n) of A: at once, or, when `threads` splits n, in two parts
// of about equal nonzeros, the second on the worker. The parts must not throw.
template <class Matrix, class RowsPass>
void for_row_halves(const Matrix& A, const RowsPass& rows_pass, const PassThreads& threads = {}) {
  const Eigen::Index n = A.rows();
  if (!threads.split(static_cast<long>(n))) {
    rows_pass(Eigen::Index(0), n);
    return;
  }
  const auto* outer = A.outerIndexPtr();
  const auto half = outer[n] / 2;
  const Eigen::Index mid = std::upper_bound(outer, outer + n, half) - outer;
  threads.worker->run([&](int part) { part == 0 ? rows_pass(Eigen::Index(0), mid) : rows_pass(mid, n); },
                      [&] { rows_pass(Eigen::Index(0), n); });
}

// y = A x (Add false) or y += A x (Add true) on columns [First, First + Count), rows [begin, end).
template <bool Add, int First, int Count, class Matrix, class X, class Y>
void product_columns(const Matrix& A, const X& x, Y& y, Eigen::Index begin, Eigen::Index end) {
  const auto* outer = A.outerIndexPtr();
  const auto* inner = A.innerIndexPtr();
  const auto* value = A.valuePtr();
  const typename X::Scalar* xc[Count];
  typename Y::Scalar* yc[Count];
  for (int c = 0; c < Count; ++c) xc[c] = x.col(First + c).data(), yc[c] = y.col(First + c).data();
  for (Eigen::Index i = begin; i < end; ++i) {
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
void multiply_two_columns(const Matrix& A, const X& x, Y& y, const PassThreads& threads = {}) {
  y.resize(A.rows(), 2);
  for_row_halves(
      A, [&](Eigen::Index begin, Eigen::Index end) { product_columns<false, 0, 2>(A, x, y, begin, end); }, threads);
}

// y += A x (y has A.rows() rows).
template <class Matrix, class X, class Y>
void add_product_two_columns(const Matrix& A, const X& x, Y& y, const PassThreads& threads = {}) {
  for_row_halves(
      A, [&](Eigen::Index begin, Eigen::Index end) { product_columns<true, 0, 2>(A, x, y, begin, end); }, threads);
}

}  // namespace hcut::detail
