#include "cut/mesh_arrays.h"

#include <string>

#include "mesh/errors.h"

namespace hcut::detail {

MeshArrays build_mesh_arrays(const Mesh& mesh) {
  // Handles are made from indices directly (edge e has halfedges 2e, 2e+1 in OpenMesh's array
  // kernel): the index-to-handle accessors check validity out of line and dominated the cost.
  using HH = OpenMesh::HalfedgeHandle;
  MeshArrays a;
  a.n_vertices = static_cast<int>(mesh.n_vertices());
  a.n_edges = static_cast<int>(mesh.n_edges());
  a.n_faces = static_cast<int>(mesh.n_faces());
  a.edge_vertex.resize(2 * a.n_edges);
  a.edge_face.resize(2 * a.n_edges);
  for (int e = 0; e < a.n_edges; ++e) {
    const HH h0(2 * e), h1(2 * e + 1);
    a.edge_vertex[2 * e] = mesh.to_vertex_handle(h1).idx();
    a.edge_vertex[2 * e + 1] = mesh.to_vertex_handle(h0).idx();
    a.edge_face[2 * e] = mesh.face_handle(h0).idx();
    a.edge_face[2 * e + 1] = mesh.face_handle(h1).idx();
  }
  a.face_edge.resize(3 * a.n_faces);
  a.face_vertex.resize(3 * a.n_faces);
  for (int f = 0; f < a.n_faces; ++f) {
    const HH h = mesh.halfedge_handle(OpenMesh::FaceHandle(f));
    HH hk = h;
    int k = 0;
    do {
      if (k == 3) throw InputError("cut: face " + std::to_string(f) + " is not a triangle");
      a.face_edge[3 * f + k] = hk.idx() >> 1;
      a.face_vertex[3 * f + k] = mesh.to_vertex_handle(mesh.opposite_halfedge_handle(hk)).idx();
      ++k;
      hk = mesh.next_halfedge_handle(hk);
    } while (hk != h);
    if (k != 3) throw InputError("cut: face " + std::to_string(f) + " is not a triangle");
  }
  a.vertex_begin.assign(a.n_vertices + 1, 0);
  for (int e = 0; e < a.n_edges; ++e) {
    ++a.vertex_begin[a.edge_vertex[2 * e] + 1];
    ++a.vertex_begin[a.edge_vertex[2 * e + 1] + 1];
  }
  for (int v = 0; v < a.n_vertices; ++v) a.vertex_begin[v + 1] += a.vertex_begin[v];
  a.vertex_edges.resize(2 * a.n_edges);
  std::vector<int> fill(a.vertex_begin.begin(), a.vertex_begin.end() - 1);
  for (int e = 0; e < a.n_edges; ++e) {  // increasing e => each vertex's list is sorted
    a.vertex_edges[fill[a.edge_vertex[2 * e]]++] = e;
    a.vertex_edges[fill[a.edge_vertex[2 * e + 1]]++] = e;
  }
  return a;
}

}  // namespace hcut::detail
