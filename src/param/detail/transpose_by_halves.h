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
  const auto half = [](long begin) { return begin == 0 ? 0 : 1; };
  // count[h][j]: the entries of column j in half h of P's rows; then where half h's entries of
  // column j start in the transpose.
  std::vector<int> count[2];
  for_halves(
      n,
      [&](long begin, long end) {
        std::vector<int>& c = count[half(begin)];
        c.assign(cols, 0);
        for (int k = outer[begin]; k < outer[end]; ++k) ++c[inner[k]];
      },
      threads);
  if (count[1].empty()) count[1].assign(cols, 0);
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
  for_halves(
      n,
      [&](long begin, long end) {
        std::vector<int>& next = count[half(begin)];
        for (long i = begin; i < end; ++i)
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
