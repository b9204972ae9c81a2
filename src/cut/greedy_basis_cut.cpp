#include "cut/greedy_basis_cut.h"

#include <algorithm>
#include <cstdint>

#include "cut/detail/cotree_cut.h"
#include "mesh/mesh_connectivity.h"
#include "cut/source_tree.h"
#include "mesh/detail/union_find.h"

namespace hcut {
namespace {

// The edges by decreasing loop length, ties by increasing edge index (`edges` comes in increasing
// index): a counting sort into as many buckets as edges over the range of lengths, then each
// bucket sorted. The bucket index is a monotone function of the length, so the order is exact.
void sort_by_decreasing_length(std::vector<int>& edges, const std::vector<double>& length) {
  const std::size_t n = edges.size();
  if (n < 2) return;
  double lo = length[edges[0]], hi = lo;
  for (int e : edges) lo = std::min(lo, length[e]), hi = std::max(hi, length[e]);
  auto by_length = [&](int x, int y) { return length[x] > length[y]; };
  if (!(hi > lo)) return;
  const double scale = static_cast<double>(n) / (hi - lo);
  std::vector<uint32_t> bucket(n), start(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    bucket[i] = static_cast<uint32_t>(std::min<double>(static_cast<double>(n - 1), (hi - length[edges[i]]) * scale));
    ++start[bucket[i] + 1];
  }
  for (std::size_t b = 0; b < n; ++b) start[b + 1] += start[b];
  std::vector<int> sorted(n);
  for (std::size_t i = 0; i < n; ++i) sorted[start[bucket[i]]++] = edges[i];  // stable
  for (std::size_t b = 0, from = 0; b < n; from = start[b++]) {
    if (start[b] - from < 2) continue;
    const auto first = sorted.begin() + static_cast<std::ptrdiff_t>(from);
    const auto last = sorted.begin() + static_cast<std::ptrdiff_t>(start[b]);
    if (last - first <= 16) {
      for (auto it = first + 1; it != last; ++it)  // insertion sort, stable
        for (auto j = it; j != first && by_length(*j, *(j - 1)); --j) std::iter_swap(j, j - 1);
    } else {
      std::stable_sort(first, last, by_length);
    }
  }
  edges.swap(sorted);
}

}  // namespace

GreedyBasisResult greedy_basis_cut(const Mesh& mesh, int source, const GreedyBasisOptions& o) {
  return greedy_basis_cut(mesh, build_mesh_connectivity(mesh), source, o);
}

GreedyBasisResult greedy_basis_cut(const Mesh& mesh, const MeshConnectivity& a, int source,
                                   const GreedyBasisOptions& o) {
  SourceTreeOptions to;
  to.kind = o.field ? SourceTreeKind::ExactField : SourceTreeKind::GraphDistance;
  to.field = o.field;
  to.arrivals = o.arrivals;
  const std::vector<double>& len = a.edge_length;
  SourceTree tree = build_source_tree(mesh, a, source, to);

  // Loop length of every interior edge not in T.
  std::vector<double> loop_length(a.n_edges, 0);
  std::vector<int> candidates;
  candidates.reserve(a.n_edges - a.n_vertices + 1);
  for (int e = 0; e < a.n_edges; ++e) {
    if (tree.in_tree[e] || a.is_boundary_edge(e)) continue;
    loop_length[e] = tree.distance[a.edge_vertex[2 * e]] + len[e] + tree.distance[a.edge_vertex[2 * e + 1]];
    candidates.push_back(e);
  }
  // Kruskal, longest loops first (ties: smaller edge index): the dual tree keeps the long loops
  // off the cut, so the edges left over close the shortest independent loops (the matroid greedy).
  sort_by_decreasing_length(candidates, loop_length);
  std::vector<uint8_t> dual(a.n_edges, 0);
  UnionFind faces(a.n_faces);
  int joined = 0;
  for (const int e : candidates) {
    if (!faces.unite(a.edge_face[2 * e], a.edge_face[2 * e + 1])) continue;
    dual[e] = 1;
    if (++joined + 1 == a.n_faces) break;  // a spanning tree: the remaining edges are all loops
  }

  detail::CotreeCut c = detail::cut_from_cotree(a, tree, std::move(dual));
  GreedyBasisResult r;
  r.cut = std::move(c.cut);
  r.loop_edges = std::move(c.loop_edges);
  std::stable_sort(r.loop_edges.begin(), r.loop_edges.end(),
                   [&](int x, int y) { return loop_length[x] < loop_length[y]; });
  for (int e : r.loop_edges) r.loop_lengths.push_back(loop_length[e]);
  r.vertex_distance = std::move(tree.distance);
  r.parent_edge = std::move(tree.parent_edge);
  return r;
}

}  // namespace hcut
