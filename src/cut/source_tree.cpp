#include "cut/source_tree.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "cut/detail/vertex_heap.h"
#include "mesh/mesh_connectivity.h"
#include "geodesic/vertex_arrival.h"
#include "mesh/errors.h"

namespace hcut {
namespace {

// The boundary vertices, which the trees treat as one node (see source_tree.h).
struct BoundaryNode {
  std::vector<int> vertices;  // increasing index
  std::vector<uint8_t> flag;  // per vertex; empty on a closed surface
  bool on(int v) const { return !flag.empty() && flag[v]; }
  explicit BoundaryNode(const MeshConnectivity& a) {
    for (int e = 0; e < a.n_edges; ++e) {
      if (!a.is_boundary_edge(e)) continue;
      if (flag.empty()) flag.assign(a.n_vertices, 0);
      flag[a.edge_vertex[2 * e]] = flag[a.edge_vertex[2 * e + 1]] = 1;
    }
    for (int v = 0; v < static_cast<int>(flag.size()); ++v)
      if (flag[v]) vertices.push_back(v);
  }
};

void breadth_first(const MeshConnectivity& a, const BoundaryNode& bd, SourceTree& t) {
  std::vector<uint8_t> reached(a.n_vertices, 0);
  std::vector<int> queue;
  auto reach = [&](int w, double hops) {
    reached[w] = 1, t.distance[w] = hops, queue.push_back(w);
    if (!bd.on(w)) return;
    for (int b : bd.vertices)  // the whole boundary is reached with w
      if (!reached[b]) reached[b] = 1, t.distance[b] = hops, queue.push_back(b);
  };
  reach(t.root, 0);
  for (std::size_t i = 0; i < queue.size(); ++i) {
    const int v = queue[i];
    for (int k = a.vertex_begin[v]; k < a.vertex_begin[v + 1]; ++k) {
      const int e = a.vertex_edges[k], w = a.other_vertex(e, v);
      if (reached[w]) continue;
      t.parent_edge[w] = e;
      reach(w, t.distance[v] + 1);
    }
  }
}

// kBoundary: the surface has a boundary (the boundary node's tests are compiled out on a closed one).
template <bool kBoundary>
void dijkstra(const MeshConnectivity& a, const std::vector<double>& len, const BoundaryNode& bd, SourceTree& t) {
  // Vertices leave the queue in (distance, vertex) order, so on equal distances the smaller vertex
  // is settled first. The boundary node waits as vertex n_vertices, reached through the best edge
  // into any boundary vertex; settling it settles every boundary vertex at its distance, and they
  // relax their edges in increasing index.
  // Each vertex leaves the queue once: a settled vertex is never reached closer again (edge
  // lengths are not negative). The arrays are read through raw pointers and the row bounds held in
  // locals: the stores into `parent_edge` may alias the rows, which would make the compiler reload
  // them after each store.
  const int star = a.n_vertices;
  const int *vertex_begin = a.vertex_begin.data(), *vertex_edges = a.vertex_edges.data();
  const int* edge_vertex = a.edge_vertex.data();
  const double* length = len.data();
  const uint8_t* on_boundary = bd.flag.empty() ? nullptr : bd.flag.data();
  double* distance = t.distance.data();
  int* parent_edge = t.parent_edge.data();
  detail::VertexHeap heap(a.n_vertices + 1);
  heap.reserve(a.n_vertices);
  double star_distance = std::numeric_limits<double>::infinity();
  int star_edge = -1, star_vertex = -1;
  bool star_settled = false;
  const int start = bd.on(t.root) ? star : t.root;
  if (start == star) star_distance = 0;
  distance[t.root] = 0;
  heap.push_or_lower(start, 0.0);
  while (!heap.empty()) {
    double dv;
    int v;
    heap.pop(dv, v);
    // The vertices whose edges are relaxed: v, or every boundary vertex when v is the node.
    const int *from = &v, *to = &v + 1;
    if (v == star) {
      star_settled = true;
      for (int b : bd.vertices) distance[b] = dv;
      if (star_vertex >= 0) parent_edge[star_vertex] = star_edge;
      from = bd.vertices.data(), to = from + bd.vertices.size();
    }
    for (const int* u = from; u != to; ++u) {
      const int x = *u, row_end = vertex_begin[x + 1];
      for (int k = vertex_begin[x]; k < row_end; ++k) {
        const int e = vertex_edges[k];
        const int w = edge_vertex[2 * e] ^ edge_vertex[2 * e + 1] ^ x;  // the other end, without a branch
        const double nd = dv + length[e];
        if (kBoundary && on_boundary[w]) {
          if (!star_settled && nd < star_distance) {
            star_distance = nd, star_edge = e, star_vertex = w;
            heap.push_or_lower(star, nd);
          }
          continue;
        }
        // Equal lengths: keep the parent found first (smaller distance, then smaller vertex index).
        if (nd < distance[w]) {
          distance[w] = nd;
          parent_edge[w] = e;
          heap.push_or_lower(w, nd);
        }
      }
    }
  }
}

void field_predecessors(const MeshConnectivity& a, const std::vector<double>& len, const GeodesicField& field,
                        const std::vector<VertexArrival>& arrival, const BoundaryNode& bd, SourceTree& t) {
  // Distances in the tree's graph: the boundary node is as far as its nearest vertex, b0, which
  // alone of the boundary vertices gets a parent (none when v_s is on the boundary).
  std::vector<double> d = field.vertex_distance;
  int b0 = -1;
  for (int b : bd.vertices)
    if (b0 < 0 || d[b] < d[b0]) b0 = b;
  if (b0 >= 0) {
    if (bd.on(t.root)) b0 = t.root;
    for (int b : bd.vertices) d[b] = d[b0];
  }
  auto node = [&](int v) { return bd.on(v) ? b0 : v; };
  // A strict order of the nodes with the root first, so that hanging each vertex from a node
  // before it makes no cycle (a vertex at the root's distance, for example one at its position,
  // must not come before it).
  const int root_node = node(t.root);
  auto precedes = [&](int u, int v) {
    u = node(u), v = node(v);
    if (u == v || v == root_node) return false;
    return u == root_node || d[u] < d[v] || (d[u] == d[v] && u < v);
  };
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
    // The parent is set once chosen: `allowed` may follow v's parents.
    double best = std::numeric_limits<double>::infinity();
    int best_edge = -1;
    for (int k = a.vertex_begin[v]; k < a.vertex_begin[v + 1]; ++k) {
      const int e = a.vertex_edges[k], u = a.other_vertex(e, v);
      if (allowed(u) && d[u] + len[e] < best) best = d[u] + len[e], best_edge = e;
    }
    t.parent_edge[v] = best_edge;
    if (best_edge >= 0) ++t.off_path;
  };
  std::vector<int> deferred;
  auto hung_here = [&](int v) { return !(v == t.root || (bd.on(v) && v != b0) || (v == b0 && bd.on(t.root))); };
  for (int v = 0; v < a.n_vertices; ++v) {
    t.distance[v] = d[v];
    if (!hung_here(v)) continue;
    hang(v, [&](int u) { return precedes(u, v); });
    if (t.parent_edge[v] < 0) deferred.push_back(v);
  }
  if (deferred.empty()) return;  // one tree: every other node hangs from one before it
  // Vertices with no preceding neighbour: the tree grows into them from their neighbours, but not
  // from one whose parents lead back to the vertex itself (its neighbours may all hang below it,
  // for example when it lies at the source's distance).
  auto parent_node = [&](int x) { return node(a.other_vertex(t.parent_edge[x], x)); };
  auto chain_end = [&](int u) {
    u = node(u);
    for (int steps = 0; u != root_node && t.parent_edge[u] >= 0; ++steps) {
      if (steps == a.n_vertices)  // the construction makes no cycle; a walk must not hang if it did
        throw AlgorithmError("cut: the exact field's tree has a cycle through vertex " + std::to_string(u));
      u = parent_node(u);
    }
    return u;
  };
  auto grow = [&](auto allowed) {
    while (!deferred.empty()) {
      std::size_t kept = 0;
      bool grew = false;
      for (int v : deferred) {
        hang(v, [&](int u) { return allowed(u, v); });
        if (t.parent_edge[v] >= 0)
          grew = true;
        else
          deferred[kept++] = v;
      }
      deferred.resize(kept);
      if (!grew) return;
    }
  };
  grow([&](int u, int v) { return node(u) != node(v) && (node(u) == root_node || t.parent_edge[node(u)] >= 0) &&
                                  chain_end(u) != node(v); });
  if (deferred.empty()) return;
  // What is left hangs below vertices no neighbour can take without a cycle: every vertex whose
  // parents do not lead to the root loses its parent, and the tree grows into them all from the
  // part that does.
  std::vector<int8_t> rooted(a.n_vertices, -1);  // per node: -1 not known yet, 0 no, 1 yes
  std::vector<int> chain;
  for (int v = 0; v < a.n_vertices; ++v) {  // each chain walked once
    int u = node(v);
    chain.clear();
    while (rooted[u] < 0 && u != root_node && t.parent_edge[u] >= 0) chain.push_back(u), u = parent_node(u);
    if (rooted[u] < 0) rooted[u] = u == root_node;
    for (int x : chain) rooted[x] = rooted[u];
  }
  deferred.clear();
  for (int v = 0; v < a.n_vertices; ++v)
    if (hung_here(v) && rooted[node(v)] == 0) t.parent_edge[v] = -1, deferred.push_back(v);
  // Every node with a parent leads to the root from here on.
  grow([&](int u, int v) { return node(u) != node(v) && (node(u) == root_node || t.parent_edge[node(u)] >= 0); });
  // A vertex still deferred is not connected to the source (reported by the caller).
}

}  // namespace

