// The tree-cotree cut (Eppstein, "Dynamic generators of topologically embedded graphs", SODA 2003),
// as parameterization codes (e.g. Boundary First Flattening) build it:
//  1. a spanning tree T of the mesh graph from v_s (breadth-first by default; source_tree.h);
//  2. a breadth-first spanning tree T* of the dual graph over the edges not in T, from the face of
//     smallest index around v_s;
//  3. the 2g edges in neither tree each close a loop through T; the cut is the union of those loops
//     (every edge T* does not cross, dangling edges pruned), on a closed genus-g surface.
// On a surface with b boundary loops the input boundary is part of the cut, T treats the boundary
// as one node (source_tree.h) and 2g + b - 1 edges are left over, closing loops at v_s or arcs
// between boundary points; T* is completed across T should it not span (cotree_cut.h). Closed
// genus 0: a two-edge path at v_s.
#pragma once

#include <vector>

#include "cut/cut_graph.h"
#include "cut/source_tree.h"
#include "mesh/mesh.h"
#include "mesh/mesh_connectivity.h"

namespace hcut {

struct TreeCotreeOptions {
  SourceTreeKind tree = SourceTreeKind::BreadthFirst;    // the primal tree T
  const GeodesicField* field = nullptr;                  // for SourceTreeKind::ExactField
  const std::vector<VertexArrival>* arrivals = nullptr;  // optional, see SourceTreeOptions
};

struct TreeCotreeResult {
  CutGraph cut;                 // pruned cut graph (input boundary edges included); opens to a disk
  std::vector<int> loop_edges;  // the edges in neither tree (2g + b - 1; 2g closed), increasing index
};

// Preconditions: connected triangle mesh, 0 <= source < n_vertices (InputError otherwise; see
// build_source_tree for the field). Throws AlgorithmError if an internal check fails.
TreeCotreeResult tree_cotree_cut(const Mesh& mesh, int source, const TreeCotreeOptions& options = {});
// The same on the mesh's connectivity, when the caller has built it.
TreeCotreeResult tree_cotree_cut(const Mesh& mesh, const MeshConnectivity& connectivity, int source,
                                 const TreeCotreeOptions& options = {});

}  // namespace hcut
