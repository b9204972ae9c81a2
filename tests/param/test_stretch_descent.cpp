// The L-BFGS stretch descent (param/detail/stretch_descent.h): on flat disks whose best map is the
// isometry it must find it from a distorted start (a wrong gradient or step rule would stall far
// from it), it never flips or lets the boundary leave its square or circle, and it rejects bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "param/detail/stretch_descent.h"
#include "param/disk_fixtures.h"
#include "param/stretch.h"

namespace hcut {
namespace {

using detail::VertexFreedom;

test::TestDisk flat_square(int n) {
  return test::make_grid(n, n, 1.0, 1.0, [](double, double) { return 0.0; });
}

// The flat grid's own (x, y) warped by a monotone map per axis: flip-free, sides kept.
std::vector<Vec2> warped(const Mesh& m) {
  std::vector<Vec2> uv(m.n_vertices());
  for (auto v : m.vertices()) {
    const double x = m.point(v)[0], y = m.point(v)[1];
    uv[v.idx()] = Vec2(std::pow(x, 1.6), 0.5 * (y + y * y));
  }
  return uv;
}

TEST(StretchDescent, FindsTheIsometryWithTheBoundaryFixed) {
  const test::TestDisk d = flat_square(12);
  std::vector<VertexFreedom> freedom(d.mesh.n_vertices(), VertexFreedom::Free);
  std::vector<Vec2> uv = warped(d.mesh);
  // boundary at the identity, interior warped
  for (int v : d.boundary_loop) {
    freedom[v] = VertexFreedom::Fixed;
    const Vec3 p = d.mesh.point(d.mesh.vertex_handle(v));
    uv[v] = Vec2(p[0], p[1]);
  }
  ASSERT_EQ(compute_stretch(d.mesh, uv).flipped, 0);
  const double before = compute_stretch(d.mesh, uv).l2;
  detail::StretchDescentOptions o;
  o.max_iterations = 2000;
  o.tolerance = 1e-12;
  const detail::StretchDescentResult r = detail::descend_stretch(d.mesh, freedom, uv, o);
  const StretchMetrics after = compute_stretch(d.mesh, uv);
  EXPECT_GT(before, 1.05);
  EXPECT_EQ(after.flipped, 0);
  EXPECT_NEAR(after.l2, 1.0, 1e-6);
  EXPECT_NEAR(r.l2_after, after.l2, 1e-9);
  EXPECT_NEAR(r.l2_before, before, 1e-9);
  EXPECT_GT(r.iterations, 0);
}

TEST(StretchDescent, SlidesTheSidesBackToTheIsometry) {
  const test::TestDisk d = flat_square(12);
  std::vector<Vec2> uv = warped(d.mesh);
  std::vector<VertexFreedom> freedom(d.mesh.n_vertices(), VertexFreedom::Free);
  for (int v : d.boundary_loop) {
    const Vec2 p = uv[v];
    const bool on_u_side = p[1] == 0 || p[1] == 1, on_v_side = p[0] == 0 || p[0] == 1;
    freedom[v] = on_u_side && on_v_side ? VertexFreedom::Fixed
                 : on_u_side            ? VertexFreedom::AlongU
                                        : VertexFreedom::AlongV;
  }
  const double before = compute_stretch(d.mesh, uv).l2;
  detail::StretchDescentOptions o;
  o.max_iterations = 3000;
  o.tolerance = 1e-12;
  detail::descend_stretch(d.mesh, freedom, uv, o);
  const StretchMetrics after = compute_stretch(d.mesh, uv);
  EXPECT_GT(before, 1.05);
  EXPECT_EQ(after.flipped, 0);
  EXPECT_NEAR(after.l2, 1.0, 1e-5);
  for (int v : d.boundary_loop) {
    const Vec2 p = uv[v];
    EXPECT_TRUE(p[0] == 0 || p[0] == 1 || p[1] == 0 || p[1] == 1) << "vertex " << v << " left the square";
    const Vec3 q = d.mesh.point(d.mesh.vertex_handle(v));
    EXPECT_NEAR(p[0], q[0], 1e-3);
    EXPECT_NEAR(p[1], q[1], 1e-3);
  }
}

TEST(StretchDescent, KeepsTheCircleAndLowersTheStretch) {
  const test::TestDisk d = test::make_hemisphere(8, 24);
  std::vector<Vec2> uv(d.mesh.n_vertices());
  std::vector<VertexFreedom> freedom(d.mesh.n_vertices(), VertexFreedom::Free);
  // polar coordinates (radius = polar angle / (pi/2)): flip-free, the equator on the unit circle;
  // the boundary bunched towards one side so that sliding round the circle pays
  for (auto v : d.mesh.vertices()) {
    const Vec3 p = d.mesh.point(v);
    const double r = std::hypot(p[0], p[1]);
    const double radius = std::atan2(r, p[2]) / (0.5 * std::numbers::pi);
    uv[v.idx()] = r > 0 ? Vec2(p[0], p[1]) * (radius / r) : Vec2(0, 0);
  }
  for (std::size_t i = 0; i < d.boundary_loop.size(); ++i) {
    const int v = d.boundary_loop[i];
    const double a = std::atan2(uv[v][1], uv[v][0]);
    const double b = a + 0.15 * std::sin(a);
    uv[v] = Vec2(std::cos(b), std::sin(b));
    freedom[v] = i == 0 ? VertexFreedom::Fixed : VertexFreedom::OnCircle;
  }
  ASSERT_EQ(compute_stretch(d.mesh, uv).flipped, 0);
  const double before = compute_stretch(d.mesh, uv).l2;
  detail::descend_stretch(d.mesh, freedom, uv);
  const StretchMetrics after = compute_stretch(d.mesh, uv);
  EXPECT_EQ(after.flipped, 0);
  // from 1.040; the reweighted map with the boundary sliding reaches 1.022 (test_sliding_boundary)
  EXPECT_LT(after.l2, before - 0.01);
  EXPECT_LT(after.l2, 1.025);
  for (int v : d.boundary_loop) EXPECT_NEAR(uv[v].norm(), 1.0, 1e-12);
  // the boundary still goes round once, every step the same way
  const int n = static_cast<int>(d.boundary_loop.size());
  std::vector<double> steps;
  double turn = 0;
  for (int i = 0; i < n; ++i) {
    const Vec2 a = uv[d.boundary_loop[i]], b = uv[d.boundary_loop[(i + 1) % n]];
    steps.push_back(std::atan2(a[0] * b[1] - a[1] * b[0], a[0] * b[0] + a[1] * b[1]));
    turn += steps.back();
  }
  EXPECT_NEAR(std::abs(turn), 2 * std::numbers::pi, 1e-9);
  for (int i = 0; i < n; ++i) EXPECT_GT(steps[i] * turn, 0) << "boundary step " << i;
}

TEST(StretchDescent, RefusesBadInput) {
  const test::TestDisk d = flat_square(4);
  std::vector<Vec2> uv = warped(d.mesh);
  std::vector<VertexFreedom> freedom(d.mesh.n_vertices(), VertexFreedom::Free);
  std::vector<VertexFreedom> short_freedom(3, VertexFreedom::Free);
  EXPECT_THROW(detail::descend_stretch(d.mesh, short_freedom, uv), std::invalid_argument);
  std::vector<Vec2> flipped = uv;
  for (Vec2& p : flipped) p[0] = -p[0];
  EXPECT_THROW(detail::descend_stretch(d.mesh, freedom, flipped), std::invalid_argument);
  detail::StretchDescentOptions o;
  o.history = 0;
  EXPECT_THROW(detail::descend_stretch(d.mesh, freedom, uv, o), std::invalid_argument);
}

}  // namespace
}  // namespace hcut
