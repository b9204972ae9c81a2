// Source trees (source_tree.h) and the tree-cotree cut (tree_cotree_cut.h): trees that are what they
// claim (breadth-first, shortest-path, snapped to given distances), cuts that open into disks and
// carry 2g independent loops.
#include <gtest/gtest.h>

#include <cmath>
#include <queue>

#include "cut/cut_open.h"
#include "cut/homology_rank.h"
#include "cut/source_tree.h"
#include "cut/tree_cotree_cut.h"
#include "cut_test_util.h"
#include "mesh/genus_surface.h"
#include "mesh/shapes.h"

namespace hcut {
namespace {

void expect_disk(const Mesh& m, const CutGraph& cut, const std::string& what) {
  const DiskCheck c = check_cut_opens_to_disk(m, cut.in_cut);
  EXPECT_TRUE(c.is_disk()) << what << ": euler=" << c.euler << " loops=" << c.boundary_loops;
  const auto ind = test::open_independently(m, test::edge_pairs(m, cut.edges()));
  EXPECT_EQ(ind.euler, 1) << what;
  EXPECT_EQ(ind.components, 1) << what;
  EXPECT_NO_THROW(cut_open(m, cut)) << what;
}

std::vector<int> hop_counts(const Mesh& m, int s) {
  std::vector<int> d(m.n_vertices(), -1);
  std::queue<int> q;
  d[s] = 0, q.push(s);
  while (!q.empty()) {
    const int v = q.front();
    q.pop();
    for (auto w : m.vv_range(m.vertex_handle(v)))
      if (d[w.idx()] < 0) d[w.idx()] = d[v] + 1, q.push(w.idx());
  }
  return d;
}

// The parent of v across parent_edge[v].
int parent_of(const Mesh& m, const SourceTree& t, int v) {
  const auto h = m.halfedge_handle(m.edge_handle(t.parent_edge[v]), 0);
  const int a = m.from_vertex_handle(h).idx(), b = m.to_vertex_handle(h).idx();
  EXPECT_TRUE(a == v || b == v);
  return a == v ? b : a;
}

// Every vertex reaches the root along parent edges without a cycle, and the tree has V - 1 edges.
void expect_spanning(const Mesh& m, const SourceTree& t) {
  const int nv = static_cast<int>(m.n_vertices());
  int edges = 0;
  for (uint8_t b : t.in_tree) edges += b;
  EXPECT_EQ(edges, nv - 1);
  for (int v = 0; v < nv; ++v) {
    int x = v, steps = 0;
    while (x != t.root && steps <= nv) x = parent_of(m, t, x), ++steps;
    EXPECT_EQ(x, t.root) << "vertex " << v;
  }
}

TEST(SourceTree, BreadthFirstFollowsHopCounts) {
  const Mesh t = make_torus({20, 10, 1.0, 0.4});
  const int s = 37;
  SourceTreeOptions o;
  o.kind = SourceTreeKind::BreadthFirst;
  const SourceTree tree = build_source_tree(t, s, o);
  expect_spanning(t, tree);
  const auto hops = hop_counts(t, s);
  for (int v = 0; v < static_cast<int>(t.n_vertices()); ++v) {
    EXPECT_EQ(tree.distance[v], hops[v]);
    if (v != s) {
      EXPECT_EQ(hops[parent_of(t, tree, v)], hops[v] - 1);
    }
  }
}

TEST(SourceTree, GraphDistanceIsAShortestPathTree) {
  const Mesh t = make_sliver_torus({});
  const int s = 5;
  const SourceTree tree = build_source_tree(t, s, {});
  expect_spanning(t, tree);
  const auto d = test::graph_distance(t, s);
  for (int v = 0; v < static_cast<int>(t.n_vertices()); ++v) {
    EXPECT_NEAR(tree.distance[v], d[v], 1e-12);
    if (v == s) continue;
    const double len = t.calc_edge_length(t.edge_handle(tree.parent_edge[v]));
    EXPECT_NEAR(d[parent_of(t, tree, v)] + len, d[v], 1e-12) << v;
  }
}

TEST(SourceTree, GivenDistancesAreSnappedToEdges) {
  const Mesh t = make_torus({24, 12, 1.0, 0.4});
  const int s = 3;
  // Graph distances given: the snapped tree is a shortest-path tree of them.
  const auto d = test::graph_distance(t, s);
  SourceTreeOptions o;
  o.kind = SourceTreeKind::GivenDistance;
  o.vertex_distance = &d;
  const SourceTree tree = build_source_tree(t, s, o);
  expect_spanning(t, tree);
  for (int v = 0; v < static_cast<int>(t.n_vertices()); ++v) {
    if (v == s) continue;
    const double len = t.calc_edge_length(t.edge_handle(tree.parent_edge[v]));
    EXPECT_NEAR(d[parent_of(t, tree, v)] + len, d[v], 1e-12) << v;
  }
  // Straight-line distances from v_s's position (no mesh path is that short): still a spanning tree,
  // each vertex hung from a nearer tree neighbour.
  std::vector<double> euclid(t.n_vertices());
  for (auto v : t.vertices()) euclid[v.idx()] = (t.point(v) - t.point(t.vertex_handle(s))).norm();
  o.vertex_distance = &euclid;
  const SourceTree e = build_source_tree(t, s, o);
  expect_spanning(t, e);
  EXPECT_NE(e.in_tree, tree.in_tree);
}

TEST(SourceTree, BadInputsThrow) {
  const Mesh t = make_torus({12, 6, 1.0, 0.4});
  EXPECT_THROW(build_source_tree(t, -1, {}), InputError);
  EXPECT_THROW(build_source_tree(t, static_cast<int>(t.n_vertices()), {}), InputError);
  SourceTreeOptions o;
  o.kind = SourceTreeKind::GivenDistance;
  EXPECT_THROW(build_source_tree(t, 0, o), std::invalid_argument);
  std::vector<double> d(t.n_vertices(), 1.0);
  d[4] = std::nan("");
  o.vertex_distance = &d;
  EXPECT_THROW(build_source_tree(t, 0, o), std::invalid_argument);
}

TEST(TreeCotree, TorusGivesTwoLoops) {
  const Mesh t = make_torus();
  for (int s : {0, 100, 555}) {
    const TreeCotreeResult r = tree_cotree_cut(t, s);
    const std::string what = "torus source " + std::to_string(s);
    expect_disk(t, r.cut, what);
    EXPECT_EQ(r.loop_edges.size(), 2u) << what;
    EXPECT_EQ(test::cycle_rank(t, r.cut.in_cut), 2) << what;
    EXPECT_EQ(homology_rank(t, r.cut.in_cut), 2) << what;
    for (int e : r.loop_edges) EXPECT_TRUE(r.cut.in_cut[e]) << what;
    EXPECT_EQ(tree_cotree_cut(t, s).cut.in_cut, r.cut.in_cut) << "deterministic";
  }
}

TEST(TreeCotree, GenusThreeGivesSixLoopsWithEveryTree) {
  GenusSurfaceOptions o;
  o.genus = 3;
  o.resolution = 10;
  const Mesh m = make_genus_surface(o).mesh;
  const auto d = test::graph_distance(m, 11);
  for (auto kind : {SourceTreeKind::BreadthFirst, SourceTreeKind::GraphDistance, SourceTreeKind::GivenDistance}) {
    TreeCotreeOptions to;
    to.tree = kind;
    to.vertex_distance = &d;
    const TreeCotreeResult r = tree_cotree_cut(m, 11, to);
    expect_disk(m, r.cut, "genus 3");
    EXPECT_EQ(r.loop_edges.size(), 6u);
    EXPECT_EQ(homology_rank(m, r.cut.in_cut), 6);
  }
}

TEST(TreeCotree, ClosedGenusZeroGetsATwoEdgePath) {
  const Mesh cube = make_cube();
  const TreeCotreeResult r = tree_cotree_cut(cube, 10);
  EXPECT_TRUE(r.loop_edges.empty());
  EXPECT_EQ(r.cut.edge_count(), 2u);
  expect_disk(cube, r.cut, "cube");
}

TEST(TreeCotree, BoundaryStaysInTheCut) {
  // A cylinder: a tree path from one end to the other does not split it, but a grid's does; both
  // must open into a disk with every boundary edge in the cut.
  GridOptions g;
  g.nx = 7, g.ny = 5;
  for (const Mesh& m : {make_cylinder({}), make_grid(g)}) {
    for (int s : {0, static_cast<int>(m.n_vertices()) / 2}) {
      const TreeCotreeResult r = tree_cotree_cut(m, s);
      expect_disk(m, r.cut, "boundary");
      for (auto e : m.edges())
        if (m.is_boundary(e)) {
          EXPECT_TRUE(r.cut.in_cut[e.idx()]);
        }
    }
  }
}

}  // namespace
}  // namespace hcut
