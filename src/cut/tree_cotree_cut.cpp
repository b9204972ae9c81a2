#include "cut/tree_cotree_cut.h"

#include <algorithm>

#include "cut/detail/cotree_cut.h"
#include "mesh/mesh_connectivity.h"

namespace hcut {

TreeCotreeResult tree_cotree_cut(const Mesh& mesh, int source, const TreeCotreeOptions& o) {
  return tree_cotree_cut(mesh, build_mesh_connectivity(mesh), source, o);
}

TreeCotreeResult tree_cotree_cut(const Mesh& mesh, const MeshConnectivity& a, int source, const TreeCotreeOptions& o) {
  SourceTreeOptions to;
  to.kind = o.tree;
  to.field = o.field;
  to.arrivals = o.arrivals;
  const SourceTree tree = build_source_tree(mesh, a, source, to);

  // Breadth-first search of the dual graph across interior edges not in T, from the face of
  // smallest index around v_s, each face's edges in halfedge order.
  std::vector<uint8_t> dual(a.n_edges, 0), reached(a.n_faces, 0);
  int root_face = -1;
  for (int k = a.vertex_begin[source]; k < a.vertex_begin[source + 1]; ++k)
    for (int side = 0; side < 2; ++side) {
      const int f = a.edge_face[2 * a.vertex_edges[k] + side];
      if (f >= 0 && (root_face < 0 || f < root_face)) root_face = f;
    }
  int dual_edges = 0;
  if (root_face >= 0) {
    std::vector<int> queue;
    queue.reserve(a.n_faces);
    queue.push_back(root_face);
    reached[root_face] = 1;
    for (std::size_t i = 0; i < queue.size(); ++i) {
      const int f = queue[i];
      for (int c = 0; c < 3; ++c) {
        const int e = a.face_edge[3 * f + c];
        if (tree.in_tree[e] || (!tree.closed && a.is_boundary_edge(e))) continue;
        const int g = a.edge_face[2 * e] == f ? a.edge_face[2 * e + 1] : a.edge_face[2 * e];
        if (reached[g]) continue;
        reached[g] = 1;
        dual[e] = 1;
        queue.push_back(g);
      }
    }
    dual_edges = static_cast<int>(queue.size()) - 1;
  }
  detail::CotreeCut c = detail::cut_from_cotree(a, tree, std::move(dual), dual_edges);
  TreeCotreeResult r;
  r.cut = std::move(c.cut);
  r.loop_edges = std::move(c.loop_edges);
  return r;
}

}  // namespace hcut
