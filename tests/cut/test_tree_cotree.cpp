// Source trees (source_tree.h) and the tree-cotree cut (tree_cotree_cut.h): trees that are what they
// claim (breadth-first, shortest-path, the exact field's predecessors snapped to edges), cuts that open into disks and
// carry 2g independent loops.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <queue>

#include "cut/cut_open.h"
#include "cut/greedy_basis_cut.h"
#include "cut/homology_rank.h"
#include "cut/source_tree.h"
#include "cut/tree_cotree_cut.h"
#include "cut_test_util.h"
#include "geodesic/exact_geodesic.h"
#include "geodesic/geodesic_path.h"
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

// The parent of v is the first step of the geodesic path traced from v through the field's windows:
// the vertex it reaches first, or an end of the edge it crosses first.
bool parent_on_traced_path(const Mesh& m, const GeodesicField& field, const SourceTree& t, int v) {
  const std::vector<Vec3> path = trace_geodesic_path_from_vertex(m, field, v);
  if (path.size() < 2) return false;
  const int p = parent_of(m, t, v);
  const Vec3 q = path[1], P = m.point(m.vertex_handle(p));
  const double scale = (path[0] - q).norm() + 1e-300;
  if ((q - P).norm() <= 1e-9 * scale) return true;
  // q on an edge p-r of a face around v (r a common neighbour of v and p).
  for (auto r : m.vv_range(m.vertex_handle(v))) {
    bool common = false;
    for (auto x : m.vv_range(m.vertex_handle(p))) common = common || x == r;
    if (!common) continue;
    const Vec3 R = m.point(r), d = R - P;
    const double u = ((q - P) | d) / (d | d);
    if (u >= -1e-9 && u <= 1 + 1e-9 && (P + d * u - q).norm() <= 1e-7 * scale) return true;
  }
  return false;
}

TEST(SourceTree, ExactFieldTreeFollowsTheTracedGeodesics) {
  HCUT_REQUIRE_MODELS();
  for (const char* name :
       {"knot.off", "rotor.off", "eight.off", "anchor.off", "double-torus-example.off", "mpi.off", "3torus.off"}) {
    const Mesh m = load_mesh(test::model_path(name));
    const int nv = static_cast<int>(m.n_vertices());
    for (int s : {0, nv / 2}) {
      const std::string what = std::string(name) + " source " + std::to_string(s);
      const GeodesicField field = compute_exact_geodesic(m, s);
      SourceTreeOptions o;
      o.kind = SourceTreeKind::ExactField;
      o.field = &field;
      const SourceTree tree = build_source_tree(m, s, o);
      EXPECT_EQ(tree.root, s);
      expect_spanning(m, tree);
      // The arrivals read off the field by the caller give the same tree.
      const std::vector<VertexArrival> arrivals = geodesic_vertex_arrivals(m, field);
      o.arrivals = &arrivals;
      const SourceTree given = build_source_tree(m, s, o);
      EXPECT_EQ(given.parent_edge, tree.parent_edge) << what;
      EXPECT_EQ(given.off_path, tree.off_path) << what;
      o.arrivals = nullptr;
      int on_path = 0;
      for (int v = 0; v < nv; ++v) {
        EXPECT_EQ(tree.distance[v], field.vertex_distance[v]);
        if (v == s) continue;
        const auto& d = field.vertex_distance;
        auto precedes = [&](int u) { return d[u] < d[v] || (d[u] == d[v] && u < v); };
        // The parent is closer to v_s, unless no neighbour of v is (a local minimum of d).
        bool has_closer = false;
        for (auto u : m.vv_range(m.vertex_handle(v))) has_closer = has_closer || precedes(u.idx());
        const int p = parent_of(m, tree, v);
        EXPECT_TRUE(precedes(p) || !has_closer) << what << ": vertex " << v << " parent " << p;
        on_path += parent_on_traced_path(m, field, tree, v);
      }
      // Every vertex hung from its path's first step is on the traced path; the others are counted.
      EXPECT_EQ(on_path + tree.off_path, nv - 1) << what;
      EXPECT_LE(tree.off_path, nv / 50) << what;
    }
  }
}

