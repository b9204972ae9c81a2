#include "cut/prune_dangling.h"

#include <stdexcept>

#include "cut/mesh_arrays.h"

namespace hcut {
namespace detail {

// Shared by the public function and the peeling, which has the arrays already.
PruneResult prune_dangling_edges(const MeshArrays& a, std::vector<uint8_t>& set, bool keep_boundary) {
  PruneResult result;
  std::vector<int> valence(a.n_vertices, 0);
  for (int e = 0; e < a.n_edges; ++e)
    if (set[e]) ++valence[a.edge_vertex[2 * e]], ++valence[a.edge_vertex[2 * e + 1]];
  std::vector<int> queue;
  queue.reserve(a.n_vertices);
  for (int v = 0; v < a.n_vertices; ++v)
    if (valence[v] == 1) queue.push_back(v);
  for (std::size_t qi = 0; qi < queue.size(); ++qi) {
    const int v = queue[qi];
    if (valence[v] != 1) continue;
    int edge = -1;
    for (int k = a.vertex_begin[v]; k < a.vertex_begin[v + 1]; ++k)
      if (set[a.vertex_edges[k]]) { edge = a.vertex_edges[k]; break; }
    if (keep_boundary && a.is_boundary_edge(edge)) continue;
    set[edge] = 0;
    ++result.removed_edges;
    --valence[v];
    const int w = a.other_vertex(edge, v);
    if (--valence[w] == 1) queue.push_back(w);
    else if (valence[w] == 0) result.last_vertex = w;
  }
  return result;
}

}  // namespace detail

PruneResult prune_dangling_edges(const Mesh& mesh, std::vector<uint8_t>& edge_set,
                                 const PruneOptions& options) {
  if (edge_set.size() != mesh.n_edges())
    throw std::invalid_argument("prune_dangling_edges: edge set size differs from the edge count");
  const auto arrays = detail::build_mesh_arrays(mesh);
  return detail::prune_dangling_edges(arrays, edge_set, options.keep_boundary_edges);
}

}  // namespace hcut
