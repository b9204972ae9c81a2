// A spanning tree of the mesh graph rooted at v_s: the primal tree of the tree-cotree cuts
// (tree_cotree_cut.h, greedy_basis_cut.h).
//  - BreadthFirst: breadth-first search from v_s in hop count, neighbours in increasing edge index
//    (the tree of Eppstein 2003's tree-cotree decomposition as parameterization codes build it).
//  - GraphDistance: Dijkstra's shortest-path tree of the edge graph, weighted by 3D edge lengths.
//  - ExactField: the exact geodesic field's predecessors snapped to edges. The geodesic path from v
//    leaves v along an edge or through a face (geodesic_vertex_arrivals, geodesic/vertex_arrival.h);
//    v hangs from the vertex it reaches first, or from the nearer end of the edge it crosses (the
//    other end if the nearer one is not closer to v_s). Every parent u precedes its child v in the
//    order (d(u), u) < (d(v), v) of the field's distances d, so the tree has no cycle; a vertex
//    whose path gives no such parent hangs from the preceding neighbour minimising d(u) + |uv|,
//    (counted in off_path). A vertex with no preceding neighbour at all (a local minimum of d over
//    the vertices, seen on coarse meshes) cannot have a closer parent: it hangs from its path's
//    first step, or the tree neighbour minimising d(u) + |uv|, once that neighbour is in the tree.
// On a surface with boundary the boundary vertices are one node of the tree's graph (the surface
// with its boundary collapsed to a point, where H1 has rank 2g + b - 1 for b boundary loops): the
// node is reached through the best edge into any boundary vertex, which alone of them gets a parent
// (none if v_s is on the boundary), and every boundary vertex gets the node's distance. The
// tree-cotree cuts then leave 2g + b - 1 loop edges, each closing a loop at v_s or an arc between
// boundary points.
// Ties are broken by vertex then edge index, so the tree is deterministic.
#pragma once

#include <vector>

#include "geodesic/geodesic_field.h"
#include "geodesic/vertex_arrival.h"
#include "mesh/mesh.h"
#include "mesh/mesh_connectivity.h"

namespace hcut {

enum class SourceTreeKind { BreadthFirst, GraphDistance, ExactField };

struct SourceTreeOptions {
  SourceTreeKind kind = SourceTreeKind::GraphDistance;
  const GeodesicField* field = nullptr;  // ExactField only: complete, computed from the same source
  // ExactField only: geodesic_vertex_arrivals(mesh, *field), when the caller has them (a pipeline
  // running both tree methods reads them off the field once, as it does the peeling keys);
  // nullptr: computed here.
  const std::vector<VertexArrival>* arrivals = nullptr;
};

struct SourceTree {
  int root = -1;
  std::vector<int> parent_edge;  // per vertex: the edge to its parent; -1 at the root (and at the
                                 // boundary vertices but the one the tree reaches the boundary by)
  std::vector<double> distance;  // per vertex: hops (BreadthFirst), graph distance, or the field's
  std::vector<uint8_t> in_tree;  // per edge: 1 for tree edges
  int off_path = 0;              // ExactField: vertices not hung from their geodesic path's first step
  bool closed = true;            // the surface has no boundary edge
};

// Preconditions: connected triangle mesh, 0 <= source < n_vertices; for ExactField a field of this
// mesh from `source` with finite distances. Throws std::invalid_argument when these are violated
// (InputError for a bad source or a vertex the tree cannot reach).
SourceTree build_source_tree(const Mesh& mesh, int source, const SourceTreeOptions& options = {});

// The same tree on the mesh's connectivity, when the caller has built it (the cuts do).
SourceTree build_source_tree(const Mesh& mesh, const MeshConnectivity& connectivity, int source,
                             const SourceTreeOptions& options = {});

}  // namespace hcut
