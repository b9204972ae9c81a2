// linear_isolines: isolines of per-vertex values, on a torus with coordinate functions.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "geodesic/linear_isolines.h"
#include "mesh/shapes.h"

namespace hcut {
namespace {

std::vector<double> coordinate(const Mesh& mesh, int c) {
  std::vector<double> f;
  for (auto v : mesh.vertices()) f.push_back(mesh.point(v)[c]);
  return f;
}

TEST(LinearIsolines, HeightLevelsOfATorusAreTwoClosedCircles) {
  const Mesh torus = make_torus();
  const auto z = coordinate(torus, 2);
  for (double level : {0.05, -0.2, 0.0}) {  // 0.0 runs through vertices (they count as above)
    const auto lines = linear_isolines(torus, z, level);
    ASSERT_EQ(lines.size(), 2u) << level;
    double radius[2];
    for (int i = 0; i < 2; ++i) {
      const auto& line = lines[i];
      ASSERT_GE(line.size(), 4u);
      EXPECT_EQ(line.front(), line.back());
      radius[i] = 0;
      for (const Vec3& p : line) {
        EXPECT_NEAR(p[2], level, 1e-12);
        radius[i] += std::hypot(p[0], p[1]) / line.size();
      }
    }
    // One circle outside the tube's centre line (R = 1), one inside.
    EXPECT_GT(std::max(radius[0], radius[1]), 1.0);
    EXPECT_LT(std::min(radius[0], radius[1]), 1.0);
  }
  EXPECT_TRUE(linear_isolines(torus, z, 1.0).empty());
}

TEST(LinearIsolines, UnreachedFacesCutTheCurvesOpen) {
  const Mesh torus = make_torus();
  auto x = coordinate(torus, 0);
  // Vertices with y > 0.5 unreached: the level x = 0 meets them on the tube at y > 0.
  std::vector<double> f = x;
  for (auto v : torus.vertices())
    if (torus.point(v)[1] > 0.5) f[v.idx()] = std::numeric_limits<double>::infinity();
  const auto lines = linear_isolines(torus, f, 0.0);
  ASSERT_EQ(lines.size(), 1u);  // the circle at y < 0 stays closed
  EXPECT_EQ(lines[0].front(), lines[0].back());
  for (const Vec3& p : lines[0]) EXPECT_LT(p[1], 0);
  // Now cut an arc out of that circle too (its outer side, y < -1.2): one open polyline is left.
  for (auto v : torus.vertices())
    if (torus.point(v)[1] < -1.2) f[v.idx()] = std::numeric_limits<double>::infinity();
  const auto open = linear_isolines(torus, f, 0.0);
  ASSERT_EQ(open.size(), 1u);
  EXPECT_NE(open[0].front(), open[0].back());
  EXPECT_LT(open[0].size(), lines[0].size());
}

TEST(LinearIsolines, RefusesBadValues) {
  const Mesh torus = make_torus();
  EXPECT_THROW(linear_isolines(torus, std::vector<double>(3, 0.0), 0.0), std::invalid_argument);
  auto z = coordinate(torus, 2);
  z[5] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(linear_isolines(torus, z, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace hcut
