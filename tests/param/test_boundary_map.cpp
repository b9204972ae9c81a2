// Boundary maps: the corner rule on hand-built disks, arc length, orientation, errors, bulging.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "mesh/errors.h"
#include "param/boundary_map.h"
#include "param/disk_fixtures.h"
#include "param/mean_value_parameterization.h"

namespace hcut {
namespace {

using test::TestDisk;

// A 3 x 1 strip in the plane z = 0: bottom vertices 0..3 at (i, 0), top vertices 4..7 at (i, 1).
// With `ear`, vertex 8 at (1.5, -0.5) and face (1, 8, 2): edge 1-2 becomes an interior edge
// with both ends on the boundary.
TestDisk strip(bool ear) {
  std::vector<Vec3> p;
  for (int i = 0; i < 4; ++i) p.emplace_back(i, 0, 0);
  for (int i = 0; i < 4; ++i) p.emplace_back(i, 1, 0);
  std::vector<std::array<int, 3>> f;
  for (int i = 0; i < 3; ++i) {
    f.push_back({i, i + 1, i + 5});
    f.push_back({i, i + 5, i + 4});
  }
  if (ear) {
    p.emplace_back(1.5, -0.5, 0);
    f.push_back({1, 8, 2});
  }
  TestDisk d = test::make_disk(p, f);
  // Input numbering: vertex 1 has the smallest input index, so the loop starts there.
  d.input_vertex = {5, 0, 6, 7, 1, 2, 3, 4};
  if (ear) d.input_vertex.push_back(8);
  return d;
}

void expect_vec(const Vec2& a, const Vec2& b, double tol = 1e-14) {
  EXPECT_NEAR(a[0], b[0], tol);
  EXPECT_NEAR(a[1], b[1], tol);
}

TEST(BoundaryMap, SquareCornersAtQuarterLengthsFromSmallestInputVertex) {
  const TestDisk d = strip(false);
  const BoundaryMap m = map_boundary(d.mesh, d.boundary_loop, d.input_vertex);
  // Counter-clockwise from vertex 1 (1,0): 2, 3, 7, 6, 5, 4, 0; every edge has length 1, the loop 8.
  // Quarters at 2, 4, 6 -> corners 3, 6, 4.
  EXPECT_EQ(m.loop, (std::vector<int>{1, 2, 3, 7, 6, 5, 4, 0}));
  EXPECT_EQ(m.corners, (std::vector<int>{1, 3, 6, 4}));
  const std::vector<Vec2> want{Vec2(0, 0), Vec2(0.5, 0), Vec2(1, 0), Vec2(1, 0.5),
                               Vec2(1, 1), Vec2(0.5, 1), Vec2(0, 1), Vec2(0, 0.5)};
  ASSERT_EQ(m.position.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) expect_vec(m.position[i], want[i]);
  EXPECT_EQ(m.bulged_chords, 0);
  EXPECT_EQ(m.straight_dividing_edges, 0);
}

TEST(BoundaryMap, LoopDirectionGivenDoesNotMatter) {
  const TestDisk d = strip(false);
  std::vector<int> reversed(d.boundary_loop.rbegin(), d.boundary_loop.rend());
  std::rotate(reversed.begin(), reversed.begin() + 3, reversed.end());
  const BoundaryMap a = map_boundary(d.mesh, d.boundary_loop, d.input_vertex);
  const BoundaryMap b = map_boundary(d.mesh, reversed, d.input_vertex);
  EXPECT_EQ(a.loop, b.loop);
  EXPECT_EQ(a.corners, b.corners);
  for (size_t i = 0; i < a.position.size(); ++i) EXPECT_EQ(a.position[i], b.position[i]);
}

TEST(BoundaryMap, TiesBetweenCopiesOfOneInputVertexGoToTheSmallestDiskIndex) {
  TestDisk d = strip(false);
  d.input_vertex[6] = 0;  // disk vertices 1 and 6 are copies of input vertex 0
  d.input_vertex[1] = 0;
  EXPECT_EQ(map_boundary(d.mesh, d.boundary_loop, d.input_vertex).loop[0], 1);
  d.input_vertex[1] = 9;
  EXPECT_EQ(map_boundary(d.mesh, d.boundary_loop, d.input_vertex).loop[0], 6);
}

TEST(BoundaryMap, CircleByArcLength) {
  const TestDisk d = strip(false);
  const BoundaryMap m = map_boundary(d.mesh, d.boundary_loop, d.input_vertex, {BoundaryShape::Circle});
  EXPECT_TRUE(m.corners.empty());
  for (size_t i = 0; i < m.position.size(); ++i) {
    const double angle = 2 * std::numbers::pi * static_cast<double>(i) / 8;  // unit edges
    expect_vec(m.position[i], Vec2(std::cos(angle), std::sin(angle)));
  }
}

TEST(BoundaryMap, CornersStayDistinctOnSkewedBoundaries) {
  // Quad with one very long edge: every quarter point is nearest to the same vertex.
  const TestDisk d =
      test::make_disk({Vec3(0, 0, 0), Vec3(0.1, 0, 0), Vec3(0.1, 0.1, 0), Vec3(0, 5, 0)}, {{0, 1, 2}, {0, 2, 3}});
  const BoundaryMap m = map_boundary(d.mesh, d.boundary_loop, d.input_vertex);
  EXPECT_EQ(m.corners, (std::vector<int>{0, 1, 2, 3}));
  const std::vector<Vec2> want{Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
  for (int i = 0; i < 4; ++i) expect_vec(m.position[i], want[i]);
  // The same on a hemisphere with many boundary vertices: corners distinct and in loop order.
  const TestDisk h = test::make_hemisphere(6, 24);
  const BoundaryMap mh = map_boundary(h.mesh, h.boundary_loop, h.input_vertex);
  ASSERT_EQ(mh.corners.size(), 4u);
  std::vector<int> at;
  for (int c : mh.corners)
    at.push_back(static_cast<int>(std::find(mh.loop.begin(), mh.loop.end(), c) - mh.loop.begin()));
  EXPECT_TRUE(at[0] == 0 && at[0] < at[1] && at[1] < at[2] && at[2] < at[3]);
  // 24 equal edges: corners every 6 vertices.
  EXPECT_EQ(at, (std::vector<int>{0, 6, 12, 18}));
}

TEST(BoundaryMap, SquareIsConvexAndCounterClockwise) {
  const TestDisk d = test::make_hemisphere(8, 37);
  const BoundaryMap m = map_boundary(d.mesh, d.boundary_loop, d.input_vertex);
  const int n = static_cast<int>(m.position.size());
  for (int i = 0; i < n; ++i) {
    const Vec2 a = m.position[i], b = m.position[(i + 1) % n], c = m.position[(i + 2) % n];
    const double turn = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]);
    EXPECT_GE(turn, -1e-15) << "reflex at loop position " << i + 1;
    EXPECT_TRUE(std::abs(a[0]) < 1e-15 || std::abs(a[0] - 1) < 1e-15 || std::abs(a[1]) < 1e-15 ||
                std::abs(a[1] - 1) < 1e-15);
  }
}

TEST(BoundaryMap, TinyBoundariesAreAClearError) {
  const TestDisk t = test::make_disk({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}, {{0, 1, 2}});
  try {
    map_boundary(t.mesh, t.boundary_loop, t.input_vertex);
    FAIL() << "no error for a 3-vertex boundary";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at least 4"), std::string::npos) << e.what();
  }
  const ParamResult c = parameterize_mean_value(t.mesh, t.boundary_loop, t.input_vertex, {BoundaryShape::Circle});
  EXPECT_EQ(c.stretch.flipped, 0);
}

TEST(BoundaryMap, BadLoopsAreRejected) {
  const TestDisk d = strip(false);
  std::vector<int> missing = d.boundary_loop;
  missing.pop_back();
  EXPECT_THROW(map_boundary(d.mesh, missing, d.input_vertex), InputError);
  std::vector<int> shuffled = d.boundary_loop;
  std::swap(shuffled[1], shuffled[3]);
  EXPECT_THROW(map_boundary(d.mesh, shuffled, d.input_vertex), InputError);
  std::vector<int> short_map(d.input_vertex.begin(), d.input_vertex.end() - 1);
  EXPECT_THROW(map_boundary(d.mesh, d.boundary_loop, short_map), InputError);
}

// A disk of degenerate triangles only (all its points on one line, as a fuzzed input once gave):
// refused, since its stretch would be 0/0, never scored as L2 = 0.
TEST(BoundaryMap, ZeroAreaDiskIsRefused) {
  std::vector<Vec3> p;
  for (int i = 0; i < 4; ++i) p.emplace_back(i, 0, 0);
  for (int i = 0; i < 4; ++i) p.emplace_back(i + 0.5, 0, 0);
  std::vector<std::array<int, 3>> f;
  for (int i = 0; i < 3; ++i) {
    f.push_back({i, i + 1, i + 5});
    f.push_back({i, i + 5, i + 4});
  }
  const TestDisk d = test::make_disk(p, f);
  for (const BoundaryShape shape : {BoundaryShape::Square, BoundaryShape::Circle}) {
    try {
      map_boundary(d.mesh, d.boundary_loop, d.input_vertex, {shape});
      FAIL() << "a zero-area disk was mapped";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("zero area"), std::string::npos) << e.what();
    }
  }
}

