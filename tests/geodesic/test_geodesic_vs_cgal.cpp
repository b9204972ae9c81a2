// The exact engine against CGAL's Surface_mesh_shortest_path (an independent exact algorithm) on
// the shared models and on a sliver-heavy torus: max |ours - CGAL| <= 1e-9 * max distance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "cgal_reference.h"
#include "geodesic/exact_geodesic.h"
#include "geodesic_checks.h"
#include "test_meshes.h"
#include "mesh/genus_surface.h"
#include "mesh/errors.h"

namespace hcut::test {
namespace {

struct Agreement {
  double max_abs = 0, max_dist = 0;
  int reached_ours = 0, reached_cgal = 0;
};

Agreement compare(const Mesh& mesh, const CgalMesh& cm, int source, const std::string& name) {
  const GeodesicField f = compute_exact_geodesic(mesh, source);
  expect_field_invariants(mesh, f, name + " source " + std::to_string(source));
  const std::vector<double> ref = cgal_vertex_distances(cm, source);
  Agreement a;
  for (std::size_t v = 0; v < ref.size(); ++v) {
    const double o = f.vertex_distance[v], r = ref[v];
    a.reached_ours += std::isfinite(o);
    a.reached_cgal += std::isfinite(r);
    if (std::isfinite(o) && std::isfinite(r)) {
      a.max_abs = std::max(a.max_abs, std::fabs(o - r));
      a.max_dist = std::max(a.max_dist, r);
    }
  }
  return a;
}

void expect_agreement(const Mesh& mesh, const std::string& name, int n_sources) {
  const CgalMesh cm = to_cgal(mesh);
  const int nv = static_cast<int>(mesh.n_vertices());
  for (int k = 0; k < n_sources; ++k) {
    const int s = int((long long)k * nv / n_sources);
    const Agreement a = compare(mesh, cm, s, name);
    std::printf("  %-26s source %5d: max |ours - CGAL| = %.3g (relative %.3g), max distance %.6g\n", name.c_str(), s,
                a.max_abs, a.max_abs / std::max(1e-300, a.max_dist), a.max_dist);
    EXPECT_EQ(a.reached_ours, a.reached_cgal) << name << " source " << s;
    EXPECT_LE(a.max_abs, 1e-9 * a.max_dist) << name << " source " << s;
  }
}

TEST(GeodesicVsCgal, SharedModels) {
  const std::filesystem::path dir = shared_models_dir();
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "shared models folder not found: " << dir;
  int tested = 0;
  for (const std::string& name : shared_model_names()) {
    // CGAL's algorithm asserts on zero-area triangles; that model has its own known-answer test.
    if (name == "degtri_sliding.off") continue;
    Mesh m;
    try {
      m = load_mesh((dir / name).string());
    } catch (const InputError& e) {
      ADD_FAILURE() << e.what();
      continue;
    }
    // CGAL on the biggest models is slow: three sources on the small ones, one on the big ones.
    expect_agreement(m, name, m.n_faces() > 3000 ? 1 : 3);
    ++tested;
  }
  EXPECT_GE(tested, 15);
}

TEST(GeodesicVsCgal, SliverTorus) {
  SliverTorusOptions o;
  o.m = 8;
  o.stretch = 50;
  o.seed = 7;
  const Mesh m = make_sliver_torus(o);
  expect_agreement(m, "sliver torus 8x400", 3);
}

TEST(GeodesicVsCgal, ObtuseShearedGrid) {
  GridOptions o;
  o.nx = 12;
  o.ny = 9;
  o.shear = 0.31;
  o.alternate_diagonals = true;
  expect_agreement(make_grid(o), "sheared grid", 3);
}

TEST(GeodesicVsCgal, GenusSurface) {
  GenusSurfaceOptions o;
  o.genus = 3;
  o.resolution = 14;
  expect_agreement(make_genus_surface(o).mesh, "genus-3 surface", 2);
}

}  // namespace
}  // namespace hcut::test
