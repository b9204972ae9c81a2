// One step of cut augmentation (augment_cut.h): the branch to a vertex off the cut.
#include <gtest/gtest.h>

#include <limits>
#include <queue>

#include "cut/augment_cut.h"
#include "cut/cut_open.h"
#include "cut_test_util.h"
#include "mesh/shapes.h"

namespace hcut {
namespace {

using test::edge_of;

using test::torus_grid_loops;

TEST(AugmentCut, AddsTheShortestPathFromTheVertexToTheCutAndKeepsADisk) {
  TorusOptions o;
  o.n = 16, o.m = 10;
  const Mesh t = make_torus(o);
  const CutGraph cut = torus_grid_loops(t, o.n, o.m);
  std::vector<char> on_cut(t.n_vertices(), 0);
  for (int e : cut.edges()) {
    const auto h = t.halfedge_handle(t.edge_handle(e), 0);
    on_cut[t.from_vertex_handle(h).idx()] = on_cut[t.to_vertex_handle(h).idx()] = 1;
  }
  // Brute-force distance to the cut (Dijkstra from all cut vertices).
  std::vector<double> d(t.n_vertices(), std::numeric_limits<double>::infinity());
  std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>, std::greater<>> q;
  for (int v = 0; v < static_cast<int>(t.n_vertices()); ++v)
    if (on_cut[v]) d[v] = 0, q.push({0, v});
  while (!q.empty()) {
    const auto [dv, v] = q.top();
    q.pop();
    if (dv > d[v]) continue;
    for (auto h : t.voh_range(t.vertex_handle(v))) {
      const int w = t.to_vertex_handle(h).idx();
      if (dv + t.calc_edge_length(h) < d[w]) d[w] = dv + t.calc_edge_length(h), q.push({d[w], w});
    }
  }
  for (int target : {5 * o.m + 5, 8 * o.m + 3, 1 * o.m + 1}) {
    ASSERT_FALSE(on_cut[target]);
    AugmentCutOptions ao;
    ao.vertex = target;
    const AugmentCutResult r = augment_cut(t, cut, ao);
    ASSERT_GE(r.path.size(), 2u);
    EXPECT_EQ(r.path.back(), target);
    EXPECT_TRUE(on_cut[r.path.front()]);
    for (std::size_t k = 1; k < r.path.size(); ++k)
      EXPECT_FALSE(on_cut[r.path[k]]) << "meets the cut only at its start";
    EXPECT_NEAR(r.path_length, d[target], 1e-12);
    double length = 0;
    for (std::size_t k = 0; k + 1 < r.path.size(); ++k) {
      const int e = edge_of(t, r.path[k], r.path[k + 1]);
      EXPECT_TRUE(r.cut.in_cut[e]);
      EXPECT_FALSE(cut.in_cut[e]);
      length += t.calc_edge_length(t.edge_handle(e));
    }
    EXPECT_NEAR(length, r.path_length, 1e-12);
    EXPECT_EQ(r.cut.edge_count(), cut.edge_count() + r.path.size() - 1);
    EXPECT_TRUE(check_cut_opens_to_disk(t, r.cut.in_cut).is_disk());
    EXPECT_TRUE(check_disk(cut_open(t, r.cut).mesh).is_disk());
  }
}

TEST(AugmentCut, RefusesAVertexOnTheCutOrOutOfRangeAndAnEmptyCut) {
  TorusOptions o;
  o.n = 8, o.m = 6;
  const Mesh t = make_torus(o);
  const CutGraph cut = torus_grid_loops(t, o.n, o.m);
  AugmentCutOptions ao;
  ao.vertex = 0;
  EXPECT_THROW(augment_cut(t, cut, ao), std::invalid_argument);
  ao.vertex = static_cast<int>(t.n_vertices());
  EXPECT_THROW(augment_cut(t, cut, ao), std::invalid_argument);
  CutGraph empty;
  empty.in_cut.assign(t.n_edges(), 0);
  ao.vertex = 7;
  EXPECT_THROW(augment_cut(t, empty, ao), std::invalid_argument);
}

}  // namespace
}  // namespace hcut