TEST(BoundaryMap, DividingEdgeOnOneSideIsBulgedSoNothingFlips) {
  const TestDisk d = strip(true);
  // Loop from vertex 1: 8, 2, 3, ...; corners 1, 3, 6, 4 as before: edge 1-2 joins two vertices
  // of the bottom side with vertex 8 between them.
  BoundaryMapOptions straight;
  straight.bulge_dividing_edges = false;
  const BoundaryMap s = map_boundary(d.mesh, d.boundary_loop, d.input_vertex, straight);
  EXPECT_EQ(s.corners, (std::vector<int>{1, 3, 6, 4}));
  EXPECT_EQ(s.straight_dividing_edges, 1);
  const ParamResult flat = parameterize_mean_value(d.mesh, d.boundary_loop, d.input_vertex, straight);
  EXPECT_EQ(flat.stretch.flipped, 1) << "the ear collapses onto the side";

  const BoundaryMap b = map_boundary(d.mesh, d.boundary_loop, d.input_vertex);
  EXPECT_EQ(b.bulged_chords, 1);
  EXPECT_EQ(b.loop[1], 8);
  EXPECT_LT(b.position[1][1], 0.0) << "vertex 8 lifted below the bottom side";
  EXPECT_EQ(b.position[0], s.position[0]) << "corners stay";
  EXPECT_EQ(b.side_sagitta, 0.01);
  EXPECT_LT(b.position[2][1], 0.0) << "with bulged chords the sides are lifted too";
  BoundaryMapOptions flat_sides;
  flat_sides.side_sagitta = 0;
  const BoundaryMap f = map_boundary(d.mesh, d.boundary_loop, d.input_vertex, flat_sides);
  EXPECT_EQ(f.side_sagitta, 0.0);
  EXPECT_EQ(f.position[2], s.position[2]);
  EXPECT_LT(f.position[1][1], 0.0);
  const ParamResult r = parameterize_mean_value(d.mesh, d.boundary_loop, d.input_vertex);
  EXPECT_EQ(r.stretch.flipped, 0);
  EXPECT_EQ(r.bulged_chords, 1);
  EXPECT_TRUE(std::isfinite(r.stretch.l2));
}

