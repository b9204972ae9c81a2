// Isolines without the window field (compute_geodesic_with_isolines with keep_field = false: the
// crossings are read from each edge's windows while it is final) against geodesic_isolines on the
// whole field: the same polylines to 1e-12 of the bounding-box diagonal, on every shared model from
// three sources and on generated meshes (also with a stop radius and the approximate algorithm);
// and the hook sees every window of the field exactly once.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "geodesic/isolines.h"
#include "geodesic/surface_point.h"
#include "mesh/genus_surface.h"
#include "mesh/mesh_connectivity.h"
#include "test_meshes.h"

namespace hcut::test {
namespace {

double diagonal(const Mesh& m) {
  Vec3 lo(1e300, 1e300, 1e300), hi(-1e300, -1e300, -1e300);
  for (const auto v : m.vertices()) lo.minimize(m.point(v)), hi.maximize(m.point(v));
  return (hi - lo).norm();
}

// Isovalues as the viewer's: n evenly spaced up to the largest distance, and one beyond it.
std::vector<double> viewer_values(const GeodesicField& f, int n) {
  double maxd = 0;
  for (const double d : f.vertex_distance)
    if (std::isfinite(d)) maxd = std::max(maxd, d);
  std::vector<double> v;
  for (int k = 1; k <= n + 1; ++k) v.push_back(k * maxd / n);
  return v;
}

// Each segment's chord (face, barycentric ends) is the segment: its ends at the polyline's points,
// with non-negative coordinates summing to 1, at most two of them non-zero (on an edge of the face).
void check_chords(const Mesh& mesh, const GeodesicWithIsolines& g, const std::string& what) {
  ASSERT_EQ(g.chords.size(), g.lines.size()) << what;
  const double tol = 1e-12 * diagonal(mesh);
  double worst = 0;
  int bad = 0;
  for (std::size_t k = 0; k < g.lines.size(); ++k) {
    ASSERT_EQ(g.chords[k].size(), g.lines[k].size()) << what;
    for (std::size_t i = 0; i < g.lines[k].size(); ++i) {
      ASSERT_EQ(g.chords[k][i].size() + 1, g.lines[k][i].size()) << what;
      for (std::size_t j = 0; j < g.chords[k][i].size(); ++j) {
        const IsolineChord& c = g.chords[k][i][j];
        for (int end = 0; end < 2; ++end) {
          const auto& b = c.bary[end];
          const int zeros = int(b[0] == 0) + int(b[1] == 0) + int(b[2] == 0);
          if (std::fabs(b[0] + b[1] + b[2] - 1) > 1e-15 || zeros == 0 || *std::min_element(b.begin(), b.end()) < 0)
            ++bad;
          worst = std::max(worst, (surface_point_position(mesh, {c.face, b}) - g.lines[k][i][j + end]).norm());
        }
      }
    }
  }
  EXPECT_EQ(bad, 0) << what << ": chord ends off their face's edges";
  EXPECT_LE(worst, tol) << what;
}

// Compares the no-field run's isolines with geodesic_isolines on the whole field `f`; returns the
// number of points compared (so a test can check that there were some).
std::size_t compare(const Mesh& mesh, const GeodesicField& f, int source, const ExactGeodesicOptions& keep,
                    const std::string& what) {
  const std::vector<double> values = viewer_values(f, 20);
  ExactGeodesicOptions o = keep;
  o.keep_field = false;
  const GeodesicWithIsolines got =
      compute_geodesic_with_isolines(mesh, build_mesh_connectivity(mesh), source, values, o);
  EXPECT_FALSE(got.field.windows_kept) << what;
  EXPECT_EQ(got.lines.size(), values.size()) << what;
  const double tol = 1e-12 * diagonal(mesh);
  std::size_t points = 0;
  double worst = 0;
  for (std::size_t k = 0; k < values.size() && k < got.lines.size(); ++k) {
    const auto want = geodesic_isolines(mesh, f, values[k]);
    const auto& have = got.lines[k];
    EXPECT_EQ(have.size(), want.size()) << what << ": polylines of value " << values[k];
    for (std::size_t i = 0; i < std::min(have.size(), want.size()); ++i) {
      EXPECT_EQ(have[i].size(), want[i].size()) << what << ": value " << values[k] << ", polyline " << i;
      for (std::size_t j = 0; j < std::min(have[i].size(), want[i].size()); ++j) {
        worst = std::max(worst, (have[i][j] - want[i][j]).norm());
        ++points;
      }
    }
  }
  EXPECT_LE(worst, tol) << what;
  check_chords(mesh, got, what);
  return points;
}

TEST(IsolinesWithoutField, SharedModelsMatchTheWholeField) {
  int models = 0;
  for (const std::string& name : shared_model_names()) {
    const auto path = shared_models_dir() / name;
    if (!std::filesystem::exists(path)) continue;
    const Mesh mesh = load_mesh(path.string());
    const int nv = static_cast<int>(mesh.n_vertices());
    ++models;
    for (const int source : {0, nv / 3, 2 * nv / 3}) {
      const GeodesicField f = compute_exact_geodesic(mesh, source);
      EXPECT_GT(compare(mesh, f, source, {}, name + " from " + std::to_string(source)), 0u) << name;
    }
  }
  if (models == 0) GTEST_SKIP() << "shared models folder not found: " << shared_models_dir();
}

TEST(IsolinesWithoutField, GeneratedMeshesStopRadiusAndApproximate) {
  GenusSurfaceOptions go;
  go.genus = 2;
  go.resolution = 12;
  const Mesh genus2 = make_genus_surface(go).mesh, torus = make_sliver_torus({});
  for (const Mesh* m : {&genus2, &torus}) {
    for (const int mode : {0, 1, 2}) {
      ExactGeodesicOptions keep;
      if (mode == 1) keep.stop_radius = 0.5;
      if (mode == 2) keep.merge_tolerance = 1e-4;
      const GeodesicField f = compute_exact_geodesic(*m, 7, keep);
      EXPECT_GT(compare(*m, f, 7, keep, "mode " + std::to_string(mode)), 0u);
    }
  }
}

// Values spaced on the field's own largest distance, known only at the end: from the approximate
// field's estimate, the windows near its values are kept and the crossings solved on them; the same
// polylines as geodesic_isolines at k * M / n. An estimate too far off gives its own values.
TEST(IsolinesWithoutField, SpacedOnTheFieldsOwnRange) {
  std::vector<Mesh> meshes = query_meshes();
  GenusSurfaceOptions go;
  go.genus = 2;
  go.resolution = 12;
  meshes.push_back(make_genus_surface(go).mesh);
  for (const Mesh& mesh : meshes) {
    const MeshConnectivity c = build_mesh_connectivity(mesh);
    ExactGeodesicOptions fast, o;
    fast.keep_field = false;
    fast.merge_tolerance = 1e-4;
    o.keep_field = false;
    const std::vector<double> approx = viewer_values(compute_exact_geodesic(mesh, c, 5, fast), 20);
    const double estimate = approx[19];
    const GeodesicField f = compute_exact_geodesic(mesh, c, 5);
    const std::vector<double> exact = viewer_values(f, 20);
    ASSERT_NE(estimate, exact[19]);
    const GeodesicWithIsolines got = compute_geodesic_with_spaced_isolines(mesh, c, 5, 20, estimate, 5e-3, o);
    ASSERT_EQ(got.values, exact);
    const double tol = 1e-12 * diagonal(mesh);
    double worst = 0;
    std::size_t points = 0;
    for (std::size_t k = 0; k < exact.size(); ++k) {
      const auto want = geodesic_isolines(mesh, f, exact[k]);
      ASSERT_EQ(got.lines[k].size(), want.size()) << "value " << exact[k];
      for (std::size_t i = 0; i < want.size(); ++i) {
        ASSERT_EQ(got.lines[k][i].size(), want[i].size());
        for (std::size_t j = 0; j < want[i].size(); ++j, ++points)
          worst = std::max(worst, (got.lines[k][i][j] - want[i][j]).norm());
      }
    }
    EXPECT_GT(points, 100u);
    EXPECT_LE(worst, tol);
    check_chords(mesh, got, "spaced");
    const GeodesicWithIsolines off = compute_geodesic_with_spaced_isolines(mesh, c, 5, 20, 2 * exact[19], 5e-3, o);
    EXPECT_DOUBLE_EQ(off.values[0], 2 * exact[19] / 20);
    EXPECT_EQ(off.lines[0].size(), geodesic_isolines(mesh, f, off.values[0]).size());
  }
}

// The windows the spaced variant keeps until the field's largest distance is known count against
// the memory budget with the propagation's: a budget that holds the propagation without the field
// but not those windows stops it with MemoryBudgetError; one that holds both gives the same isolines.
TEST(IsolinesWithoutField, SpacedKeptWindowsCountInTheMemoryBudget) {
  GenusSurfaceOptions go;
  go.genus = 2;
  go.resolution = 12;
  const Mesh mesh = make_genus_surface(go).mesh;
  ASSERT_LT(mesh.n_edges(), 8192u);  // pool blocks of 2^12 windows (48 bytes each)
  const std::size_t block = std::size_t(48) << 12;
  const MeshConnectivity c = build_mesh_connectivity(mesh);
  ExactGeodesicOptions fast, o;
  fast.keep_field = false;
  fast.merge_tolerance = 1e-4;
  o.keep_field = false;
  const double estimate = viewer_values(compute_exact_geodesic(mesh, c, 5, fast), 20)[19];
  constexpr double kBand = 0.05;  // a wide band: many windows kept
  const GeodesicWithIsolines free = compute_geodesic_with_spaced_isolines(mesh, c, 5, 20, estimate, kBand, o);
  ASSERT_GT(free.held_bytes, 8 * block);
  ExactGeodesicStats st;
  compute_exact_geodesic(mesh, c, 5, o, &st);
  ExactGeodesicOptions tight = o;
  tight.memory_budget = st.peak_bytes + free.held_bytes / 4;
  EXPECT_NO_THROW(compute_exact_geodesic(mesh, c, 5, tight));  // the propagation alone fits
  try {
    compute_geodesic_with_spaced_isolines(mesh, c, 5, 20, estimate, kBand, tight);
    ADD_FAILURE() << "the kept windows (" << free.held_bytes << " bytes) were not counted in a budget of "
                  << tight.memory_budget;
  } catch (const MemoryBudgetError& e) {
    EXPECT_EQ(e.budget_bytes, tight.memory_budget);
    EXPECT_GT(e.needed_bytes, e.budget_bytes);
  }
  ExactGeodesicOptions ample = o;
  ample.memory_budget = st.peak_bytes + block + 2 * free.held_bytes;
  const GeodesicWithIsolines fits = compute_geodesic_with_spaced_isolines(mesh, c, 5, 20, estimate, kBand, ample);
  EXPECT_EQ(fits.values, free.values);
  EXPECT_EQ(fits.lines, free.lines);
  // The share is the isolines' own.
  MemoryBudgetShare share;
  ample.budget_share = &share;
  EXPECT_THROW(compute_geodesic_with_spaced_isolines(mesh, c, 5, 20, estimate, kBand, ample), std::invalid_argument);
}

// Every window the whole field holds reaches the hook once: the per-edge counts of the windows it
// is given add up to the field's, edge by edge (late windows included).
TEST(IsolinesWithoutField, HookSeesEveryWindowOnce) {
  GenusSurfaceOptions go;
  go.genus = 3;
  go.resolution = 14;
  const Mesh mesh = make_genus_surface(go).mesh;
  const GeodesicField f = compute_exact_geodesic(mesh, 3);
  std::vector<std::size_t> seen(mesh.n_edges(), 0), calls(mesh.n_edges(), 0);
  ExactGeodesicOptions o;
  o.keep_field = false;
  o.on_final_edge = [&](int e, std::span<const Window> w) { seen[e] += w.size(), ++calls[e]; };
  const GeodesicField s = compute_exact_geodesic(mesh, 3, o);
  int bad = 0;
  for (int e = 0; e < int(mesh.n_edges()); ++e)
    if (seen[e] != f.edge_window_count(e) && ++bad <= 3)
      ADD_FAILURE() << "edge " << e << ": " << seen[e] << " windows seen, the field holds " << f.edge_window_count(e);
  EXPECT_EQ(bad, 0);
  std::printf("  %zu edges, %ld called twice (late windows)\n", seen.size(),
              long(std::count(calls.begin(), calls.end(), 2u)));
  EXPECT_EQ(std::count(calls.begin(), calls.end(), 0u), 0);
}

// The hook's second call for an edge (the windows a final edge takes later, in parts it left
// uncovered: edge_finalization.cpp's finalize_rest) hands over more windows of an edge already
// seen. The crossings do not depend on how an edge's windows are split between calls: each edge's
// windows given in two calls, every other window later and in reverse, give the whole field's
// isolines exactly.
TEST(IsolinesWithoutField, AnEdgesWindowsInTwoCallsGiveTheSameIsolines) {
  GenusSurfaceOptions go;
  go.genus = 2;
  go.resolution = 12;
  const Mesh mesh = make_genus_surface(go).mesh;
  const GeodesicField f = compute_exact_geodesic(mesh, 7);
  const std::vector<double> values = viewer_values(f, 20);
  IsolineCrossings split(values, int(f.n_edges()));
  std::vector<Window> later;
  for (int e = 0; e < int(f.n_edges()); ++e) {
    std::vector<Window> first;
    for (std::size_t i = 0; i < f.edge_window_count(e); ++i)
      (i % 2 ? later : first).push_back(f.edge_windows_begin(e)[i]);
    split.add(e, first);
  }
  // The later calls, after every edge had its first one.
  std::size_t at = 0;
  for (int e = 0; e < int(f.n_edges()); ++e) {
    const std::size_t n = f.edge_window_count(e) / 2;
    std::vector<Window> part(later.begin() + at, later.begin() + at + n);
    std::reverse(part.begin(), part.end());
    split.add(e, part);
    at += n;
  }
  ASSERT_EQ(at, later.size());
  std::size_t points = 0;
  for (std::size_t k = 0; k < values.size(); ++k) {
    const auto want = geodesic_isolines(mesh, f, values[k]);
    EXPECT_EQ(split.polylines(mesh, f, k), want) << "value " << values[k];
    for (const auto& l : want) points += l.size();
  }
  EXPECT_GT(points, 500u);
}

TEST(IsolinesWithoutField, Refusals) {
  const Mesh m = make_sliver_torus({});
  ExactGeodesicOptions o;
  o.keep_field = false;
  const GeodesicField s = compute_exact_geodesic(m, 0, o);
  EXPECT_THROW(geodesic_isolines(m, s, 0.1), std::logic_error);
  o.on_final_edge = [](int, std::span<const Window>) {};
  const double v = 0.1;
  EXPECT_THROW(compute_geodesic_with_isolines(m, build_mesh_connectivity(m), 0, {&v, 1}, o), std::invalid_argument);
}

}  // namespace
}  // namespace hcut::test
