// Loop shortening (shorten_cut.h): shorter, still a disk, same homology, boundary never moved.
#include <gtest/gtest.h>

#include "cut/cut_open.h"
#include "cut/homology_rank.h"
#include "cut/peel_cut.h"
#include "cut/greedy_basis_cut.h"
#include "cut/shorten_cut.h"
#include "cut/tree_cotree_cut.h"
#include "cut_test_util.h"
#include "geodesic/exact_geodesic.h"
#include "mesh/mesh_io.h"
#include "mesh/shapes.h"

namespace hcut {
namespace {

using test::edge_of;

// The node where the two loops cross stays (branch ends are fixed), but the longitude's halves move
// towards the inner equator.
TEST(Shorten, OuterLongitudeMovesInwards) {
  TorusOptions o;
  o.n = 32, o.m = 16;
  const Mesh t = make_torus(o);
  CutGraph cut;
  cut.in_cut.assign(t.n_edges(), 0);
  for (int j = 0; j < o.m; ++j) cut.in_cut[edge_of(t, j, (j + 1) % o.m)] = 1;                // meridian
  for (int i = 0; i < o.n; ++i) cut.in_cut[edge_of(t, i * o.m, ((i + 1) % o.n) * o.m)] = 1;  // outer equator
  const auto vd = test::graph_distance(t, 0);
  const ShortenResult r = shorten_cut(t, cut, vd);
  EXPECT_NEAR(r.length_before, cut.length(t), 1e-12);
  EXPECT_NEAR(r.length_after, r.cut.length(t), 1e-9);
  EXPECT_LT(r.length_after, 0.95 * r.length_before);
  EXPECT_GT(r.accepted, 0);
  EXPECT_TRUE(check_cut_opens_to_disk(t, r.cut.in_cut).is_disk());
  EXPECT_NO_THROW(cut_open(t, r.cut));
  EXPECT_EQ(homology_rank(t, r.cut.in_cut), 2);
  EXPECT_EQ(test::cycle_rank(t, r.cut.in_cut), 2);
  // Deterministic.
  EXPECT_EQ(shorten_cut(t, cut, vd).cut.in_cut, r.cut.in_cut);
}

TEST(Shorten, DisabledKeepsTheCut) {
  const Mesh t = make_torus();
  const auto vd = test::graph_distance(t, 5);
  const CutGraph cut = cut_gu2002(t, test::midpoint_keys(t, vd), 5);
  const ShortenResult r = shorten_cut(t, cut, vd, {.enabled = false});
  EXPECT_EQ(r.cut.in_cut, cut.in_cut);
  EXPECT_DOUBLE_EQ(r.length_before, r.length_after);
}

TEST(Shorten, PeeledCutsGetShorterAndStayDisks) {
  const Mesh t = make_torus();
  for (int s : {0, 300}) {
    const auto vd = test::graph_distance(t, s);
    const CutGraph cut = cut_gu2002(t, test::midpoint_keys(t, vd), s);
    const ShortenResult r = shorten_cut(t, cut, vd);
    EXPECT_LE(r.length_after, r.length_before);
    EXPECT_TRUE(check_cut_opens_to_disk(t, r.cut.in_cut).is_disk());
    EXPECT_EQ(homology_rank(t, r.cut.in_cut), 2);
  }
}

TEST(Shorten, BoundaryEdgesStay) {
  CylinderOptions o;
  const Mesh cyl = make_cylinder(o);
  const auto vd = test::graph_distance(cyl, 3);
  const CutGraph cut = cut_gu2002(cyl, test::midpoint_keys(cyl, vd), 3);
  const ShortenResult r = shorten_cut(cyl, cut, vd);
  for (auto eh : cyl.edges())
    if (cyl.is_boundary(eh)) {
      EXPECT_TRUE(r.cut.in_cut[eh.idx()]);
    }
  EXPECT_TRUE(check_cut_opens_to_disk(cyl, r.cut.in_cut).is_disk());
  // The join between the two ends becomes a straight seam of m edges.
  EXPECT_EQ(static_cast<int>(r.cut.edge_count()), 2 * o.n + o.m);
}

TEST(Shorten, GenusZeroPathKeepsTwoEdges) {
  // A single edge would open into a 2-gon, which no triangle mesh can represent.
  const Mesh cube = make_cube();
  for (int s : {0, 20}) {
    const auto vd = test::graph_distance(cube, s);
    const CutGraph cut = cut_gu2002(cube, test::midpoint_keys(cube, vd), s);
    const ShortenResult r = shorten_cut(cube, cut, vd);
    EXPECT_EQ(r.cut.edge_count(), 2u);
    EXPECT_NO_THROW(cut_open(cube, r.cut));
  }
}

// The search bound and the reuse of unchanged tries are for speed only: with either or both off,
// every cut shortens to the same edges, after the same rounds, replacements and refusals.
void expect_speedups_change_nothing(const Mesh& mesh, int source, const std::vector<double>& vd,
                                    const std::vector<CutGraph>& cuts) {
  const MeshConnectivity a = build_mesh_connectivity(mesh);
  for (std::size_t k = 0; k < cuts.size(); ++k) {
    ShortenOptions plain;
    plain.distance_bound = plain.reuse_unchanged = false;
    const ShortenResult ref = shorten_cut(a, cuts[k], vd, plain);
    for (int variant = 1; variant < 4; ++variant) {
      ShortenOptions o;
      o.distance_bound = variant & 1, o.reuse_unchanged = variant & 2;
      const ShortenResult r = shorten_cut(a, cuts[k], vd, o);
      SCOPED_TRACE("source " + std::to_string(source) + ", cut " + std::to_string(k) + ", variant " +
                   std::to_string(variant));
      EXPECT_EQ(r.cut.in_cut, ref.cut.in_cut);
      EXPECT_EQ(r.length_after, ref.length_after);
      EXPECT_EQ(r.rounds, ref.rounds);
      EXPECT_EQ(r.accepted, ref.accepted);
      EXPECT_EQ(r.rejected, ref.rejected);
    }
  }
}

std::vector<CutGraph> all_cuts(const Mesh& mesh, const GeodesicField& field, int s) {
  TreeCotreeOptions tc;
  tc.tree = SourceTreeKind::GraphDistance;
  GreedyBasisOptions exact;
  exact.field = &field;
  return {cut_gu2002(mesh, test::midpoint_keys(field), s), tree_cotree_cut(mesh, s, tc).cut,
          tree_cotree_cut(mesh, s).cut, greedy_basis_cut(mesh, s).cut, greedy_basis_cut(mesh, s, exact).cut};
}

TEST(Shorten, SpeedupsChangeNothingOnATorus) {
  TorusOptions o;
  o.n = 24, o.m = 12;
  const Mesh t = make_torus(o);
  int reused_rounds = 0;
  for (int s : {0, 100, 201}) {
    const GeodesicField field = compute_exact_geodesic(t, s);
    const std::vector<CutGraph> cuts = all_cuts(t, field, s);
    expect_speedups_change_nothing(t, s, field.vertex_distance, cuts);
    // Graph distances bound paths too; arbitrary numbers turn the bound off (same result).
    expect_speedups_change_nothing(t, s, test::graph_distance(t, s), cuts);
    std::vector<double> noise(t.n_vertices());
    for (std::size_t v = 0; v < noise.size(); ++v) noise[v] = static_cast<double>((v * 7919) % 13);
    expect_speedups_change_nothing(t, s, noise, cuts);
    for (const CutGraph& c : cuts) reused_rounds += shorten_cut(t, c, field.vertex_distance).rounds > 1;
  }
  EXPECT_GT(reused_rounds, 0);  // some cut took a second round, where tries can be reused
}

TEST(Shorten, SpeedupsChangeNothingOnSharedModels) {
  HCUT_REQUIRE_MODELS();
  for (const char* name : {"eight.off", "helmet.off", "3torus.off", "holes.off"}) {
    const Mesh mesh = load_mesh(test::model_path(name));
    const int nv = static_cast<int>(mesh.n_vertices());
    for (int s : {0, nv / 3}) {
      SCOPED_TRACE(name);
      const GeodesicField field = compute_exact_geodesic(mesh, s);
      expect_speedups_change_nothing(mesh, s, field.vertex_distance, all_cuts(mesh, field, s));
    }
  }
}

TEST(Shorten, RejectsACutThatIsNotADisk) {
  const Mesh t = make_torus();
  CutGraph none;
  none.in_cut.assign(t.n_edges(), 0);
  EXPECT_THROW(shorten_cut(t, none, std::vector<double>(t.n_vertices(), 0.0)), AlgorithmError);
  EXPECT_THROW(shorten_cut(t, none, std::vector<double>(3, 0.0)), std::invalid_argument);
}

}  // namespace
}  // namespace hcut
