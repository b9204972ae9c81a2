// The greedy system of loops (greedy_basis_cut.h) against brute force: on small genus-1 and genus-2
// meshes every set of 2g loops (each loop: tree path, one non-tree edge, tree path) is enumerated,
// the sets that are systems (cutting along them leaves one disk) are kept, and the shortest total
// must be the greedy's. The brute force builds its own shortest-path tree and distances.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <numeric>

#include "cut/cut_open.h"
#include "cut/greedy_basis_cut.h"
#include "cut/homology_rank.h"
#include "cut/source_tree.h"
#include "cut/tree_cotree_cut.h"
#include "cut_test_util.h"
#include "geodesic/exact_geodesic.h"
#include "geodesic/vertex_arrival.h"
#include "mesh/polygon_soup.h"
#include "mesh/shapes.h"
#include "mesh/detail/union_find.h"

namespace hcut {
namespace {

void expect_disk(const Mesh& m, const CutGraph& cut, const std::string& what) {
  EXPECT_TRUE(check_cut_opens_to_disk(m, cut.in_cut).is_disk()) << what;
  const auto ind = test::open_independently(m, test::edge_pairs(m, cut.edges()));
  EXPECT_EQ(ind.euler, 1) << what;
  EXPECT_EQ(ind.components, 1) << what;
}

// Two coarse tori joined by a tube between a face of each: a closed genus-2 surface of 24 vertices.
Mesh two_tori() {
  PolygonSoup soup;
  const Mesh a = make_torus({4, 3, 1.0, 0.4});
  const int n = static_cast<int>(a.n_vertices());
  for (int copy = 0; copy < 2; ++copy)
    for (auto v : a.vertices()) soup.points.push_back(a.point(v) + Vec3(3.0 * copy, 0.2 * copy, 0.1 * copy));
  std::vector<std::vector<int>> faces;
  for (auto f : a.faces()) {
    std::vector<int> t;
    for (auto v : a.fv_range(f)) t.push_back(v.idx());
    faces.push_back(t);
  }
  const std::vector<int> hole = faces[0];  // removed from both copies; the tube joins the two holes
  for (int copy = 0; copy < 2; ++copy)
    for (std::size_t f = 1; f < faces.size(); ++f) {
      std::vector<int> t = faces[f];
      for (int& v : t) v += copy * n;
      soup.faces.push_back(t);
    }
  for (int k = 0; k < 3; ++k) {
    const int a0 = hole[k], a1 = hole[(k + 1) % 3], b0 = hole[k] + n, b1 = hole[(k + 1) % 3] + n;
    soup.faces.push_back({a1, a0, b0});
    soup.faces.push_back({a1, b0, b1});
  }
  return mesh_from_soup(soup, "two tori");
}

struct BruteForce {
  double best_total = std::numeric_limits<double>::infinity();
  std::vector<double> best_lengths;
  long long systems = 0;
};

// Every set of `k` loops of the test's own shortest-path tree; a set L is a system when the faces
// joined across the edges outside T and L form one piece (then, with E - (V - 1) - 2g = F - 1 such
// edges on a closed surface, a tree of faces: a disk). Branch and bound on the sorted lengths.
BruteForce brute_force(const Mesh& m, int s, int k) {
  const auto d = test::graph_distance(m, s);
  std::vector<uint8_t> tree(m.n_edges(), 0);
  for (auto v : m.vertices()) {
    if (v.idx() == s) continue;
    int best = -1;
    for (auto h : m.voh_range(v)) {
      const int u = m.to_vertex_handle(h).idx();
      const double len = m.calc_edge_length(h);
      if (std::fabs(d[u] + len - d[v.idx()]) < 1e-12 && (best < 0 || u < best)) best = u;
    }
    tree[test::edge_of(m, v.idx(), best)] = 1;
  }
  std::vector<std::pair<double, int>> loops;  // (length, edge)
  for (auto e : m.edges()) {
    if (tree[e.idx()]) continue;
    const auto h = m.halfedge_handle(e, 0);
    loops.push_back(
        {d[m.from_vertex_handle(h).idx()] + m.calc_edge_length(e) + d[m.to_vertex_handle(h).idx()], e.idx()});
  }
  std::sort(loops.begin(), loops.end());
  BruteForce r;
  std::vector<int> chosen;
  auto is_system = [&] {
    std::vector<uint8_t> out = tree;
    for (int i : chosen) out[loops[i].second] = 1;
    UnionFind faces(static_cast<int>(m.n_faces()));
    int joined = 0;
    for (auto e : m.edges())
      if (!out[e.idx()])
        joined +=
            faces.unite(m.face_handle(m.halfedge_handle(e, 0)).idx(), m.face_handle(m.halfedge_handle(e, 1)).idx());
    return joined + 1 == static_cast<int>(m.n_faces());
  };
  std::function<void(std::size_t, double)> search = [&](std::size_t from, double total) {
    if (static_cast<int>(chosen.size()) == k) {
      if (is_system()) {
        ++r.systems;
        if (total < r.best_total - 1e-12) {
          r.best_total = total;
          r.best_lengths.clear();
          for (int i : chosen) r.best_lengths.push_back(loops[i].first);
        }
      }
      return;
    }
    const int need = k - static_cast<int>(chosen.size());
    for (std::size_t i = from; i + need <= loops.size(); ++i) {
      double bound = total;
      for (int j = 0; j < need; ++j) bound += loops[i + j].first;
      if (bound >= r.best_total - 1e-12) break;  // sorted: every later choice is longer
      chosen.push_back(static_cast<int>(i));
      search(i + 1, total + loops[i].first);
      chosen.pop_back();
    }
  };
  search(0, 0.0);
  return r;
}

void expect_shortest_system(const Mesh& m, int s, int genus, const std::string& what) {
  const GreedyBasisResult g = greedy_basis_cut(m, s);
  expect_disk(m, g.cut, what);
  ASSERT_EQ(g.loop_lengths.size(), static_cast<std::size_t>(2 * genus)) << what;
  EXPECT_EQ(homology_rank(m, g.cut.in_cut), 2 * genus) << what;
  EXPECT_TRUE(std::is_sorted(g.loop_lengths.begin(), g.loop_lengths.end())) << what;
  const BruteForce b = brute_force(m, s, 2 * genus);
  ASSERT_GT(b.systems, 0) << what;
  const double total = std::accumulate(g.loop_lengths.begin(), g.loop_lengths.end(), 0.0);
  EXPECT_NEAR(total, b.best_total, 1e-9) << what;
  // A matroid's greedy basis is also optimal term by term.
  for (int i = 0; i < 2 * genus; ++i) EXPECT_NEAR(g.loop_lengths[i], b.best_lengths[i], 1e-9) << what << " loop " << i;
  // The tree-cotree cut's loops are a system too, never shorter.
  const TreeCotreeResult tc = tree_cotree_cut(m, s);
  const auto d = test::graph_distance(m, s);
  double tc_total = 0;
  for (int e : tc.loop_edges) {
    const auto h = m.halfedge_handle(m.edge_handle(e), 0);
    tc_total += d[m.from_vertex_handle(h).idx()] + m.calc_edge_length(h) + d[m.to_vertex_handle(h).idx()];
  }
  EXPECT_GE(tc_total, b.best_total - 1e-9) << what;
}

TEST(GreedyBasis, TorusIsTheShortestSystemByBruteForce) {
  const Mesh t = make_torus({8, 5, 1.0, 0.45});
  for (int s : {0, 2, 17}) expect_shortest_system(t, s, 1, "torus source " + std::to_string(s));
  const Mesh sliver = make_sliver_torus({4, 4, 1.0, 0.4, 0.3, 3});
  for (int s : {0, 9}) expect_shortest_system(sliver, s, 1, "sliver torus source " + std::to_string(s));
}

TEST(GreedyBasis, GenusTwoIsTheShortestSystemByBruteForce) {
  const Mesh m = two_tori();
  ASSERT_EQ(m.n_vertices(), 24u);
  for (int s : {0, 7, 20}) expect_shortest_system(m, s, 2, "two tori source " + std::to_string(s));
}

TEST(GreedyBasis, LoopLengthsAreTreePathsPlusTheEdge) {
  const Mesh t = make_torus();
  const int s = 40;
  const GreedyBasisResult g = greedy_basis_cut(t, s);
  ASSERT_EQ(g.loop_edges.size(), 2u);
  const auto d = test::graph_distance(t, s);
  for (std::size_t i = 0; i < g.loop_edges.size(); ++i) {
    // Walk both ends up the tree to v_s, summing edge lengths.
    const auto h = t.halfedge_handle(t.edge_handle(g.loop_edges[i]), 0);
    double len = t.calc_edge_length(h);
    for (int v : {t.from_vertex_handle(h).idx(), t.to_vertex_handle(h).idx()}) {
      EXPECT_NEAR(g.vertex_distance[v], d[v], 1e-12);
      while (v != s) {
        const auto eh = t.edge_handle(g.parent_edge[v]);
        len += t.calc_edge_length(eh);
        const auto hh = t.halfedge_handle(eh, 0);
        v = t.from_vertex_handle(hh).idx() == v ? t.to_vertex_handle(hh).idx() : t.from_vertex_handle(hh).idx();
      }
    }
    EXPECT_NEAR(len, g.loop_lengths[i], 1e-9);
    EXPECT_TRUE(g.cut.in_cut[g.loop_edges[i]]);
  }
}

TEST(GreedyBasis, ExactDistancesGiveTheLoopsOfThatField) {
  const Mesh t = make_torus({32, 16, 1.0, 0.4});
  const int s = 5;
  const GeodesicField field = compute_exact_geodesic(t, s);
  GreedyBasisOptions o;
  o.field = &field;
  const GreedyBasisResult g = greedy_basis_cut(t, s, o);
  expect_disk(t, g.cut, "exact");
  ASSERT_EQ(g.loop_lengths.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto h = t.halfedge_handle(t.edge_handle(g.loop_edges[i]), 0);
    EXPECT_NEAR(g.loop_lengths[i],
                field.vertex_distance[t.from_vertex_handle(h).idx()] + t.calc_edge_length(h) +
                    field.vertex_distance[t.to_vertex_handle(h).idx()],
                1e-12);
  }
  // Exact distances are shorter than graph distances, so are the loops.
  const GreedyBasisResult graph = greedy_basis_cut(t, s);
  EXPECT_LT(g.loop_lengths[0], graph.loop_lengths[0]);
  EXPECT_EQ(homology_rank(t, g.cut.in_cut), 2);
}

// fuzz_pipeline (CI, stop 20): a vertex w at the source's distance (coincident with it through
// zero-area triangles) but of smaller index came before the source in the tree's order, so it had
// no preceding neighbour; its neighbours hung from it, and then it was hung from one of them: a
// cycle, with one tree edge too few, which overran greedy_basis_cut's candidate array (ASan). Here
// the field is edited into that shape: w far from the source gets the source's distance and every
// path from its neighbours is said to reach it first, while its own path reaches a neighbour.
TEST(GreedyBasis, AVertexWithoutAPrecedingNeighbourJoinsTheTreeWithoutACycle) {
  const Mesh t = make_torus({16, 8, 1.0, 0.4});
  const int s = 70, w = 3;
  GeodesicField field = compute_exact_geodesic(t, s);
  std::vector<VertexArrival> arrivals = geodesic_vertex_arrivals(t, field);
  field.vertex_distance[w] = 0;
  const auto neighbours = t.vv_range(t.vertex_handle(w));
  ASSERT_NE(neighbours.begin(), neighbours.end());
  for (auto u : neighbours) arrivals[u.idx()] = VertexArrival{w, -1, -1, 0};
  arrivals[w] = VertexArrival{(*neighbours.begin()).idx(), -1, -1, 0};

  SourceTreeOptions to;
  to.kind = SourceTreeKind::ExactField;
  to.field = &field;
  to.arrivals = &arrivals;
  const SourceTree tree = build_source_tree(t, s, to);
  const int nv = static_cast<int>(t.n_vertices());
  int tree_edges = 0;
  for (uint8_t in : tree.in_tree) tree_edges += in;
  EXPECT_EQ(tree_edges, nv - 1);
  for (int v = 0; v < nv; ++v) {  // every vertex's parents lead to the source
    int x = v, steps = 0;
    while (x != s && steps++ <= nv) {
      ASSERT_GE(tree.parent_edge[x], 0) << "vertex " << x;
      const auto h = t.halfedge_handle(t.edge_handle(tree.parent_edge[x]), 0);
      x = t.from_vertex_handle(h).idx() == x ? t.to_vertex_handle(h).idx() : t.from_vertex_handle(h).idx();
    }
    EXPECT_EQ(x, s) << "the parents of vertex " << v << " form a cycle";
  }

  GreedyBasisOptions o;
  o.field = &field;
  o.arrivals = &arrivals;
  const GreedyBasisResult g = greedy_basis_cut(t, s, o);
  expect_disk(t, g.cut, "edited field");
  EXPECT_EQ(g.loop_lengths.size(), 2u);
}

TEST(GreedyBasis, BoundaryAndGenusZero) {
  const Mesh cube = make_cube();
  const GreedyBasisResult c = greedy_basis_cut(cube, 0);
  EXPECT_TRUE(c.loop_edges.empty());
  EXPECT_EQ(c.cut.edge_count(), 2u);
  expect_disk(cube, c.cut, "cube");
  GridOptions go;
  go.nx = 6, go.ny = 4;
  const Mesh grid = make_grid(go);
  const GreedyBasisResult g = greedy_basis_cut(grid, 17);
  expect_disk(grid, g.cut, "grid");
  for (auto e : grid.edges())
    if (grid.is_boundary(e)) {
      EXPECT_TRUE(g.cut.in_cut[e.idx()]);
    }
}

}  // namespace
}  // namespace hcut
