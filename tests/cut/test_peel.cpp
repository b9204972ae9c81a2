// Peeling (peel_cut.h) and pruning (prune_dangling.h) on generated shapes, with graph-distance keys:
// the mechanics must give a valid cut graph for any keys and any queue classes.
#include <gtest/gtest.h>

#include "cut/cut_open.h"
#include "cut/homology_rank.h"
#include "cut/peel_cut.h"
#include "cut/prune_dangling.h"
#include "cut_test_util.h"
#include "mesh/shapes.h"

namespace hcut {
namespace {

std::vector<double> keys(const Mesh& m, int s) { return test::midpoint_keys(m, test::graph_distance(m, s)); }

void expect_disk(const Mesh& m, const CutGraph& cut, const std::string& what) {
  const DiskCheck c = check_cut_opens_to_disk(m, cut.in_cut);
  EXPECT_TRUE(c.is_disk()) << what << ": euler=" << c.euler << " loops=" << c.boundary_loops
                           << " components=" << c.components;
  const auto ind = test::open_independently(m, test::edge_pairs(m, cut.edges()));
  EXPECT_EQ(ind.euler, 1) << what;
  EXPECT_EQ(ind.components, 1) << what;
}

TEST(Peel, TorusGivesTwoLoops) {
  const Mesh t = make_torus();
  for (int s : {0, 100, 555}) {
    const CutGraph cut = cut_gu2002(t, keys(t, s), s);
    expect_disk(t, cut, "torus source " + std::to_string(s));
    EXPECT_EQ(test::cycle_rank(t, cut.in_cut), 2);
    EXPECT_EQ(homology_rank(t, cut.in_cut), 2);
  }
}

TEST(Peel, AnyQueueClassesGiveAValidCut) {
  const Mesh t = make_torus();
  std::vector<uint8_t> cls(t.n_edges());
  uint64_t x = 12345;
  for (auto& c : cls) {
    x = x * 6364136223846793005ULL + 1442695040888963407ULL;
    c = static_cast<uint8_t>((x >> 33) % 3);
  }
  const auto r = peel_cut(t, keys(t, 7), cls, 7);
  expect_disk(t, r.cut, "random classes");
  EXPECT_EQ(homology_rank(t, r.cut.in_cut), 2);
  EXPECT_GT(r.pruned_edges, 0);
  EXPECT_EQ(r.unpruned.edge_count(), r.cut.edge_count() + r.pruned_edges);
}

TEST(Peel, ClosedGenusZeroGetsATwoEdgePath) {
  const Mesh cube = make_cube();
  for (int s : {0, 10, static_cast<int>(cube.n_vertices()) - 1}) {
    const auto r = peel_cut(cube, keys(cube, s), {}, s);
    EXPECT_TRUE(r.genus0_path_added);
    EXPECT_EQ(r.cut.edge_count(), 2u);
    expect_disk(cube, r.cut, "cube");
    // The two edges share the genus-0 vertex.
    for (int e : r.cut.edges()) {
      const auto h = cube.halfedge_handle(cube.edge_handle(e), 0);
      EXPECT_TRUE(cube.from_vertex_handle(h).idx() == r.genus0_vertex ||
                  cube.to_vertex_handle(h).idx() == r.genus0_vertex);
    }
  }
}

TEST(Peel, DiskNeedsOnlyItsBoundary) {
  const Mesh grid = make_grid();
  for (int s : {0, 60}) {
    const CutGraph cut = cut_gu2002(grid, keys(grid, s), s);
    int boundary = 0;
    for (auto eh : grid.edges()) boundary += grid.is_boundary(eh);
    EXPECT_EQ(static_cast<int>(cut.edge_count()), boundary);
    for (int e : cut.edges()) EXPECT_TRUE(grid.is_boundary(grid.edge_handle(e)));
    expect_disk(grid, cut, "grid");
  }
}

TEST(Peel, CylinderJoinsItsTwoBoundaries) {
  CylinderOptions o;
  const Mesh cyl = make_cylinder(o);
  for (int s : {0, 3 * o.n + 5, o.m * o.n}) {  // interior and boundary sources
    const CutGraph cut = cut_gu2002(cyl, keys(cyl, s), s);
    for (auto eh : cyl.edges())
      if (cyl.is_boundary(eh)) {
        EXPECT_TRUE(cut.in_cut[eh.idx()]);
      }
    EXPECT_EQ(test::cycle_rank(cyl, cut.in_cut), 2);  // 2g + b
    EXPECT_EQ(homology_rank(cyl, cut.in_cut), 1);
    expect_disk(cyl, cut, "cylinder source " + std::to_string(s));
  }
}

TEST(Peel, Deterministic) {
  const Mesh t = make_torus();
  const auto k = keys(t, 42);
  EXPECT_EQ(cut_gu2002(t, k, 42).in_cut, cut_gu2002(t, k, 42).in_cut);
}

TEST(Peel, TiesBrokenByEdgeIndex) {
  // Constant keys: the order is the edge index alone, still a valid cut.
  const Mesh t = make_torus();
  const CutGraph cut = cut_gu2002(t, std::vector<double>(t.n_edges(), 1.0), 0);
  expect_disk(t, cut, "constant keys");
}

TEST(Peel, BadInput) {
  const Mesh t = make_torus();
  const auto k = keys(t, 0);
  EXPECT_THROW(cut_gu2002(t, k, -1), InputError);
  EXPECT_THROW(cut_gu2002(t, k, static_cast<int>(t.n_vertices())), InputError);
  EXPECT_THROW(cut_gu2002(t, std::vector<double>(5, 0.0), 0), std::invalid_argument);
  EXPECT_THROW(peel_cut(t, k, std::vector<uint8_t>(5, 0), 0), std::invalid_argument);
  auto nan_keys = k;
  nan_keys[3] = std::nan("");
  EXPECT_THROW(cut_gu2002(t, nan_keys, 0), std::invalid_argument);
}

TEST(Peel, DisconnectedMeshIsRejected) {
  Mesh m;
  std::vector<Mesh::VertexHandle> v;
  for (int i = 0; i < 6; ++i) v.push_back(m.add_vertex(Vec3(i, i % 2, 0)));
  m.add_face(v[0], v[1], v[2]);
  m.add_face(v[3], v[4], v[5]);
  EXPECT_THROW(cut_gu2002(m, std::vector<double>(m.n_edges(), 0.0), 0), InputError);
}

TEST(Prune, KeepsBoundaryAndLoops) {
  const Mesh grid = make_grid();
  std::vector<uint8_t> all(grid.n_edges(), 1);
  auto set = all;
  prune_dangling_edges(grid, set);  // nothing dangles in the full edge set
  EXPECT_EQ(set, all);
  // A path from the boundary inwards is pruned back to the boundary.
  std::vector<uint8_t> s(grid.n_edges(), 0);
  for (auto eh : grid.edges()) s[eh.idx()] = grid.is_boundary(eh);
  auto with_path = s;
  with_path[grid.edge_handle(grid.find_halfedge(grid.vertex_handle(1), grid.vertex_handle(12))).idx()] = 1;
  const auto r = prune_dangling_edges(grid, with_path);
  EXPECT_EQ(r.removed_edges, 1);
  EXPECT_EQ(with_path, s);
  // Without the boundary protection the boundary loop stays too (a cycle), a tree vanishes.
  auto tree = std::vector<uint8_t>(grid.n_edges(), 0);
  tree[grid.edge_handle(grid.find_halfedge(grid.vertex_handle(12), grid.vertex_handle(13))).idx()] = 1;
  tree[grid.edge_handle(grid.find_halfedge(grid.vertex_handle(13), grid.vertex_handle(14))).idx()] = 1;
  const auto r2 = prune_dangling_edges(grid, tree, {.keep_boundary_edges = false});
  EXPECT_EQ(r2.removed_edges, 2);
  EXPECT_GE(r2.last_vertex, 12);
}

}  // namespace
}  // namespace hcut
