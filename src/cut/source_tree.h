// A spanning tree of the mesh graph rooted at v_s: the primal tree of the tree-cotree cuts
// (tree_cotree_cut.h, greedy_basis_cut.h).
//  - BreadthFirst: breadth-first search from v_s in hop count, neighbours in increasing edge index
//    (the tree of Eppstein 2003's tree-cotree decomposition as parameterization codes build it).
//  - GraphDistance: Dijkstra's shortest-path tree of the edge graph, weighted by 3D edge lengths.
//  - GivenDistance: a tree that follows given vertex distances (the exact geodesic's), snapped to
//    edges: vertices join in increasing distance, each hung from the tree neighbour u that
//    minimises distance(u) + |uv|, i.e. the edge-graph predecessor closest to the geodesic one.
// Ties are broken by vertex then edge index, so the tree is deterministic.
#pragma once

#include <vector>

#include "mesh/mesh.h"
#include "mesh/mesh_connectivity.h"

namespace hcut {

enum class SourceTreeKind { BreadthFirst, GraphDistance, GivenDistance };

struct SourceTreeOptions {
  SourceTreeKind kind = SourceTreeKind::GraphDistance;
  const std::vector<double>* vertex_distance = nullptr;  // GivenDistance only: one per vertex, finite
};

struct SourceTree {
  int root = -1;
  std::vector<int> parent_edge;   // per vertex: the edge to its parent; -1 at the root
  std::vector<double> distance;   // per vertex: hops (BreadthFirst), graph distance, or the given one
  std::vector<uint8_t> in_tree;   // per edge: 1 for tree edges
};

// Preconditions: connected triangle mesh, 0 <= source < n_vertices; for GivenDistance a distance
// vector of n_vertices finite values. Throws std::invalid_argument when these are violated
// (InputError for a bad source or a vertex the tree cannot reach).
SourceTree build_source_tree(const Mesh& mesh, int source, const SourceTreeOptions& options = {});

namespace detail {
// 3D length per edge, from the arrays' edge ends.
std::vector<double> edge_lengths(const Mesh& mesh, const MeshConnectivity& arrays);
// The same tree on prebuilt arrays and edge lengths (used by the cuts, which need both anyway).
SourceTree build_source_tree(const MeshConnectivity& arrays, const std::vector<double>& edge_length, int source,
                             const SourceTreeOptions& options);
}  // namespace detail

}  // namespace hcut
