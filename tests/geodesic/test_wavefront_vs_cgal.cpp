// The distances-only wavefront engine (wavefront_distances.h) against CGAL's
// Surface_mesh_shortest_path (an independent exact algorithm) on every shared model from three
// sources (0, V/3, 2V/3): max |ours - CGAL| <= 1e-12 * max distance, the same vertices reached.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "cgal_reference.h"
#include "geodesic/wavefront_distances.h"
#include "mesh/genus_surface.h"
#include "test_meshes.h"

namespace hcut::test {
namespace {

void expect_agreement_with_cgal(const Mesh& mesh, const std::string& name, double& worst) {
  const CgalMesh cm = to_cgal(mesh);
  const int nv = int(mesh.n_vertices());
  for (const int s : {0, nv / 3, 2 * nv / 3}) {
    const std::vector<double> ours = compute_wavefront_distances(mesh, s);
    const std::vector<double> ref = cgal_vertex_distances(cm, s);
    double max_abs = 0, max_dist = 0;
    int mismatched = 0;
    for (std::size_t v = 0; v < ref.size(); ++v) {
      if (std::isfinite(ours[v]) != std::isfinite(ref[v])) ++mismatched;
      if (!std::isfinite(ours[v]) || !std::isfinite(ref[v])) continue;
      max_abs = std::max(max_abs, std::fabs(ours[v] - ref[v]));
      max_dist = std::max(max_dist, ref[v]);
    }
    const double rel = max_abs / std::max(1e-300, max_dist);
    worst = std::max(worst, rel);
    std::printf("  %-26s source %6d: max |wavefront - CGAL| / max distance = %.3g\n", name.c_str(), s, rel);
    EXPECT_EQ(mismatched, 0) << name << " source " << s;
    EXPECT_LE(rel, 1e-12) << name << " source " << s;
  }
}

TEST(WavefrontVsCgal, SharedModels) {
  const std::filesystem::path dir = shared_models_dir();
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "shared models folder not found: " << dir;
  int tested = 0;
  double worst = 0;
  for (const std::string& name : shared_model_names()) {
    // CGAL's algorithm asserts on zero-area triangles; that model is compared with the MMP engine
    // and known answers (test_wavefront_distances.cpp).
    if (name == "degtri_sliding.off") continue;
    expect_agreement_with_cgal(load_mesh((dir / name).string()), name, worst);
    ++tested;
  }
  std::printf("  worst relative difference over the shared models: %.3g\n", worst);
  EXPECT_GE(tested, 15);
}

TEST(WavefrontVsCgal, SliverTorusAndGenusSurface) {
  double worst = 0;
  SliverTorusOptions so;
  so.m = 8;
  so.stretch = 50;
  expect_agreement_with_cgal(make_sliver_torus(so), "sliver torus x50", worst);
  GenusSurfaceOptions go;
  go.genus = 2;
  go.resolution = 20;
  expect_agreement_with_cgal(make_genus_surface(go).mesh, "genus 2", worst);
}

}  // namespace
}  // namespace hcut::test
