// Topology, boundary loops, components and component extraction.
#include <gtest/gtest.h>

#include "mesh/component.h"
#include "mesh/polygon_soup.h"
#include "mesh/shapes.h"
#include "mesh/topology.h"
#include "test_util.h"

namespace hcut::test {
namespace {

// Two disjoint tetrahedra and an isolated vertex (index 8).
Mesh two_tetrahedra() {
  PolygonSoup soup;
  soup.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {5, 0, 0}, {6, 0, 0}, {5, 1, 0}, {5, 0, 1}, {9, 9, 9}};
  soup.faces = {{0, 2, 1}, {0, 1, 3}, {4, 6, 5}, {0, 3, 2}, {1, 2, 3}, {4, 5, 7}, {4, 7, 6}, {5, 6, 7}};
  LoadReport rep;
  Mesh m = mesh_from_soup(soup, "two tetrahedra", &rep);
  EXPECT_EQ(rep.unreferenced_vertices, 1);
  return m;
}

TEST(Topology, SeveralComponentsSumTheirGenus) {
  const Mesh m = two_tetrahedra();
  const Topology t = compute_topology(m);
  EXPECT_EQ(t.vertices, 9);
  EXPECT_EQ(t.edges, 12);
  EXPECT_EQ(t.faces, 8);
  EXPECT_EQ(t.components, 2);
  EXPECT_EQ(t.euler, 5);  // V - E + F over all vertices, the isolated one too
  EXPECT_EQ(t.genus, 0);
  EXPECT_TRUE(t.closed());
  const ComponentLabels labels = label_components(m);
  EXPECT_EQ(labels.count, 2);
  EXPECT_EQ(labels.face, (std::vector<int>{0, 0, 1, 0, 0, 1, 1, 1}));
  EXPECT_EQ(labels.vertex, (std::vector<int>{0, 0, 0, 0, 1, 1, 1, 1, -1}));
}

TEST(Topology, TorusPlusSphereHasGenusOne) {
  const Mesh torus = make_torus({12, 6, 1.0, 0.4});
  const Mesh cube = make_cube({2, 1.0});
  PolygonSoup soup;
  for (const Mesh* m : {&torus, &cube}) {
    const int base = static_cast<int>(soup.points.size());
    for (auto v : m->vertices()) soup.points.push_back(m->point(v) + Vec3(base ? 5 : 0, 0, 0));
    for (auto f : m->faces()) {
      std::vector<int> face;
      for (auto v : m->fv_range(f)) face.push_back(base + v.idx());
      soup.faces.push_back(face);
    }
  }
  const Topology t = compute_topology(mesh_from_soup(soup, "torus + cube"));
  EXPECT_EQ(t.components, 2);
  EXPECT_EQ(t.genus, 1);
  EXPECT_EQ(t.euler, 2);
}

TEST(Topology, BoundaryLoopsAreOrdered) {
  const Mesh grid = make_grid({4, 3});
  const auto loops = boundary_loops(grid);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].size(), 14u);  // 2 * (4 + 3)
  for (size_t k = 0; k < loops[0].size(); ++k) {
    const auto h = Mesh::HalfedgeHandle(loops[0][k]);
    EXPECT_TRUE(grid.is_boundary(h));
    const auto next = Mesh::HalfedgeHandle(loops[0][(k + 1) % loops[0].size()]);
    EXPECT_EQ(grid.to_vertex_handle(h), grid.from_vertex_handle(next));
  }
  EXPECT_EQ(*std::min_element(loops[0].begin(), loops[0].end()), loops[0][0]);
  const Mesh cylinder = make_cylinder({8, 2});
  const auto cl = boundary_loops(cylinder);
  ASSERT_EQ(cl.size(), 2u);
  EXPECT_EQ(cl[0].size(), 8u);
  EXPECT_EQ(cl[1].size(), 8u);
  EXPECT_LT(cl[0][0], cl[1][0]);
  EXPECT_EQ(compute_topology(cylinder).boundary_loops, 2);
}

TEST(Component, ExtractKeepsOrderAndMapsBack) {
  const Mesh m = two_tetrahedra();
  const Submesh second = extract_component(m, 6);
  EXPECT_EQ(second.input_vertex, (std::vector<int>{4, 5, 6, 7}));
  EXPECT_EQ(second.input_face, (std::vector<int>{2, 5, 6, 7}));
  ASSERT_EQ(second.mesh.n_faces(), 4u);
  for (size_t f = 0; f < 4; ++f) {
    std::vector<int> a, b;
    for (auto v : second.mesh.fv_range(Mesh::FaceHandle(static_cast<int>(f))))
      a.push_back(second.input_vertex[v.idx()]);
    for (auto v : m.fv_range(Mesh::FaceHandle(second.input_face[f]))) b.push_back(v.idx());
    EXPECT_EQ(a, b);
  }
  for (size_t v = 0; v < 4; ++v)
    EXPECT_EQ(second.mesh.point(Mesh::VertexHandle(static_cast<int>(v))),
              m.point(Mesh::VertexHandle(second.input_vertex[v])));
  const Topology t = compute_topology(second.mesh);
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.euler, 2);
}

TEST(Component, OneComponentIsTheMeshItself) {
  const Mesh torus = make_torus({10, 5, 1.0, 0.3});
  const Submesh s = extract_component(torus, 7);
  ASSERT_EQ(s.mesh.n_vertices(), torus.n_vertices());
  ASSERT_EQ(s.mesh.n_faces(), torus.n_faces());
  for (size_t i = 0; i < s.input_vertex.size(); ++i) EXPECT_EQ(s.input_vertex[i], static_cast<int>(i));
  for (size_t i = 0; i < s.input_face.size(); ++i) EXPECT_EQ(s.input_face[i], static_cast<int>(i));
}

TEST(Component, IsolatedOrOutOfRangeVertexIsAnInputError) {
  const Mesh m = two_tetrahedra();
  EXPECT_THROW(extract_component(m, 8), InputError);
  EXPECT_THROW(extract_component(m, 9), InputError);
  EXPECT_THROW(extract_component(m, -1), InputError);
}

}  // namespace
}  // namespace hcut::test
