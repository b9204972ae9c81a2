// The screened reweighting solves (ParamOptions::screening_tolerance, FixedBoundarySolver::solve
// with a tolerance): a solve stopped at a loose tolerance and then taken on to the full one is the
// full solve; the stretch-minimizing map keeps the same map and history while a clear rise costs
// fewer iterations; the direct backends ignore the tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "param/boundary_map.h"
#include "param/disk_fixtures.h"
#include "param/fixed_boundary_solver.h"
#include "param/mean_value_weights.h"
#include "param/stretch_minimizing.h"
#include "param/solver_test_helpers.h"

namespace hcut {
namespace {

TEST(ScreenedSolve, LooseSolveTakenOnIsTheFullSolve) {
  const test::TestDisk d = test::make_bumpy_grid(40);
  const BoundaryMap map = map_boundary(d.mesh, d.boundary_loop, d.input_vertex);
  const std::vector<double> w = mean_value_weights(d.mesh);
  FixedBoundarySolver lu(d.mesh, map.loop, map.position, test::backend_options(LinearBackend::SparseLU));
  const std::vector<Vec2> ref = lu.solve(w);

  FixedBoundarySolver full(d.mesh, map.loop, map.position, test::backend_options(LinearBackend::Multigrid));
  ASSERT_TRUE(full.iterative());
  full.solve(w);
  const int full_iterations = full.last_iterations();

  FixedBoundarySolver mg(d.mesh, map.loop, map.position, test::backend_options(LinearBackend::Multigrid));
  const std::vector<Vec2> loose = mg.solve(w, 1e-6);
  const int loose_iterations = mg.last_iterations();
  EXPECT_GT(loose_iterations, 0);
  EXPECT_LT(loose_iterations, full_iterations);
  EXPECT_GT(test::max_uv_difference(loose, ref), 1e-12);  // stopped early: not yet the map
  EXPECT_LE(test::max_uv_difference(loose, ref), 1e-4);
  EXPECT_LE(test::max_uv_difference(mg.solve(w), ref), 1e-11);  // taken on from there
  EXPECT_GT(mg.last_iterations(), 0);
  EXPECT_LT(mg.last_iterations(), full_iterations);

  FixedBoundarySolver fin(d.mesh, map.loop, map.position, test::backend_options(LinearBackend::Multigrid));
  EXPECT_THROW(fin.finish(w), std::logic_error);  // nothing to finish yet
  fin.solve(w, 1e-6);
  EXPECT_EQ(fin.last_iterations(), loose_iterations);
  EXPECT_LE(test::max_uv_difference(fin.finish(w), ref), 1e-11);  // the same, without assembling again
  EXPECT_GT(fin.last_iterations(), 0);
  EXPECT_LT(fin.last_iterations(), full_iterations);
  const std::vector<Vec2> finished = fin.finish(w);  // already full: nothing more to do
  EXPECT_EQ(fin.last_iterations(), 0);
  EXPECT_LE(test::max_uv_difference(finished, ref), 1e-11);
}

TEST(ScreenedSolve, DiskWithoutUnknownsFinishes) {
  const test::TestDisk d = test::make_bumpy_grid(1);  // every vertex on the boundary
  const BoundaryMap map = map_boundary(d.mesh, d.boundary_loop, d.input_vertex);
  const std::vector<double> w = mean_value_weights(d.mesh);
  FixedBoundarySolver s(d.mesh, map.loop, map.position, test::backend_options(LinearBackend::Multigrid));
  ASSERT_EQ(s.unknowns(), 0);
  const std::vector<Vec2> screened = s.solve(w, 1e-8);
  EXPECT_EQ(test::max_uv_difference(s.finish(w), screened), 0.0);
}

TEST(ScreenedSolve, BadToleranceIsRefused) {
  const test::TestDisk d = test::make_bumpy_grid(6);
  const BoundaryMap map = map_boundary(d.mesh, d.boundary_loop, d.input_vertex);
  const std::vector<double> w = mean_value_weights(d.mesh);
  FixedBoundarySolver s(d.mesh, map.loop, map.position, test::backend_options(LinearBackend::Multigrid));
  for (double t : {0.0, -1e-8, std::numeric_limits<double>::quiet_NaN()})
    EXPECT_THROW(s.solve(w, t), std::invalid_argument);
}

TEST(ScreenedSolve, DirectBackendsIgnoreTheTolerance) {
  const test::TestDisk d = test::make_bumpy_grid(24);
  const BoundaryMap map = map_boundary(d.mesh, d.boundary_loop, d.input_vertex);
  const std::vector<double> w = mean_value_weights(d.mesh);
  FixedBoundarySolver a(d.mesh, map.loop, map.position, test::backend_options(LinearBackend::SparseLU));
  FixedBoundarySolver b(d.mesh, map.loop, map.position, test::backend_options(LinearBackend::SparseLU));
  EXPECT_FALSE(a.iterative());
  const std::vector<Vec2> exact = a.solve(w);
  const std::vector<Vec2> loose = b.solve(w, 1e-2);
  EXPECT_EQ(test::max_uv_difference(exact, loose), 0.0);
}

ParamResult square_map(const test::TestDisk& d, LinearBackend backend, double screening) {
  ParamOptions o;
  o.solver.backend = backend;
  o.screening_tolerance = screening;
  return parameterize_stretch_minimizing(d.mesh, d.boundary_loop, d.input_vertex, o);
}

TEST(StretchScreening, SameMapFewerIterations) {
  const test::TestDisk d = test::make_bumpy_grid(60);
  const ParamResult lu = square_map(d, LinearBackend::SparseLU, 0);
  const ParamResult full = square_map(d, LinearBackend::Multigrid, 0);
  const ParamResult screened = square_map(d, LinearBackend::Multigrid, 1e-8);
  ASSERT_GE(lu.iterations, 2);
  // The iteration ended on a rise, which the screening must have caught without the full solve.
  ASSERT_GT(lu.l2_history.back(), lu.stretch.l2 * (1 + 1e-4));
  for (const ParamResult* r : {&full, &screened}) {
    EXPECT_EQ(r->iterations, lu.iterations);
    EXPECT_EQ(r->best_iteration, lu.best_iteration);
    EXPECT_EQ(r->l2_history.size(), lu.l2_history.size());
    for (std::size_t i = 0; i < r->l2_history.size() && i < lu.l2_history.size(); ++i)
      EXPECT_NEAR(r->l2_history[i], lu.l2_history[i], 1e-7 * lu.l2_history[i]) << "solve " << i;
    EXPECT_NEAR(r->stretch.l2, lu.stretch.l2, 1e-9 * lu.stretch.l2);
    EXPECT_EQ(r->stretch.flipped, 0);
    EXPECT_LE(test::max_uv_difference(r->uv, lu.uv), 1e-10);
  }
  EXPECT_EQ(lu.solver_iterations, 0);
  EXPECT_GT(full.solver_iterations, 0);
  EXPECT_LT(screened.solver_iterations, full.solver_iterations);
}

TEST(StretchScreening, NoEffectOnTheDirectBackend) {
  const test::TestDisk d = test::make_hemisphere(10, 24);
  const ParamResult off = square_map(d, LinearBackend::SparseLU, 0);
  const ParamResult on = square_map(d, LinearBackend::SparseLU, 1e-2);
  EXPECT_EQ(on.iterations, off.iterations);
  EXPECT_EQ(on.l2_history, off.l2_history);
  EXPECT_EQ(test::max_uv_difference(on.uv, off.uv), 0.0);
}

}  // namespace
}  // namespace hcut
