// Queries on a GeodesicField: distance at corners, traced paths (length = distance, ends at the
// source), isolines (exact crossings). Distances at surface points against CGAL:
// test_geodesic_queries_vs_cgal.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geodesic/distance_at_point.h"
#include "geodesic/exact_geodesic.h"
#include "geodesic/geodesic_path.h"
#include "geodesic/isolines.h"
#include "test_meshes.h"

namespace hcut::test {
namespace {

TEST(GeodesicQueries, PointDistanceAtCornersIsVertexDistance) {
  const Mesh m = make_torus({});
  const GeodesicField f = compute_exact_geodesic(m, 7);
  for (int face = 0; face < int(m.n_faces()); face += 17) {
    const auto c = face_corners(m, face);
    for (int k = 0; k < 3; ++k) {
      SurfacePoint p;
      p.face = face;
      p.bary = {0, 0, 0};
      p.bary[k] = 1;
      EXPECT_NEAR(geodesic_distance_at(m, f, p), f.vertex_distance[c[k]], 1e-12);
    }
  }
}

TEST(GeodesicQueries, TracedPathLengthIsTheDistance) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0, 1);
  for (const Mesh& m : query_meshes()) {
    const int s = 1;
    const GeodesicField f = compute_exact_geodesic(m, s);
    double mx = 0;
    for (const double d : f.vertex_distance) mx = std::max(mx, d);
    const Vec3 src = m.point(m.vertex_handle(s));
    int failures = 0;
    double err = 0;
    for (int v = 0; v < int(m.n_vertices()); v += 7) {
      const auto path = trace_geodesic_path_from_vertex(m, f, v);
      if (path.empty() || !(path.back() == src)) {
        ++failures;
        continue;
      }
      err = std::max(err, std::fabs(polyline_length(path) - f.vertex_distance[v]));
    }
    for (int k = 0; k < 100; ++k) {
      SurfacePoint p;
      p.face = int(u(rng) * m.n_faces()) % int(m.n_faces());
      double b0 = u(rng), b1 = u(rng);
      if (b0 + b1 > 1) b0 = 1 - b0, b1 = 1 - b1;
      p.bary = {b0, b1, 1 - b0 - b1};
      const auto path = trace_geodesic_path(m, f, p);
      if (path.empty()) {
        ++failures;
        continue;
      }
      err = std::max(err, std::fabs(polyline_length(path) - geodesic_distance_at(m, f, p)));
    }
    std::printf("  %zu faces: traced path length - distance: max %.3g (max distance %.4g), failures %d\n", m.n_faces(),
                err, mx, failures);
    EXPECT_EQ(failures, 0);
    EXPECT_LE(err, 1e-9 * mx);
  }
}

TEST(GeodesicQueries, IsolinesOnAFlatGridAreCircles) {
  GridOptions o;
  o.nx = 16;
  o.ny = 16;
  const Mesh m = make_grid(o);
  const GeodesicField f = compute_exact_geodesic(m, 0);  // corner (0, 0)
  const auto lines = geodesic_isolines(m, f, 0.5);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_GT(lines[0].size(), 10u);
  for (const Vec3& p : lines[0]) EXPECT_NEAR(p.norm(), 0.5, 1e-12);
  // Closed isolines on a torus: two loops around a source on the outer equator at a small radius.
  const Mesh t = make_torus({});
  const GeodesicField g = compute_exact_geodesic(t, 0);
  const auto small = geodesic_isolines(t, g, 0.2);
  ASSERT_EQ(small.size(), 1u);
  EXPECT_TRUE(small[0].front() == small[0].back());
}

}  // namespace
}  // namespace hcut::test
