#include "cut/greedy_basis_cut.h"

#include <algorithm>
#include <cstdint>
#include <limits>

#include "cut/detail/cotree_cut.h"
#include "mesh/mesh_connectivity.h"
#include "cut/source_tree.h"
#include "mesh/detail/union_find.h"

namespace hcut {
namespace {

// An interior edge not in T and the length of the loop it closes.
struct LoopCandidate {
  double length;
  int edge;
};

// The interior edges not in T with their loop lengths, in increasing index, and bounds lo <= hi of
// those lengths.
struct Candidates {
  std::vector<LoopCandidate> c;
  double lo, hi;
};
Candidates loop_candidates(const MeshConnectivity& a, const SourceTree& tree) {
  // Every edge is written to the next slot, which only a candidate keeps: no branch on the tree's
  // flags. The slots: one per edge not in T (n_edges less one per vertex with a parent), and one
  // for the last edge.
  int tree_edges = 0;
  for (uint8_t in : tree.in_tree) tree_edges += in;
  Candidates r;
  r.c.resize(static_cast<std::size_t>(a.n_edges - tree_edges + 1));
  std::size_t n = 0;
  const uint8_t* in_tree = tree.in_tree.data();
  const int *edge_vertex = a.edge_vertex.data(), *edge_face = a.edge_face.data();
  const double *d = tree.distance.data(), *length = a.edge_length.data();
  LoopCandidate* slot = r.c.data();
  const bool closed = tree.closed;
  for (int e = 0; e < a.n_edges; ++e) {
    const double l = d[edge_vertex[2 * e]] + length[e] + d[edge_vertex[2 * e + 1]];
    slot[n] = {l, e};
    const bool interior = closed || (edge_face[2 * e] >= 0 && edge_face[2 * e + 1] >= 0);
    n += (in_tree[e] == 0) & interior;
  }
  r.c.resize(n);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const LoopCandidate& c : r.c) lo = std::min(lo, c.length), hi = std::max(hi, c.length);
  r.lo = lo, r.hi = hi;
  return r;
}

// The candidates by decreasing length, ties by increasing edge index (`c` comes in increasing
// index; lo and hi bound the lengths): a stable counting sort into as many buckets as candidates
// over the range of lengths, then each bucket sorted. The bucket index is a monotone function of
// the length, so the order is exact. When no bucket holds more than a few candidates, one stable
// insertion pass over the whole array sorts them all (only candidates of one bucket can be out
// of order), with no branch per bucket.
std::vector<LoopCandidate> sort_by_decreasing_length(std::vector<LoopCandidate> c, double lo, double hi) {
  constexpr uint32_t kSmallBucket = 16;
  const std::size_t n = c.size();
  if (n < 2 || !(hi > lo)) return c;
  const double scale = static_cast<double>(n) / (hi - lo);
  // One buffer: each candidate's bucket, then the buckets' starts.
  std::vector<uint32_t> buffer(2 * n + 1, 0);
  uint32_t *bucket = buffer.data(), *start = buffer.data() + n;
  const uint32_t last_bucket = static_cast<uint32_t>(n - 1);
  for (std::size_t i = 0; i < n; ++i) {
    const uint32_t b = static_cast<uint32_t>((hi - c[i].length) * scale);
    bucket[i] = b < last_bucket ? b : last_bucket;
    ++start[bucket[i] + 1];
  }
  uint32_t largest = 0;
  for (std::size_t b = 0; b < n; ++b) largest = std::max(largest, start[b + 1]), start[b + 1] += start[b];
  std::vector<LoopCandidate> sorted(n);
  for (std::size_t i = 0; i < n; ++i) sorted[start[bucket[i]]++] = c[i];  // stable
  auto longer = [](const LoopCandidate& x, const LoopCandidate& y) { return x.length > y.length; };
  auto insertion_sort = [&](auto first, auto last) {  // stable
    for (auto it = first + 1; it < last; ++it) {
      if (!longer(*it, *(it - 1))) continue;
      const LoopCandidate x = *it;
      auto j = it;
      do *j = *(j - 1), --j;
      while (j != first && longer(x, *(j - 1)));
      *j = x;
    }
  };
  if (largest <= kSmallBucket) {
    insertion_sort(sorted.begin(), sorted.end());
    return sorted;
  }
  for (std::size_t b = 0, from = 0; b < n; from = start[b++]) {
    if (start[b] - from < 2) continue;
    const auto first = sorted.begin() + static_cast<std::ptrdiff_t>(from);
    const auto last = sorted.begin() + static_cast<std::ptrdiff_t>(start[b]);
    if (last - first <= kSmallBucket)
      insertion_sort(first, last);
    else
      std::stable_sort(first, last, longer);
  }
  return sorted;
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
  auto loop_length = [&](int e) {
    return tree.distance[a.edge_vertex[2 * e]] + len[e] + tree.distance[a.edge_vertex[2 * e + 1]];
  };
  Candidates candidates = loop_candidates(a, tree);
  // Kruskal, longest loops first (ties: smaller edge index): the dual tree keeps the long loops
  // off the cut, so the edges left over close the shortest independent loops (the matroid greedy).
  std::vector<LoopCandidate> sorted = sort_by_decreasing_length(std::move(candidates.c), candidates.lo, candidates.hi);
  std::vector<uint8_t> dual(a.n_edges, 0);
  UnionFind faces(a.n_faces);
  int joined = 0;
  for (const LoopCandidate& c : sorted) {
    const int e = c.edge;
    if (!faces.unite(a.edge_face[2 * e], a.edge_face[2 * e + 1])) continue;
    dual[e] = 1;
    if (++joined + 1 == a.n_faces) break;  // a spanning tree: the remaining edges are all loops
  }

  detail::CotreeCut c = detail::cut_from_cotree(a, tree, std::move(dual), joined);
  GreedyBasisResult r;
  r.cut = std::move(c.cut);
  r.loop_edges = std::move(c.loop_edges);
  // By increasing length, ties in increasing index: an insertion sort (stable; 2g edges, few).
  std::vector<int>& loops = r.loop_edges;
  r.loop_lengths.reserve(loops.size());
  for (int e : loops) r.loop_lengths.push_back(loop_length(e));
  for (std::size_t i = 1; i < loops.size(); ++i)
    for (std::size_t j = i; j > 0 && r.loop_lengths[j] < r.loop_lengths[j - 1]; --j)
      std::swap(loops[j], loops[j - 1]), std::swap(r.loop_lengths[j], r.loop_lengths[j - 1]);
  r.vertex_distance = std::move(tree.distance);
  r.parent_edge = std::move(tree.parent_edge);
  return r;
}

}  // namespace hcut
