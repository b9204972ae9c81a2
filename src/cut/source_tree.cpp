#include "cut/source_tree.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "cut/mesh_arrays.h"
#include "geodesic/vertex_arrival.h"
#include "mesh/errors.h"

namespace hcut {
namespace {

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
  // Lazy deletion: a vertex may wait several times, the stale entries are skipped. Entries pop in
  // (distance, vertex) order, so on equal distances the smaller vertex is settled first.
  using Entry = std::pair<double, int>;
  std::vector<Entry> heap;
  heap.reserve(a.n_vertices);
  std::vector<uint8_t> settled(a.n_vertices, 0);
  t.distance[t.root] = 0;
  heap.push_back({0.0, t.root});
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), std::greater<Entry>());
    const auto [dv, v] = heap.back();
    heap.pop_back();
    if (settled[v]) continue;
    settled[v] = 1;
    for (int k = a.vertex_begin[v]; k < a.vertex_begin[v + 1]; ++k) {
      const int e = a.vertex_edges[k], w = a.other_vertex(e, v);
      const double nd = dv + len[e];
      // Equal lengths: keep the parent found first (smaller distance, then smaller vertex index).
      if (nd < t.distance[w]) {
        t.distance[w] = nd;
        t.parent_edge[w] = e;
        heap.push_back({nd, w});
        std::push_heap(heap.begin(), heap.end(), std::greater<Entry>());
      }
    }
  }
}

void field_predecessors(const Mesh& mesh, const detail::MeshArrays& a, const std::vector<double>& len,
                        const GeodesicField& field, SourceTree& t) {
  const std::vector<double>& d = field.vertex_distance;
  const std::vector<VertexArrival> arrival = geodesic_vertex_arrivals(mesh, field);
  auto precedes = [&](int u, int v) { return d[u] < d[v] || (d[u] == d[v] && u < v); };
  // The edge from v to its neighbour u (-1 if they are not neighbours).
  auto edge_to = [&](int v, int u) {
    for (int k = a.vertex_begin[v]; k < a.vertex_begin[v + 1]; ++k)
      if (a.other_vertex(a.vertex_edges[k], v) == u) return a.vertex_edges[k];
    return -1;
  };
  // The path's first step snapped to a neighbour: the preferred parent, then the other.
  auto snapped = [&](int v) -> std::pair<int, int> {
    const VertexArrival& r = arrival[v];
    if (r.vertex >= 0) return {r.vertex, -1};
    if (r.edge < 0) return {-1, -1};
    const int p = field.edge_vertex[2 * r.edge], q = field.edge_vertex[2 * r.edge + 1];
    return r.t <= 0.5 ? std::pair{p, q} : std::pair{q, p};
  };
  // Hangs v from the first of u1, u2 that `allowed` accepts and is its neighbour; else, counted
  // as off the path, from the allowed neighbour minimising d(u) + |uv|.
  auto hang = [&](int v, auto allowed) {
    const auto [u1, u2] = snapped(v);
    for (int u : {u1, u2}) {
      if (u < 0 || !allowed(u)) continue;
      const int e = edge_to(v, u);
      if (e >= 0) return void(t.parent_edge[v] = e);
    }
    double best = std::numeric_limits<double>::infinity();
    for (int k = a.vertex_begin[v]; k < a.vertex_begin[v + 1]; ++k) {
      const int e = a.vertex_edges[k], u = a.other_vertex(e, v);
      if (allowed(u) && d[u] + len[e] < best) best = d[u] + len[e], t.parent_edge[v] = e;
    }
    if (t.parent_edge[v] >= 0) ++t.off_path;
  };
  std::vector<int> deferred;
  for (int v = 0; v < a.n_vertices; ++v) {
    t.distance[v] = d[v];
    if (v == t.root) continue;
    hang(v, [&](int u) { return precedes(u, v); });
    if (t.parent_edge[v] < 0) deferred.push_back(v);
  }
  // Vertices with no preceding neighbour: the tree grows into them from its neighbours.
  while (!deferred.empty()) {
    std::size_t kept = 0;
    bool grew = false;
    for (int v : deferred) {
      hang(v, [&](int u) { return u == t.root || t.parent_edge[u] >= 0; });
      if (t.parent_edge[v] >= 0) grew = true;
      else deferred[kept++] = v;
    }
    deferred.resize(kept);
    if (!grew) break;  // the rest is not connected to the source (reported by the caller)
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

SourceTree build_source_tree(const Mesh& mesh, const MeshArrays& a, const std::vector<double>& len, int source,
                             const SourceTreeOptions& o) {
  const int nv = a.n_vertices;
  if (source < 0 || source >= nv)
    throw InputError("cut: source vertex " + std::to_string(source) + " out of range [0, " + std::to_string(nv) +
                     ")");
  if (o.kind == SourceTreeKind::ExactField) {
    const GeodesicField* f = o.field;
    if (!f || f->vertex_distance.size() != static_cast<std::size_t>(nv) || f->n_edges() != std::size_t(a.n_edges))
      throw std::invalid_argument("build_source_tree: ExactField needs a geodesic field of this mesh");
    if (f->source != source)
      throw std::invalid_argument("build_source_tree: the geodesic field is from vertex " + std::to_string(f->source) +
                                  ", not from the source " + std::to_string(source));
    for (int v = 0; v < nv; ++v)
      if (!std::isfinite(f->vertex_distance[v]))
        throw std::invalid_argument("build_source_tree: the field's distance of vertex " + std::to_string(v) +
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
    case SourceTreeKind::ExactField: field_predecessors(mesh, a, len, *o.field, t); break;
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
  return detail::build_source_tree(mesh, a, detail::edge_lengths(mesh, a), source, o);
}

}  // namespace hcut
