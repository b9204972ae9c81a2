// Flat index arrays of a triangle mesh (edge -> vertices/faces, face -> edges), built once so the
// cut algorithms' inner loops run on plain vectors instead of OpenMesh circulators.
#pragma once

#include <vector>

#include "mesh/mesh.h"

namespace hcut::detail {

struct MeshArrays {
  int n_vertices = 0, n_edges = 0, n_faces = 0;
  std::vector<int> edge_vertex;  // 2 per edge: from/to of halfedge(e, 0)
  std::vector<int> edge_face;    // 2 per edge: face of halfedge(e, 0) / (e, 1); -1 on the boundary side
  std::vector<int> face_edge;    // 3 per face, in halfedge order starting at face's halfedge
  std::vector<int> face_vertex;  // 3 per face: from-vertex of the same halfedges
  std::vector<int> vertex_begin; // CSR vertex -> incident edges (sorted by edge index)
  std::vector<int> vertex_edges;

  bool is_boundary_edge(int e) const { return edge_face[2 * e] < 0 || edge_face[2 * e + 1] < 0; }
  int other_vertex(int e, int v) const {
    return edge_vertex[2 * e] == v ? edge_vertex[2 * e + 1] : edge_vertex[2 * e];
  }
};

// Precondition: `mesh` is a triangle mesh (every face has 3 vertices); throws InputError otherwise.
MeshArrays build_mesh_arrays(const Mesh& mesh);

}  // namespace hcut::detail
