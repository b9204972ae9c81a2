// The distances-only wavefront engine (wavefront_distances.h) against the MMP engine
// (compute_exact_geodesic's vertex distances) on generated meshes, outliers, boundaries and holes,
// several components, degenerate faces, the shared models and the regression inputs; its errors
// and cancellation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "geodesic/exact_geodesic.h"
#include "geodesic/outlier_mesh.h"
#include "geodesic/wavefront_distances.h"
#include "mesh/errors.h"
#include "mesh/genus_surface.h"
#include "geodesic/memory_budget.h"
#include "geodesic_checks.h"
#include "test_meshes.h"

namespace hcut::test {
namespace {

// Largest |wavefront - MMP| relative to the largest distance; reachability must agree exactly.
double relative_difference(const Mesh& mesh, int source, const std::string& name) {
  const std::vector<double> ours = compute_wavefront_distances(mesh, source);
  const GeodesicField ref = compute_exact_geodesic(mesh, source);
  EXPECT_EQ(ours.size(), ref.vertex_distance.size());
  double max_abs = 0, max_dist = 0;
  int mismatched = 0;
  for (std::size_t v = 0; v < ours.size(); ++v) {
    const double o = ours[v], r = ref.vertex_distance[v];
    if (std::isfinite(o) != std::isfinite(r)) {
      ++mismatched;
      continue;
    }
    if (!std::isfinite(r)) continue;
    max_abs = std::max(max_abs, std::fabs(o - r));
    max_dist = std::max(max_dist, r);
  }
  EXPECT_EQ(mismatched, 0) << name << " source " << source << ": vertices reached by one engine only";
  return max_abs / std::max(1e-300, max_dist);
}

void expect_same_as_mmp(const Mesh& mesh, const std::string& name, double tolerance = 1e-12) {
  const int nv = int(mesh.n_vertices());
  for (const int s : {0, nv / 3, 2 * nv / 3}) {
    const double rel = relative_difference(mesh, s, name);
    std::printf("  %-28s source %6d: max |wavefront - MMP| / max distance = %.3g\n", name.c_str(), s, rel);
    EXPECT_LE(rel, tolerance) << name << " source " << s;
  }
}

TEST(WavefrontDistances, GeneratedMeshes) {
  expect_same_as_mmp(make_grid({}), "grid");
  expect_same_as_mmp(make_cylinder({}), "cylinder (two boundaries)");
  expect_same_as_mmp(make_cone({}), "cone");
  expect_same_as_mmp(make_cube({}), "cube");
  expect_same_as_mmp(make_torus({.n = 30, .m = 14}), "torus");
  expect_same_as_mmp(make_sliver_torus({}), "sliver torus");
  SliverTorusOptions so;
  so.m = 8;
  so.stretch = 50;
  expect_same_as_mmp(make_sliver_torus(so), "sliver torus x50");
  GenusSurfaceOptions go;
  go.genus = 3;
  go.resolution = 24;
  expect_same_as_mmp(make_genus_surface(go).mesh, "genus 3");
}

TEST(WavefrontDistances, FlatGridIsEuclidean) {
  const Mesh m = make_grid({});
  const std::vector<double> d = compute_wavefront_distances(m, 0);
  const Vec3 p0 = m.point(m.vertex_handle(0));
  double err = 0;
  for (int v = 0; v < int(m.n_vertices()); ++v)
    err = std::max(err, std::fabs(d[v] - (m.point(m.vertex_handle(v)) - p0).norm()));
  EXPECT_LE(err, 1e-12);
}

TEST(WavefrontDistances, Outliers) {
  const Mesh torus = make_torus({.n = 26, .m = 13});
  // A vertex 10 and 1e3 times its offset out: windows circle its cone tip many times, turned into
  // a new frame each time, and must keep their distances to round-off.
  for (const double factor : {10.0, 1e3}) {
    const Mesh m = with_outlier_vertex(torus, 100, factor);
    WavefrontDistanceStats st;
    compute_wavefront_distances(m, 0, {}, &st);
    if (factor == 10) {
      EXPECT_FALSE(st.delegated_to_mmp);
    }
    expect_same_as_mmp(m, "torus outlier", 1e-12);
  }
  // 1e5 times: the tip's total angle is below kSharpCone, and the MMP engine answers (it is held to
  // 1e-9 against CGAL on such meshes, test_outlier_cost.cpp).
  {
    const Mesh m = with_outlier_vertex(torus, 100, 1e5);
    WavefrontDistanceStats st;
    compute_wavefront_distances(m, 0, {}, &st);
    EXPECT_TRUE(st.delegated_to_mmp);
    expect_same_as_mmp(m, "torus outlier", 1e-12);
  }
  // Beyond the spread limit both engines refuse the mesh (or both reach every vertex).
  for (const double factor : {1e10, 1e17}) {
    const Mesh m = with_outlier_vertex(torus, 100, factor);
    bool mmp_threw = false, ours_threw = false;
    try {
      compute_exact_geodesic(m, 0);
    } catch (const InputError&) {
      mmp_threw = true;
    }
    try {
      const std::vector<double> d = compute_wavefront_distances(m, 0);
      for (const double x : d) EXPECT_TRUE(std::isfinite(x));
    } catch (const InputError& e) {
      ours_threw = true;
      EXPECT_NE(std::string(e.what()).find("vertex 100 at"), std::string::npos) << e.what();
    }
    if (!mmp_threw && !ours_threw) expect_same_as_mmp(m, "torus far outlier", 1e-9);
  }
}

TEST(WavefrontDistances, SeveralComponents) {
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
  const std::vector<double> d = compute_wavefront_distances(m, 1);
  for (int v = 0; v < int(m.n_vertices()); ++v) EXPECT_EQ(std::isfinite(d[v]), v < n0) << v;
  expect_same_as_mmp(m, "two components");
}

TEST(WavefrontDistances, SharedModels) {
  const std::filesystem::path dir = shared_models_dir();
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "shared models folder not found: " << dir;
  int tested = 0;
  for (const std::string& name : shared_model_names()) {
    // Includes degtri_sliding.off (zero-area faces), holes.off and elephant-with-holes.off (boundaries).
    expect_same_as_mmp(load_mesh((dir / name).string()), name);
    ++tested;
  }
  EXPECT_GE(tested, 15);
}

TEST(WavefrontDistances, ZeroAreaTrianglesModel) {
  const auto path = shared_models_dir() / "degtri_sliding.off";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared models folder not found: " << path;
  const Mesh m = load_mesh(path.string());
  const std::vector<double> d = compute_wavefront_distances(m, 2);
  const Vec3 ps = m.point(m.vertex_handle(2));
  for (int v = 0; v < int(m.n_vertices()); ++v) EXPECT_NEAR(d[v], (m.point(m.vertex_handle(v)) - ps).norm(), 1e-12);
  const std::vector<double> g = compute_wavefront_distances(m, 7);
  EXPECT_NEAR(g[1], std::sqrt(8.0) + 1.0, 1e-12);
  EXPECT_NEAR(g[0], std::sqrt(1.0 + 16.0), 1e-12);
}

// A fuzzed finding (fuzz_geodesic): a cylinder whose vertex 7 was moved onto vertex 1, so that two
// triangles have zero area. Carried across them, the wavefront gave vertices 1 and 7 2.1015, less
// than their straight-line distance sqrt(5) from the source; such meshes go to the MMP engine.
TEST(WavefrontDistances, CoincidentVerticesGoToTheMmpEngine) {
  const std::string path = ::testing::TempDir() + "hcut-wavefront-coincident.off";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("OFF\n18 24 0\n", f);
    const double r = std::sqrt(3.0) / 2;
    const double ring[6][2] = {{1, 0}, {0.5, r}, {-0.5, r}, {-1, 0}, {-0.5, -r}, {0.5, -r}};
    for (int z = 0; z < 3; ++z)
      for (int i = 0; i < 6; ++i) {
        double x = ring[i][0], y = ring[i][1], h = z;
        if (z == 1 && i == 1) h = 0;                // vertex 7 onto vertex 1
        if (z == 1 && i == 2) y = 0.83301270189221935;  // as fuzzed
        if (z == 2 && i == 4) h = 73;                   // a long spike, as fuzzed
        std::fprintf(f, "%.17g %.17g %.17g\n", x, y, h);
      }
    for (int z = 0; z < 2; ++z)
      for (int i = 0; i < 6; ++i) {
        const int a = 6 * z + i, b = 6 * z + (i + 1) % 6;
        std::fprintf(f, "3 %d %d %d\n3 %d %d %d\n", a, b, b + 6, a, b + 6, a + 6);
      }
    std::fclose(f);
  }
  const Mesh m = load_mesh(path);
  std::remove(path.c_str());
  WavefrontDistanceStats st;
  const std::vector<double> d = compute_wavefront_distances(m, 14, {}, &st);
  EXPECT_TRUE(st.delegated_to_mmp);
  const Vec3 ps = m.point(m.vertex_handle(14));
  for (const int v : {1, 7}) EXPECT_NEAR(d[v], (m.point(m.vertex_handle(v)) - ps).norm(), 1e-12) << "vertex " << v;
  EXPECT_LE(relative_difference(m, 14, "coincident vertices"), 1e-12);
}

// The cylinder of the fuzz seeds (6 x 2 segments, radius 1, height 2) with vertex 12 moved onto
// vertex 6, to `fraction` of their distance: two faces with an edge that short.
Mesh cylinder_with_short_edge(double fraction) {
  Mesh m = make_cylinder({6, 2, 1.0, 2.0});
  const Vec3 p6 = m.point(m.vertex_handle(6)), p12 = m.point(m.vertex_handle(12));
  m.set_point(m.vertex_handle(12), p6 + fraction * (p12 - p6));
  return m;
}

TEST(WavefrontDistances, ThinFacesKeepTheirPrecision) {
  // An edge 1e-7 of its faces' longest: the windows turned into its frame must not be rotated by
  // the round-off of the apex's coordinates, as they would be with the apex measured from the far
  // end of the edge it is laid out on.
  for (const double fraction : {1e-7, 3e-8}) {
    const Mesh m = cylinder_with_short_edge(fraction);
    for (int s = 0; s < int(m.n_vertices()); ++s) {
      WavefrontDistanceStats st;
      compute_wavefront_distances(m, s, {}, &st);
      EXPECT_FALSE(st.delegated_to_mmp);
      EXPECT_LE(relative_difference(m, s, "short edge"), 1e-12) << "fraction " << fraction << " source " << s;
    }
  }
}

TEST(WavefrontDistances, FacesThinnerThanTheLimitGoToTheMmpEngine) {
  // An edge 8.5e-10 of its faces' longest (as fuzzed): below kThinFace, where the wavefront's
  // tolerances are as large as the face, the MMP engine answers.
  const Mesh m = cylinder_with_short_edge(8.492e-10);
  WavefrontDistanceStats st;
  const std::vector<double> d = compute_wavefront_distances(m, 2, {}, &st);
  EXPECT_TRUE(st.delegated_to_mmp);
  EXPECT_NEAR(d[6], std::sqrt(5.0), 1e-12);  // straight across the unrolled cylinder
  EXPECT_LE(relative_difference(m, 2, "very short edge"), 1e-12);
}

TEST(WavefrontDistances, RegressionInputs) {
  const std::filesystem::path dir(HCUT_SHARED_REGRESSIONS_DIR);
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "regressions folder not found: " << dir;
  int tested = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    Mesh m;
    try {
      m = load_mesh(entry.path().string());
    } catch (const std::exception&) {
      continue;  // not a mesh, or one load_mesh refuses
    }
    if (m.n_vertices() == 0) continue;
    expect_same_as_mmp(m, entry.path().filename().string());
    ++tested;
  }
  EXPECT_GE(tested, 1);
}

