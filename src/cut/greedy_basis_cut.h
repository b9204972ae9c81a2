// The greedy shortest system of loops at v_s (Erickson & Whittlesey, "Greedy optimal homotopy and
// homology generators", SODA 2005), as a cut graph:
//  1. the shortest-path tree T from v_s (edge-graph distances d by default; or the exact geodesic
//     field's distances d, T its predecessors snapped to edges: source_tree.h);
//  2. every edge uv not in T closes the loop T(v_s -> u) + uv + T(v -> v_s) of length
//     d(u) + |uv| + d(v);
//  3. a maximum spanning tree T* of the dual graph over the edges not in T, weighted by those
//     lengths (ties: smaller edge index first);
//  4. the edges in neither tree close the loops of the system: on a closed genus-g surface 2g loops,
//     the shortest system of loops based at v_s (their theorem 3.1); the cut is their union, pruned.
// On a surface with b boundary loops the input boundary is part of the cut and counts as one node
// at distance zero along it (source_tree.h): the 2g + b - 1 edges left over close the shortest
// loops at v_s and arcs between boundary points (a basis of H1 relative to the boundary), their
// lengths taken with the boundary free; T* is completed across T should it not span.
#pragma once

#include <vector>

#include "cut/cut_graph.h"
#include "geodesic/geodesic_field.h"
#include "geodesic/vertex_arrival.h"
#include "mesh/mesh.h"
#include "mesh/mesh_connectivity.h"

namespace hcut {

struct GreedyBasisOptions {
  // nullptr: edge-graph (Dijkstra) distances; else the exact geodesic field from v_s, whose
  // distances d and predecessors (snapped to edges) make T.
  const GeodesicField* field = nullptr;
  // With a field: its geodesic_vertex_arrivals, when the caller has them (see SourceTreeOptions).
  const std::vector<VertexArrival>* arrivals = nullptr;
};

struct GreedyBasisResult {
  CutGraph cut;                         // pruned cut graph (input boundary edges included); opens to a disk
  std::vector<int> loop_edges;          // the edges in neither tree, by increasing loop length (then index)
  std::vector<double> loop_lengths;     // d(u) + |uv| + d(v) of each loop edge, same order
  std::vector<double> vertex_distance;  // d, per vertex
  std::vector<int> parent_edge;         // T: per vertex, the edge to its parent (-1 at v_s)
};

// Preconditions: connected triangle mesh, 0 <= source < n_vertices (InputError otherwise); a given
// field is of this mesh, from `source`, with finite distances (std::invalid_argument otherwise). Throws
// AlgorithmError if an internal check fails.
GreedyBasisResult greedy_basis_cut(const Mesh& mesh, int source, const GreedyBasisOptions& options = {});
// The same on the mesh's connectivity, when the caller has built it.
GreedyBasisResult greedy_basis_cut(const Mesh& mesh, const MeshConnectivity& connectivity, int source,
                                   const GreedyBasisOptions& options = {});

}  // namespace hcut
