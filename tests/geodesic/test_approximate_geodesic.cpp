// Surazhsky et al.'s approximate algorithm (ExactGeodesicOptions::merge_tolerance > 0): fewer
// windows, every vertex still reached, windows still partitioning every edge, and distances within
// a measured multiple of the per-merge tolerance of the exact ones; tolerance 0 is the exact field.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "geodesic/exact_geodesic.h"
#include "mesh/genus_surface.h"
#include "geodesic_checks.h"
#include "test_meshes.h"

namespace hcut {
namespace {

struct Comparison {
  double max_error = 0;  // max |approx - exact| over the vertices, mesh units
  std::size_t exact_windows = 0, approx_windows = 0;
  long long merges = 0;
};

Comparison compare(const Mesh& m, int source, double tolerance, const std::string& what) {
  const GeodesicField exact = compute_exact_geodesic(m, source);
  ExactGeodesicOptions o;
  o.merge_tolerance = tolerance;
  ExactGeodesicStats st;
  const GeodesicField approx = compute_exact_geodesic(m, source, o, &st);
  EXPECT_TRUE(approx.complete) << what;
  EXPECT_GT(approx.merge_tolerance, 0) << what;
  EXPECT_EQ(exact.merge_tolerance, 0) << what;
  Comparison c;
  c.exact_windows = exact.windows.size();
  c.approx_windows = approx.windows.size();
  c.merges = st.windows_merged;
  for (std::size_t v = 0; v < m.n_vertices(); ++v) {
    EXPECT_EQ(std::isfinite(exact.vertex_distance[v]), std::isfinite(approx.vertex_distance[v])) << what << " v " << v;
    if (std::isfinite(exact.vertex_distance[v]) != std::isfinite(approx.vertex_distance[v])) continue;
    if (std::isfinite(exact.vertex_distance[v]))
      c.max_error = std::max(c.max_error, std::fabs(exact.vertex_distance[v] - approx.vertex_distance[v]));
  }
  // Windows of every reached edge partition [0, L].
  for (std::size_t e = 0; e < approx.n_edges(); ++e) {
    const Window* w = approx.edge_windows_begin(static_cast<int>(e));
    const std::size_t n = approx.edge_window_count(static_cast<int>(e));
    if (n == 0) continue;
    EXPECT_EQ(w[0].b0, 0.0) << what << " edge " << e;
    EXPECT_EQ(w[n - 1].b1, approx.edge_length[e]) << what << " edge " << e;
    for (std::size_t i = 0; i + 1 < n; ++i) EXPECT_EQ(w[i].b1, w[i + 1].b0) << what << " edge " << e;
  }
  // The measured bound, in units of the per-merge tolerance: errors add up along a path over
  // successive merges (measured: up to 11.3x on holes.off, 13x on a 20K-face genus-2 surface), so 25x.
  EXPECT_LE(c.max_error, 25 * approx.merge_tolerance) << what;
  std::printf("[ info     ] %s: %zu -> %zu windows (%lld merges), max error %.3g = %.1f x tolerance\n", what.c_str(),
              c.exact_windows, c.approx_windows, c.merges, c.max_error, c.max_error / approx.merge_tolerance);
  return c;
}

TEST(ApproximateGeodesic, ZeroToleranceIsTheExactField) {
  const Mesh m = make_torus({});
  const GeodesicField a = compute_exact_geodesic(m, 3);
  ExactGeodesicOptions o;
  o.merge_tolerance = 0;
  test::expect_identical_fields(a, compute_exact_geodesic(m, 3, o));
}

TEST(ApproximateGeodesic, SharedModelsFewerWindowsBoundedError) {
  const std::filesystem::path dir = test::shared_models_dir();
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "shared models folder not found: " << dir;
  for (const char* name : {"cow.off", "knot.off", "holes.off", "elephant-with-holes.off", "eight.off"}) {
    const Mesh m = load_mesh((dir / name).string());
    for (const double tol : {1e-5, 1e-3}) {
      const Comparison c = compare(m, static_cast<int>(m.n_vertices() / 3), tol, name);
      EXPECT_GT(c.merges, 0) << name;
      EXPECT_LT(c.approx_windows, c.exact_windows) << name;
    }
  }
}

TEST(ApproximateGeodesic, GenusSurfaceIsMuchSmaller) {
  GenusSurfaceOptions go;
  go.genus = 2;
  go.resolution = 14;
  const Mesh m = make_genus_surface(go).mesh;
  const Comparison c = compare(m, 0, 1e-4, "genus 2 res 14");
  // Where exact windows multiply (many saddle vertices), merging removes most of them.
  EXPECT_LT(3 * c.approx_windows, c.exact_windows);
}

TEST(ApproximateGeodesic, TighterToleranceSmallerError) {
  const Mesh m = make_torus({});
  const Comparison loose = compare(m, 0, 1e-2, "torus 1e-2");
  const Comparison tight = compare(m, 0, 1e-6, "torus 1e-6");
  EXPECT_LE(tight.max_error, loose.max_error);
  EXPECT_GE(tight.approx_windows, loose.approx_windows);
}

}  // namespace
}  // namespace hcut
