// Smoothed-aggregation multigrid (aggregation_multigrid.h, in double and in single precision), the
// two-column sparse products (detail/two_column_kernels.h) and the two-column BiCGSTAB
// (two_column_bicgstab.h) on a nonsymmetric M-matrix like the parameterization's, against a
// direct solve and Eigen's own products.
#include <gtest/gtest.h>

#include <Eigen/SparseLU>
#include <algorithm>
#include <random>

#include "param/aggregation_multigrid.h"
#include "mesh/errors.h"
#include "param/detail/transpose_by_halves.h"
#include "param/detail/two_column_kernels.h"
#include "param/two_column_bicgstab.h"

namespace hcut {
namespace {

using RowMatrix = AggregationMultigrid::RowMatrix;

template <class T>
class Multigrid : public testing::Test {};
using Precisions = testing::Types<AggregationMultigrid, SinglePrecisionAggregationMultigrid>;
TYPED_TEST_SUITE(Multigrid, Precisions);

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

TYPED_TEST(Multigrid, BuildsShrinkingLevels) {
  const RowMatrix A = grid_system(60, 1);
  TypeParam mg;
  mg.setup(A);
  const std::vector<int> sizes = mg.level_sizes();
  ASSERT_GE(sizes.size(), 2u);
  EXPECT_EQ(sizes.front(), 3600);
  for (std::size_t l = 1; l < sizes.size(); ++l) EXPECT_LT(sizes[l], sizes[l - 1] / 3);
  EXPECT_LE(sizes.back(), AggregationMultigrid::Options{}.coarsest_size);
}

TYPED_TEST(Multigrid, CycleIsAConvergentIteration) {
  // As a stationary iteration x <- x + M(b - A x), the error must fall fast on every step.
  const RowMatrix A = grid_system(60, 2);
  TypeParam mg;
  mg.setup(A);
  const Eigen::MatrixX2d b = Eigen::MatrixX2d::Random(A.rows(), 2);
  const Eigen::MatrixX2d exact = direct_solve(A, b);
  Eigen::MatrixX2d x = Eigen::MatrixX2d::Zero(A.rows(), 2), z;
  double error = exact.norm();
  for (int it = 0; it < 8; ++it) {
    mg.apply(b - A * x, z);
    x += z;
    const double e = (x - exact).norm();
    EXPECT_LT(e, 0.5 * error) << "cycle " << it;
    error = e;
  }
}

TYPED_TEST(Multigrid, ZeroDiagonalIsAnError) {
  RowMatrix A = grid_system(30, 3);
  A.coeffRef(5, 5) = 0;
  TypeParam mg;
  EXPECT_THROW(mg.setup(A), AlgorithmError);
}

// New fine values (as a stretch reweighting makes them: the same pattern, weights changed by up to
// 15%, each row's sum kept): the cycle smooths with them and converges on the new system; another pattern or a zero
// diagonal is refused.
TYPED_TEST(Multigrid, NewFineValues) {
  const RowMatrix A = grid_system(60, 7);
  RowMatrix B = A;
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> factor(0.85, 1.0);
  for (int i = 0; i < B.outerSize(); ++i) {  // each row's off-diagonal sum kept, as the rescaled rows keep it
    double before = 0, after = 0;
    for (RowMatrix::InnerIterator it(B, i); it; ++it)
      if (it.col() != it.row()) before += it.value(), after += it.valueRef() *= factor(rng);
    for (RowMatrix::InnerIterator it(B, i); it; ++it)
      if (it.col() != it.row()) it.valueRef() *= before / after;
  }
  B.makeCompressed();
  TypeParam stale, mg;
  stale.setup(A);
  mg.setup(A);
  mg.set_fine_values(B);
  const Eigen::MatrixX2d b = Eigen::MatrixX2d::Random(B.rows(), 2);
  Eigen::MatrixX2d z_stale, z;
  stale.apply(b, z_stale);
  mg.apply(b, z);
  EXPECT_GT((z - z_stale).norm(), 1e-3 * z.norm());  // the new values are used
  const Eigen::MatrixX2d exact = direct_solve(B, b);
  Eigen::MatrixX2d x = Eigen::MatrixX2d::Zero(B.rows(), 2);
  double error = exact.norm();
  for (int it = 0; it < 8; ++it) {
    mg.apply(b - B * x, z);
    x += z;
    const double e = (x - exact).norm();
    EXPECT_LT(e, 0.5 * error) << "cycle " << it;
    error = e;
  }

  RowMatrix other = grid_system(61, 7);
  other.makeCompressed();
  EXPECT_THROW(mg.set_fine_values(other), std::invalid_argument);
  RowMatrix zero = B;
  zero.coeffRef(7, 7) = 0;
  EXPECT_THROW(mg.set_fine_values(zero), AlgorithmError);
  EXPECT_THROW(mg.apply(Eigen::MatrixX2d::Zero(10, 2), z), std::invalid_argument);
}

// A system no larger than the coarsest size is one level, solved exactly, also with new values.
TYPED_TEST(Multigrid, SmallSystemIsSolvedDirectly) {
  const RowMatrix A = grid_system(20, 9);
  RowMatrix B = grid_system(20, 10);
  B.makeCompressed();
  TypeParam mg;
  mg.setup(A);
  EXPECT_EQ(mg.levels(), 1);
  mg.set_fine_values(B);
  const Eigen::MatrixX2d b = Eigen::MatrixX2d::Random(B.rows(), 2);
  Eigen::MatrixX2d x;
  mg.apply(b, x);
  EXPECT_LT((x - direct_solve(B, b)).norm(), 1e-5 * x.norm());
}

TEST(TwoColumnKernels, SameAsEigensProducts) {
  const RowMatrix A = grid_system(25, 11);
  const Eigen::MatrixX2d x = Eigen::MatrixX2d::Random(A.cols(), 2);
  Eigen::MatrixX2d y;
  detail::multiply_two_columns(A, x, y);
  const Eigen::MatrixX2d expected = A * x;
  EXPECT_LE((y - expected).cwiseAbs().maxCoeff(), 1e-15);
  Eigen::MatrixX2d z = Eigen::MatrixX2d::Ones(A.rows(), 2);
  detail::add_product_two_columns(A, x, z);
  EXPECT_LE((z - (expected + Eigen::MatrixX2d::Ones(A.rows(), 2))).cwiseAbs().maxCoeff(), 1e-14);
  // A float matrix on double columns, into float columns.
  const Eigen::SparseMatrix<float, Eigen::RowMajor> Af = A.cast<float>();
  Eigen::Matrix<float, Eigen::Dynamic, 2> yf;
  detail::multiply_two_columns(Af, x, yf);
  EXPECT_LE((yf.cast<double>() - expected).cwiseAbs().maxCoeff(), 1e-5);
}

// Each column on its own thread gives the one-pass results bit for bit: the products, the
// hierarchy (its setup with the rows split between the threads), a V-cycle
// (sweeps, restriction, prolongation) and the preconditioned BiCGSTAB.
TEST(TwoColumnKernels, TheWorkerThreadGivesTheSameBits) {
  const RowMatrix A = grid_system(30, 12);
  const Eigen::MatrixX2d x = Eigen::MatrixX2d::Random(A.cols(), 2);
  detail::PassWorker worker(true);  // every pass split between the two threads
  const detail::PassThreads every_pass{&worker, 0};
  Eigen::MatrixX2d y1, y2;
  detail::multiply_two_columns(A, x, y1);
  detail::multiply_two_columns(A, x, y2, every_pass);
  EXPECT_EQ(y1, y2);
  detail::add_product_two_columns(A, x, y1);
  detail::add_product_two_columns(A, x, y2, every_pass);
  EXPECT_EQ(y1, y2);
  // The halves cover every row once: a product with the worker differs from zero everywhere A x does.
  ASSERT_GT((y1.array() != 0).count(), A.rows());

  AggregationMultigridOptions one, two, alternating;
  one.coarsest_size = two.coarsest_size = alternating.coarsest_size = 50;
  two.threads = every_pass;
  // Every other pass split, every other one run whole: no pass may rely on the one before having
  // been split (or not) alike.
  detail::PassWorker alternating_worker(true, true);
  alternating.threads = {&alternating_worker, 0};
  AggregationMultigrid a, b, c;
  a.setup(A, one);
  b.setup(A, two);
  c.setup(A, alternating);
  ASSERT_GE(a.levels(), 3);
  Eigen::MatrixX2d za, zb, zc;
  a.apply(x, za);
  b.apply(x, zb);
  c.apply(x, zc);
  EXPECT_EQ(za, zb);
  EXPECT_EQ(za, zc);

  Eigen::MatrixX2d xa = Eigen::MatrixX2d::Zero(A.rows(), 2), xb = xa;
  TwoColumnBicgstabOptions threaded;
  threaded.threads = every_pass;
  const TwoColumnBicgstabResult ra =
      two_column_bicgstab(A, x, xa, [&](const Eigen::MatrixX2d& v, Eigen::MatrixX2d& z) { a.apply(v, z); }, {});
  const TwoColumnBicgstabResult rb = two_column_bicgstab(
      A, x, xb, [&](const Eigen::MatrixX2d& v, Eigen::MatrixX2d& z) { b.apply(v, z); }, threaded);
  ASSERT_TRUE(ra.converged);
  EXPECT_EQ(ra.iterations, rb.iterations);
  EXPECT_EQ(xa, xb);
}

// The transpose by halves of the rows is Eigen's transposed copy, bit for bit, on one thread, with
// every pass split and with every other pass split (a rectangular matrix, as the setup's
// prolongation is).
TEST(TransposeByHalves, IsEigensTranspose) {
  // 400 rows, 150 columns, each column with entries in both halves of the rows.
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < 400; ++i)
    for (int k = 0; k < 3; ++k) t.emplace_back(i, (i * 37 + k * 11) % 150, value(rng));
  RowMatrix P(400, 150);
  P.setFromTriplets(t.begin(), t.end());
  const RowMatrix expected(P.transpose());
  detail::PassWorker worker(true), alternating(true, true);
  // With `alternating`, the count and the scatter are split differently, in both orders.
  const detail::PassThreads every_pass{&worker, 0}, every_other_pass{&alternating, 0};
  for (const detail::PassThreads threads : {detail::PassThreads{}, every_pass, every_other_pass, every_other_pass}) {
    const RowMatrix R = detail::transpose_by_halves(P, threads);
    if (threads.worker == &alternating)
      detail::for_two_parts(
          2, [](int) {}, threads);  // shifts the order
    ASSERT_EQ(R.rows(), expected.rows());
    ASSERT_EQ(R.cols(), expected.cols());
    ASSERT_EQ(R.nonZeros(), expected.nonZeros());
    EXPECT_TRUE(std::equal(R.outerIndexPtr(), R.outerIndexPtr() + R.rows() + 1, expected.outerIndexPtr()));
    EXPECT_TRUE(std::equal(R.innerIndexPtr(), R.innerIndexPtr() + R.nonZeros(), expected.innerIndexPtr()));
    EXPECT_TRUE(std::equal(R.valuePtr(), R.valuePtr() + R.nonZeros(), expected.valuePtr()));
  }
}

// A workspace kept from one solve to the next (the stretch reweighting's) changes no result.
TEST(TwoColumnBicgstab, KeptWorkspaceGivesTheSameSolutions) {
  const RowMatrix A = grid_system(25, 13), B = grid_system(25, 14);
  AggregationMultigrid mg;
  mg.setup(A);
  const auto precondition = [&](const Eigen::MatrixX2d& v, Eigen::MatrixX2d& z) { mg.apply(v, z); };
  const Eigen::MatrixX2d b = Eigen::MatrixX2d::Random(A.rows(), 2);
  TwoColumnBicgstabWorkspace kept;
  for (const RowMatrix* M : {&A, &B, &A}) {
    Eigen::MatrixX2d fresh = Eigen::MatrixX2d::Zero(A.rows(), 2), reused = fresh;
    const TwoColumnBicgstabResult r1 = two_column_bicgstab(*M, b, fresh, precondition);
    const TwoColumnBicgstabResult r2 = two_column_bicgstab(*M, b, reused, precondition, {}, &kept);
    ASSERT_TRUE(r1.converged);
    EXPECT_EQ(r1.iterations, r2.iterations);
    EXPECT_EQ(fresh, reused);
  }
}

TYPED_TEST(Multigrid, PreconditionedBicgstabSolvesBothColumnsToTheTolerance) {
  const RowMatrix A = grid_system(80, 4);
  TypeParam mg;
  mg.setup(A);
  Eigen::MatrixX2d b = Eigen::MatrixX2d::Random(A.rows(), 2);
  b.col(1) *= 1e-3;  // columns of different scale converge on their own
  const Eigen::MatrixX2d exact = direct_solve(A, b);
  Eigen::MatrixX2d x = Eigen::MatrixX2d::Zero(A.rows(), 2);
  const TwoColumnBicgstabResult r = two_column_bicgstab(
      A, b, x, [&](const Eigen::MatrixX2d& v, Eigen::MatrixX2d& z) { mg.apply(v, z); }, {1e-13, 200, {}});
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
  const TwoColumnBicgstabResult r = two_column_bicgstab(A, b, x, identity, {1e-14, 3, {}});
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.iterations, 3);
  EXPECT_GT(r.relative_residual, 1e-14);
}

}  // namespace
}  // namespace hcut
