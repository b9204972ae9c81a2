// The engine without the whole field (ExactGeodesicOptions::keep_field = false): the same vertex
// distances, bit for bit, and per edge the summary the whole field's windows give
// (summarize_edge_windows, the midpoint distance), on every shared model from three sources and on
// generated meshes; and the windows really are freed while the propagation runs.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "geodesic/edge_summary.h"
#include "geodesic/exact_geodesic.h"
#include "mesh/genus_surface.h"
#include "mesh/mesh_connectivity.h"
#include "test_meshes.h"

namespace hcut::test {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Compares the summary field `s` with the whole field `f` of the same run; returns the number of
// edges that differ (and reports the first few).
int compare_fields(const Mesh& mesh, const GeodesicField& f, const GeodesicField& s, const std::string& what) {
  EXPECT_TRUE(f.windows_kept);
  EXPECT_FALSE(s.windows_kept);
  EXPECT_TRUE(s.windows.empty()) << what;
  EXPECT_EQ(s.n_edges(), f.n_edges()) << what;
  EXPECT_EQ(s.complete, f.complete) << what;
  EXPECT_EQ(s.edge_vertex, f.edge_vertex) << what;
  EXPECT_EQ(s.edge_length, f.edge_length) << what;
  EXPECT_EQ(s.vertex_distance.size(), f.vertex_distance.size()) << what;
  int bad = 0;
  for (std::size_t v = 0; v < f.vertex_distance.size() && v < s.vertex_distance.size(); ++v)
    if (!same_bits(f.vertex_distance[v], s.vertex_distance[v]) && ++bad <= 3)
      ADD_FAILURE() << what << ": vertex " << v << " distance " << s.vertex_distance[v] << " vs "
                    << f.vertex_distance[v];
  const MeshConnectivity a = build_mesh_connectivity(mesh);
  EXPECT_EQ(s.edge_summary.size(), static_cast<std::size_t>(a.n_edges)) << what;
  if (s.edge_summary.size() != static_cast<std::size_t>(a.n_edges)) return bad + 1;
  for (int e = 0; e < a.n_edges; ++e) {
    EdgeNeighbours nb;
    for (int k = 0; k < 2; ++k) {
      const int h = 2 * e + k;
      nb.face[k] = a.face(h);
      nb.edge[2 * k] = nb.edge[2 * k + 1] = -2;
      if (nb.face[k] >= 0) nb.edge[2 * k] = a.next(h) >> 1, nb.edge[2 * k + 1] = a.prev_in_face(h) >> 1;
    }
    const EdgeSummary want = summarize_edge_windows(f.edge_windows_begin(e), f.edge_windows_end(e), nb);
    const EdgeSummary& got = s.edge_summary[e];
    const double mid = f.edge_midpoint_distance(e);
    if ((want.fed != got.fed || want.faces != got.faces || want.windows != got.windows ||
         !same_bits(mid, got.midpoint_distance) || !same_bits(mid, s.edge_midpoint_distance(e))) &&
        ++bad <= 3)
      ADD_FAILURE() << what << ": edge " << e << " summary (fed " << int(got.fed) << ", faces " << int(got.faces)
                    << ", windows " << got.windows << ", midpoint " << got.midpoint_distance << ") vs the field's (fed "
                    << int(want.fed) << ", faces " << int(want.faces) << ", windows " << want.windows << ", midpoint "
                    << mid << ")";
  }
  return bad;
}

TEST(EdgeSummary, SharedModelsMatchTheWholeField) {
  int models = 0;
  for (const std::string& name : shared_model_names()) {
    const auto path = shared_models_dir() / name;
    if (!std::filesystem::exists(path)) continue;
    const Mesh mesh = load_mesh(path.string());
    const int nv = static_cast<int>(mesh.n_vertices());
    ++models;
    for (const int source : {0, nv / 3, 2 * nv / 3}) {
      ExactGeodesicOptions keep, summary;
      summary.keep_field = false;
      const GeodesicField f = compute_exact_geodesic(mesh, source, keep);
      const GeodesicField s = compute_exact_geodesic(mesh, source, summary);
      EXPECT_EQ(compare_fields(mesh, f, s, name + " from " + std::to_string(source)), 0);
    }
  }
  if (models == 0) GTEST_SKIP() << "shared models folder not found: " << shared_models_dir();
}

// Generated meshes (no shared models needed), a stop radius and the approximate algorithm
// (summarized only at the end, also identical).
TEST(EdgeSummary, GeneratedMeshesStopRadiusAndApproximate) {
  GenusSurfaceOptions go;
  go.genus = 2;
  go.resolution = 10;
  const Mesh genus2 = make_genus_surface(go).mesh, torus = make_sliver_torus({});
  for (const Mesh* m : {&genus2, &torus}) {
    for (const int mode : {0, 1, 2}) {
      ExactGeodesicOptions keep;
      if (mode == 1) keep.stop_radius = 0.5;
      if (mode == 2) keep.merge_tolerance = 1e-4;
      ExactGeodesicOptions summary = keep;
      summary.keep_field = false;
      const GeodesicField f = compute_exact_geodesic(*m, 7, keep);
      const GeodesicField s = compute_exact_geodesic(*m, 7, summary);
      EXPECT_EQ(compare_fields(*m, f, s, "mode " + std::to_string(mode)), 0);
    }
  }
}

// The point of the summaries: windows are freed while the wavefront moves on, so far fewer are
// alive at once than the whole field holds, and most edges are summarized before the queue is empty.
TEST(EdgeSummary, WindowsAreFreedBehindTheWavefront) {
  GenusSurfaceOptions go;
  go.genus = 2;
  go.resolution = 24;
  const Mesh mesh = make_genus_surface(go).mesh;
  ExactGeodesicOptions keep, summary;
  summary.keep_field = false;
  ExactGeodesicStats sk, ss;
  const GeodesicField f = compute_exact_geodesic(mesh, 0, keep, &sk);
  const GeodesicField s = compute_exact_geodesic(mesh, 0, summary, &ss);
  EXPECT_EQ(compare_fields(mesh, f, s, "genus 2"), 0);
  EXPECT_EQ(sk.windows_created, ss.windows_created);
  EXPECT_LT(ss.peak_windows * 3, f.windows.size())
      << "alive at once " << ss.peak_windows << ", field " << f.windows.size();
  EXPECT_LT(ss.peak_bytes * 2, sk.total_peak_bytes);
  EXPECT_GT(ss.edges_finalized_early * 10, static_cast<long long>(mesh.n_edges()) * 9);
  EXPECT_EQ(sk.edges_finalized_early, 0);
}

// Without summaries (edge_summaries = false, what `hcut geodesic --out` runs): the same vertex
// distances bit for bit, the same propagation, the whole field's window count, no summaries.
TEST(EdgeSummary, DistancesOnlyKeepTheDistancesAndTheWindowCount) {
  GenusSurfaceOptions go;
  go.genus = 2;
  go.resolution = 16;
  std::vector<std::pair<std::string, Mesh>> meshes;
  meshes.emplace_back("genus 2", make_genus_surface(go).mesh);
  meshes.emplace_back("sliver torus", make_sliver_torus({}));
  for (const std::string& name : shared_model_names())
    if (const auto path = shared_models_dir() / name; std::filesystem::exists(path))
      meshes.emplace_back(name, load_mesh(path.string()));
  for (const auto& [name, mesh] : meshes) {
    const int nv = static_cast<int>(mesh.n_vertices());
    for (const int source : {0, nv / 3, 2 * nv / 3}) {
      ExactGeodesicOptions summary, counts;
      summary.keep_field = counts.keep_field = false;
      counts.edge_summaries = false;
      ExactGeodesicStats ss, sc;
      const GeodesicField s = compute_exact_geodesic(mesh, source, summary, &ss);
      const GeodesicField c = compute_exact_geodesic(mesh, source, counts, &sc);
      const std::string what = name + " from " + std::to_string(source);
      EXPECT_TRUE(c.edge_summary.empty()) << what;
      EXPECT_FALSE(c.windows_kept) << what;
      EXPECT_EQ(c.window_count(), s.window_count()) << what;
      EXPECT_EQ(sc.windows_created, ss.windows_created) << what;
      EXPECT_EQ(sc.windows_propagated, ss.windows_propagated) << what;
      EXPECT_EQ(sc.edges_finalized_early, ss.edges_finalized_early) << what;
      ASSERT_EQ(c.vertex_distance.size(), s.vertex_distance.size()) << what;
      int bad = 0;
      for (std::size_t v = 0; v < s.vertex_distance.size(); ++v)
        if (!same_bits(s.vertex_distance[v], c.vertex_distance[v]) && ++bad <= 3)
          ADD_FAILURE() << what << ": vertex " << v << " distance " << c.vertex_distance[v] << " vs "
                        << s.vertex_distance[v];
    }
  }
}

TEST(EdgeSummary, WindowReadersRefuseASummaryField) {
  const Mesh m = make_sliver_torus({});
  ExactGeodesicOptions summary;
  summary.keep_field = false;
  const GeodesicField s = compute_exact_geodesic(m, 0, summary);
  EXPECT_THROW(s.distance_on_edge(0, 0.1), std::logic_error);
  EXPECT_NO_THROW(s.edge_midpoint_distance(0));
}

}  // namespace
}  // namespace hcut::test
