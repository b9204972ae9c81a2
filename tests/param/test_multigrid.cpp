// Smoothed-aggregation multigrid (aggregation_multigrid.h) and the two-column BiCGSTAB
// (two_column_bicgstab.h) on a grid Laplacian and a nonsymmetric M-matrix like the
// parameterization's, against a direct solve.
#include <gtest/gtest.h>

#include <Eigen/SparseLU>
#include <random>

#include "param/aggregation_multigrid.h"
#include "param/detail/two_columns.h"
#include "param/two_column_bicgstab.h"

namespace hcut {
namespace {

using RowMatrix = AggregationMultigrid::RowMatrix;

// Rows of a k x k grid's interior unknowns: unit diagonal, the four neighbours' weights drawn at
// random and scaled to sum 0.999 (an M-matrix, not symmetric, like the mean-value rows).
RowMatrix grid_system(int k, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> weight(0.2, 1.0);
  std::vector<Eigen::Triplet<double>> t;
  auto id = [k](int i, int j) { return i * k + j; };
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) {
      const int r = id(i, j);
      t.emplace_back(r, r, 1.0);
      double w[4], sum = 0;
      for (double& x : w) sum += x = weight(rng);
      const int di[4] = {-1, 1, 0, 0}, dj[4] = {0, 0, -1, 1};
      for (int n = 0; n < 4; ++n) {
        const int a = i + di[n], b = j + dj[n];
        if (a >= 0 && a < k && b >= 0 && b < k) t.emplace_back(r, id(a, b), -0.999 * w[n] / sum);
      }
    }
  RowMatrix A(k * k, k * k);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

Eigen::MatrixX2d direct_solve(const RowMatrix& A, const Eigen::MatrixX2d& b) {
  Eigen::SparseMatrix<double> C = A;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(C);
  return lu.solve(b);
}

TEST(AggregationMultigrid, BuildsShrinkingLevels) {
  const RowMatrix A = grid_system(60, 1);
  AggregationMultigrid mg;
  mg.setup(A);
  const std::vector<int> sizes = mg.level_sizes();
  ASSERT_GE(sizes.size(), 2u);
  EXPECT_EQ(sizes.front(), 3600);
  for (std::size_t l = 1; l < sizes.size(); ++l) EXPECT_LT(sizes[l], sizes[l - 1] / 3);
  EXPECT_LE(sizes.back(), AggregationMultigrid::Options{}.coarsest_size);
}

TEST(AggregationMultigrid, CycleIsAConvergentIteration) {
  // As a stationary iteration x <- x + M(b - A x), the error must fall fast on every step.
  const RowMatrix A = grid_system(60, 2);
  AggregationMultigrid mg;
  mg.setup(A);
  const Eigen::MatrixX2d b = Eigen::MatrixX2d::Random(A.rows(), 2);
  const Eigen::MatrixX2d exact = direct_solve(A, b);
  Eigen::MatrixX2d x = Eigen::MatrixX2d::Zero(A.rows(), 2), z;
  double error = exact.norm();
  for (int it = 0; it < 8; ++it) {
    mg.apply(A, b - A * x, z);
    x += z;
    const double e = (x - exact).norm();
    EXPECT_LT(e, 0.5 * error) << "cycle " << it;
    error = e;
  }
}

TEST(AggregationMultigrid, ZeroDiagonalIsAnError) {
  RowMatrix A = grid_system(30, 3);
  A.coeffRef(5, 5) = 0;
  AggregationMultigrid mg;
  EXPECT_THROW(mg.setup(A), std::runtime_error);
}

TEST(TwoColumnBicgstab, SolvesBothColumnsToTheTolerance) {
  const RowMatrix A = grid_system(80, 4);
  AggregationMultigrid mg;
  mg.setup(A);
  Eigen::MatrixX2d b = Eigen::MatrixX2d::Random(A.rows(), 2);
  b.col(1) *= 1e-3;  // columns of different scale converge on their own
  const Eigen::MatrixX2d exact = direct_solve(A, b);
  Eigen::MatrixX2d x = Eigen::MatrixX2d::Zero(A.rows(), 2);
  const TwoColumnBicgstabResult r = two_column_bicgstab(
      A, b, x, [&](const Eigen::MatrixX2d& v, Eigen::MatrixX2d& z) { mg.apply(A, v, z); }, {1e-13, 200});
  ASSERT_TRUE(r.converged);
  EXPECT_GT(r.iterations, 0);
  EXPECT_LT(r.iterations, 40);
  for (int c = 0; c < 2; ++c) {
    EXPECT_LE((b.col(c) - A * x.col(c)).norm(), 1e-13 * b.col(c).norm() * 1.0001) << c;
    EXPECT_LE((x.col(c) - exact.col(c)).cwiseAbs().maxCoeff(), 1e-9 * exact.col(c).cwiseAbs().maxCoeff()) << c;
  }
}

TEST(TwoColumnBicgstab, ZeroColumnAndExactStartNeedNoWork) {
  const RowMatrix A = grid_system(20, 5);
  Eigen::MatrixX2d b = Eigen::MatrixX2d::Zero(A.rows(), 2);
  Eigen::MatrixX2d x = Eigen::MatrixX2d::Zero(A.rows(), 2);
  const auto identity = [](const Eigen::MatrixX2d& v, Eigen::MatrixX2d& z) { z = v; };
  const TwoColumnBicgstabResult r = two_column_bicgstab(A, b, x, identity);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(x.norm(), 0);
}

TEST(TwoColumnBicgstab, ReportsNonConvergence) {
  const RowMatrix A = grid_system(40, 6);
  const Eigen::MatrixX2d b = Eigen::MatrixX2d::Random(A.rows(), 2);
  Eigen::MatrixX2d x = Eigen::MatrixX2d::Zero(A.rows(), 2);
  const auto identity = [](const Eigen::MatrixX2d& v, Eigen::MatrixX2d& z) { z = v; };
  const TwoColumnBicgstabResult r = two_column_bicgstab(A, b, x, identity, {1e-14, 3});
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.iterations, 3);
  EXPECT_GT(r.relative_residual, 1e-14);
}

TEST(ForBothColumns, RunsEachColumnOnceOnEitherPath) {
  for (long rows : {10L, detail::kParallelColumnRows}) {
    int calls[2] = {0, 0};
    detail::for_both_columns(rows, [&](int c) { ++calls[c]; });
    EXPECT_EQ(calls[0], 1) << rows;
    EXPECT_EQ(calls[1], 1) << rows;
  }
}

TEST(ForBothColumns, AnExceptionOfEitherColumnReachesTheCaller) {
  for (int failing : {0, 1}) {
    for (long rows : {10L, detail::kParallelColumnRows}) {
      EXPECT_THROW(detail::for_both_columns(rows,
                                            [&](int c) {
                                              if (c == failing) throw std::runtime_error("column failed");
                                            }),
                   std::runtime_error)
          << failing << " " << rows;
    }
  }
}

}  // namespace
}  // namespace hcut
