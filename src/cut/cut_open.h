// Opening a mesh along a cut graph into a disk, and the disk check (NOTES.md §1 "Disk check").
// Each vertex is split once per wedge of faces around it: a wedge is a maximal fan of faces joined
// across edges not in the cut. This also covers vertices on the input boundary and vertices where
// several cut branches meet.
#pragma once

#include <cstdint>
#include <vector>

#include "cut/cut_graph.h"
#include "cut/disk_mesh.h"
#include "mesh/mesh.h"

namespace hcut {

struct CutOpenOptions {
  bool verify = true;  // run check_disk and throw AlgorithmError when the result is not a disk
};

// Disk face i is input face i (same corner order); disk vertex v < n_vertices is the first wedge
// (in face order) of input vertex v, further wedges are numbered after all input vertices in order
// of (input vertex, first face). boundary_loop starts at the disk vertex of smallest input index
// (then smallest disk index) and goes the way the faces run: each (loop[i], loop[i+1]) is a
// halfedge of a disk face, i.e. counter-clockwise when the disk is laid out with positive area.
// Preconditions: triangle mesh; cut.in_cut.size() == n_edges (std::invalid_argument otherwise).
// Throws AlgorithmError with the check's counts when verify is on and the result is not a disk.
DiskMesh cut_open(const Mesh& mesh, const CutGraph& cut, const CutOpenOptions& options = {});

// χ = V - E + F, boundary loops, connected components (of vertices via edges, isolated vertices
// count), manifold (every vertex a single fan, at most one boundary gap).
DiskCheck check_disk(const Mesh& disk);

// Fast combinatorial version for use in loops (loop shortening): the counts the opened mesh would
// have, without building it. Same precondition as cut_open.
DiskCheck check_cut_opens_to_disk(const Mesh& mesh, const std::vector<uint8_t>& in_cut);

}  // namespace hcut
