// The mesh's connectivity and cached geometry as flat arrays, built once from the OpenMesh mesh, so
// that the geodesic, cut and param algorithms run their inner loops on plain vectors instead of
// handles and circulators, and all read the same numbering.
//
// Numbering is OpenMesh's array kernel's: vertex, edge, face and halfedge indices are handle.idx(),
// and edge e has halfedges 2e and 2e + 1, so twin(h) = h ^ 1 and edge(h) = h >> 1.
#pragma once

#include <vector>

#include "mesh/mesh.h"

namespace hcut {

struct MeshConnectivity {
  int n_vertices = 0, n_edges = 0, n_faces = 0;

  // Per halfedge: its to-vertex, its face (-1 on the boundary side) and the next halfedge of its
  // face or boundary loop.
  std::vector<int> halfedge_to, halfedge_face, halfedge_next;

  // Per edge, two each: edge_vertex[2e] = from(2e), edge_vertex[2e + 1] = to(2e);
  // edge_face[2e + s] = face(2e + s).
  std::vector<int> edge_vertex, edge_face;
  // Per face, three each, in halfedge order starting at the face's OpenMesh halfedge: the edges and
  // the from-vertices of those halfedges.
  std::vector<int> face_edge, face_vertex;
  // Vertex -> incident edges (compressed rows, each row sorted by edge index).
  std::vector<int> vertex_begin, vertex_edges;

  // Cached geometry: edge lengths, and per halfedge of a face the interior angle of that face at the
  // vertex opposite the halfedge (radians, atan2 of the two edge vectors; 0 on boundary halfedges).
  // The corner at from(h) in face(h) is therefore corner_angle[next(h)].
  std::vector<double> edge_length;
  std::vector<double> corner_angle;

  static int twin(int h) { return h ^ 1; }
  static int edge(int h) { return h >> 1; }
  int to(int h) const { return halfedge_to[h]; }
  int from(int h) const { return halfedge_to[h ^ 1]; }
  int face(int h) const { return halfedge_face[h]; }
  int next(int h) const { return halfedge_next[h]; }
  // The previous halfedge of a face halfedge (faces are triangles).
  int prev_in_face(int h) const { return halfedge_next[halfedge_next[h]]; }
  int n_halfedges() const { return 2 * n_edges; }

  bool is_boundary_edge(int e) const { return edge_face[2 * e] < 0 || edge_face[2 * e + 1] < 0; }
  int other_vertex(int e, int v) const { return edge_vertex[2 * e] == v ? edge_vertex[2 * e + 1] : edge_vertex[2 * e]; }
};

// Builds the arrays of `mesh`.
// Precondition: every face of `mesh` is a triangle; throws InputError naming the face otherwise.
MeshConnectivity build_mesh_connectivity(const Mesh& mesh);

}  // namespace hcut
