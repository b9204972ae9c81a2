#include "cut/source_tree.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <tuple>

#include "cut/mesh_arrays.h"
#include "mesh/errors.h"

namespace hcut {
namespace {

// Min-heap entries (key, vertex): smaller key first, then smaller vertex index.
using Entry = std::pair<double, int>;
using MinHeap = std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>>;

void breadth_first(const detail::MeshArrays& a, SourceTree& t) {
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

void dijkstra(const detail::MeshArrays& a, const std::vector<double>& len, SourceTree& t) {
  // Lazy binary heap on a reserved vector: an entry whose key is above the vertex's distance is stale.
  std::vector<Entry> heap;
  heap.reserve(a.n_edges + 1);
  const auto later = std::greater<Entry>();
  t.distance[t.root] = 0;
  heap.push_back({0.0, t.root});
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), later);
    const auto [dv, v] = heap.back();
    heap.pop_back();
    if (dv > t.distance[v]) continue;
    for (int k = a.vertex_begin[v]; k < a.vertex_begin[v + 1]; ++k) {
      const int e = a.vertex_edges[k], w = a.other_vertex(e, v);
      const double nd = dv + len[e];
      // Equal lengths: keep the parent found first (smaller distance, then smaller vertex index).
      if (nd < t.distance[w]) {
        t.distance[w] = nd;
        t.parent_edge[w] = e;
        heap.push_back({nd, w});
        std::push_heap(heap.begin(), heap.end(), later);
      }
    }
  }
}

void snapped(const detail::MeshArrays& a, const std::vector<double>& len, const std::vector<double>& given,
             SourceTree& t) {
  // Prim-like growth keyed by the given distance: a vertex joins when it is the nearest (by the
  // given distance) vertex adjacent to the tree; it hangs from the tree neighbour that gives the
  // shortest snapped path, d(u) + |uv|.
  MinHeap heap;
  std::vector<uint8_t> joined(a.n_vertices, 0), queued(a.n_vertices, 0);
  heap.push({given[t.root], t.root});
  queued[t.root] = 1;
  while (!heap.empty()) {
    const int v = heap.top().second;
    heap.pop();
    if (v != t.root) {
      double best = std::numeric_limits<double>::infinity();
      for (int k = a.vertex_begin[v]; k < a.vertex_begin[v + 1]; ++k) {
        const int e = a.vertex_edges[k], u = a.other_vertex(e, v);
        if (joined[u] && given[u] + len[e] < best) best = given[u] + len[e], t.parent_edge[v] = e;
      }
    }
    joined[v] = 1;
    t.distance[v] = given[v];
    for (int k = a.vertex_begin[v]; k < a.vertex_begin[v + 1]; ++k) {
      const int w = a.other_vertex(a.vertex_edges[k], v);
      if (!queued[w]) queued[w] = 1, heap.push({given[w], w});
    }
  }
}

}  // namespace

namespace detail {

std::vector<double> edge_lengths(const Mesh& mesh, const MeshArrays& a) {
  std::vector<double> len(a.n_edges);
  for (int e = 0; e < a.n_edges; ++e)
    len[e] = (mesh.point(OpenMesh::VertexHandle(a.edge_vertex[2 * e])) -
              mesh.point(OpenMesh::VertexHandle(a.edge_vertex[2 * e + 1])))
                 .norm();
  return len;
}

SourceTree build_source_tree(const MeshArrays& a, const std::vector<double>& len, int source,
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
  const auto a = detail::build_mesh_arrays(mesh);
  return detail::build_source_tree(a, detail::edge_lengths(mesh, a), source, o);
}

}  // namespace hcut
