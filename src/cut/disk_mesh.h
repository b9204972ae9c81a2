// The mesh opened along a cut graph: a topological disk, with the map back to the input.
#pragma once

#include <vector>

#include "mesh/mesh.h"

namespace hcut {

// Counts the disk check reports (NOTES.md "Disk check").
struct DiskCheck {
  int vertices = 0, edges = 0, faces = 0;
  int euler = 0;
  int boundary_loops = 0;
  int components = 0;
  bool manifold = true;
  bool is_disk() const { return euler == 1 && boundary_loops == 1 && components == 1 && manifold; }
};

struct DiskMesh {
  Mesh mesh;                       // the opened mesh; disk face i is input face i (same order)
  std::vector<int> input_vertex;   // disk vertex -> input vertex it was split from
  std::vector<int> boundary_loop;  // disk vertices in order around the one boundary loop,
                                   // following the disk's orientation (halfedge next order)
  DiskCheck check;                 // the disk check cut_open ran on `mesh` (default-constructed if it ran none)
};

}  // namespace hcut
