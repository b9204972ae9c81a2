// The disk check (NOTES.md §1 "Disk check"): does a mesh, opened along a set of cut edges, become one
// topological disk? One test, on flat connectivity, serves the prediction before opening (loop
// shortening, the cut methods) and the certificate of a mesh already opened (cut_open, which runs it
// with no cut edge on the disk it built).
//
// The mesh opened along the cut: each vertex splits once per wedge (a maximal fan of its faces
// joined across edges that are neither cut nor input boundary), each cut interior edge doubles.
// Reported: χ = V - E + F of that mesh, its boundary loops (traced along the face halfedges of cut
// and boundary edges), its components (faces joined across uncut edges, plus isolated vertices), and
// `manifold`, false when a cut interior edge has both ends on no other cut or boundary edge (it would
// open into a 2-gon, which no triangle mesh represents).
#pragma once

#include <cstdint>
#include <vector>

#include "cut/disk_mesh.h"
#include "mesh/mesh.h"
#include "mesh/mesh_connectivity.h"

namespace hcut {

// The counts `mesh` opened along `in_cut` (one flag per edge) would have, without building it.
// Precondition: in_cut.size() == n_edges (std::invalid_argument otherwise).
DiskCheck check_cut_opens_to_disk(const MeshConnectivity& mesh, const std::vector<uint8_t>& in_cut);
DiskCheck check_cut_opens_to_disk(const Mesh& mesh, const std::vector<uint8_t>& in_cut);

// The check of an opened mesh: the same test with no cut edge, and `manifold` also false when a
// vertex has more than one fan (a vertex that opening with no cut would split). V is the mesh's
// vertex count.
DiskCheck check_disk(const Mesh& disk);

}  // namespace hcut
