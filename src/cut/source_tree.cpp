#include "cut/source_tree.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>

#include "mesh/mesh_connectivity.h"
#include "mesh/errors.h"

namespace hcut {
namespace {

// Binary min-heap of vertices keyed by key[v] (ties: smaller vertex first) with decrease-key, so
// it holds each vertex at most once. The caller lowers key[v] before calling push_or_decrease(v).
class VertexHeap {
 public:
  VertexHeap(int n, const std::vector<double>& key) : key_(key), pos_(n, kOut) { heap_.reserve(n); }
  bool empty() const { return heap_.empty(); }
  bool popped(int v) const { return pos_[v] == kPopped; }
  void push_or_decrease(int v) {
    if (pos_[v] == kOut) {
      pos_[v] = static_cast<int>(heap_.size());
      heap_.push_back(v);
    }
    up(pos_[v]);
  }
  int pop() {
    const int top = heap_[0], last = heap_.back();
    heap_.pop_back();
    pos_[top] = kPopped;
    if (!heap_.empty()) {
      heap_[0] = last;
      pos_[last] = 0;
      down(0);
    }
    return top;
  }

 private:
  static constexpr int kOut = -1, kPopped = -2;
  bool before(int a, int b) const { return key_[a] < key_[b] || (key_[a] == key_[b] && a < b); }
  void place(int i, int v) { heap_[i] = v, pos_[v] = i; }
  void up(int i) {
    const int v = heap_[i];
    while (i > 0) {
      const int p = (i - 1) / 2;
      if (!before(v, heap_[p])) break;
      place(i, heap_[p]);
      i = p;
    }
    place(i, v);
  }
  void down(int i) {
    const int v = heap_[i], n = static_cast<int>(heap_.size());
    for (;;) {
      int c = 2 * i + 1;
      if (c >= n) break;
      if (c + 1 < n && before(heap_[c + 1], heap_[c])) ++c;
      if (!before(heap_[c], v)) break;
      place(i, heap_[c]);
      i = c;
    }
    place(i, v);
  }
  const std::vector<double>& key_;
  std::vector<int> heap_, pos_;
};

void breadth_first(const MeshConnectivity& a, SourceTree& t) {
  std::vector<int> queue{t.root};
  t.distance[t.root] = 0;
  for (std::size_t i = 0; i < queue.size(); ++i) {
    const int v = queue[i];
    for (int k = a.vertex_begin[v]; k < a.vertex_begin[v + 1]; ++k) {
      const int e = a.vertex_edges[k], w = a.other_vertex(e, v);
      if (w == t.root || t.parent_edge[w] >= 0) continue;
      t.parent_edge[w] = e;
      t.distance[w] = t.distance[v] + 1;
      queue.push_back(w);
    }
  }
}

void dijkstra(const MeshConnectivity& a, const std::vector<double>& len, SourceTree& t) {
  VertexHeap heap(a.n_vertices, t.distance);
  t.distance[t.root] = 0;
  heap.push_or_decrease(t.root);
  while (!heap.empty()) {
    const int v = heap.pop();
    const double dv = t.distance[v];
    for (int k = a.vertex_begin[v]; k < a.vertex_begin[v + 1]; ++k) {
      const int e = a.vertex_edges[k], w = a.other_vertex(e, v);
      if (heap.popped(w)) continue;
      const double nd = dv + len[e];
      // Equal lengths: keep the parent found first (smaller distance, then smaller vertex index).
      if (nd < t.distance[w]) {
        t.distance[w] = nd;
        t.parent_edge[w] = e;
        heap.push_or_decrease(w);
      }
    }
  }
}

void snapped(const MeshConnectivity& a, const std::vector<double>& len, const std::vector<double>& given,
             SourceTree& t) {
  // Prim-like growth keyed by the given distance: a vertex joins when it is the nearest (by the
  // given distance) vertex adjacent to the tree; it hangs from the tree neighbour that gives the
  // shortest snapped path, d(u) + |uv|.
  VertexHeap heap(a.n_vertices, given);
  heap.push_or_decrease(t.root);
  std::vector<uint8_t> queued(a.n_vertices, 0);
  queued[t.root] = 1;
  while (!heap.empty()) {
    const int v = heap.pop();
    if (v != t.root) {
      double best = std::numeric_limits<double>::infinity();
      for (int k = a.vertex_begin[v]; k < a.vertex_begin[v + 1]; ++k) {
        const int e = a.vertex_edges[k], u = a.other_vertex(e, v);
        if (heap.popped(u) && given[u] + len[e] < best) best = given[u] + len[e], t.parent_edge[v] = e;
      }
    }
    t.distance[v] = given[v];
    for (int k = a.vertex_begin[v]; k < a.vertex_begin[v + 1]; ++k) {
      const int w = a.other_vertex(a.vertex_edges[k], v);
      if (!queued[w]) queued[w] = 1, heap.push_or_decrease(w);
    }
  }
}

}  // namespace

namespace detail {

std::vector<double> edge_lengths(const Mesh& mesh, const MeshConnectivity& a) {
  std::vector<double> len(a.n_edges);
  for (int e = 0; e < a.n_edges; ++e)
    len[e] = (mesh.point(OpenMesh::VertexHandle(a.edge_vertex[2 * e])) -
              mesh.point(OpenMesh::VertexHandle(a.edge_vertex[2 * e + 1])))
                 .norm();
  return len;
}

SourceTree build_source_tree(const MeshConnectivity& a, const std::vector<double>& len, int source,
                             const SourceTreeOptions& o) {
  const int nv = a.n_vertices;
  if (source < 0 || source >= nv)
    throw InputError("cut: source vertex " + std::to_string(source) + " out of range [0, " + std::to_string(nv) +
                     ")");
  if (o.kind == SourceTreeKind::GivenDistance) {
    if (!o.vertex_distance || o.vertex_distance->size() != static_cast<std::size_t>(nv))
      throw std::invalid_argument("build_source_tree: GivenDistance needs one distance per vertex");
    for (int v = 0; v < nv; ++v)
      if (!std::isfinite((*o.vertex_distance)[v]))
        throw std::invalid_argument("build_source_tree: the given distance of vertex " + std::to_string(v) +
                                    " is not finite");
  }
  SourceTree t;
  t.root = source;
  t.parent_edge.assign(nv, -1);
  t.distance.assign(nv, std::numeric_limits<double>::infinity());
  t.in_tree.assign(a.n_edges, 0);
  switch (o.kind) {
    case SourceTreeKind::BreadthFirst: breadth_first(a, t); break;
    case SourceTreeKind::GraphDistance: dijkstra(a, len, t); break;
    case SourceTreeKind::GivenDistance: snapped(a, len, *o.vertex_distance, t); break;
  }
  for (int v = 0; v < nv; ++v) {
    if (v == source) continue;
    if (t.parent_edge[v] < 0)
      throw InputError("cut: vertex " + std::to_string(v) + " is not connected to the source vertex " +
                       std::to_string(source));
    t.in_tree[t.parent_edge[v]] = 1;
  }
  return t;
}

}  // namespace detail

SourceTree build_source_tree(const Mesh& mesh, int source, const SourceTreeOptions& o) {
  const int nv = static_cast<int>(mesh.n_vertices());
  if (source < 0 || source >= nv)
    throw InputError("cut: source vertex " + std::to_string(source) + " out of range [0, " + std::to_string(nv) +
                     ")");
  const auto a = build_mesh_connectivity(mesh);
  return detail::build_source_tree(a, detail::edge_lengths(mesh, a), source, o);
}

}  // namespace hcut
