// End to end on the shared models with the exact geodesic field: both methods, five sources each,
// give a cut that opens into a disk (checked by cut_open and by an independent re-opening), with
// cycle rank 2g + b and homology rank dim H1; shortening keeps all of it; runs are deterministic.
#include <gtest/gtest.h>

#include <cstdio>

#include "cut/classify_edges.h"
#include "cut/cut_open.h"
#include "cut/homology_rank.h"
#include "cut/peel_cut.h"
#include "cut/shorten_cut.h"
#include "cut_test_util.h"
#include "geodesic/exact_geodesic.h"
#include "mesh/shapes.h"
#include "mesh/topology.h"

namespace hcut {
namespace {

using test::midpoint_keys;

struct ModelCase {
  const char* file;
  int sources;  // how many sources (spread over the vertex range)
};

// All shared models; the colour-only meshes are included when they load as one manifold component.
const ModelCase kModels[] = {
    {"sphere.off", 5},
    {"cow.off", 5},
    {"mushroom.off", 5},
    {"holes.off", 5},
    {"knot.off", 5},
    {"rotor.off", 5},
    {"eight.off", 5},
    {"helmet.off", 5},
    {"anchor.off", 5},
    {"elephant-with-holes.off", 5},
    {"double-torus-example.off", 5},
    {"mpi.off", 5},
    {"3torus.off", 5},
    {"degtri_sliding.off", 5},
    {"cactus.off", 5},
    {"mesh_with_colors.off", 5},
};

class SharedModel : public ::testing::TestWithParam<ModelCase> {};

TEST_P(SharedModel, BothMethodsGiveVerifiedDisks) {
  HCUT_REQUIRE_MODELS();
  const ModelCase mc = GetParam();
  const Mesh mesh = load_mesh(test::model_path(mc.file));
  const Topology topo = compute_topology(mesh);
  if (topo.components != 1) GTEST_SKIP() << mc.file << " has " << topo.components << " components";
  const int g = topo.genus, b = topo.boundary_loops;
  const int h1_dim = b == 0 ? 2 * g : 2 * g + b - 1;
  HomologyRanker ranker(mesh);
  ASSERT_EQ(ranker.dimension(), h1_dim) << mc.file;
  const int nv = static_cast<int>(mesh.n_vertices());
  for (int k = 0; k < mc.sources; ++k) {
    const int s = static_cast<int>((static_cast<long long>(k) * nv) / mc.sources);
    const GeodesicField field = compute_exact_geodesic(mesh, s);
    const auto keys = midpoint_keys(field);
    const EdgeClasses classes = classify_edges(mesh, field);
    for (int method = 0; method < 2; ++method) {
      const std::string what =
          std::string(mc.file) + " source " + std::to_string(s) + (method == 0 ? " gu2002" : " crossing");
      const CutGraph cut = method == 0 ? cut_gu2002(mesh, keys, s) : cut_crossing(mesh, keys, classes, s);
      ShortenOptions so;
      so.cross_check_disk_test = true;  // every replacement also tested on the whole mesh
      const ShortenResult sh = shorten_cut(mesh, cut, field.vertex_distance, so);
      EXPECT_LE(sh.length_after, sh.length_before + 1e-12) << what;
      for (const CutGraph* c : {&cut, &sh.cut}) {
        DiskMesh disk;
        ASSERT_NO_THROW(disk = cut_open(mesh, *c)) << what;
        const DiskCheck dc = check_disk(disk.mesh);
        EXPECT_EQ(dc.euler, 1) << what;
        EXPECT_EQ(dc.boundary_loops, 1) << what;
        const auto ind = test::open_independently(mesh, test::edge_pairs(mesh, c->edges()));
        EXPECT_EQ(ind.euler, 1) << what;
        EXPECT_EQ(ind.components, 1) << what;
        EXPECT_EQ(ind.vertices, dc.vertices) << what;
        EXPECT_EQ(test::cycle_rank(mesh, c->in_cut), 2 * g + b) << what;
        EXPECT_EQ(ranker.rank(c->in_cut), h1_dim) << what;
        for (auto eh : mesh.edges()) {
          if (mesh.is_boundary(eh)) {
            EXPECT_TRUE(c->in_cut[eh.idx()]) << what << " boundary edge dropped";
          }
        }
      }
      if (b == 0 && g == 0) {
        EXPECT_EQ(cut.edge_count(), 2u) << what;  // the genus-0 path
      }
      if (b == 1 && g == 0) {  // already a disk: the boundary only
        EXPECT_EQ(static_cast<int>(cut.edge_count()), static_cast<int>(boundary_loops(mesh)[0].size())) << what;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Models, SharedModel, ::testing::ValuesIn(kModels),
                         [](const ::testing::TestParamInfo<ModelCase>& i) {
                           std::string n = i.param.file;
                           n = n.substr(0, n.find('.'));
                           for (char& c : n)
                             if (!isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(CutDeterminism, TwoRunsBitIdentical) {
  HCUT_REQUIRE_MODELS();
  const Mesh mesh = load_mesh(test::model_path("eight.off"));
  auto run = [&]() {
    const GeodesicField field = compute_exact_geodesic(mesh, 0);
    const auto keys = midpoint_keys(field);
    const EdgeClasses classes = classify_edges(mesh, field);
    const CutGraph a = cut_gu2002(mesh, keys, 0), c = cut_crossing(mesh, keys, classes, 0);
    const ShortenResult sa = shorten_cut(mesh, a, field.vertex_distance);
    const ShortenResult sc = shorten_cut(mesh, c, field.vertex_distance);
    const DiskMesh d = cut_open(mesh, sc.cut);
    return std::make_tuple(classes.red, classes.yellow, a.in_cut, c.in_cut, sa.cut.in_cut, sc.cut.in_cut,
                           d.input_vertex, d.boundary_loop, sa.length_after, sc.length_after);
  };
  EXPECT_TRUE(run() == run());
}

// The paper's Figure 7 on a clean torus: few green, more blue, red on the cut locus. The paper's
// rules are fragile on this symmetric mesh (ties along edges): measured on the 60 x 30 torus with
// sources (17, j), j = 0, 3, .., 27, h1_red = 1 1 1 1 1 2 1 1 1 1 (only the inner-equator source
// j = 15 gives both loops; with 1e-6 noise none does). NOTES.md says the rules work on this torus;
// we see that only for the inner-equator source. The locus rule gets 2 everywhere (test_locus.cpp).
TEST(EdgeClassesTorus, LikeFigure7) {
  TorusOptions o;
  o.n = 60, o.m = 30;
  const Mesh t = make_torus(o);
  for (int s : {0, 17 * o.m + 4, 17 * o.m + o.m / 2}) {
    const GeodesicField field = compute_exact_geodesic(t, s);
    const EdgeClasses c = classify_edges(t, field);
    EXPECT_GT(c.n_green, 0) << s;
    EXPECT_GT(c.n_blue, c.n_green) << s;
    EXPECT_GT(c.n_red, 0) << s;
    EXPECT_GT(c.n_yellow, 0) << s;
    EXPECT_GE(c.h1_red, 1) << s;
    if (s == 17 * o.m + o.m / 2) {
      EXPECT_EQ(c.h1_red, 2) << "inner-equator source: green " << c.n_green << " blue " << c.n_blue;
      EXPECT_EQ(c.h1_rho, 2);
    }
    for (auto eh : t.edges()) {
      const int e = eh.idx();
      if (c.red[e]) {
        EXPECT_TRUE(c.green[e] || c.blue[e]);
      }
      EXPECT_FALSE(c.red[e] && c.yellow[e]);
    }
    // The crossing cut runs along red where it can.
    const auto keys = midpoint_keys(field);
    const CutGraph cut = cut_crossing(t, keys, c, s);
    int on_red = 0;
    for (int e : cut.edges()) on_red += c.red[e];
    EXPECT_GT(on_red, static_cast<int>(cut.edge_count()) / 3) << s;
  }
}

TEST(EdgeClassesTorus, OffEquatorSourceKeepsTheMeridianLoop) {
  TorusOptions o;
  o.n = 60, o.m = 30;
  const Mesh t = make_torus(o);
  const int s = 17 * o.m + 4;
  const EdgeClasses c = classify_edges(t, compute_exact_geodesic(t, s));
  EXPECT_GE(c.h1_red, 1);
  EXPECT_GE(c.h1_rho, c.h1_red);
  // Still a valid cut: the peeling does not depend on Ẽ carrying every loop.
  const GeodesicField field = compute_exact_geodesic(t, s);
  const CutGraph cut = cut_crossing(t, midpoint_keys(field), c, s);
  EXPECT_TRUE(check_cut_opens_to_disk(t, cut.in_cut).is_disk());
  EXPECT_EQ(homology_rank(t, cut.in_cut), 2);
}

TEST(EdgeClasses, BoundaryEdgesAreNeverGreenOrBlue) {
  HCUT_REQUIRE_MODELS();
  const Mesh mesh = load_mesh(test::model_path("elephant-with-holes.off"));
  const GeodesicField field = compute_exact_geodesic(mesh, 10);
  const EdgeClasses c = classify_edges(mesh, field);
  for (auto eh : mesh.edges())
    if (mesh.is_boundary(eh)) {
      EXPECT_FALSE(c.green[eh.idx()]);
      EXPECT_FALSE(c.blue[eh.idx()]);
    }
  EXPECT_THROW(classify_edges(make_torus(), field), std::invalid_argument);
}

}  // namespace
}  // namespace hcut
