#include "cut/detail/cotree_cut.h"

#include <algorithm>

#include "cut/prune_dangling.h"
#include "mesh/errors.h"
#include "mesh/detail/union_find.h"

namespace hcut::detail {
namespace {

// On a closed surface the pruned complement of the dual tree is the union of the loops closed
// through T: each loop edge with the tree paths from its ends to v_s, less the trunk that joins
// v_s to the first branching (what pruning would take off). Built directly from the loop edges,
// without visiting the rest of T.
void union_of_loops(const MeshConnectivity& a, const SourceTree& tree, const std::vector<int>& loop_edges,
                    std::vector<uint8_t>& in_cut) {
  // A vertex's path to v_s is in the cut once its parent edge is (loop edges are no tree edges).
  for (int e : loop_edges) {
    in_cut[e] = 1;
    for (int x : {a.edge_vertex[2 * e], a.edge_vertex[2 * e + 1]}) {
      while (x != tree.root && !in_cut[tree.parent_edge[x]]) {
        const int p = tree.parent_edge[x];
        in_cut[p] = 1;
        x = a.other_vertex(p, x);
      }
    }
  }
  // Trim the trunk: while the current end has one cut edge, drop it and move along.
  for (int v = tree.root;;) {
    int only = -1, count = 0;
    for (int k = a.vertex_begin[v]; k < a.vertex_begin[v + 1] && count < 2; ++k)
      if (in_cut[a.vertex_edges[k]]) only = a.vertex_edges[k], ++count;
    if (count != 1) break;
    in_cut[only] = 0;
    v = a.other_vertex(only, v);
  }
}

}  // namespace

CotreeCut cut_from_cotree(const MeshConnectivity& a, const SourceTree& tree, std::vector<uint8_t> dual,
                          int dual_edges) {
  // The callers grow forests; a forest of F - 1 edges spans every face, else it is completed.
  int joined = dual_edges;
  const bool closed = tree.closed;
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
  r.loop_edges.reserve(std::max(0, a.n_edges - a.n_vertices - a.n_faces + 2) + 8);  // 2g (+ b - 1) expected
  bool empty = true;
  if (closed && joined + 1 == a.n_faces) {
    for (int e = 0; e < a.n_edges; ++e)
      if (!dual[e] && !tree.in_tree[e]) r.loop_edges.push_back(e);
    r.cut.in_cut.assign(a.n_edges, 0);
    union_of_loops(a, tree, r.loop_edges, r.cut.in_cut);
    empty = r.loop_edges.empty();  // else the loops (cycles) stay after trimming
  } else {
    for (int e = 0; e < a.n_edges; ++e)
      if (!dual[e] && !tree.in_tree[e] && !a.is_boundary_edge(e)) r.loop_edges.push_back(e);
    r.cut.in_cut.resize(a.n_edges);
    for (int e = 0; e < a.n_edges; ++e) r.cut.in_cut[e] = !dual[e];
    prune_dangling_edges(a, r.cut.in_cut, /*keep_boundary_edges=*/true);
    for (uint8_t c : r.cut.in_cut) empty = empty && !c;
  }
  r.in_dual = std::move(dual);
  const int root = tree.root;
  if (empty && a.vertex_begin[root + 1] - a.vertex_begin[root] >= 2) {
    // Closed genus 0: a disk needs a cut of at least one edge; a two-edge path keeps v_s inside it.
    r.cut.in_cut[a.vertex_edges[a.vertex_begin[root]]] = 1;
    r.cut.in_cut[a.vertex_edges[a.vertex_begin[root] + 1]] = 1;
  }
  return r;
}

}  // namespace hcut::detail
