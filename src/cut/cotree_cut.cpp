#include "cut/cotree_cut.h"

#include "cut/prune_dangling.h"
#include "mesh/errors.h"
#include "mesh/union_find.h"

namespace hcut::detail {

CotreeCut cut_from_cotree(const MeshConnectivity& a, const SourceTree& tree, std::vector<uint8_t> dual) {
  // The callers grow forests; a forest of F - 1 edges spans every face, else it is completed.
  int joined = 0;
  for (int e = 0; e < a.n_edges; ++e) joined += dual[e] != 0;
  if (a.n_faces > 0 && joined + 1 < a.n_faces) {
    UnionFind faces(a.n_faces);
    for (int e = 0; e < a.n_edges; ++e)
      if (dual[e] && !faces.unite(a.edge_face[2 * e], a.edge_face[2 * e + 1]))
        throw AlgorithmError("cut_from_cotree: the dual tree has a cycle");
    for (int e = 0; e < a.n_edges && joined + 1 < a.n_faces; ++e)
      if (!dual[e] && !a.is_boundary_edge(e) && faces.unite(a.edge_face[2 * e], a.edge_face[2 * e + 1]))
        dual[e] = 1, ++joined;
  }
  if (a.n_faces > 0 && joined + 1 != a.n_faces) throw AlgorithmError("cut_from_cotree: the dual graph is not a tree");

  CotreeCut r;
  r.cut.in_cut.assign(a.n_edges, 0);
  for (int e = 0; e < a.n_edges; ++e) {
    r.cut.in_cut[e] = !dual[e];
    if (!dual[e] && !tree.in_tree[e] && !a.is_boundary_edge(e)) r.loop_edges.push_back(e);
  }
  r.in_dual = std::move(dual);
  prune_dangling_edges(a, r.cut.in_cut, /*keep_boundary_edges=*/true);
  bool empty = true;
  for (uint8_t c : r.cut.in_cut) empty = empty && !c;
  const int root = tree.root;
  if (empty && a.vertex_begin[root + 1] - a.vertex_begin[root] >= 2) {
    // Closed genus 0: a disk needs a cut of at least one edge; a two-edge path keeps v_s inside it.
    r.cut.in_cut[a.vertex_edges[a.vertex_begin[root]]] = 1;
    r.cut.in_cut[a.vertex_edges[a.vertex_begin[root] + 1]] = 1;
  }
  return r;
}

}  // namespace hcut::detail
