#include "cut/greedy_basis_cut.h"

#include <algorithm>
#include <bit>
#include <cstdint>

#include "cut/cotree_cut.h"
#include "mesh/mesh_connectivity.h"
#include "cut/source_tree.h"
#include "mesh/union_find.h"

namespace hcut {
namespace {

// Stable sort of (key, value) pairs by key: least-significant-digit radix sort, a byte per pass
// (passes where every key has the same byte are skipped); a comparison sort for few items.
void radix_sort(std::vector<std::pair<uint64_t, int>>& items) {
  if (items.size() < 1024) {
    std::stable_sort(items.begin(), items.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    return;
  }
  std::vector<std::pair<uint64_t, int>> buffer(items.size());
  for (int shift = 0; shift < 64; shift += 8) {
    std::size_t count[257] = {};
    for (const auto& it : items) ++count[((it.first >> shift) & 0xff) + 1];
    if (std::find(count + 1, count + 257, items.size()) != count + 257) continue;
    for (int b = 0; b < 256; ++b) count[b + 1] += count[b];
    for (const auto& it : items) buffer[count[(it.first >> shift) & 0xff]++] = it;
    items.swap(buffer);
  }
}

}  // namespace

GreedyBasisResult greedy_basis_cut(const Mesh& mesh, int source, const GreedyBasisOptions& o) {
  SourceTreeOptions to;
  to.kind = o.field ? SourceTreeKind::ExactField : SourceTreeKind::GraphDistance;
  to.field = o.field;
  const auto a = detail::build_mesh_arrays(mesh);
  const std::vector<double> len = detail::edge_lengths(mesh, a);
  SourceTree tree = detail::build_source_tree(mesh, a, len, source, to);

  // Loop length of every interior edge not in T. Lengths are finite and >= 0, so their bit patterns
  // sort as the numbers do; the complement puts the longest loop first, and the stable sort of the
  // edges (pushed in increasing index) breaks ties by smaller edge index.
  std::vector<double> loop_length(a.n_edges, 0);
  std::vector<std::pair<uint64_t, int>> candidates;
  candidates.reserve(a.n_edges - a.n_vertices + 1);
  for (int e = 0; e < a.n_edges; ++e) {
    if (tree.in_tree[e] || a.is_boundary_edge(e)) continue;
    loop_length[e] = tree.distance[a.edge_vertex[2 * e]] + len[e] + tree.distance[a.edge_vertex[2 * e + 1]];
    candidates.push_back({~std::bit_cast<uint64_t>(loop_length[e]), e});
  }
  // Kruskal, longest loops first: the dual tree keeps the long loops off the cut, so the edges
  // left over close the shortest independent loops (the matroid greedy).
  radix_sort(candidates);
  std::vector<uint8_t> dual(a.n_edges, 0);
  UnionFind faces(a.n_faces);
  int joined = 0;
  for (const auto& [key, e] : candidates) {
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
