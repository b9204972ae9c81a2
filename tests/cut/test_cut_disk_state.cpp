// The local disk test of a path replacement (cut_disk_state.h) against the whole-mesh test: random
// replacement paths on a torus, some homotopic to the old path (kept), some not
// (refused); every decision is cross-checked.
#include <gtest/gtest.h>

#include <cstdio>
#include <queue>
#include <random>

#include "cut/detail/cut_disk_state.h"
#include "cut/cut_open.h"
#include "mesh/mesh_connectivity.h"
#include "cut_test_util.h"
#include "mesh/shapes.h"

namespace hcut {
namespace {

// A path from s to t over edges that are uncut or in `own`, through no vertex of another cut edge
// (s and t excepted): Dijkstra with random positive edge weights.
std::vector<int> random_path(const MeshConnectivity& a, const std::vector<uint8_t>& cut,
                             const std::vector<uint8_t>& own, int s, int t, std::mt19937& rng) {
  std::uniform_real_distribution<double> weight(0.01, 1.0);
  std::vector<double> w(a.n_edges);
  for (double& x : w) x = weight(rng);
  auto vertex_ok = [&](int v) {
    if (v == s || v == t) return true;
    for (int k = a.vertex_begin[v]; k < a.vertex_begin[v + 1]; ++k)
      if (cut[a.vertex_edges[k]] && !own[a.vertex_edges[k]]) return false;
    return true;
  };
  std::vector<double> dist(a.n_vertices, 1e300);
  std::vector<int> pred(a.n_vertices, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  dist[s] = 0;
  heap.push({0, s});
  while (!heap.empty()) {
    const auto [d, v] = heap.top();
    heap.pop();
    if (d > dist[v] || v == t) continue;
    if (v != s && !vertex_ok(v)) continue;
    for (int k = a.vertex_begin[v]; k < a.vertex_begin[v + 1]; ++k) {
      const int e = a.vertex_edges[k];
      if ((cut[e] && !own[e]) || a.is_boundary_edge(e)) continue;
      const int u = a.other_vertex(e, v);
      if (d + w[e] < dist[u]) dist[u] = d + w[e], pred[u] = e, heap.push({dist[u], u});
    }
  }
  std::vector<int> path;
  if (pred[t] < 0) return path;
  for (int v = t; v != s; v = a.other_vertex(pred[v], v)) path.push_back(pred[v]);
  return path;
}

// Replaces the half of the loop `loop` (cut edges from its first vertex back to it) starting at its
// first vertex by random paths, many times, with the cross-check on.
void exercise(const Mesh& mesh, CutGraph cut, const std::vector<int>& loop_vertices, int& kept, int& refused) {
  const MeshConnectivity a = build_mesh_connectivity(mesh);
  detail::CutDiskState state(a, cut.in_cut);
  ASSERT_TRUE(state.opens_to_disk_whole());
  state.cross_check = true;
  std::mt19937 rng(7);
  const int s = loop_vertices.front(), t = loop_vertices[loop_vertices.size() / 2];
  std::vector<int> old_path;
  for (std::size_t i = 0; i + 1 <= loop_vertices.size() / 2; ++i)
    old_path.push_back(test::edge_of(mesh, loop_vertices[i], loop_vertices[i + 1]));
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<uint8_t> own(a.n_edges, 0);
    for (int e : old_path) own[e] = 1;
    const std::vector<int> path = random_path(a, state.in_cut(), own, s, t, rng);
    if (path.empty()) continue;
    bool ok = false;
    ASSERT_NO_THROW(ok = state.replace(old_path, path));
    if (ok) {
      ++kept;
      EXPECT_TRUE(check_cut_opens_to_disk(mesh, state.in_cut()).is_disk());
      old_path = path;
    } else {
      ++refused;
    }
  }
}

TEST(CutDiskState, LocalTestAgreesWithWholeMeshTestOnATorus) {
  TorusOptions o;
  o.n = 16, o.m = 8;
  const Mesh t = make_torus(o);
  CutGraph cut;
  cut.in_cut.assign(t.n_edges(), 0);
  std::vector<int> equator;
  for (int j = 0; j < o.m; ++j) cut.in_cut[test::edge_of(t, j, (j + 1) % o.m)] = 1;  // meridian
  for (int i = 0; i <= o.n; ++i) equator.push_back((i % o.n) * o.m);
  for (int i = 0; i < o.n; ++i) cut.in_cut[test::edge_of(t, i * o.m, ((i + 1) % o.n) * o.m)] = 1;
  int kept = 0, refused = 0;
  exercise(t, cut, equator, kept, refused);
  // Both outcomes must occur, or the cross-check has shown nothing.
  EXPECT_GT(kept, 10);
  EXPECT_GT(refused, 10);
  std::printf("kept %d, refused %d\n", kept, refused);
}

}  // namespace
}  // namespace hcut
