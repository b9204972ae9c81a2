// Removing dangling edges from an edge set: repeatedly drop the edge at a vertex of valence 1
// (Gu et al. 2002 as described in the paper, Section 3 and Figure 4; also used on Ẽ in 5.2).
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/mesh_connectivity.h"

namespace hcut {

struct PruneOptions {
  bool keep_boundary_edges = true;  // input boundary edges are never removed (they stay in the cut)
};

struct PruneResult {
  int removed_edges = 0;
  // The vertex where pruning ended when it removed every edge of a tree component (the genus-0
  // closed case of the paper: "the cut consists of only one vertex"); -1 if no component vanished.
  int last_vertex = -1;
};

// Prunes `edge_set` (one flag per edge index) in place. Deterministic: valence-1 vertices are
// processed first-in first-out, seeded in increasing vertex index.
// Precondition: edge_set.size() == mesh.n_edges(); throws std::invalid_argument otherwise.
PruneResult prune_dangling_edges(const Mesh& mesh, std::vector<uint8_t>& edge_set, const PruneOptions& options = {});

namespace detail {
// The same on the mesh's connectivity (built by the caller). No size check.
PruneResult prune_dangling_edges(const MeshConnectivity& arrays, std::vector<uint8_t>& edge_set,
                                 bool keep_boundary_edges);
}  // namespace detail

}  // namespace hcut
