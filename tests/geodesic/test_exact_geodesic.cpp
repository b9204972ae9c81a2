// Known answers and invariants of the exact geodesic engine.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "geodesic/exact_geodesic.h"
#include "geodesic_checks.h"
#include "mesh/errors.h"
#include "test_meshes.h"
#include "mesh/genus_surface.h"
#include "support/graph_distance.h"

namespace hcut::test {
namespace {

double max_error_vs(const Mesh& m, const GeodesicField& f, const std::function<double(int)>& truth) {
  double err = 0;
  for (int v = 0; v < int(m.n_vertices()); ++v) err = std::max(err, std::fabs(f.vertex_distance[v] - truth(v)));
  return err;
}

TEST(ExactGeodesic, FlatGridIsEuclidean) {
  for (const bool alternate : {false, true})
    for (const double shear : {0.0, 0.37}) {  // shear: obtuse triangles
      GridOptions o;
      o.nx = 10;
      o.ny = 7;
      o.shear = shear;
      o.alternate_diagonals = alternate;
      const Mesh m = make_grid(o);
      // Inside, on the boundary (middle of the bottom side), at a corner.
      for (const int s : {3 * 11 + 4, 5, 0, int(m.n_vertices()) - 1}) {
        const GeodesicField f = compute_exact_geodesic(m, s);
        const Vec3 ps = m.point(m.vertex_handle(s));
        const double err = max_error_vs(m, f, [&](int v) { return (m.point(m.vertex_handle(v)) - ps).norm(); });
        EXPECT_LE(err, 1e-12) << "alternate " << alternate << " shear " << shear << " source " << s;
        expect_field_invariants(m, f, "grid");
      }
    }
}

TEST(ExactGeodesic, CylinderUnrolled) {
  CylinderOptions o;
  o.n = 24;
  o.m = 10;
  o.radius = 1.0;
  o.height = 3.0;
  const Mesh m = make_cylinder(o);
  const double chord = 2 * o.radius * std::sin(M_PI / o.n), W = o.n * chord;
  for (const int s : {0, 5 * o.n + 7}) {
    const GeodesicField f = compute_exact_geodesic(m, s);
    const int si = s % o.n, sj = s / o.n;
    const double err = max_error_vs(m, f, [&](int v) {
      const int i = v % o.n, j = v / o.n;
      const double du = std::fabs(i - si) * chord, dz = (j - sj) * o.height / o.m;
      const double u = std::min(du, W - du);
      return std::hypot(u, dz);
    });
    EXPECT_LE(err, 1e-12) << "source " << s;
    expect_field_invariants(m, f, "cylinder");
  }
}

TEST(ExactGeodesic, ConeUnrolled) {
  ConeOptions o;
  o.n = 20;
  o.m = 6;
  o.radius = 1.0;
  o.height = 2.0;
  const Mesh m = make_cone(o);
  const Vec3 apex = m.point(m.vertex_handle(0));
  // From the apex: straight along the generators.
  {
    const GeodesicField f = compute_exact_geodesic(m, 0);
    EXPECT_LE(max_error_vs(m, f, [&](int v) { return (m.point(m.vertex_handle(v)) - apex).norm(); }), 1e-12);
    expect_field_invariants(m, f, "cone from apex");
  }
  // From a base vertex: in the development (a fan of n sectors of angle alpha around the apex),
  // straight when the angle between the two generators is below pi, else through the apex.
  const Vec3 g0 = m.point(m.vertex_handle(1)) - apex, g1 = m.point(m.vertex_handle(2)) - apex;
  const double alpha = std::acos((g0 | g1) / (g0.norm() * g1.norm()));
  const int s = 1 + (o.m - 1) * o.n;  // ring m (base), i = 0
  const GeodesicField f = compute_exact_geodesic(m, s);
  const double rs = (m.point(m.vertex_handle(s)) - apex).norm();
  const double err = max_error_vs(m, f, [&](int v) {
    const double rv = (m.point(m.vertex_handle(v)) - apex).norm();
    if (v == 0) return rs;
    const int i = (v - 1) % o.n;
    const double d = std::min(i, o.n - i) * alpha;
    return d >= M_PI ? rs + rv : std::sqrt(std::max(0.0, rs * rs + rv * rv - 2 * rs * rv * std::cos(d)));
  });
  EXPECT_LE(err, 1e-12);
  expect_field_invariants(m, f, "cone from base");
}

TEST(ExactGeodesic, Cube) {
  CubeOptions o;
  o.k = 4;
  o.size = 2.0;
  const Mesh m = make_cube(o);
  const GeodesicField f = compute_exact_geodesic(m, 0);  // corner (-,-,-)
  const double s = o.size;
  EXPECT_NEAR(f.vertex_distance[cube_vertex(4, 4, 4, 4)], s * std::sqrt(5.0), 1e-12);  // opposite corner
  EXPECT_NEAR(f.vertex_distance[cube_vertex(4, 2, 2, 4)], s * std::sqrt(2.5), 1e-12);  // centre of the far face z=+
  EXPECT_NEAR(f.vertex_distance[cube_vertex(4, 4, 0, 4)], s * std::sqrt(2.0), 1e-12);  // corner across a face
  // On the three faces through the corner: straight in the face.
  const Vec3 p0 = m.point(m.vertex_handle(0));
  for (int a = 0; a <= 4; ++a)
    for (int b = 0; b <= 4; ++b)
      for (const int v : {cube_vertex(4, a, b, 0), cube_vertex(4, 0, a, b), cube_vertex(4, a, 0, b)})
        EXPECT_NEAR(f.vertex_distance[v], (m.point(m.vertex_handle(v)) - p0).norm(), 1e-12);
  expect_field_invariants(m, f, "cube");
}

TEST(ExactGeodesic, ZeroAreaTrianglesModel) {
  const auto path = shared_models_dir() / "degtri_sliding.off";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared models folder not found: " << path;
  const Mesh m = load_mesh(path.string());
  // From (4,0): every vertex is seen in a straight line across the zero-area strip on y = 0.
  const int s = 2;
  const GeodesicField f = compute_exact_geodesic(m, s);
  const Vec3 ps = m.point(m.vertex_handle(s));
  EXPECT_LE(max_error_vs(m, f, [&](int v) { return (m.point(m.vertex_handle(v)) - ps).norm(); }), 1e-12);
  // From (3,2) to (6,0): the straight line leaves the surface; around the corner (5,0).
  const GeodesicField g = compute_exact_geodesic(m, 7);
  EXPECT_NEAR(g.vertex_distance[1], std::sqrt(8.0) + 1.0, 1e-12);
  EXPECT_NEAR(g.vertex_distance[0], std::sqrt(1.0 + 16.0), 1e-12);
}

TEST(ExactGeodesic, BoundsEuclideanAndDijkstra) {
  TorusOptions to;
  to.n = 30;
  to.m = 14;
  for (const Mesh& m : {make_torus(to), make_sliver_torus({})}) {
    for (const int s : {0, int(m.n_vertices()) / 2}) {
      const GeodesicField f = compute_exact_geodesic(m, s);
      const std::vector<double> dj = test_support::graph_distance(m, s);
      const Vec3 ps = m.point(m.vertex_handle(s));
      int bad = 0;
      for (int v = 0; v < int(m.n_vertices()); ++v) {
        const double e = (m.point(m.vertex_handle(v)) - ps).norm(), d = f.vertex_distance[v];
        if (!(e <= d + 1e-12 && d <= dj[v] + 1e-12)) ++bad;
      }
      EXPECT_EQ(bad, 0);
      expect_field_invariants(m, f, "torus");
    }
  }
}

TEST(ExactGeodesic, SeveralComponents) {
  Mesh m = make_cube({});
  const int n0 = int(m.n_vertices());
  const Mesh other = make_torus({});
  std::vector<Mesh::VertexHandle> map;
  for (const auto v : other.vertices()) map.push_back(m.add_vertex(other.point(v) + Vec3(5, 0, 0)));
  for (const auto fh : other.faces()) {
    std::vector<Mesh::VertexHandle> c;
    for (const auto v : other.fv_range(fh)) c.push_back(map[v.idx()]);
    m.add_face(c);
  }
  const GeodesicField f = compute_exact_geodesic(m, 1);
  EXPECT_TRUE(f.complete);
  for (int v = 0; v < int(m.n_vertices()); ++v) EXPECT_EQ(std::isfinite(f.vertex_distance[v]), v < n0) << v;
  expect_field_invariants(m, f, "two components");
}

TEST(ExactGeodesic, StopRadius) {
  const Mesh m = make_torus({});
  const GeodesicField full = compute_exact_geodesic(m, 0);
  ExactGeodesicOptions o;
  o.stop_radius = 1.0;
  const GeodesicField part = compute_exact_geodesic(m, 0, o);
  EXPECT_FALSE(part.complete);
  EXPECT_EQ(part.stop_radius, 1.0);
  int inside = 0;
  for (int v = 0; v < int(m.n_vertices()); ++v)
    if (full.vertex_distance[v] < 1.0) {
      ++inside;
      EXPECT_NEAR(part.vertex_distance[v], full.vertex_distance[v], 1e-12);
    }
  EXPECT_GT(inside, 10);
}

TEST(ExactGeodesic, BadInput) {
  const Mesh m = make_cube({});
  EXPECT_THROW(compute_exact_geodesic(m, -1), InputError);
  EXPECT_THROW(compute_exact_geodesic(m, int(m.n_vertices())), InputError);
}

TEST(ExactGeodesic, CancelThrowsPromptly) {
  expect_cancel_throws_promptly<ExactGeodesicOptions>(
      [](const Mesh& m, const ExactGeodesicOptions& o) { return compute_exact_geodesic(m, 0, o); });
}

TEST(ExactGeodesic, Deterministic) {
  const Mesh m = make_sliver_torus({});
  expect_identical_fields(compute_exact_geodesic(m, 3), compute_exact_geodesic(m, 3));
}

// Pool groups change where windows are stored and when the pool is freed, never the field (exact or
// approximate), and they lower the whole computation's peak.
TEST(ExactGeodesic, PoolGroupsKeepTheFieldAndLowerThePeak) {
  GenusSurfaceOptions go;
  go.genus = 2;
  go.resolution = 8;
  const Mesh torus = make_sliver_torus({}), genus2 = make_genus_surface(go).mesh;
  for (const Mesh* m : {&torus, &genus2}) {
    for (const double merge : {0.0, 1e-4}) {
      ExactGeodesicOptions one, many;
      one.pool_groups = 1;
      one.merge_tolerance = many.merge_tolerance = merge;
      ExactGeodesicStats s1, s7;
      const GeodesicField a = compute_exact_geodesic(*m, 5, one, &s1);
      for (const int groups : {2, 3, 7}) {
        many.pool_groups = groups;
        const GeodesicField b = compute_exact_geodesic(*m, 5, many, &s7);
        expect_identical_fields(a, b);
        EXPECT_LT(s7.total_peak_bytes, s1.total_peak_bytes) << groups << " groups, merge " << merge;
      }
      EXPECT_GE(s1.total_peak_bytes, s1.peak_bytes);
    }
  }
}

TEST(ExactGeodesic, PruningKeepsExactness) {
  const Mesh m = make_sliver_torus({});
  ExactGeodesicOptions off;
  off.prune = false;
  const GeodesicField a = compute_exact_geodesic(m, 0), b = compute_exact_geodesic(m, 0, off);
  double err = 0;
  for (std::size_t v = 0; v < a.vertex_distance.size(); ++v)
    err = std::max(err, std::fabs(a.vertex_distance[v] - b.vertex_distance[v]));
  EXPECT_LE(err, 1e-12);
}

// The insertion counts of ExactGeodesicStats: every window offered to an edge either keeps a part
// (a new pool slot, so created covers them) or is counted as keeping nothing; the field's windows all
// come from such insertions. The same counts with and without the field (one propagation).
TEST(ExactGeodesic, InsertionCountsAddUp) {
  GenusSurfaceOptions o;
  o.genus = 2;
  o.resolution = 8;
  const Mesh m = make_genus_surface(o).mesh;
  ExactGeodesicStats st, ss;
  const GeodesicField f = compute_exact_geodesic(m, 0, {}, &st);
  ExactGeodesicOptions no_field;
  no_field.keep_field = false;
  compute_exact_geodesic(m, 0, no_field, &ss);
  EXPECT_GT(st.windows_inserted, 0);
  EXPECT_LE(st.insertions_kept_nothing, st.windows_inserted);
  EXPECT_GE(st.windows_created, st.windows_inserted - st.insertions_kept_nothing);
  EXPECT_GE(st.windows_created, st.windows_propagated);
  EXPECT_EQ(st.windows_inserted, ss.windows_inserted);
  EXPECT_EQ(st.insertions_kept_nothing, ss.insertions_kept_nothing);
  // Fresh windows are most of what is created: trims that split an old window add the rest.
  EXPECT_GE(double(st.windows_inserted - st.insertions_kept_nothing), 0.5 * double(st.windows_created));
  EXPECT_GT(f.windows.size(), 0u);
}

}  // namespace
}  // namespace hcut::test
