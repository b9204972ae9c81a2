// The halfedge connectivity of a list of validated triangles, built in flat arrays and written into
// the Mesh at once, instead of one OpenMesh add_face call per triangle (which finds each edge by
// circulating around a vertex and grows every property array one element at a time).
//
// The result is the one add_face gives, handle for handle: the same edge numbering (an edge is
// created by the first triangle that uses it, halfedge 2e running that triangle's way), the same
// next/prev links, face halfedges and vertex halfedges: the arrays go through add_face's own steps
// (its boundary re-linking and its choice of each vertex's outgoing halfedge), without its checks'
// costs. Its refusals are kept too: a triangle add_face would refuse is reported, not added.
#pragma once

#include <array>
#include <vector>

#include "mesh/mesh.h"

namespace hcut::detail {

struct HalfedgeBuildResult {
  bool ok = true;
  int refused_triangle = -1;  // the first triangle add_face would have refused (when !ok)
};

// mesh: its vertices added, no edges or faces yet. triangles: corners in mesh vertex indices, in
// the order they become faces. edge_of_corner[3 t + k]: a number in [0, n_edge_ids) naming the
// undirected edge from corner k to corner k + 1 of triangle t (the same number for both triangles
// of an edge). On failure the mesh is left without edges and faces.
HalfedgeBuildResult build_halfedges(Mesh& mesh, const std::vector<std::array<int, 3>>& triangles,
                                    const std::vector<int>& edge_of_corner, int n_edge_ids);

}  // namespace hcut::detail
