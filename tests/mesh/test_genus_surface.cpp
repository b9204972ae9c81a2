// Generated closed surfaces have the genus asked for, are clean manifolds, and are deterministic.
#include <gtest/gtest.h>

#include "mesh/genus_surface.h"
#include "mesh/topology.h"

namespace hcut::test {
namespace {

TEST(GenusSurface, GenusZeroToEightClosedManifoldAndWellShaped) {
  for (int g = 0; g <= 8; ++g) {
    GenusSurfaceOptions o;
    o.genus = g;
    o.resolution = 8;
    const GenusSurfaceResult r = make_genus_surface(o);
    const Topology t = compute_topology(r.mesh);
    EXPECT_EQ(t.genus, g);
    EXPECT_EQ(t.components, 1);
    EXPECT_EQ(t.boundary_loops, 0);
    EXPECT_EQ(t.euler, 2 - 2 * g);
    EXPECT_GT(r.min_angle_deg, 15.0) << "genus " << g;
    EXPECT_NEAR(r.min_angle_deg, min_triangle_angle_deg(r.mesh), 1e-12);
    EXPECT_LT(r.max_level_error, 1e-9);
    // Outward orientation: positive enclosed volume.
    double volume = 0;
    for (auto f : r.mesh.faces()) {
      Vec3 q[3];
      int k = 0;
      for (auto u : r.mesh.fv_range(f)) q[k++] = r.mesh.point(u);
      volume += OpenMesh::dot(q[0], OpenMesh::cross(q[1], q[2])) / 6;
    }
    EXPECT_GT(volume, 0);
  }
}

TEST(GenusSurface, ResolutionScalesTheFaceCount) {
  GenusSurfaceOptions o;
  o.genus = 2;
  o.resolution = 6;
  const int coarse = static_cast<int>(make_genus_surface(o).mesh.n_faces());
  o.resolution = 24;
  const GenusSurfaceResult fine = make_genus_surface(o);
  EXPECT_GT(coarse, 800);
  EXPECT_LT(coarse, 2000);
  EXPECT_GT(static_cast<int>(fine.mesh.n_faces()), 12 * coarse);  // ~ resolution squared
  EXPECT_EQ(compute_topology(fine.mesh).genus, 2);
  EXPECT_GT(fine.min_angle_deg, 15.0);
}

TEST(GenusSurface, DeterministicAndSeeded) {
  GenusSurfaceOptions o;
  o.genus = 3;
  o.resolution = 8;
  const Mesh a = make_genus_surface(o).mesh, b = make_genus_surface(o).mesh;
  ASSERT_EQ(a.n_vertices(), b.n_vertices());
  ASSERT_EQ(a.n_faces(), b.n_faces());
  for (auto v : a.vertices()) ASSERT_EQ(a.point(v), b.point(v));
  for (auto f : a.faces()) ASSERT_EQ(a.fv_range(f).to_vector(), b.fv_range(f).to_vector());
  o.seed = 5;
  const GenusSurfaceResult c = make_genus_surface(o);
  EXPECT_EQ(compute_topology(c.mesh).genus, 3);
  EXPECT_TRUE(c.mesh.n_vertices() != a.n_vertices() ||
              c.mesh.point(Mesh::VertexHandle(0)) != a.point(Mesh::VertexHandle(0)));
}

TEST(GenusSurface, BadOptionsThrow) {
  GenusSurfaceOptions o;
  o.genus = -1;
  EXPECT_THROW(make_genus_surface(o), std::invalid_argument);
  o.genus = 2;
  o.resolution = 2;
  EXPECT_THROW(make_genus_surface(o), std::invalid_argument);
}

}  // namespace
}  // namespace hcut::test
