// The transpose of a compressed row-major matrix, its entries counted and scattered by halves of
// the rows on two threads when the worker takes the pass. Each of the transpose's rows lists the
// original rows in increasing order, as Eigen's transposed copy does: the same matrix, bit for bit.
#pragma once

#include <Eigen/Sparse>

#include <vector>

#include "param/detail/pass_worker.h"

namespace hcut::detail {

inline Eigen::SparseMatrix<double, Eigen::RowMajor> transpose_by_halves(
    const Eigen::SparseMatrix<double, Eigen::RowMajor>& P, const PassThreads& threads) {
  if (!P.isCompressed()) return Eigen::SparseMatrix<double, Eigen::RowMajor>(P.transpose());
  const long n = static_cast<long>(P.rows());
  const int cols = static_cast<int>(P.cols());
  const int* outer = P.outerIndexPtr();
  const int* inner = P.innerIndexPtr();
  const double* value = P.valuePtr();
  // The two halves of P's rows, [0, n / 2) and [n / 2, n): the same ones whether a pass is split or
  // run whole (for_two_parts), so that the scatter finds the counts it was sized by.
  const long bounds[3] = {0, n / 2, n};
  // count[h][j]: the entries of column j in half h of P's rows; then where half h's entries of
  // column j start in the transpose.
  std::vector<int> count[2];
  for_two_parts(
      n,
      [&](int h) {
        std::vector<int>& c = count[h];
        c.assign(cols, 0);
        for (int k = outer[bounds[h]]; k < outer[bounds[h + 1]]; ++k) ++c[inner[k]];
      },
      threads);
  Eigen::SparseMatrix<double, Eigen::RowMajor> R(P.cols(), P.rows());
  R.resizeNonZeros(P.nonZeros());
  int* r_outer = R.outerIndexPtr();
  int start = 0;
  for (int j = 0; j < cols; ++j) {
    r_outer[j] = start;
    const int c0 = count[0][j], c1 = count[1][j];
    count[0][j] = start;
    count[1][j] = start + c0;
    start += c0 + c1;
  }
  r_outer[cols] = start;
  // Half 0's rows fill the front of each of the transpose's rows, half 1's the rest: disjoint.
  int* r_inner = R.innerIndexPtr();
  double* r_value = R.valuePtr();
  for_two_parts(
      n,
      [&](int h) {
        std::vector<int>& next = count[h];
        for (long i = bounds[h]; i < bounds[h + 1]; ++i)
          for (int k = outer[i]; k < outer[i + 1]; ++k) {
            const int slot = next[inner[k]]++;
            r_inner[slot] = static_cast<int>(i);
            r_value[slot] = value[k];
          }
      },
      threads);
  return R;
}

}  // namespace hcut::detail
