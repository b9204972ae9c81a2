// MeshConnectivity against OpenMesh's own queries, on a closed mesh and on a mesh with boundary and
// an isolated vertex.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mesh/mesh_connectivity.h"
#include "mesh/polygon_soup.h"
#include "mesh/shapes.h"

namespace hcut::test {
namespace {

void expect_matches_openmesh(const Mesh& mesh) {
  using HH = OpenMesh::HalfedgeHandle;
  const MeshConnectivity c = build_mesh_connectivity(mesh);
  ASSERT_EQ(c.n_vertices, static_cast<int>(mesh.n_vertices()));
  ASSERT_EQ(c.n_edges, static_cast<int>(mesh.n_edges()));
  ASSERT_EQ(c.n_faces, static_cast<int>(mesh.n_faces()));
  for (int h = 0; h < c.n_halfedges(); ++h) {
    const HH hh(h);
    EXPECT_EQ(c.to(h), mesh.to_vertex_handle(hh).idx());
    EXPECT_EQ(c.from(h), mesh.from_vertex_handle(hh).idx());
    EXPECT_EQ(c.face(h), mesh.face_handle(hh).idx());
    EXPECT_EQ(c.next(h), mesh.next_halfedge_handle(hh).idx());
    EXPECT_EQ(MeshConnectivity::twin(h), mesh.opposite_halfedge_handle(hh).idx());
    EXPECT_EQ(MeshConnectivity::edge(h), mesh.edge_handle(hh).idx());
    if (c.face(h) >= 0) {
      EXPECT_EQ(c.prev_in_face(h), mesh.prev_halfedge_handle(hh).idx());
      // The corner opposite h: at to(next(h)), between the face's other two edges.
      const auto apex = mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(hh)));
      const auto u = (mesh.point(mesh.from_vertex_handle(hh)) - apex).normalized();
      const auto w = (mesh.point(mesh.to_vertex_handle(hh)) - apex).normalized();
      EXPECT_NEAR(c.corner_angle[h], std::acos(std::clamp(u | w, -1.0, 1.0)), 1e-7);
    } else {
      EXPECT_EQ(c.corner_angle[h], 0.0);
    }
  }
  for (int e = 0; e < c.n_edges; ++e) {
    const auto eh = mesh.edge_handle(e);
    EXPECT_EQ(c.edge_length[e], mesh.calc_edge_length(eh));  // bit for bit
    EXPECT_EQ(c.is_boundary_edge(e), mesh.is_boundary(eh));
    EXPECT_EQ(c.edge_vertex[2 * e], mesh.from_vertex_handle(mesh.halfedge_handle(eh, 0)).idx());
    EXPECT_EQ(c.edge_vertex[2 * e + 1], mesh.to_vertex_handle(mesh.halfedge_handle(eh, 0)).idx());
    EXPECT_EQ(c.other_vertex(e, c.edge_vertex[2 * e]), c.edge_vertex[2 * e + 1]);
  }
  for (int f = 0; f < c.n_faces; ++f) {
    int k = 0;
    for (auto hh : mesh.fh_range(mesh.face_handle(f))) {
      EXPECT_EQ(c.face_edge[3 * f + k], mesh.edge_handle(hh).idx());
      EXPECT_EQ(c.face_vertex[3 * f + k], mesh.from_vertex_handle(hh).idx());
      ++k;
    }
    EXPECT_EQ(k, 3);
  }
  for (int v = 0; v < c.n_vertices; ++v) {
    std::vector<int> expected;
    for (auto eh : mesh.ve_range(mesh.vertex_handle(v))) expected.push_back(eh.idx());
    std::sort(expected.begin(), expected.end());
    const std::vector<int> got(c.vertex_edges.begin() + c.vertex_begin[v],
                               c.vertex_edges.begin() + c.vertex_begin[v + 1]);
    EXPECT_EQ(got, expected) << "vertex " << v;
  }
}

TEST(MeshConnectivity, MatchesOpenMeshOnATorus) { expect_matches_openmesh(make_torus()); }

TEST(MeshConnectivity, MatchesOpenMeshWithBoundaryAndAnIsolatedVertex) {
  PolygonSoup soup;
  soup.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0.5}, {2, 0, 0.2}, {7, 7, 7}};
  soup.faces = {{0, 1, 2}, {1, 3, 2}, {1, 4, 3}};
  LoadReport report;
  const Mesh m = mesh_from_soup(soup, "fan", &report);
  expect_matches_openmesh(m);
  const MeshConnectivity c = build_mesh_connectivity(m);
  EXPECT_EQ(c.vertex_begin[6] - c.vertex_begin[5], 0);  // the isolated vertex has no edge
}

}  // namespace
}  // namespace hcut::test
