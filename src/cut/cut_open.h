// Opening a mesh along a cut graph into a disk (the disk check itself is in disk_check.h).
// Each vertex is split once per wedge of faces around it: a wedge is a maximal fan of faces joined
// across edges not in the cut. This also covers vertices on the input boundary and vertices where
// several cut branches meet.
#pragma once

#include <cstdint>
#include <vector>

#include "cut/cut_graph.h"
#include "cut/disk_check.h"
#include "cut/disk_mesh.h"
#include "mesh/mesh.h"

namespace hcut {

struct CutOpenOptions {
  bool verify = true;  // run check_disk (kept in DiskMesh::check); throw AlgorithmError if not a disk
};

// Disk face i is input face i (same corner order); disk vertex v < n_vertices is the first wedge
// (in face order) of input vertex v, further wedges are numbered after all input vertices in order
// of (input vertex, first face). boundary_loop starts at the disk vertex of smallest input index
// (then smallest disk index) and goes the way the faces run: each (loop[i], loop[i+1]) is a
// halfedge of a disk face, i.e. counter-clockwise when the disk is laid out with positive area.
// Preconditions: triangle mesh; cut.in_cut.size() == n_edges (std::invalid_argument otherwise).
// Throws AlgorithmError with the check's counts when verify is on and the result is not a disk.
DiskMesh cut_open(const Mesh& mesh, const CutGraph& cut, const CutOpenOptions& options = {});

}  // namespace hcut
