// The parametric shapes: topology, documented vertex layouts, outward orientation.
#include <gtest/gtest.h>

#include <cmath>

#include "mesh/genus_surface.h"
#include "mesh/shapes.h"
#include "mesh/topology.h"

namespace hcut::test {
namespace {

Vec3 P(const Mesh& m, int v) { return m.point(Mesh::VertexHandle(v)); }

double signed_volume(const Mesh& m) {
  double v = 0;
  for (auto f : m.faces()) {
    Vec3 q[3];
    int k = 0;
    for (auto u : m.fv_range(f)) q[k++] = m.point(u);
    v += OpenMesh::dot(q[0], OpenMesh::cross(q[1], q[2])) / 6;
  }
  return v;
}

void expect_near(const Vec3& a, const Vec3& b) { EXPECT_NEAR((a - b).norm(), 0.0, 1e-12) << a << " vs " << b; }

TEST(Shapes, Grid) {
  GridOptions o;
  o.nx = 5, o.ny = 3, o.width = 2, o.height = 1.5;
  const Mesh m = make_grid(o);
  const Topology t = compute_topology(m);
  EXPECT_EQ(t.vertices, 24);
  EXPECT_EQ(t.faces, 30);
  EXPECT_EQ(t.boundary_loops, 1);
  EXPECT_EQ(t.euler, 1);
  expect_near(P(m, 2 * 6 + 3), Vec3(3 * 2.0 / 5, 2 * 1.5 / 3, 0));
  for (auto f : m.faces()) EXPECT_GT(m.calc_face_normal(f)[2], 0.99);
  // Shear makes obtuse triangles.
  o.shear = 0.8;
  const Mesh s = make_grid(o);
  expect_near(P(s, 2 * 6 + 3), Vec3(3 * 2.0 / 5 + 0.8 * 1.0, 1.0, 0));
  double max_angle = 0;
  for (auto h : s.halfedges())
    if (!s.is_boundary(h)) max_angle = std::max(max_angle, s.calc_sector_angle(h));
  EXPECT_GT(max_angle, M_PI / 2 + 0.1);
  o.shear = 0, o.alternate_diagonals = true;
  EXPECT_EQ(compute_topology(make_grid(o)).faces, 30);
}

TEST(Shapes, CylinderAndCone) {
  const Mesh c = make_cylinder({16, 4, 2.0, 3.0});
  const Topology t = compute_topology(c);
  EXPECT_EQ(t.vertices, 16 * 5);
  EXPECT_EQ(t.boundary_loops, 2);
  EXPECT_EQ(t.genus, 0);
  expect_near(P(c, 2 * 16 + 4), Vec3(0, 2.0, 1.5));
  for (auto f : c.faces()) {  // outward
    const Vec3 centre = c.calc_face_centroid(f);
    EXPECT_GT(OpenMesh::dot(c.calc_face_normal(f), Vec3(centre[0], centre[1], 0)), 0);
  }
  const Mesh k = make_cone({12, 3, 1.0, 2.0});
  const Topology tk = compute_topology(k);
  EXPECT_EQ(tk.vertices, 1 + 12 * 3);
  EXPECT_EQ(tk.boundary_loops, 1);
  EXPECT_EQ(tk.euler, 1);
  expect_near(P(k, 0), Vec3(0, 0, 2));
  expect_near(P(k, 1 + 2 * 12 + 3), Vec3(0, 1.0, 0));  // ring 3 (the base), angle 90 degrees
  EXPECT_EQ(k.valence(Mesh::VertexHandle(0)), 12u);
  for (auto f : k.faces()) EXPECT_GT(k.calc_face_normal(f)[2], 0);
}

TEST(Shapes, Cube) {
  const Mesh c = make_cube({3, 2.0});
  const Topology t = compute_topology(c);
  EXPECT_EQ(t.vertices, 4 * 4 * 4 - 2 * 2 * 2);
  EXPECT_EQ(t.faces, 6 * 9 * 2);
  EXPECT_EQ(t.genus, 0);
  EXPECT_TRUE(t.closed());
  EXPECT_NEAR(signed_volume(c), 8.0, 1e-12);
  int n = 0;
  for (int l = 0; l <= 3; ++l)
    for (int j = 0; j <= 3; ++j)
      for (int i = 0; i <= 3; ++i) {
        const int v = cube_vertex(3, i, j, l);
        const bool surface = i == 0 || j == 0 || l == 0 || i == 3 || j == 3 || l == 3;
        ASSERT_EQ(v >= 0, surface);
        if (!surface) continue;
        EXPECT_EQ(v, n++);  // lexicographic order, i fastest
        expect_near(P(c, v), Vec3(i * 2.0 / 3 - 1, j * 2.0 / 3 - 1, l * 2.0 / 3 - 1));
      }
}

TEST(Shapes, Torus) {
  const Mesh m = make_torus({20, 8, 2.0, 0.5});
  const Topology t = compute_topology(m);
  EXPECT_EQ(t.vertices, 160);
  EXPECT_EQ(t.genus, 1);
  EXPECT_TRUE(t.closed());
  expect_near(P(m, 0), Vec3(2.5, 0, 0));
  expect_near(P(m, 4), Vec3(1.5, 0, 0));
  expect_near(P(m, 5 * 8 + 2), Vec3(0, 2.0, 0.5));  // theta = 90, phi = 90 degrees
  EXPECT_GT(signed_volume(m), 0);
}

TEST(Shapes, SliverTorusIsAValidManifoldWithSlivers) {
  SliverTorusOptions o;
  o.m = 5, o.stretch = 50, o.seed = 7;
  const Mesh m = make_sliver_torus(o);
  const Topology t = compute_topology(m);
  EXPECT_EQ(t.vertices, 5 * 250);
  EXPECT_EQ(t.genus, 1);
  EXPECT_TRUE(t.closed());
  EXPECT_LT(min_triangle_angle_deg(m), 2.0);
  // Flips happened, and positions follow the torus layout.
  const Mesh plain = make_torus({250, 5, 1.0, 0.4});
  int moved = 0;
  for (auto e : m.edges()) {
    const auto h = m.halfedge_handle(e, 0);
    if (!plain.find_halfedge(m.from_vertex_handle(h), m.to_vertex_handle(h)).is_valid()) ++moved;
  }
  EXPECT_GT(moved, 100);
  for (auto v : m.vertices()) EXPECT_EQ(m.point(v), plain.point(v));
  for (auto v : m.vertices()) EXPECT_GE(m.valence(v), 3u);
  // Deterministic per seed.
  const Mesh again = make_sliver_torus(o);
  for (auto f : m.faces()) {
    auto a = m.fv_range(f).to_vector(), b = again.fv_range(f).to_vector();
    ASSERT_EQ(a, b);
  }
  o.seed = 8;
  const Mesh other = make_sliver_torus(o);
  bool differs = false;
  for (auto f : m.faces()) differs |= m.fv_range(f).to_vector() != other.fv_range(f).to_vector();
  EXPECT_TRUE(differs);
}

TEST(Shapes, BadOptionsThrow) {
  EXPECT_THROW(make_grid({0, 3}), std::invalid_argument);
  EXPECT_THROW(make_torus({10, 5, 0.3, 0.5}), std::invalid_argument);
  EXPECT_THROW(make_cube({0, 1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace hcut::test
