#include "param/aggregation_multigrid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "mesh/errors.h"
#include "param/detail/two_columns.h"

namespace hcut {

namespace {

using RowMatrix = AggregationMultigrid::RowMatrix;

// Aggregate of every row (see the header); returns the number of aggregates in `count`.
std::vector<int> aggregate(const RowMatrix& A, double theta, int& count) {
  const int n = static_cast<int>(A.rows());
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const double* value = A.valuePtr();
  std::vector<double> strongest(n, 0.0);
  for (int i = 0; i < n; ++i)
    for (int k = outer[i]; k < outer[i + 1]; ++k)
      if (inner[k] != i) strongest[i] = std::max(strongest[i], std::abs(value[k]));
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

// One forward Gauss-Seidel sweep on A x = b from x = 0 (column c), then the residual b - A x.
// From zero, row i only sees the new values of the rows before it, and afterwards its residual is
// what the rows after it contribute: each row is read once for each half. Eigen's compressed rows
// are sorted by column, so each half is a contiguous range; diagonal[i] is row i's diagonal slot.
void forward_sweep_from_zero(const RowMatrix& A, const std::vector<int>& diagonal, const Eigen::MatrixX2d& b,
                             Eigen::MatrixX2d& x, Eigen::MatrixX2d& residual, int c) {
  const int n = static_cast<int>(A.rows());
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const double* value = A.valuePtr();
  for (int i = 0; i < n; ++i) {
    double s = b(i, c);
    const int d = diagonal[i];
    for (int k = outer[i]; k < d; ++k) s -= value[k] * x(inner[k], c);
    x(i, c) = s / value[d];
  }
  for (int i = 0; i < n; ++i) {
    double r = 0;
    for (int k = diagonal[i] + 1; k < outer[i + 1]; ++k) r -= value[k] * x(inner[k], c);
    residual(i, c) = r;
  }
}

// The slot of each row's diagonal entry; hcut::AlgorithmError if one is missing or zero.
std::vector<int> diagonal_slots(const RowMatrix& A) {
  const int n = static_cast<int>(A.rows());
  std::vector<int> slot(n);
  for (int i = 0; i < n; ++i) {
    const int* begin = A.innerIndexPtr() + A.outerIndexPtr()[i];
    const int* end = A.innerIndexPtr() + A.outerIndexPtr()[i + 1];
    const int* it = std::lower_bound(begin, end, i);
    if (it == end || *it != i || A.valuePtr()[it - A.innerIndexPtr()] == 0 ||
        !std::isfinite(A.valuePtr()[it - A.innerIndexPtr()]))
      throw AlgorithmError("multigrid: zero, non-finite or missing diagonal entry in row " + std::to_string(i));
    slot[i] = static_cast<int>(it - A.innerIndexPtr());
  }
  return slot;
}

// One backward Gauss-Seidel sweep on A x = b (column c).
void backward_sweep(const RowMatrix& A, const Eigen::MatrixX2d& b, Eigen::MatrixX2d& x, int c) {
  const int n = static_cast<int>(A.rows());
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const double* value = A.valuePtr();
  for (int i = n - 1; i >= 0; --i) {
    double s = b(i, c), diagonal = 0;
    for (int k = outer[i]; k < outer[i + 1]; ++k) {
      const int j = inner[k];
      if (j == i)
        diagonal = value[k];
      else
        s -= value[k] * x(j, c);
    }
    x(i, c) = s / diagonal;
  }
}

}  // namespace

void AggregationMultigrid::setup(const RowMatrix& A0, const Options& options) {
  levels_.clear();
  RowMatrix A = A0;
  A.makeCompressed();
  fine_nonzeros_ = A.nonZeros();
  while (A.rows() > options.coarsest_size) {
    Level level;
    level.diagonal = diagonal_slots(A);
    const Eigen::VectorXd inv_diagonal = inverse_diagonal(A);
    int count = 0;
    const std::vector<int> agg = aggregate(A, options.strength_threshold, count);
    if (count > 0.8 * A.rows()) break;  // no longer coarsening: solve this level directly
    const int n = static_cast<int>(A.rows());
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(n);
    for (int i = 0; i < n; ++i) t.emplace_back(i, agg[i], 1.0);
    RowMatrix P0(n, count);
    P0.setFromTriplets(t.begin(), t.end());
    const RowMatrix jacobi = inv_diagonal.asDiagonal() * A;
    const RowMatrix jacobi_p0 = jacobi * P0;
    level.P = P0 - (2.0 / 3.0) * jacobi_p0;
    level.R = RowMatrix(level.P.transpose());
    const RowMatrix AP = A * level.P;
    RowMatrix coarse = level.R * AP;
    if (!levels_.empty()) level.A = std::move(A);  // level 0's matrix is the caller's
    levels_.push_back(std::move(level));
    A = std::move(coarse);
  }
  inverse_diagonal(A);  // checks the coarsest diagonal too
  work_.assign(levels_.size(), Workspace{});
  coarsest_ = A;
  coarsest_.makeCompressed();
  coarsest_lu_.analyzePattern(coarsest_);
  coarsest_lu_.factorize(coarsest_);
  if (coarsest_lu_.info() != Eigen::Success)
    throw AlgorithmError("multigrid: the coarsest system (" + std::to_string(coarsest_.rows()) +
                         " unknowns) is singular");
}

std::vector<int> AggregationMultigrid::level_sizes() const {
  std::vector<int> sizes;
  for (const Level& l : levels_) sizes.push_back(static_cast<int>(l.P.rows()));
  sizes.push_back(static_cast<int>(coarsest_.rows()));
  return sizes;
}

void AggregationMultigrid::cycle(int l, const RowMatrix& fine, const Eigen::MatrixX2d& b, Eigen::MatrixX2d& x) const {
  if (l == static_cast<int>(levels_.size())) {
    x = coarsest_lu_.solve(b);
    return;
  }
  const Level& level = levels_[l];
  const RowMatrix& A = l == 0 ? fine : level.A;
  const long n = A.rows();
  Workspace& w = work_[l];
  w.residual.resize(n, 2);
  w.coarse_b.resize(level.R.rows(), 2);
  x.resize(n, 2);
  detail::for_both_columns(n, [&](int c) {
    forward_sweep_from_zero(A, level.diagonal, b, x, w.residual, c);
    w.coarse_b.col(c).noalias() = level.R * w.residual.col(c);
  });
  Eigen::MatrixX2d& coarse_x = w.coarse_x;
  cycle(l + 1, fine, w.coarse_b, coarse_x);
  detail::for_both_columns(n, [&](int c) {
    x.col(c).noalias() += level.P * coarse_x.col(c);
    backward_sweep(A, b, x, c);
  });
}

void AggregationMultigrid::apply(const RowMatrix& fine, const Eigen::MatrixX2d& b, Eigen::MatrixX2d& x) const {
  if (!levels_.empty()) {
    const std::vector<int>& d = levels_.front().diagonal;
    if (!fine.isCompressed() || fine.rows() != static_cast<Eigen::Index>(d.size()) || fine.nonZeros() != fine_nonzeros_)
      throw std::invalid_argument("multigrid: the fine matrix must have the setup matrix's pattern");
    for (std::size_t i = 0; i < d.size(); ++i)  // new values: a zero diagonal would divide by zero
      if (fine.valuePtr()[d[i]] == 0)
        throw AlgorithmError("multigrid: zero diagonal entry in row " + std::to_string(i));
  }
  cycle(0, fine, b, x);
}

}  // namespace hcut
