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
  Mesh build(LoadReport* report = nullptr) const {
    return mesh_from_triangles(
        static_cast<int>(points.size()), [&](int i) { return points[i]; }, static_cast<int>(tris.size()),
        [&](int t) { return tris[t]; }, "arrays", report);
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

}  // namespace
}  // namespace hcut
