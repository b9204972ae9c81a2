// The propagation's work on meshes whose distances and edge lengths spread over 1e5 edge lengths
// (one vertex far away): it must follow the number of windows, as on the same mesh without the
// outlier, and stay exact. Checked by work counters, not by time: windows created per window of the
// field (a queue whose order degrades to last-in-first-out creates many times more) and the
// queue's steps beyond its pushes and pops (empty buckets scanned, entries moved, rebases) per pop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "cgal_reference.h"
#include "geodesic/exact_geodesic.h"
#include "geodesic/outlier_mesh.h"
#include "geodesic_checks.h"
#include "mesh/errors.h"
#include "mesh/mesh_io.h"
#include "mesh/shapes.h"
#include "test_meshes.h"

namespace hcut::test {
namespace {

// Bounds well above what a run in distance order creates and far below what a last-in-first-out
// order does (figures: docs/performance.md).
constexpr double kMaxCreatedPerWindow = 1.3;
constexpr double kMaxQueueStepsPerPop = 0.25;

void expect_cost_follows_windows(const Mesh& mesh, const std::string& name) {
  const CgalMesh cm = to_cgal(mesh);
  const int nv = int(mesh.n_vertices());
  for (const int source : {0, nv / 3, 2 * nv / 3}) {
    SCOPED_TRACE(name + " source " + std::to_string(source));
    ExactGeodesicStats st;
    const GeodesicField f = compute_exact_geodesic(mesh, source, {}, &st);
    expect_field_invariants(mesh, f, name);
    ASSERT_GT(f.windows.size(), 0u);
    EXPECT_LE(double(st.windows_created) / double(f.windows.size()), kMaxCreatedPerWindow)
        << st.windows_created << " windows created for " << f.windows.size() << " in the field";
    EXPECT_LE(double(st.queue.steps()) / double(std::max(1LL, st.queue.pops)), kMaxQueueStepsPerPop)
        << st.queue.buckets_scanned << " buckets scanned, " << st.queue.entries_moved << " entries moved, "
        << st.queue.rebases << " rebases for " << st.queue.pops << " pops";
    const std::vector<double> ref = cgal_vertex_distances(cm, source);
    double max_abs = 0, max_dist = 0;
    for (std::size_t v = 0; v < ref.size(); ++v) {
      ASSERT_EQ(std::isfinite(ref[v]), std::isfinite(f.vertex_distance[v])) << "vertex " << v;
      if (!std::isfinite(ref[v])) continue;
      max_abs = std::max(max_abs, std::fabs(ref[v] - f.vertex_distance[v]));
      max_dist = std::max(max_dist, ref[v]);
    }
    EXPECT_LE(max_abs, 1e-9 * max_dist);
  }
}

// ../shared/regressions/far-vertex-genus2.off: a genus-2 surface of about one unit with one vertex
// at ~6e4 (found by fuzz_pipeline). Its queue's buckets were a tenth of the mean edge, which the far
// vertex's edges made as wide as the whole surface.
TEST(GeodesicOutlierCost, FarVertexRegression) {
  const std::filesystem::path path = std::filesystem::path(HCUT_SHARED_REGRESSIONS_DIR) / "far-vertex-genus2.off";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "regression input not found: " << path;
  expect_cost_follows_windows(load_mesh(path.string()), "far-vertex-genus2.off");
}

TEST(GeodesicOutlierCost, SharedModelWithOneVertexScaledBy1e5) {
  const std::filesystem::path path = shared_models_dir() / "knot.off";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared model not found: " << path;
  const Mesh knot = load_mesh(path.string());
  expect_cost_follows_windows(with_outlier_vertex(knot, int(knot.n_vertices() / 2), 1e5), "knot.off x1e5");
}

// A vertex so far away that the bounding box spans more than 1e7 median edge lengths: the engine's
// relative tolerances cannot resolve the distances there, and vertices were left at +inf without an
// error (found by fuzz_pipeline, a vertex at 2e17). Now every vertex gets a distance or the engine
// refuses the mesh with an InputError that names the far vertex.
TEST(GeodesicOutlierCost, BeyondTheSpreadLimitEveryVertexIsReachedOrTheFarVertexNamed) {
  const Mesh torus = make_torus({.n = 26, .m = 13});
  const int far = 100;
  for (const double factor : {1e10, 1e17}) {
    const Mesh m = with_outlier_vertex(torus, far, factor);
    for (const int source : {far, 5, 0, 200}) {
      SCOPED_TRACE("factor " + std::to_string(factor) + ", source " + std::to_string(source));
      try {
        const GeodesicField f = compute_exact_geodesic(m, source);
        for (std::size_t v = 0; v < f.vertex_distance.size(); ++v)
          ASSERT_TRUE(std::isfinite(f.vertex_distance[v])) << "vertex " << v;
      } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("median edge length"), std::string::npos) << what;
        EXPECT_NE(what.find("vertex " + std::to_string(far) + " at"), std::string::npos) << what;
      }
    }
  }
}

// Below the limit every vertex is reached, from the far vertex and from the others.
TEST(GeodesicOutlierCost, ASpreadBelowTheLimitReachesEveryVertex) {
  const Mesh torus = make_torus({.n = 26, .m = 13});
  const Mesh m = with_outlier_vertex(torus, 100, 2e5);
  for (const int source : {100, 5, 0, 200}) {
    const GeodesicField f = compute_exact_geodesic(m, source);
    for (std::size_t v = 0; v < f.vertex_distance.size(); ++v)
      ASSERT_TRUE(std::isfinite(f.vertex_distance[v])) << "source " << source << ", vertex " << v;
  }
}

}  // namespace
}  // namespace hcut::test
