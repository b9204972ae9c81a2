// A cut graph that is kept opening the mesh into a disk while paths in it are replaced, with the
// disk test of each replacement done locally, in time proportional to the cut rather than the mesh.
//
// The whole-mesh test (opens_to_disk_whole) is the disk check (disk_check.h): the mesh opened along
// the cut (cut or input boundary edges) has Euler characteristic 1, no 2-gon (a cut interior edge
// whose two ends lie on no other cut edge), one component and one boundary loop.
//
// replace() swaps a path of the cut for another path between the same two ends and keeps the swap
// only if the result still passes that test, decided from the cut alone:
//  - Euler characteristic: wedges = corners - 2 (uncut interior edges) + (faced vertices no cut
//    edge meets), so its change comes from the edges that change state and the vertices at them;
//  - 2-gons: only edges at a vertex whose cut valence changed can become one;
//  - one boundary loop: traced from one cut halfedge, it must visit all 2 (cut interior edges) +
//    (boundary edges) of them;
//  - one component then follows: on a mesh whose faces are connected and with no isolated vertex
//    (the constructor's test of the starting cut shows both), every component of the opened mesh
//    has a boundary loop of its own.
// So the result equals that of the whole-mesh test on the new cut (`cross_check` runs both and
// throws hcut::AlgorithmError if they ever differ).
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/mesh_connectivity.h"

namespace hcut::detail {

class CutDiskState {
 public:
  // `mesh` must outlive this object. in_cut has one flag per edge.
  CutDiskState(const MeshConnectivity& mesh, std::vector<uint8_t> in_cut);

  // The whole-mesh test on the current cut (check_cut_opens_to_disk).
  bool opens_to_disk_whole() const;

  // Replaces the path `old_path` (cut edges, no input boundary edge) by `new_path` (edges joining
  // the same two end vertices; each either in old_path or not in the cut, none on the input
  // boundary), if the cut then still opens the mesh into a disk. Precondition: the current cut
  // opens the mesh into a disk (checked once by the caller through opens_to_disk_whole()).
  bool replace(const std::vector<int>& old_path, const std::vector<int>& new_path);

  const std::vector<uint8_t>& in_cut() const { return in_cut_; }
  // Cut edges (input boundary edges included when in the cut) in increasing index.
  const std::vector<int>& cut_edges();

  bool cross_check = false;

 private:
  void set_cut(int e, bool c);
  bool locally_opens_to_disk(int euler_change);
  int boundary_loop_size(int start_halfedge) const;

  const MeshConnectivity& a_;
  std::vector<uint8_t> in_cut_;
  std::vector<uint8_t> cutb_;      // cut or input boundary, per edge
  std::vector<uint8_t> boundary_;  // input boundary, per edge
  std::vector<uint8_t> has_face_;  // per vertex
  std::vector<int> valence_;       // cut-or-boundary edges per vertex
  int boundary_edges_ = 0, cut_interior_ = 0;
  std::vector<int> cut_list_;  // superset of the cut edges, possibly repeated (cut_edges() cleans it)
  bool cut_list_clean_ = false;
  std::vector<int> changed_vertices_;
  std::vector<uint8_t> vertex_mark_;
};

}  // namespace hcut::detail