TEST(SourceTree, BadInputsThrow) {
  const Mesh t = make_torus({12, 6, 1.0, 0.4});
  EXPECT_THROW(build_source_tree(t, -1, {}), InputError);
  EXPECT_THROW(build_source_tree(t, static_cast<int>(t.n_vertices()), {}), InputError);
  SourceTreeOptions o;
  o.kind = SourceTreeKind::ExactField;
  EXPECT_THROW(build_source_tree(t, 0, o), std::invalid_argument);
  const GeodesicField other = compute_exact_geodesic(t, 5);
  o.field = &other;  // from another source
  EXPECT_THROW(build_source_tree(t, 0, o), std::invalid_argument);
  GeodesicField unreached = compute_exact_geodesic(t, 0);
  unreached.vertex_distance[4] = std::numeric_limits<double>::infinity();
  o.field = &unreached;
  EXPECT_THROW(build_source_tree(t, 0, o), std::invalid_argument);
  const GeodesicField field = compute_exact_geodesic(t, 0);
  const std::vector<VertexArrival> too_few(3);
  o.field = &field;
  o.arrivals = &too_few;  // not of this mesh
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
  const GeodesicField field = compute_exact_geodesic(m, 11);
  for (auto kind : {SourceTreeKind::BreadthFirst, SourceTreeKind::GraphDistance, SourceTreeKind::ExactField}) {
    TreeCotreeOptions to;
    to.tree = kind;
    to.field = &field;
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

// With b boundary loops the boundary is one node of the tree: 2g + b - 1 loop edges are left over
// (a basis of H1 relative to the boundary), for every tree and both methods, and the cut opens
// into a disk with the boundary in it.
TEST(TreeCotree, BoundaryLeavesTwoGPlusBMinusOneLoops) {
  HCUT_REQUIRE_MODELS();
  struct Case {
    const char* file;
    int genus, boundary_loops;
  };
  for (const Case c : {Case{"mushroom.off", 0, 1}, Case{"holes.off", 0, 7}, Case{"elephant-with-holes.off", 3, 106}}) {
    const Mesh m = load_mesh(test::model_path(c.file));
    const std::size_t expected = 2 * c.genus + c.boundary_loops - 1;
    int boundary_source = -1;
    for (auto v : m.vertices())
      if (m.is_boundary(v)) {
        boundary_source = v.idx();
        break;
      }
    for (int s : {static_cast<int>(m.n_vertices()) / 3, boundary_source}) {
      const GeodesicField field = compute_exact_geodesic(m, s);
      for (auto kind : {SourceTreeKind::BreadthFirst, SourceTreeKind::GraphDistance, SourceTreeKind::ExactField}) {
        const std::string what =
            std::string(c.file) + " source " + std::to_string(s) + " tree " + std::to_string(static_cast<int>(kind));
        TreeCotreeOptions to;
        to.tree = kind;
        to.field = &field;
        const TreeCotreeResult r = tree_cotree_cut(m, s, to);
        EXPECT_EQ(r.loop_edges.size(), expected) << what;
        expect_disk(m, r.cut, what);
        for (auto e : m.edges())
          if (m.is_boundary(e)) {
            EXPECT_TRUE(r.cut.in_cut[e.idx()]) << what;
          }
      }
      for (const GeodesicField* f : {static_cast<const GeodesicField*>(nullptr), &field}) {
        GreedyBasisOptions go;
        go.field = f;
        const GreedyBasisResult g = greedy_basis_cut(m, s, go);
        EXPECT_EQ(g.loop_lengths.size(), expected) << c.file << " greedy";
        expect_disk(m, g.cut, std::string(c.file) + " greedy");
      }
    }
  }
}

}  // namespace
}  // namespace hcut
