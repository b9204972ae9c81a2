// The disk's connectivity as flat arrays, and its faces' 3D areas, built once per map for the
// passes that every stretch reweighting iteration repeats (the faces' stretch, the vertex stretch,
// the reweighting): three vertex indices per face and each vertex's outgoing halfedges read from
// arrays, in place of OpenMesh's circulators. Each list keeps its circulator's order, so every sum over it is formed
// in the same order as before (the same bits).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "mesh/mesh.h"

namespace hcut::detail {

struct DiskTables {
  // The vertices of face f as fv_range lists them; empty when a face is not a triangle (the first
  // such face is non_triangle, -1 when there is none).
  std::vector<std::array<int, 3>> face_vertex;
  int non_triangle = -1;
  // Of each face (with face_vertex): the 3D triangle's area and degeneracy (triangle_surface(),
  // face_stretch.h), which do not change from one map to the next.
  std::vector<double> face_area3d;
  std::vector<uint8_t> face_degenerate3d;
  // Vertex v's outgoing halfedges (voh_range's order) are slots [outgoing_begin[v],
  // outgoing_begin[v + 1]): the halfedge and the vertex it points to.
  std::vector<int> outgoing_begin, outgoing_halfedge, outgoing_to;
};

// The tables of `disk`; without `faces` or `outgoing` that part stays empty (non_triangle -1).
DiskTables disk_tables(const Mesh& disk, bool faces = true, bool outgoing = true);

}  // namespace hcut::detail
