// The step the tree-cotree cuts share (tree_cotree_cut.h, greedy_basis_cut.h): given a primal
// spanning tree T rooted at v_s and a dual tree T* over edges not in T, the cut is every edge that
// T* does not cross, with its dangling edges pruned. Gluing the faces along T* gives a disk, so the
// cut always opens into one; on a closed surface the edges in neither tree are the 2g loop edges and
// the pruned cut is the union of their loops closed through T.
#pragma once

#include <cstdint>
#include <vector>

#include "cut/cut_graph.h"
#include "mesh/mesh_connectivity.h"
#include "cut/source_tree.h"

namespace hcut::detail {

struct CotreeCut {
  CutGraph cut;                  // pruned; input boundary edges included
  std::vector<uint8_t> in_dual;  // per edge: crossed by the completed dual tree
  std::vector<int> loop_edges;   // interior edges in neither tree, increasing index
};

// dual_tree: per edge, the dual tree the caller grew over interior edges not in T (a forest, which
// is not checked when it has F - 1 edges). Where it does not join every face -- a tree with a path
// between two boundary points could split the dual graph; source_tree.h's trees, which treat the
// boundary as one node, have none -- it is completed across tree edges in increasing edge index.
// A closed genus-0 surface gets two edges at v_s so the cut is a path.
// dual_edges: the number of edges flagged in dual_tree.
CotreeCut cut_from_cotree(const MeshConnectivity& arrays, const SourceTree& tree, std::vector<uint8_t> dual_tree,
                          int dual_edges);

}  // namespace hcut::detail
