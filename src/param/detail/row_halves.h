// A compressed sparse matrix built by halves of its rows (or columns, for a column-major one): each
// half into a block of its own, on two threads when the worker takes the pass, then joined into
// the matrix. Each row is built the same way in either case, so the same bits.
#pragma once

#include <algorithm>
#include <cstddef>
#include <exception>
#include <vector>

#include "param/detail/pass_worker.h"

namespace hcut::detail {

// Rows [begin, end) of a compressed matrix: outer[k] is where row begin + k starts in inner and
// value (outer[0] = 0); value may stay empty when the caller fills the values itself.
struct RowBlock {
  std::vector<int> outer{0}, inner;
  std::vector<double> value;
};

// Sets M (outer size n) to the rows that make_block(begin, end, block) writes over [0, n): at once,
// or, when `threads` splits n, the halves [0, n / 2) and [n / 2, n) on two threads. An exception in
// either half is rethrown after both are done. The join runs in two parts (on two threads when n
// is split): part k copies block k's inner indices into M, then calls
// values(k, block, M.valuePtr() + offset) for its values and after_copy(k, first_row, offset),
// where first_row and offset are the block's first row and first slot in M (0 and 0 for block 0;
// for block 1, block 0's number of rows and of entries, also when block 1 is empty).
template <class Matrix, class MakeBlock, class Values, class AfterCopy>
void build_by_row_halves(Matrix& M, long n, const MakeBlock& make_block, const Values& values,
                         const AfterCopy& after_copy, const PassThreads& threads) {
  RowBlock part[2];
  std::exception_ptr error[2];
  for_halves(
      n,
      [&](long begin, long end) {
        const int k = begin == 0 ? 0 : 1;
        try {
          make_block(begin, end, part[k]);
        } catch (...) {
          error[k] = std::current_exception();
        }
      },
      threads);
  for (const std::exception_ptr& e : error)
    if (e) std::rethrow_exception(e);
  const int rows0 = static_cast<int>(part[0].outer.size()) - 1;
  const int nnz0 = part[0].outer.back();
  M.resizeNonZeros(static_cast<decltype(M.nonZeros())>(part[0].inner.size() + part[1].inner.size()));
  int* outer = M.outerIndexPtr();
  std::copy(part[0].outer.begin(), part[0].outer.end(), outer);
  for (std::size_t k = 1; k < part[1].outer.size(); ++k) outer[rows0 + k] = nnz0 + part[1].outer[k];
  // The two parts touch disjoint ranges of M's arrays.
  for_two_parts(
      n,
      [&](int k) {
        const int offset = k == 0 ? 0 : nnz0;
        std::copy(part[k].inner.begin(), part[k].inner.end(), M.innerIndexPtr() + offset);
        values(k, static_cast<const RowBlock&>(part[k]), M.valuePtr() + offset);
        after_copy(k, k == 0 ? 0 : rows0, offset);
      },
      threads);
}

// The values hook that copies each block's own values.
inline void copy_block_values(int, const RowBlock& block, double* out) {
  std::copy(block.value.begin(), block.value.end(), out);
}

}  // namespace hcut::detail
