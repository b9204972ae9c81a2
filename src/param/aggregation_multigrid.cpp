#include "param/aggregation_multigrid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "mesh/errors.h"
#include "param/detail/gauss_seidel_sweeps.h"
#include "param/detail/pass_worker.h"
#include "param/detail/row_halves.h"
#include "param/detail/transpose_by_halves.h"
#include "param/detail/two_column_kernels.h"

namespace hcut {

namespace {

using RowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

// Aggregate of every row (see the header); returns the number of aggregates in `count`. The
// rows' strongest couplings are found by halves of the rows (`threads`), the greedy aggregation
// itself runs in row order.
std::vector<int> aggregate(const RowMatrix& A, double theta, int& count, const detail::PassThreads& threads) {
  const int n = static_cast<int>(A.rows());
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const double* value = A.valuePtr();
  std::vector<double> strongest(n, 0.0);
  detail::for_halves(
      n,
      [&](long begin, long end) {
        for (int i = static_cast<int>(begin); i < static_cast<int>(end); ++i)
          for (int k = outer[i]; k < outer[i + 1]; ++k)
            if (inner[k] != i) strongest[i] = std::max(strongest[i], std::abs(value[k]));
      },
      threads);
  auto strong = [&](int i, int k) { return inner[k] != i && std::abs(value[k]) >= theta * strongest[i]; };
  std::vector<int> agg(n, -1);
  count = 0;
  for (int i = 0; i < n; ++i) {
    if (agg[i] >= 0) continue;
    bool free = true;
    for (int k = outer[i]; k < outer[i + 1] && free; ++k)
      if (strong(i, k) && agg[inner[k]] >= 0) free = false;
    if (!free) continue;
    agg[i] = count;
    for (int k = outer[i]; k < outer[i + 1]; ++k)
      if (strong(i, k)) agg[inner[k]] = count;
    ++count;
  }
  for (int i = 0; i < n; ++i) {
    if (agg[i] >= 0) continue;
    int best = -1;
    double best_value = -1;
    for (int k = outer[i]; k < outer[i + 1]; ++k)
      if (inner[k] != i && agg[inner[k]] >= 0 && std::abs(value[k]) > best_value)
        best_value = std::abs(value[k]), best = agg[inner[k]];
    agg[i] = best >= 0 ? best : count++;
  }
  return agg;
}

Eigen::VectorXd inverse_diagonal(const RowMatrix& A) {
  Eigen::VectorXd d(A.rows());
  for (int i = 0; i < A.rows(); ++i) {
    const double a = A.coeff(i, i);
    if (a == 0 || !std::isfinite(a))
      throw AlgorithmError("multigrid: zero or non-finite diagonal entry in row " + std::to_string(i));
    d[i] = 1 / a;
  }
  return d;
}

// The slot of each row's diagonal entry, found by halves of the rows (on two threads when
// `threads` splits them); hcut::AlgorithmError if one is missing or zero (the first such row).
std::vector<int> diagonal_slots(const RowMatrix& A, const detail::PassThreads& threads) {
  const int n = static_cast<int>(A.rows());
  std::vector<int> slot(n);
  int bad[2] = {n, n};  // each half's first row without a usable diagonal
  detail::for_halves(
      n,
      [&](long begin, long end) {
        for (int i = static_cast<int>(begin); i < static_cast<int>(end); ++i) {
          const int* first = A.innerIndexPtr() + A.outerIndexPtr()[i];
          const int* last = A.innerIndexPtr() + A.outerIndexPtr()[i + 1];
          const int* it = std::lower_bound(first, last, i);
          if (it == last || *it != i || A.valuePtr()[it - A.innerIndexPtr()] == 0 ||
              !std::isfinite(A.valuePtr()[it - A.innerIndexPtr()])) {
            bad[begin == 0 ? 0 : 1] = i;
            return;
          }
          slot[i] = static_cast<int>(it - A.innerIndexPtr());
        }
      },
      threads);
  if (const int i = std::min(bad[0], bad[1]); i < n)
    throw AlgorithmError("multigrid: zero, non-finite or missing diagonal entry in row " + std::to_string(i));
  return slot;
}

using detail::RowBlock;

// The matrix whose rows are block(begin, end)'s over [0, rows): at once, or, when `threads` splits
// `rows`, the two halves of the rows on two threads, joined (detail::build_by_row_halves).
template <class MakeBlock>
RowMatrix matrix_by_row_halves(Eigen::Index rows, Eigen::Index cols, const MakeBlock& block,
                               const detail::PassThreads& threads) {
  RowMatrix M(rows, cols);
  detail::build_by_row_halves(
      M, static_cast<long>(rows),
      [&](long begin, long end, RowBlock& out) { out = block(static_cast<int>(begin), static_cast<int>(end)); },
      detail::copy_block_values, [](int, int, int) {}, threads);
  return M;
}

// A compressed copy of A; its entries copied in two halves on two threads when `threads` splits
// its rows.
RowMatrix compressed_copy(const RowMatrix& A, const detail::PassThreads& threads) {
  RowMatrix M(A.rows(), A.cols());
  if (!A.isCompressed()) {
    M = A;
    M.makeCompressed();
    return M;
  }
  const Eigen::Index nnz = A.nonZeros(), half = nnz / 2;
  M.resizeNonZeros(nnz);
  std::copy(A.outerIndexPtr(), A.outerIndexPtr() + A.rows() + 1, M.outerIndexPtr());
  detail::for_two_parts(
      static_cast<long>(A.rows()),
      [&](int k) {
        const Eigen::Index begin = k == 0 ? 0 : half, end = k == 0 ? half : nnz;
        std::copy(A.innerIndexPtr() + begin, A.innerIndexPtr() + end, M.innerIndexPtr() + begin);
        std::copy(A.valuePtr() + begin, A.valuePtr() + end, M.valuePtr() + begin);
      },
      threads);
  return M;
}

// Rows [begin, end) of the smoothed prolongation P = P0 - omega (D^{-1} A) P0 of the aggregates
// `agg` (P0's column of row i is agg[i]): row i holds the aggregates of row i's entries, each the
// sum of its entries' a_ik / d_i in column order (the summation order of the products this stands
// for).
RowBlock smoothed_prolongation_rows(const RowMatrix& A, const std::vector<int>& diagonal, const std::vector<int>& agg,
                                    double omega, int begin, int end) {
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const double* value = A.valuePtr();
  RowBlock p;
  p.outer.reserve(end - begin + 1);
  p.inner.reserve(outer[end] - outer[begin]);
  p.value.reserve(outer[end] - outer[begin]);
  std::vector<std::pair<int, double>> row;  // (aggregate, a_ik / d_i), column order within an aggregate
  for (int i = begin; i < end; ++i) {
    const double inv_diagonal = 1 / value[diagonal[i]];
    row.clear();
    for (int k = outer[i]; k < outer[i + 1]; ++k) row.emplace_back(agg[inner[k]], inv_diagonal * value[k]);
    // By aggregate, keeping the column order within one (a stable insertion sort: a row has a few
    // entries).
    for (std::size_t k = 1; k < row.size(); ++k)
      for (std::size_t j = k; j > 0 && row[j].first < row[j - 1].first; --j) std::swap(row[j], row[j - 1]);
    for (std::size_t k = 0; k < row.size();) {
      const int column = row[k].first;
      double sum = row[k].second;
      for (++k; k < row.size() && row[k].first == column; ++k) sum += row[k].second;
      p.inner.push_back(column);
      p.value.push_back((column == agg[i] ? 1.0 : 0.0) - omega * sum);
    }
    p.outer.push_back(static_cast<int>(p.inner.size()));
  }
  return p;
}

// Rows [begin, end) of X Y, two compressed row-major matrices, row by row into a dense accumulator
// (F. G. Gustavson, "Two fast algorithms for sparse matrices: multiplication and permuted
// transposition", ACM TOMS 4(3), 1978); each row's columns sorted.
RowBlock sparse_product_rows(const RowMatrix& X, const RowMatrix& Y, int begin, int end) {
  const int cols = static_cast<int>(Y.cols());
  const int* xo = X.outerIndexPtr();
  const int* xi = X.innerIndexPtr();
  const double* xv = X.valuePtr();
  const int* yo = Y.outerIndexPtr();
  const int* yi = Y.innerIndexPtr();
  const double* yv = Y.valuePtr();
  std::vector<int> mark(cols, -1), row;
  std::vector<double> sum(cols, 0.0);
  RowBlock p;
  p.outer.reserve(end - begin + 1);
  p.inner.reserve(static_cast<std::size_t>(xo[end] - xo[begin]) * 2);
  p.value.reserve(p.inner.capacity());
  for (int i = begin; i < end; ++i) {
    row.clear();
    for (int k = xo[i]; k < xo[i + 1]; ++k) {
      const double a = xv[k];
      const int r = xi[k];
      for (int l = yo[r]; l < yo[r + 1]; ++l) {
        const int j = yi[l];
        if (mark[j] != i) {
          mark[j] = i;
          sum[j] = 0;
          row.push_back(j);
        }
        sum[j] += a * yv[l];
      }
    }
    std::sort(row.begin(), row.end());
    for (int j : row) {
      p.inner.push_back(j);
      p.value.push_back(sum[j]);
    }
    p.outer.push_back(static_cast<int>(p.inner.size()));
  }
  return p;
}

RowMatrix smoothed_prolongation(const RowMatrix& A, const std::vector<int>& diagonal, const std::vector<int>& agg,
                                int count, double omega, const detail::PassThreads& threads) {
  return matrix_by_row_halves(
      A.rows(), count,
      [&](int begin, int end) { return smoothed_prolongation_rows(A, diagonal, agg, omega, begin, end); }, threads);
}

RowMatrix sparse_product(const RowMatrix& X, const RowMatrix& Y, const detail::PassThreads& threads) {
  return matrix_by_row_halves(
      X.rows(), Y.cols(), [&](int begin, int end) { return sparse_product_rows(X, Y, begin, end); }, threads);
}

}  // namespace

template <class Scalar>
void BasicAggregationMultigrid<Scalar>::setup(const RowMatrix& A0, const Options& options) {
  levels_.clear();
  threads_ = options.threads;
  RowMatrix A = compressed_copy(A0, options.threads);
  while (A.rows() > options.coarsest_size) {
    Level level;
    // Each level's passes use the second thread as the cycle's do (from threads.min_rows rows on).
    const detail::PassThreads threads = options.threads.as_for(static_cast<long>(A.rows()));
    level.diagonal = diagonal_slots(A, threads);
    int count = 0;
    const std::vector<int> agg = aggregate(A, options.strength_threshold, count, threads);
    if (count > 0.8 * A.rows()) break;  // no longer coarsening: solve this level directly
    RowMatrix P = smoothed_prolongation(A, level.diagonal, agg, count, 2.0 / 3.0, threads);
    RowMatrix R = detail::transpose_by_halves(P, threads);
    RowMatrix coarse = sparse_product(R, sparse_product(A, P, threads), threads);
    // Eigen 3.4's sparse matrices have no move assignment: swapped in rather than copied.
    if constexpr (std::is_same_v<Scalar, double>) {
      level.A.swap(A);
      level.P.swap(P);
      level.R.swap(R);
    } else {
      level.A = A.cast<Scalar>();
      level.P = P.cast<Scalar>();
      level.R = R.cast<Scalar>();
    }
    for (Matrix* m : {&level.A, &level.P, &level.R}) m->makeCompressed();
    levels_.push_back(std::move(level));
    A.swap(coarse);
  }
  inverse_diagonal(A);  // checks the coarsest diagonal too
  work_.assign(levels_.size(), Workspace{});
  coarsest_rows_ = A.rows();
  coarsest_ = A;
  coarsest_.makeCompressed();
  coarsest_lu_.analyzePattern(coarsest_);
  coarsest_lu_.factorize(coarsest_);
  if (coarsest_lu_.info() != Eigen::Success)
    throw AlgorithmError("multigrid: the coarsest system (" + std::to_string(coarsest_.rows()) +
                         " unknowns) is singular");
}

template <class Scalar>
void BasicAggregationMultigrid<Scalar>::set_fine_values(const RowMatrix& A) {
  if (levels_.empty()) {  // the whole system is the coarsest one
    if (!A.isCompressed() || A.rows() != coarsest_rows_ || A.nonZeros() != coarsest_.nonZeros())
      throw std::invalid_argument("multigrid: the fine matrix must have the setup matrix's pattern");
    inverse_diagonal(A);
    coarsest_ = A;
    coarsest_lu_.factorize(coarsest_);
    if (coarsest_lu_.info() != Eigen::Success) throw AlgorithmError("multigrid: the system is singular");
    return;
  }
  Level& fine = levels_.front();
  if (!A.isCompressed() || A.rows() != fine.A.rows() || A.nonZeros() != fine.A.nonZeros() ||
      !std::equal(A.outerIndexPtr(), A.outerIndexPtr() + A.rows() + 1, fine.A.outerIndexPtr()) ||
      !std::equal(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros(), fine.A.innerIndexPtr()))
    throw std::invalid_argument("multigrid: the fine matrix must have the setup matrix's pattern");
  for (std::size_t i = 0; i < fine.diagonal.size(); ++i) {
    const double a = A.valuePtr()[fine.diagonal[i]];
    if (a == 0 || !std::isfinite(a))
      throw AlgorithmError("multigrid: zero or non-finite diagonal entry in row " + std::to_string(i));
  }
  std::transform(A.valuePtr(), A.valuePtr() + A.nonZeros(), fine.A.valuePtr(),
                 [](double a) { return static_cast<Scalar>(a); });
}

template <class Scalar>
std::vector<int> BasicAggregationMultigrid<Scalar>::level_sizes() const {
  std::vector<int> sizes;
  for (const Level& l : levels_) sizes.push_back(static_cast<int>(l.A.rows()));
  sizes.push_back(static_cast<int>(coarsest_rows_));
  return sizes;
}

template <class Scalar>
template <class B, class X>
void BasicAggregationMultigrid<Scalar>::solve_coarsest(const B& b, X& x) const {
  coarsest_b_ = b.template cast<double>();
  coarsest_x_ = coarsest_lu_.solve(coarsest_b_);
  x = coarsest_x_.template cast<typename X::Scalar>();
}

template <class Scalar>
template <class B, class X>
void BasicAggregationMultigrid<Scalar>::cycle(int l, const B& b, X& x) const {
  if (l == static_cast<int>(levels_.size())) {
    solve_coarsest(b, x);
    return;
  }
  const Level& level = levels_[l];
  const Eigen::Index n = level.A.rows();
  Workspace& w = work_[l];
  w.residual.resize(n, 2);
  x.resize(n, 2);
  const detail::PassThreads& threaded = threads_;
  detail::for_columns(
      n,
      [&](auto first, auto count) { detail::forward_sweep_from_zero<first(), count()>(level.A, level.diagonal, b, x); },
      threaded);
  detail::for_row_halves(
      level.A,
      [&](Eigen::Index begin, Eigen::Index end) {
        detail::residual_after_forward_sweep(level.A, level.diagonal, x, w.residual, begin, end);
      },
      threaded);
  // R has the coarse level's rows but reads this level's columns: split as this level is.
  detail::multiply_two_columns(level.R, w.residual, w.coarse_b, threaded.as_for(static_cast<long>(n)));
  cycle(l + 1, w.coarse_b, w.coarse_x);
  detail::add_product_two_columns(level.P, w.coarse_x, x, threaded);
  detail::for_columns(
      n, [&](auto first, auto count) { detail::backward_sweep<first(), count()>(level.A, level.diagonal, b, x); },
      threaded);
}

template <class Scalar>
void BasicAggregationMultigrid<Scalar>::apply(const Eigen::MatrixX2d& b, Eigen::MatrixX2d& x) const {
  if (b.rows() != (levels_.empty() ? coarsest_rows_ : levels_.front().A.rows()))
    throw std::invalid_argument("multigrid: right-hand side of the wrong size");
  cycle(0, b, x);
}

template class BasicAggregationMultigrid<double>;
template class BasicAggregationMultigrid<float>;

}  // namespace hcut
