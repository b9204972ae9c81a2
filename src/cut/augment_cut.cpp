#include "cut/augment_cut.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>

namespace hcut {

AugmentCutResult augment_cut(const Mesh& mesh, const CutGraph& cut, const AugmentCutOptions& options) {
  const int nv = static_cast<int>(mesh.n_vertices());
  if (cut.in_cut.size() != mesh.n_edges()) throw std::invalid_argument("augment_cut: one flag per edge expected");
  if (options.vertex < 0 || options.vertex >= nv)
    throw std::invalid_argument("augment_cut: vertex " + std::to_string(options.vertex) + " out of range");
  std::vector<char> on_cut(nv, 0);
  for (auto e : mesh.edges()) {
    if (!cut.in_cut[e.idx()]) continue;
    const auto h = mesh.halfedge_handle(e, 0);
    on_cut[mesh.from_vertex_handle(h).idx()] = on_cut[mesh.to_vertex_handle(h).idx()] = 1;
  }
  if (std::find(on_cut.begin(), on_cut.end(), 1) == on_cut.end())
    throw std::invalid_argument("augment_cut: the cut has no edge");
  if (on_cut[options.vertex])
    throw std::invalid_argument("augment_cut: vertex " + std::to_string(options.vertex) + " is on the cut");

  // Dijkstra from every cut vertex at once; a cut vertex is never entered through an edge, so the
  // path back from the target meets the cut only where it ends.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(nv, kInf);
  std::vector<int> parent_halfedge(nv, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (int v = 0; v < nv; ++v)
    if (on_cut[v]) dist[v] = 0, queue.push({0.0, v});
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > dist[v]) continue;
    if (v == options.vertex) break;
    for (auto h : mesh.voh_range(mesh.vertex_handle(v))) {
      const int w = mesh.to_vertex_handle(h).idx();
      const double nd = d + mesh.calc_edge_length(h);
      if (nd < dist[w]) {
        dist[w] = nd;
        parent_halfedge[w] = h.idx();
        queue.push({nd, w});
      }
    }
  }
  if (!(dist[options.vertex] < kInf))
    throw std::invalid_argument("augment_cut: vertex " + std::to_string(options.vertex) + " cannot reach the cut");

  AugmentCutResult r;
  r.cut = cut;
  r.path_length = dist[options.vertex];
  for (int v = options.vertex; parent_halfedge[v] >= 0;) {
    r.path.push_back(v);
    const auto h = mesh.halfedge_handle(parent_halfedge[v]);
    r.cut.in_cut[mesh.edge_handle(h).idx()] = 1;
    v = mesh.from_vertex_handle(h).idx();
    if (parent_halfedge[v] < 0) r.path.push_back(v);
  }
  std::reverse(r.path.begin(), r.path.end());
  return r;
}

}  // namespace hcut
