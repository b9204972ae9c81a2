// mesh_from_triangles: the loaders' checks on an indexed triangle list read in place.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "mesh/errors.h"
#include "mesh/polygon_soup.h"
#include "mesh/shapes.h"

namespace hcut {
namespace {

using ::testing::HasSubstr;

struct Arrays {
  std::vector<Vec3> points;
  std::vector<std::array<int64_t, 3>> tris;
  Mesh build(LoadReport* report = nullptr, int keep_component_of = -1) const {
    return mesh_from_triangles(
        static_cast<int>(points.size()), [&](int i) { return points[i]; }, static_cast<int>(tris.size()),
        [&](int t) { return tris[t]; }, "arrays", report, keep_component_of);
  }
};

Arrays tetrahedron() {
  return {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}};
}

std::string error_of(const Arrays& a) {
  try {
    a.build();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MeshFromTriangles, BuildsTheSameMeshAsTheSoup) {
  const Mesh torus = make_torus();
  Arrays a;
  for (auto v : torus.vertices()) a.points.push_back(torus.point(v));
  for (auto f : torus.faces()) {
    std::array<int64_t, 3> t;
    int k = 0;
    for (auto v : torus.fv_range(f)) t[k++] = v.idx();
    a.tris.push_back(t);
  }
  const Mesh m = a.build();
  ASSERT_EQ(m.n_vertices(), torus.n_vertices());
  ASSERT_EQ(m.n_faces(), torus.n_faces());
  ASSERT_EQ(m.n_edges(), torus.n_edges());
  for (auto f : m.faces()) {
    std::vector<int> got, want;
    for (auto v : m.fv_range(f)) got.push_back(v.idx());
    for (auto v : torus.fv_range(torus.face_handle(f.idx()))) want.push_back(v.idx());
    std::sort(got.begin(), got.end());
    std::sort(want.begin(), want.end());
    EXPECT_EQ(got, want);
  }
}

TEST(MeshFromTriangles, RefusesWhatTheLoadersRefuse) {
  Arrays a = tetrahedron();
  a.points[2][1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(error_of(a), "arrays: vertex 2 has a NaN coordinate");
  a = tetrahedron();
  a.tris[3][2] = 4;
  EXPECT_EQ(error_of(a), "arrays: face 3 uses vertex index 4, out of range (the mesh has 4 vertices)");
  a.tris[3][2] = -7;
  EXPECT_THAT(error_of(a), HasSubstr("face 3 uses vertex index -7, out of range"));
  a.tris[3][2] = int64_t{1} << 40;
  EXPECT_THAT(error_of(a), HasSubstr("uses vertex index 1099511627776, out of range"));
  a = tetrahedron();
  a.tris[1] = {0, 3, 3};
  EXPECT_EQ(error_of(a), "arrays: face 1 repeats vertex 3");
  a = tetrahedron();
  a.tris.push_back(a.tris[0]);
  EXPECT_THAT(error_of(a), HasSubstr("faces 0 and 4 are duplicates"));
  a = tetrahedron();
  a.points.push_back({0, -1, 0});
  a.tris.push_back({0, 1, 4});
  EXPECT_THAT(error_of(a), HasSubstr("non-manifold edge at vertices 0-1"));
  a = tetrahedron();
  a.tris.clear();
  EXPECT_EQ(error_of(a), "arrays: the mesh has vertices but no faces");
}

TEST(MeshFromTriangles, RepairsOrientationWithAWarning) {
  Arrays a = tetrahedron();
  std::swap(a.tris[3][1], a.tris[3][2]);
  LoadReport report;
  const Mesh m = a.build(&report);
  EXPECT_EQ(report.faces_flipped, 1);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_THAT(report.warnings[0], HasSubstr("1 faces re-oriented"));
  EXPECT_EQ(m.n_faces(), 4u);
}

// A tetrahedron, an unused point, then a second tetrahedron whose face 1 is flipped.
Arrays two_tetrahedra() {
  Arrays a = tetrahedron();
  a.points.push_back({9, 9, 9});
  for (int i = 0; i < 4; ++i) a.points.push_back(a.points[i] + Vec3(5, 0, 0));
  for (int t = 0; t < 4; ++t) a.tris.push_back({a.tris[t][0] + 5, a.tris[t][1] + 5, a.tris[t][2] + 5});
  std::swap(a.tris[5][1], a.tris[5][2]);
  return a;
}

TEST(MeshFromTriangles, BuildsOnlyTheComponentOfAVertex) {
  const Arrays a = two_tetrahedra();
  LoadReport report;
  const Mesh m = a.build(&report, 7);
  ASSERT_EQ(m.n_vertices(), 4u);
  ASSERT_EQ(m.n_faces(), 4u);
  EXPECT_EQ(report.vertex_origin, (std::vector<int>{5, 6, 7, 8}));
  EXPECT_EQ(report.face_origin, (std::vector<int>{4, 5, 6, 7}));
  // The checks and repairs still cover the whole input: the flipped face, the unused point, the
  // two components.
  EXPECT_EQ(report.faces_flipped, 1);
  EXPECT_EQ(report.unreferenced_vertices, 1);
  EXPECT_EQ(report.warnings.size(), 3u);
  for (auto v : m.vertices()) EXPECT_EQ(m.point(v), a.points[report.vertex_origin[v.idx()]]);
  // Consistently oriented, the same faces as the second tetrahedron built alone.
  Arrays alone = tetrahedron();
  for (auto& p : alone.points) p += Vec3(5, 0, 0);
  const Mesh b = alone.build();
  for (auto f : m.faces()) {
    std::vector<int> got, want;
    for (auto v : m.fv_range(f)) got.push_back(v.idx());
    for (auto v : b.fv_range(b.face_handle(f.idx()))) want.push_back(v.idx());
    std::rotate(got.begin(), std::min_element(got.begin(), got.end()), got.end());
    std::rotate(want.begin(), std::min_element(want.begin(), want.end()), want.end());
    EXPECT_EQ(got, want) << "face " << f.idx();
  }
  // The first component, and the whole list when the vertex is unused or out of range.
  EXPECT_EQ(a.build(&report, 2).n_faces(), 4u);
  EXPECT_EQ(report.vertex_origin, (std::vector<int>{0, 1, 2, 3}));
  for (int unused : {4, 99, -1}) {
    LoadReport whole;
    EXPECT_EQ(a.build(&whole, unused).n_faces(), 8u);
    EXPECT_TRUE(whole.vertex_origin.empty());
    EXPECT_EQ(whole.face_origin.size(), 8u);
  }
  // Refusals stay whole-input: a duplicate in the other component is an error.
  Arrays bad = two_tetrahedra();
  bad.tris.push_back(bad.tris[0]);
  EXPECT_THROW(bad.build(nullptr, 7), InputError);
}

}  // namespace
}  // namespace hcut
