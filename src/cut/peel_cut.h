// Cut graphs by peeling (Gu et al. 2002 as described in the paper's Section 3; the paths-crossing
// variant of Section 5.4; NOTES.md §1 "Peeling"):
//  1. remove every face around v_s (both methods, as in the paper's experiments);
//  2. repeatedly take a removable edge -- exactly one face still attached, not an input boundary
//     edge -- of least priority and remove it together with that face;
//  3. when no face is left, the edges never removed form the cut; prune its dangling edges, never
//     removing input boundary edges (they stay in the cut);
//  4. closed genus 0: pruning leaves one vertex; two edges at it are added so the cut is a path.
// Priority: the original method keys edges by the exact geodesic distance at their midpoint
// (GeodesicField::edge_midpoint_distance), ties by edge index. The crossing method uses three queues,
// É emptied first, then Ê, then Ẽ, each keyed the same way (queue class 0, 1, 2 per edge; see
// crossing_queue_class()). Both share one implementation: one binary heap per queue class (one for
// the original method), the next edge taken from the lowest non-empty class; every edge enters a
// queue at most once, so (class, key, edge index) is a strict order and the result does not depend
// on the heap.
// On a mesh with boundary the cut joins the holes and the handles; a disk needs no cut beyond its
// boundary.
#pragma once

#include <cstdint>
#include <vector>

#include "cut/cut_graph.h"
#include "cut/edge_classes.h"
#include "mesh/mesh.h"
#include "mesh/mesh_connectivity.h"

namespace hcut {

struct PeelOptions {
  bool prune = true;        // step 3 (off: return the raw peeling result, for inspection)
  bool genus0_path = true;  // step 4
};

struct PeelResult {
  CutGraph cut;          // final cut graph (pruned, with input boundary edges)
  CutGraph unpruned;     // the edges left by peeling, before pruning
  int peeled_edges = 0;  // edges removed by peeling (with their faces)
  int pruned_edges = 0;  // dangling edges removed by pruning
  bool genus0_path_added = false;
  int genus0_vertex = -1;  // the vertex the genus-0 path goes through
};

// Preconditions (std::invalid_argument / InputError otherwise): triangle mesh, connected (every face
// reachable from v_s), 0 <= source < n_vertices with at least one face, edge_key.size() == n_edges
// with no NaN, queue_class empty (one queue) or of size n_edges.
PeelResult peel_cut(const Mesh& mesh, const std::vector<double>& edge_key, const std::vector<uint8_t>& queue_class,
                    int source, const PeelOptions& options = {});

// The original method: one queue keyed by edge_key.
CutGraph cut_gu2002(const Mesh& mesh, const std::vector<double>& edge_key, int source, const PeelOptions& options = {});

// The paths-crossing method: queues É -> Ê -> Ẽ from `classes` (red = Ẽ, yellow = Ê).
CutGraph cut_crossing(const Mesh& mesh, const std::vector<double>& edge_key, const EdgeClasses& classes, int source,
                      const PeelOptions& options = {});

// The same three on the mesh's connectivity, when the caller has built it already.
PeelResult peel_cut(const MeshConnectivity& mesh, const std::vector<double>& edge_key,
                    const std::vector<uint8_t>& queue_class, int source, const PeelOptions& options = {});
CutGraph cut_gu2002(const MeshConnectivity& mesh, const std::vector<double>& edge_key, int source,
                    const PeelOptions& options = {});
CutGraph cut_crossing(const MeshConnectivity& mesh, const std::vector<double>& edge_key, const EdgeClasses& classes,
                      int source, const PeelOptions& options = {});

}  // namespace hcut
