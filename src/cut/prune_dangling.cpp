#include "cut/prune_dangling.h"

#include <stdexcept>

#include "mesh/mesh_connectivity.h"

namespace hcut {
namespace detail {

namespace {

// The pruning itself, on any source of edge endpoints (ends(e, a, b)) and boundary flags
// (keep(e): an input boundary edge that must stay). No vertex -> edge lists are needed: each
// vertex keeps the XOR of its incident set edges' indices, which is the one left when its
// valence is 1.
template <class Ends, class Keep>
PruneResult prune(int n_vertices, int n_edges, std::vector<uint8_t>& set, Ends ends, Keep keep) {
  PruneResult result;
  // Per vertex: valence in the set at 2v, XOR of the incident set edges at 2v + 1.
  std::vector<int> vx(2 * static_cast<std::size_t>(n_vertices), 0);
  for (int e = 0; e < n_edges; ++e) {
    if (!set[e]) continue;
    int a, b;
    ends(e, a, b);
    ++vx[2 * a], ++vx[2 * b];
    vx[2 * a + 1] ^= e, vx[2 * b + 1] ^= e;
  }
  std::vector<int> queue;
  queue.reserve(n_vertices);
  for (int v = 0; v < n_vertices; ++v)
    if (vx[2 * v] == 1) queue.push_back(v);
  for (std::size_t qi = 0; qi < queue.size(); ++qi) {
    const int v = queue[qi];
    if (vx[2 * v] != 1) continue;
    const int edge = vx[2 * v + 1];
    if (keep(edge)) continue;
    set[edge] = 0;
    ++result.removed_edges;
    int a, b;
    ends(edge, a, b);
    const int w = a == v ? b : a;
    --vx[2 * v], vx[2 * v + 1] ^= edge;
    vx[2 * w + 1] ^= edge;
    if (--vx[2 * w] == 1)
      queue.push_back(w);
    else if (vx[2 * w] == 0)
      result.last_vertex = w;
  }
  return result;
}

}  // namespace

PruneResult prune_dangling_edges(const MeshConnectivity& a, std::vector<uint8_t>& set, bool keep_boundary) {
  const int* ev = a.edge_vertex.data();
  return prune(
      a.n_vertices, a.n_edges, set, [ev](int e, int& x, int& y) { x = ev[2 * e], y = ev[2 * e + 1]; },
      [&a, keep_boundary](int e) { return keep_boundary && a.is_boundary_edge(e); });
}

}  // namespace detail

PruneResult prune_dangling_edges(const Mesh& mesh, std::vector<uint8_t>& edge_set, const PruneOptions& options) {
  if (edge_set.size() != mesh.n_edges())
    throw std::invalid_argument("prune_dangling_edges: edge set size differs from the edge count");
  return detail::prune_dangling_edges(build_mesh_connectivity(mesh), edge_set, options.keep_boundary_edges);
}

}  // namespace hcut
