// Dijkstra along the mesh's edges (edge-graph distance from one vertex): a stand-in field for tests
// of the peeling and shortening mechanics, and the upper bound the exact geodesic must not exceed.
#pragma once

#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include "mesh/mesh.h"

namespace hcut::test_support {

inline std::vector<double> graph_distance(const Mesh& mesh, int source) {
  std::vector<double> d(mesh.n_vertices(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  d[source] = 0;
  heap.push({0, source});
  while (!heap.empty()) {
    auto [dv, v] = heap.top();
    heap.pop();
    if (dv > d[v]) continue;
    for (auto heh : mesh.voh_range(mesh.vertex_handle(v))) {
      const int w = mesh.to_vertex_handle(heh).idx();
      const double nd = dv + mesh.calc_edge_length(heh);
      if (nd < d[w]) d[w] = nd, heap.push({nd, w});
    }
  }
  return d;
}

}  // namespace hcut::test_support