SourceTree build_source_tree(const Mesh& mesh, const MeshConnectivity& a, int source, const SourceTreeOptions& o) {
  const std::vector<double>& len = a.edge_length;
  const int nv = a.n_vertices;
  if (source < 0 || source >= nv)
    throw InputError("cut: source vertex " + std::to_string(source) + " out of range [0, " + std::to_string(nv) + ")");
  if (o.kind == SourceTreeKind::ExactField) {
    const GeodesicField* f = o.field;
    if (!f || f->vertex_distance.size() != static_cast<std::size_t>(nv) || f->n_edges() != std::size_t(a.n_edges))
      throw std::invalid_argument("build_source_tree: ExactField needs a geodesic field of this mesh");
    if (f->source != source)
      throw std::invalid_argument("build_source_tree: the geodesic field is from vertex " + std::to_string(f->source) +
                                  ", not from the source " + std::to_string(source));
    if (o.arrivals && o.arrivals->size() != static_cast<std::size_t>(nv))
      throw std::invalid_argument("build_source_tree: the arrivals are not of this mesh");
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
  const BoundaryNode bd(a);
  t.closed = bd.vertices.empty();
  switch (o.kind) {
    case SourceTreeKind::BreadthFirst: breadth_first(a, bd, t); break;
    case SourceTreeKind::GraphDistance:
      t.closed ? dijkstra<false>(a, len, bd, t) : dijkstra<true>(a, len, bd, t);
      break;
    case SourceTreeKind::ExactField: {
      std::vector<VertexArrival> computed;
      const std::vector<VertexArrival>& arrivals =
          o.arrivals ? *o.arrivals : (computed = geodesic_vertex_arrivals(mesh, *o.field));
      field_predecessors(a, len, *o.field, arrivals, bd, t);
      break;
    }
  }
  // The boundary node is in the tree when v_s is on it or one of its vertices has a parent.
  bool boundary_reached = !bd.vertices.empty() && bd.on(source);
  for (int b : bd.vertices) boundary_reached = boundary_reached || t.parent_edge[b] >= 0;
  for (int v = 0; v < nv; ++v) {
    if (v == source) continue;
    if (t.parent_edge[v] < 0 && !(bd.on(v) && boundary_reached))
      throw InputError("cut: vertex " + std::to_string(v) + " is not connected to the source vertex " +
                       std::to_string(source));
    if (t.parent_edge[v] >= 0) t.in_tree[t.parent_edge[v]] = 1;
  }
  return t;
}

SourceTree build_source_tree(const Mesh& mesh, int source, const SourceTreeOptions& o) {
  const int nv = static_cast<int>(mesh.n_vertices());
  if (source < 0 || source >= nv)
    throw InputError("cut: source vertex " + std::to_string(source) + " out of range [0, " + std::to_string(nv) + ")");
  return build_source_tree(mesh, build_mesh_connectivity(mesh), source, o);
}

}  // namespace hcut
