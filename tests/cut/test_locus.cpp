// The locus detector (classify_edges_locus.h): homology rank 2g of the detected set on generated and
// shared closed models, from five sources each; stable under tiny vertex noise; no counting of
// shadow boundaries; and it still drives a valid crossing cut.
#include <gtest/gtest.h>

#include <random>

#include "cut/classify_edges_locus.h"
#include "cut/cut_open.h"
#include "cut/homology_rank.h"
#include "cut/peel_cut.h"
#include "cut_test_util.h"
#include "geodesic/exact_geodesic.h"
#include "mesh/genus_surface.h"
#include "mesh/shapes.h"
#include "mesh/topology.h"

namespace hcut {
namespace {

using test::midpoint_keys;

// Checks h1 of the locus classes from `sources` spread sources; returns how often the paper's rules
// reach 2g too (reported, not required).
int expect_full_rank(const Mesh& m, int genus, int sources, const std::string& what, const LocusOptions& options = {}) {
  int paper_hits = 0;
  const int nv = static_cast<int>(m.n_vertices());
  for (int k = 0; k < sources; ++k) {
    const int s = static_cast<int>((static_cast<long long>(k) * nv) / sources);
    const GeodesicField f = compute_exact_geodesic(m, s);
    const EdgeClasses c = classify_edges_locus(m, f, options);
    EXPECT_EQ(c.h1_rho, 2 * genus) << what << " source " << s;
    EXPECT_EQ(c.h1_red, 2 * genus) << what << " source " << s;
    const EdgeClasses p = classify_edges(m, f);
    paper_hits += p.h1_rho == 2 * genus;
    // The locus classes drive a valid crossing cut.
    const CutGraph cut = cut_crossing(m, midpoint_keys(f), c, s);
    EXPECT_TRUE(check_cut_opens_to_disk(m, cut.in_cut).is_disk()) << what << " source " << s;
  }
  ::testing::Test::RecordProperty(what + "_paper_rules_full_rank", paper_hits);
  std::printf("[ info     ] %s: paper rules reach h1_rho = 2g from %d of %d sources\n", what.c_str(), paper_hits,
              sources);
  return paper_hits;
}

TEST(Locus, TorusFromManySources) {
  TorusOptions o;
  o.n = 60, o.m = 30;
  const Mesh t = make_torus(o);
  for (int j = 0; j < o.m; j += 3) {
    const int s = 17 * o.m + j;
    const EdgeClasses c = classify_edges_locus(t, compute_exact_geodesic(t, s));
    EXPECT_EQ(c.h1_red, 2) << "j = " << j;
    EXPECT_EQ(c.h1_rho, 2) << "j = " << j;
    EXPECT_GT(c.n_jump, 0);
    EXPECT_EQ(c.n_blue, 0);  // the locus rule does not use blue
  }
}

TEST(Locus, GeneratedGenusTwoAndThree) {
  // 6108 / 8768 / 11.6K faces. Genus 3 at resolution 18 from source 6046: one handle loop of the
  // locus is crossed at 0.87-0.98 degrees only, below the angle threshold; the class rule finds it.
  for (auto [g, res] : {std::pair{2, 14}, std::pair{3, 14}, std::pair{3, 18}}) {
    GenusSurfaceOptions go;
    go.genus = g;
    go.resolution = res;
    const Mesh m = make_genus_surface(go).mesh;
    expect_full_rank(m, g, 5, "genus" + std::to_string(g) + "_res" + std::to_string(res));
  }
}

// Every closed shared model of genus >= 1. double-torus-example.off (466 triangles from quads) is
// coarse and symmetric to about 6 digits: from most sources the two paths round a handle tie to
// ~1e-6 and meet at 0.05-0.3 degrees, which only the class rule sees.
const char* const kClosedModels[] = {"knot.off",   "rotor.off",  "eight.off",
                                     "helmet.off", "anchor.off", "double-torus-example.off",
                                     "mpi.off",    "3torus.off"};

TEST(Locus, ClosedSharedModels) {
  HCUT_REQUIRE_MODELS();
  for (const char* name : kClosedModels) {
    const Mesh m = load_mesh(test::model_path(name));
    const Topology t = compute_topology(m);
    ASSERT_TRUE(t.closed() && t.genus >= 1) << name;
    expect_full_rank(m, t.genus, 5, name);
  }
}

// The rank does not hang on the angle threshold: the class rule alone (threshold near pi) carries
// every handle loop, a tiny threshold only adds branches of the locus.
TEST(Locus, RankDoesNotDependOnThreshold) {
  std::vector<std::pair<std::string, Mesh>> meshes;
  TorusOptions o;
  o.n = 60, o.m = 30;
  meshes.push_back({"torus", make_torus(o)});
  GenusSurfaceOptions go;
  go.genus = 3, go.resolution = 14;
  meshes.push_back({"genus3", make_genus_surface(go).mesh});
  if (test::models_available())
    for (const char* name : {"double-torus-example.off", "anchor.off", "3torus.off"})
      meshes.push_back({name, load_mesh(test::model_path(name))});
  for (const auto& [name, m] : meshes) {
    const int g = compute_topology(m).genus;
    for (double deg : {0.1, 30.0, 179.0}) {
      LocusOptions lo;
      lo.angle_threshold = deg * 3.14159265358979323846 / 180;
      expect_full_rank(m, g, 3, name + " at " + std::to_string(deg) + " deg", lo);
    }
  }
}

// The angle rule alone misses handle loops on double-torus-example (before the class rule: h1_rho
// 4, 3, 2, 2, 4 from the five sources); the class rule only adds detections.
TEST(Locus, AngleRuleAloneMissesShallowCrossings) {
  HCUT_REQUIRE_MODELS();
  const Mesh m = load_mesh(test::model_path("double-torus-example.off"));
  const int nv = static_cast<int>(m.n_vertices());
  LocusOptions angle_only;
  angle_only.class_rule = false;
  int misses = 0;
  for (int k = 0; k < 5; ++k) {
    const GeodesicField f = compute_exact_geodesic(m, k * nv / 5);
    const EdgeClasses a = classify_edges_locus(m, f, angle_only);
    const EdgeClasses c = classify_edges_locus(m, f);
    misses += a.h1_rho < 4;
    EXPECT_EQ(c.h1_rho, 4);
    for (std::size_t e = 0; e < a.jump.size(); ++e) EXPECT_TRUE(!a.jump[e] || c.jump[e]) << "edge " << e;
  }
  EXPECT_GE(misses, 2);
}

double jaccard(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  int both = 0, either = 0;
  for (std::size_t i = 0; i < a.size(); ++i) both += a[i] && b[i], either += a[i] || b[i];
  return either ? static_cast<double>(both) / either : 1.0;
}

// Fraction of the edges of `a` that share a vertex with an edge of `b`.
double near_fraction(const Mesh& m, const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  std::vector<uint8_t> touched(m.n_vertices(), 0);
  for (auto eh : m.edges())
    if (b[eh.idx()]) {
      const auto h = m.halfedge_handle(eh, 0);
      touched[m.from_vertex_handle(h).idx()] = touched[m.to_vertex_handle(h).idx()] = 1;
    }
  int n = 0, near = 0;
  for (auto eh : m.edges())
    if (a[eh.idx()]) {
      const auto h = m.halfedge_handle(eh, 0);
      ++n;
      near += touched[m.from_vertex_handle(h).idx()] || touched[m.to_vertex_handle(h).idx()];
    }
  return n ? static_cast<double>(near) / n : 1.0;
}

Mesh with_noise(const Mesh& m, double relative, uint64_t seed) {
  Mesh out = m;
  Vec3 lo(1e300, 1e300, 1e300), hi(-1e300, -1e300, -1e300);
  for (auto v : m.vertices()) lo.minimize(m.point(v)), hi.maximize(m.point(v));
  const double scale = (hi - lo).norm() * relative;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  for (auto v : out.vertices()) out.point(v) += Vec3(u(rng), u(rng), u(rng)) * scale;
  return out;
}

TEST(Locus, StableUnderTinyNoise) {
  std::vector<std::pair<std::string, Mesh>> meshes;
  TorusOptions o;
  o.n = 60, o.m = 30;
  meshes.push_back({"torus", make_torus(o)});
  GenusSurfaceOptions go;
  go.genus = 2, go.resolution = 14;
  meshes.push_back({"genus2", make_genus_surface(go).mesh});
  if (test::models_available()) {
    meshes.push_back({"eight", load_mesh(test::model_path("eight.off"))});
    meshes.push_back({"double-torus", load_mesh(test::model_path("double-torus-example.off"))});
  }
  for (const auto& [name, m] : meshes) {
    const int g = compute_topology(m).genus;
    const Mesh noisy = with_noise(m, 1e-6, 99);
    for (int s : {0, static_cast<int>(m.n_vertices()) / 3}) {
      const EdgeClasses a = classify_edges_locus(m, compute_exact_geodesic(m, s));
      const EdgeClasses b = classify_edges_locus(noisy, compute_exact_geodesic(noisy, s));
      EXPECT_EQ(b.h1_rho, 2 * g) << name << " source " << s;
      const double jr = jaccard(a.red, b.red);
      const double near_ab = near_fraction(m, a.red, b.red), near_ba = near_fraction(m, b.red, a.red);
      std::printf(
          "[ info     ] %s source %d: red %d vs %d under 1e-6 noise, Jaccard %.3f, within one vertex %.3f / %.3f\n",
          name.c_str(), s, a.n_red, b.n_red, jr, near_ab, near_ba);
      // On the symmetric torus the locus runs along edges (ties), and double-torus-example is
      // symmetric to ~1e-6, the size of the noise: noise moves the locus to neighbouring edges
      // there, so only require that every edge stays next to the other set.
      if (name != "torus" && name != "double-torus") {
        EXPECT_GT(jr, 0.9) << name << " source " << s;
      }
      EXPECT_GT(near_ab, 0.95) << name << " source " << s;
      EXPECT_GT(near_ba, 0.95) << name << " source " << s;
    }
  }
}

TEST(Locus, ShadowBoundariesDoNotCount) {
  // Flat grids have no cut locus at all, but every interior vertex (total angle 2π) and every
  // boundary vertex is a pseudo-source for the exact geodesic, so window meetings on the edges are
  // shadow boundaries and continuations everywhere: none may count as a jump.
  for (double shear : {0.0, 0.6}) {
    GridOptions go;
    go.nx = go.ny = 12;
    go.alternate_diagonals = true;
    go.shear = shear;
    const Mesh grid = make_grid(go);
    for (int s : {0, 6 * 13 + 6, 13 * 13 - 1}) {
      const GeodesicField f = compute_exact_geodesic(grid, s);
      const EdgeClasses c = classify_edges_locus(grid, f);
      EXPECT_EQ(c.n_jump, 0) << "shear " << shear << " source " << s;
      EXPECT_EQ(c.n_red, 0) << "shear " << shear << " source " << s;
      std::size_t windows = f.windows.size();
      EXPECT_GT(windows, grid.n_edges());  // there were meetings to judge
    }
  }
}

TEST(Locus, BadOptions) {
  const Mesh t = make_torus();
  const GeodesicField f = compute_exact_geodesic(t, 0);
  LocusOptions o;
  o.angle_threshold = 0;
  EXPECT_THROW(classify_edges_locus(t, f, o), std::invalid_argument);
  EXPECT_THROW(classify_edges_locus(make_cube(), f), std::invalid_argument);
}

}  // namespace
}  // namespace hcut