// A three-rail strip: a wide base narrowing into a long thin finger (half-width `half`) whose two
// flanks and tip all fall on the second side of the square; the tip cell's ear is a dividing edge.
// The finger's middle rail is interior. Reduced from the genus-5 stress disk of
// tests/reliability/test_regressions.cpp.
TestDisk finger_disk(double half) {
  const int base = 10, finger = 24;
  const double base_length = 2.2, finger_length = 0.8, base_half = 1.0;
  std::vector<Vec3> points;
  std::vector<std::array<int, 3>> faces;
  for (int i = 0; i <= base + finger; ++i) {
    const double x = i <= base ? -base_length * (base - i) / base : finger_length * (i - base) / finger;
    const double h = i <= base ? half + (base_half - half) * (base - i) / base : half;
    for (double y : {-h, 0.0, h}) points.emplace_back(x, y, 0.0);
    if (i == 0) continue;
    const int b0 = 3 * (i - 1), m0 = b0 + 1, t0 = b0 + 2, b1 = b0 + 3, m1 = b0 + 4, t1 = b0 + 5;
    faces.push_back({b0, b1, m1});
    faces.push_back({b0, m1, m0});
    faces.push_back({m0, m1, t1});
    faces.push_back({m0, t1, t0});
  }
  return test::make_disk(points, faces);
}

