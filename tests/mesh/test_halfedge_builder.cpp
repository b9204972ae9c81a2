// detail::build_halfedges gives the connectivity of one OpenMesh add_face call per triangle,
// handle for handle, also for face orders that make add_face re-link boundary patches.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <numeric>
#include <random>

#include "mesh/detail/halfedge_builder.h"
#include "mesh/mesh_io.h"
#include "support/shared_models.h"

namespace hcut::test {
namespace {

// The triangles of `mesh` in the given face order, each rotated by `rotate[f]` corners.
std::vector<std::array<int, 3>> triangles_of(const Mesh& mesh, const std::vector<int>& order, const std::vector<int>& rotate) {
  std::vector<std::array<int, 3>> t;
  for (int f : order) {
    std::array<int, 3> c{};
    int k = 0;
    for (auto v : mesh.fv_range(mesh.face_handle(f))) c[k++] = v.idx();
    std::rotate(c.begin(), c.begin() + rotate[f], c.end());
    t.push_back(c);
  }
  return t;
}

Mesh with_add_face(const Mesh& points, const std::vector<std::array<int, 3>>& triangles) {
  Mesh m;
  for (auto v : points.vertices()) m.add_vertex(points.point(v));
  for (const auto& c : triangles) {
    const auto f = m.add_face(Mesh::VertexHandle(c[0]), Mesh::VertexHandle(c[1]), Mesh::VertexHandle(c[2]));
    EXPECT_TRUE(f.is_valid());
  }
  return m;
}

Mesh with_builder(const Mesh& points, const std::vector<std::array<int, 3>>& triangles) {
  // Edge numbers from a sort of the undirected edges.
  std::vector<std::pair<uint64_t, int>> keys;
  for (int t = 0; t < static_cast<int>(triangles.size()); ++t)
    for (int k = 0; k < 3; ++k) {
      const uint64_t a = triangles[t][k], b = triangles[t][(k + 1) % 3];
      keys.push_back({std::min(a, b) << 32 | std::max(a, b), 3 * t + k});
    }
  std::sort(keys.begin(), keys.end());
  std::vector<int> edge_of_corner(keys.size());
  int ids = 0;
  for (size_t i = 0; i < keys.size(); ++i) {
    if (i > 0 && keys[i].first != keys[i - 1].first) ++ids;
    edge_of_corner[keys[i].second] = ids;
  }
  Mesh m;
  for (auto v : points.vertices()) m.add_vertex(points.point(v));
  EXPECT_TRUE(detail::build_halfedges(m, triangles, edge_of_corner, ids + 1).ok);
  return m;
}

void expect_same_connectivity(const Mesh& a, const Mesh& b) {
  ASSERT_EQ(a.n_vertices(), b.n_vertices());
  ASSERT_EQ(a.n_edges(), b.n_edges());
  ASSERT_EQ(a.n_faces(), b.n_faces());
  for (auto v : a.vertices()) ASSERT_EQ(a.halfedge_handle(v), b.halfedge_handle(Mesh::VertexHandle(v.idx()))) << v.idx();
  for (auto f : a.faces()) ASSERT_EQ(a.halfedge_handle(f), b.halfedge_handle(Mesh::FaceHandle(f.idx()))) << f.idx();
  for (auto h : a.halfedges()) {
    const Mesh::HalfedgeHandle g(h.idx());
    ASSERT_EQ(a.to_vertex_handle(h), b.to_vertex_handle(g)) << h.idx();
    ASSERT_EQ(a.next_halfedge_handle(h), b.next_halfedge_handle(g)) << h.idx();
    ASSERT_EQ(a.prev_halfedge_handle(h), b.prev_halfedge_handle(g)) << h.idx();
    ASSERT_EQ(a.face_handle(h), b.face_handle(g)) << h.idx();
  }
}

TEST(HalfedgeBuilder, GivesAddFacesConnectivityInAnyFaceOrder) {
  const auto dir = test_support::shared_models_dir();
  int models = 0;
  for (const char* file : {"sphere.off", "holes.off", "elephant-with-holes.off", "knot.off", "3torus.off"}) {
    const auto path = dir / file;
    if (!std::filesystem::exists(path)) continue;
    ++models;
    const Mesh mesh = load_mesh(path.string());
    std::vector<int> order(mesh.n_faces()), rotate(mesh.n_faces(), 0);
    std::iota(order.begin(), order.end(), 0);
    std::mt19937 rng(21);
    for (int round = 0; round < 4; ++round) {
      SCOPED_TRACE(std::string(file) + " round " + std::to_string(round));
      const auto t = triangles_of(mesh, order, rotate);
      expect_same_connectivity(with_add_face(mesh, t), with_builder(mesh, t));
      std::shuffle(order.begin(), order.end(), rng);  // shuffled orders leave gaps in the fans
      for (int& r : rotate) r = static_cast<int>(rng() % 3);
    }
  }
  if (models == 0) GTEST_SKIP() << "shared models folder " << dir << " is absent";
}

// A triangle add_face refuses (a third face on an edge) is reported, and the mesh gets no faces.
TEST(HalfedgeBuilder, ReportsWhatAddFaceRefuses) {
  Mesh m;
  for (int i = 0; i < 5; ++i) m.add_vertex(Vec3(i, i * i, 0));
  const std::vector<std::array<int, 3>> t = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  const std::vector<int> edge_of_corner = {0, 1, 2, 0, 3, 4, 0, 5, 6};
  const detail::HalfedgeBuildResult r = detail::build_halfedges(m, t, edge_of_corner, 7);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.refused_triangle, 2);
  EXPECT_EQ(m.n_faces(), 0u);
}

}  // namespace
}  // namespace hcut::test
