// The optimized boundary (sliding_boundary.h): a true square or circle, no flips, corners kept,
// and a stretch no higher than the reweighted map it starts from.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "param/disk_fixtures.h"
#include "param/sliding_boundary.h"
#include "param/stretch.h"
#include "param/stretch_minimizing.h"

namespace hcut {
namespace {

using test::TestDisk;

void expect_optimized(const TestDisk& d, BoundaryShape shape, const char* what) {
  SCOPED_TRACE(what);
  SlidingBoundaryOptions o;
  o.shape = shape;
  const ParamResult r = parameterize_sliding_boundary(d.mesh, d.boundary_loop, d.input_vertex, o);
  ASSERT_TRUE(r.boundary_optimized);
  EXPECT_EQ(r.stretch.flipped, 0);
  EXPECT_EQ(compute_stretch(d.mesh, r.uv).l2, r.stretch.l2);
  EXPECT_EQ(r.stretch.l2, r.l2_history.back());
  // the descent only lowers the best map of the reweighting on the same boundary
  const double reweighted = r.l2_history[r.best_iteration];
  EXPECT_LE(r.stretch.l2, reweighted);
  EXPECT_GT(r.descent_iterations, 0);
  // the same as the hook in parameterize_stretch_minimizing
  ParamOptions po;
  po.boundary_map.shape = shape;
  po.boundary = BoundaryPlacement::Optimized;
  EXPECT_EQ(parameterize_stretch_minimizing(d.mesh, d.boundary_loop, d.input_vertex, po).stretch.l2, r.stretch.l2);
  // a true square / circle, boundary order kept
  if (shape == BoundaryShape::Square) {
    ASSERT_EQ(r.bulged_chords, 0) << "this fixture has no dividing edges";
    const Vec2 corner[4] = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
    for (int k = 0; k < 4; ++k) EXPECT_EQ(r.uv[r.corners[k]], corner[k]);
    int moved = 0;
    ParamOptions arc;
    const ParamResult fixed = parameterize_stretch_minimizing(d.mesh, d.boundary_loop, d.input_vertex, arc);
    for (int v : d.boundary_loop) {
      const Vec2 p = r.uv[v];
      EXPECT_TRUE(p[0] == 0 || p[0] == 1 || p[1] == 0 || p[1] == 1) << "vertex " << v << " off the square";
      EXPECT_TRUE(p[0] >= 0 && p[0] <= 1 && p[1] >= 0 && p[1] <= 1);
      moved += (p - fixed.uv[v]).norm() > 1e-6;
    }
    EXPECT_GT(moved, 0) << "the boundary slid";
  } else {
    for (int v : d.boundary_loop) EXPECT_NEAR(r.uv[v].norm(), 1.0, 1e-12);
  }
  // the boundary goes round the centre once counter-clockwise, every step forward (order kept)
  const Vec2 centre = shape == BoundaryShape::Square ? Vec2(0.5, 0.5) : Vec2(0, 0);
  const int n = static_cast<int>(d.boundary_loop.size());
  double turn = 0;
  for (int i = 0; i < n; ++i) {
    const Vec2 a = r.uv[d.boundary_loop[i]] - centre, b = r.uv[d.boundary_loop[(i + 1) % n]] - centre;
    const double step = std::atan2(a[0] * b[1] - a[1] * b[0], a[0] * b[0] + a[1] * b[1]);
    turn += step;
  }
  EXPECT_NEAR(std::abs(turn), 2 * std::numbers::pi, 1e-9);
  const double dir = turn > 0 ? 1 : -1;
  for (int i = 0; i < n; ++i) {
    const Vec2 a = r.uv[d.boundary_loop[i]] - centre, b = r.uv[d.boundary_loop[(i + 1) % n]] - centre;
    EXPECT_GT(dir * (a[0] * b[1] - a[1] * b[0]), 0) << "boundary step " << i;
  }
  std::printf("[ sliding  ] %-12s %-6s L2 %.4f (reweighted %.4f), descent %d, sweeps %d\n", what,
              shape == BoundaryShape::Square ? "square" : "circle", r.stretch.l2, reweighted, r.descent_iterations,
              r.polish_sweeps);
}

TEST(SlidingBoundary, BumpyGridAndHemisphere) {
  expect_optimized(test::make_bumpy_grid(16), BoundaryShape::Square, "bumpy grid");
  expect_optimized(test::make_bumpy_grid(16), BoundaryShape::Circle, "bumpy grid");
  expect_optimized(test::make_hemisphere(10, 32), BoundaryShape::Square, "hemisphere");
  expect_optimized(test::make_hemisphere(10, 32), BoundaryShape::Circle, "hemisphere");
}

TEST(SlidingBoundary, RefusesBadOptions) {
  const TestDisk d = test::make_bumpy_grid(6);
  SlidingBoundaryOptions o;
  o.eta = -1;
  EXPECT_THROW(parameterize_sliding_boundary(d.mesh, d.boundary_loop, d.input_vertex, o), std::invalid_argument);
  o = {};
  o.polish_sweeps = -1;
  EXPECT_THROW(parameterize_sliding_boundary(d.mesh, d.boundary_loop, d.input_vertex, o), std::invalid_argument);
}

}  // namespace
}  // namespace hcut