TEST(BoundaryMap, ThinFingerOnOneSideKeepsPositiveAreasWithCurvedSides) {
  const TestDisk d = finger_disk(0.01);
  BoundaryMapOptions flat_sides;
  flat_sides.side_sagitta = 0;
  const BoundaryMap f = map_boundary(d.mesh, d.boundary_loop, d.input_vertex, flat_sides);
  ASSERT_GT(f.bulged_chords, 0);
  // All the finger's boundary vertices (x > 0) lie on (or, the ear's tip, outside) one side.
  for (size_t i = 0; i < f.loop.size(); ++i) {
    if (d.mesh.point(d.mesh.vertex_handle(f.loop[i]))[0] > 0) {
      EXPECT_GE(f.position[i][0], 1.0) << i;
    }
  }
  const ParamResult flat = parameterize_mean_value(d.mesh, d.boundary_loop, d.input_vertex, flat_sides);
  EXPECT_GT(flat.stretch.flipped, 0) << "the finger is squeezed onto the straight side below rounding";

  const BoundaryMap b = map_boundary(d.mesh, d.boundary_loop, d.input_vertex);
  EXPECT_EQ(b.corners, f.corners);
  EXPECT_GT(b.side_sagitta, 0.0);
  for (size_t i = 0; i < b.loop.size(); ++i) {  // the finger's flanks are no longer collinear
    const bool corner = std::find(b.corners.begin(), b.corners.end(), b.loop[i]) != b.corners.end();
    if (!corner && f.position[i][0] == 1.0) {
      EXPECT_GT(b.position[i][0], 1.0) << i;
    }
  }
  const ParamResult r = parameterize_mean_value(d.mesh, d.boundary_loop, d.input_vertex);
  EXPECT_EQ(r.stretch.flipped, 0);
  EXPECT_TRUE(std::isfinite(r.stretch.l2));
}

TEST(BoundaryMap, RectangleGridCornersBulgeAndDoNotFlip) {
  // A 2:1 grid: the quarter points are not the grid's corners, and a grid corner whose cell
  // diagonal skips it has a single face (an ear) in the middle of a side.
  const TestDisk d = test::make_grid(15, 8, 2.0, 1.0, [](double, double) { return 0.0; });
  for (bool bulge : {false, true}) {
    BoundaryMapOptions o;
    o.bulge_dividing_edges = bulge;
    const ParamResult r = parameterize_mean_value(d.mesh, d.boundary_loop, d.input_vertex, o);
    if (bulge) {
      EXPECT_EQ(r.stretch.flipped, 0);
      EXPECT_GT(r.bulged_chords, 0);
    } else {
      EXPECT_GT(r.stretch.flipped, 0);
    }
  }
}

}  // namespace
}  // namespace hcut
