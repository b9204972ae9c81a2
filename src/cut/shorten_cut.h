// Loop shortening ("straightening", the paper's Section 3 end and 5.4; NOTES.md §1 "Loop
// shortening"): split the pruned cut graph into branches between nodes of valence != 2 (a loop with
// no node is split at its vertex nearest v_s), and replace each branch by a shortest edge path
// between its end nodes that stays in a band of faces around the branch (so the homotopy class is
// kept) and touches no other branch. A branch whose two ends are the same node is handled as two
// halves split at its middle vertex. A replacement is accepted only if the cut still opens the mesh
// into a disk (check_cut_opens_to_disk's test, decided from the cut alone: cut_disk_state.h);
// rounds repeat while the total length drops. Input boundary edges are never moved.
// Work per replacement grows with the band and the cut, not with the mesh.
#pragma once

#include <vector>

#include "cut/cut_graph.h"
#include "mesh/mesh.h"
#include "mesh/mesh_connectivity.h"
#include "mesh/progress.h"

namespace hcut {

struct ShortenOptions {
  bool enabled = true;  // false: return the cut unchanged (lengths still reported)
  int band_rings = 3;   // face rings around the branch that the replacement may use (>= 1)
  int max_rounds = 50;  // safety bound on the rounds
  Progress progress{};  // cancel token polled before each branch (hcut::Cancelled)
  // Speed only, the result is the same: when vertex_distance changes by at most the edge length
  // along every edge (distances from v_s do), each replacement's search leaves out the vertices
  // that its lower bound |d(w) - d(t)| shows cannot be on a shorter path. false: search the band.
  bool distance_bound = true;
  // Speed only, the result is the same: a branch tried in the previous round, with no cut edge
  // changed at its band since, keeps that try's outcome (no shorter path, or the same path, whose
  // disk test is repeated only if a replacement was accepted since). false: every try searches.
  bool reuse_unchanged = true;
  // Testing: also run the whole-mesh disk test on every replacement and throw AlgorithmError if
  // the local test ever disagrees with it.
  bool cross_check_disk_test = false;
};

struct ShortenResult {
  CutGraph cut;
  double length_before = 0, length_after = 0;  // sum of 3D edge lengths
  int rounds = 0;
  int accepted = 0;  // replacements kept
  int rejected = 0;  // shorter replacements refused by the disk check
};

// Preconditions: triangle mesh; cut.in_cut.size() == n_edges; vertex_distance.size() == n_vertices
// (distance from v_s; only used to choose where a node-less loop is split) -- std::invalid_argument
// otherwise. The input cut must open the mesh into a disk (AlgorithmError otherwise): the result
// then does too. Cancellation (options.progress.cancel) throws hcut::Cancelled.
ShortenResult shorten_cut(const Mesh& mesh, const CutGraph& cut, const std::vector<double>& vertex_distance,
                          const ShortenOptions& options = {});
// The same on the mesh's connectivity, when the caller has built it already.
ShortenResult shorten_cut(const MeshConnectivity& mesh, const CutGraph& cut, const std::vector<double>& vertex_distance,
                          const ShortenOptions& options = {});

}  // namespace hcut
