// The fixed-boundary solver's backends (fixed_boundary_solver.h) give the same map: UMFPACK to
// round-off, BiCGSTAB and multigrid to their tolerance, on the mean-value system and on a
// stretch-reweighted one; Auto picks by size and falls back to the LU; each backend's failures are
// errors, not wrong maps.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "mesh/errors.h"
#include "param/boundary_map.h"
#include "param/disk_fixtures.h"
#include "param/fixed_boundary_solver.h"
#include "param/mean_value_weights.h"
#include "param/stretch_minimizing.h"
#include "param/solver_test_helpers.h"

namespace hcut {
namespace {

TEST(LinearBackends, SameMapAsSparseLU) {
  const test::TestDisk d = test::make_bumpy_grid(24);
  const BoundaryMap map = map_boundary(d.mesh, d.boundary_loop, d.input_vertex);
  const std::vector<double> w0 = mean_value_weights(d.mesh);
  FixedBoundarySolver lu(d.mesh, map.loop, map.position, test::backend_options(LinearBackend::SparseLU));
  const std::vector<Vec2> ref0 = lu.solve(w0);
  // A reweighted system, as a stretch-minimizing iteration makes one.
  const std::vector<double> sigma = vertex_stretch(d.mesh, ref0);
  std::vector<double> w1 = w0;
  for (auto h : d.mesh.halfedges()) w1[h.idx()] /= sigma[d.mesh.to_vertex_handle(h).idx()];
  const std::vector<Vec2> ref1 = lu.solve(w1);
  ASSERT_GT(test::max_uv_difference(ref0, ref1), 1e-6);  // the two systems really differ

  std::vector<LinearBackend> backends = {LinearBackend::BiCGSTAB, LinearBackend::Multigrid};
  if (umfpack_available()) backends.push_back(LinearBackend::Umfpack);
  for (LinearBackend b : backends) {
    SCOPED_TRACE(backend_name(b));
    FixedBoundarySolver s(d.mesh, map.loop, map.position, test::backend_options(b));
    EXPECT_LE(test::max_uv_difference(s.solve(w0), ref0), 1e-11);
    EXPECT_LE(test::max_uv_difference(s.solve(w1), ref1), 1e-11);  // warm-started for BiCGSTAB
    if (b != LinearBackend::Umfpack)
      EXPECT_GT(s.last_iterations(), 0);
    else
      EXPECT_EQ(s.last_iterations(), 0);
  }
}

TEST(LinearBackends, StretchMinimizingMapIsTheSame) {
  const test::TestDisk d = test::make_hemisphere(10, 24);
  ParamOptions direct;
  direct.solver.backend = LinearBackend::SparseLU;
  const ParamResult ref = parameterize_stretch_minimizing(d.mesh, d.boundary_loop, d.input_vertex, direct);
  for (LinearBackend b : {LinearBackend::BiCGSTAB, LinearBackend::Multigrid}) {
    SCOPED_TRACE(backend_name(b));
    ParamOptions o;
    o.solver.backend = b;
    const ParamResult it = parameterize_stretch_minimizing(d.mesh, d.boundary_loop, d.input_vertex, o);
    EXPECT_EQ(it.iterations, ref.iterations);
    EXPECT_EQ(it.stretch.flipped, 0);
    EXPECT_NEAR(it.stretch.l2, ref.stretch.l2, 1e-9 * ref.stretch.l2);
    EXPECT_LE(test::max_uv_difference(it.uv, ref.uv), 1e-9);
  }
}

TEST(LinearBackends, AutoPicksByTheNumberOfUnknowns) {
  const test::TestDisk d = test::make_bumpy_grid(40);
  const BoundaryMap map = map_boundary(d.mesh, d.boundary_loop, d.input_vertex);
  const std::vector<double> w = mean_value_weights(d.mesh);
  FixedBoundarySolver lu(d.mesh, map.loop, map.position, test::backend_options(LinearBackend::SparseLU));
  const std::vector<Vec2> ref = lu.solve(w);
  FixedBoundarySolverOptions o;  // Auto
  o.auto_multigrid_unknowns = lu.unknowns() + 1;
  FixedBoundarySolver small(d.mesh, map.loop, map.position, o);
  EXPECT_EQ(small.backend(), LinearBackend::SparseLU);
  EXPECT_LE(test::max_uv_difference(small.solve(w), ref), 1e-13);
  o.auto_multigrid_unknowns = lu.unknowns();
  FixedBoundarySolver large(d.mesh, map.loop, map.position, o);
  EXPECT_EQ(large.backend(), LinearBackend::Multigrid);
  EXPECT_LE(test::max_uv_difference(large.solve(w), ref), 1e-11);
  EXPECT_GT(large.last_iterations(), 0);
}

TEST(LinearBackends, AutoFallsBackToTheLUWhenMultigridDoesNotConverge) {
  const test::TestDisk d = test::make_bumpy_grid(40);
  const BoundaryMap map = map_boundary(d.mesh, d.boundary_loop, d.input_vertex);
  const std::vector<double> w = mean_value_weights(d.mesh);
  FixedBoundarySolver lu(d.mesh, map.loop, map.position, test::backend_options(LinearBackend::SparseLU));
  const std::vector<Vec2> ref = lu.solve(w);
  FixedBoundarySolverOptions o;  // Auto, multigrid allowed one iteration: not enough at 1e-14
  o.auto_multigrid_unknowns = 1;
  o.auto_multigrid_iterations = 1;
  FixedBoundarySolver s(d.mesh, map.loop, map.position, o);
  EXPECT_EQ(s.backend(), LinearBackend::Multigrid);
  EXPECT_LE(test::max_uv_difference(s.solve(w), ref), 1e-13);
  EXPECT_EQ(s.backend(), LinearBackend::SparseLU);
  EXPECT_LE(test::max_uv_difference(s.solve(w), ref), 1e-13);  // and stays there
}

TEST(LinearBackends, MultigridThatDoesNotConvergeThrows) {
  const test::TestDisk d = test::make_bumpy_grid(40);
  const BoundaryMap map = map_boundary(d.mesh, d.boundary_loop, d.input_vertex);
  FixedBoundarySolverOptions o = test::backend_options(LinearBackend::Multigrid);
  o.max_iterations = 1;
  o.tolerance = 1e-300;
  FixedBoundarySolver s(d.mesh, map.loop, map.position, o);
  EXPECT_THROW(s.solve(mean_value_weights(d.mesh)), AlgorithmError);
}

TEST(LinearBackends, BiCGSTABThatDoesNotConvergeThrows) {
  const test::TestDisk d = test::make_bumpy_grid(24);
  const BoundaryMap map = map_boundary(d.mesh, d.boundary_loop, d.input_vertex);
  FixedBoundarySolverOptions o = test::backend_options(LinearBackend::BiCGSTAB);
  o.max_iterations = 1;
  o.tolerance = 1e-300;
  FixedBoundarySolver s(d.mesh, map.loop, map.position, o);
  EXPECT_THROW(s.solve(mean_value_weights(d.mesh)), AlgorithmError);
}

TEST(LinearBackends, UmfpackWithoutSuiteSparseIsRefused) {
  if (umfpack_available()) GTEST_SKIP() << "this build has UMFPACK";
  const test::TestDisk d = test::make_bumpy_grid(6);
  const BoundaryMap map = map_boundary(d.mesh, d.boundary_loop, d.input_vertex);
  EXPECT_THROW(FixedBoundarySolver(d.mesh, map.loop, map.position, test::backend_options(LinearBackend::Umfpack)),
               std::invalid_argument);
}

}  // namespace
}  // namespace hcut