TEST(WavefrontDistances, BadInput) {
  const Mesh m = make_cube({});
  EXPECT_THROW(compute_wavefront_distances(m, -1), InputError);
  EXPECT_THROW(compute_wavefront_distances(m, int(m.n_vertices())), InputError);
  const Mesh other = make_torus({});
  EXPECT_THROW(compute_wavefront_distances(m, build_mesh_connectivity(other), 0), std::invalid_argument);
  WavefrontDistanceOptions o;
  o.memory_budget = 1000;  // bytes: less than the mesh's own arrays
  EXPECT_THROW(compute_wavefront_distances(make_torus({.n = 60, .m = 30}), 0, o), MemoryBudgetError);
}

TEST(WavefrontDistances, CancelThrows) {
  expect_cancel_throws_promptly<WavefrontDistanceOptions>(
      [](const Mesh& m, const WavefrontDistanceOptions& o) { return compute_wavefront_distances(m, 0, o); });
}

TEST(WavefrontDistances, DeterministicAndCounted) {
  const Mesh m = make_torus({.n = 40, .m = 20});
  WavefrontDistanceStats a, b;
  const std::vector<double> d1 = compute_wavefront_distances(m, 3, {}, &a);
  const std::vector<double> d2 = compute_wavefront_distances(m, 3, {}, &b);
  EXPECT_EQ(d1, d2);
  EXPECT_EQ(a.windows_propagated, b.windows_propagated);
  EXPECT_GT(a.windows_propagated, 0);
  EXPECT_GT(a.lists_propagated, 0);
  EXPECT_LE(a.windows_propagated, a.windows_created);
  EXPECT_GT(a.peak_bytes, 0u);
}

}  // namespace
}  // namespace hcut::test
