// build_mesh_connectivity: see mesh_connectivity.h.
#include "mesh/mesh_connectivity.h"

#include <cmath>
#include <string>

#include "mesh/errors.h"

namespace hcut {

MeshConnectivity build_mesh_connectivity(const Mesh& mesh) {
  // Handles are made from indices directly (edge e has halfedges 2e, 2e + 1 in OpenMesh's array
  // kernel): the index-to-handle accessors check validity out of line.
  using HH = OpenMesh::HalfedgeHandle;
  MeshConnectivity c;
  c.n_vertices = static_cast<int>(mesh.n_vertices());
  c.n_edges = static_cast<int>(mesh.n_edges());
  c.n_faces = static_cast<int>(mesh.n_faces());
  const int nh = 2 * c.n_edges;
  c.halfedge_to.resize(nh);
  c.halfedge_face.resize(nh);
  c.halfedge_next.resize(nh);
  for (int h = 0; h < nh; ++h) {
    c.halfedge_to[h] = mesh.to_vertex_handle(HH(h)).idx();
    c.halfedge_face[h] = mesh.face_handle(HH(h)).idx();
    c.halfedge_next[h] = mesh.next_halfedge_handle(HH(h)).idx();
  }
  c.edge_vertex.resize(nh);
  c.edge_face.resize(nh);
  for (int e = 0; e < c.n_edges; ++e) {
    c.edge_vertex[2 * e] = c.halfedge_to[2 * e + 1];
    c.edge_vertex[2 * e + 1] = c.halfedge_to[2 * e];
    c.edge_face[2 * e] = c.halfedge_face[2 * e];
    c.edge_face[2 * e + 1] = c.halfedge_face[2 * e + 1];
  }
  c.face_edge.resize(3 * static_cast<std::size_t>(c.n_faces));
  c.face_vertex.resize(3 * static_cast<std::size_t>(c.n_faces));
  for (int f = 0; f < c.n_faces; ++f) {
    const int h = mesh.halfedge_handle(OpenMesh::FaceHandle(f)).idx();
    int hk = h, k = 0;
    do {
      if (k == 3) throw InputError("mesh: face " + std::to_string(f) + " is not a triangle");
      c.face_edge[3 * f + k] = hk >> 1;
      c.face_vertex[3 * f + k] = c.halfedge_to[hk ^ 1];
      ++k;
      hk = c.halfedge_next[hk];
    } while (hk != h);
    if (k != 3) throw InputError("mesh: face " + std::to_string(f) + " is not a triangle");
  }
  c.vertex_begin.assign(c.n_vertices + 1, 0);
  for (int e = 0; e < c.n_edges; ++e) {
    ++c.vertex_begin[c.edge_vertex[2 * e] + 1];
    ++c.vertex_begin[c.edge_vertex[2 * e + 1] + 1];
  }
  for (int v = 0; v < c.n_vertices; ++v) c.vertex_begin[v + 1] += c.vertex_begin[v];
  c.vertex_edges.resize(nh);
  std::vector<int> fill(c.vertex_begin.begin(), c.vertex_begin.end() - 1);
  for (int e = 0; e < c.n_edges; ++e) {  // increasing e => each vertex's row is sorted
    c.vertex_edges[fill[c.edge_vertex[2 * e]]++] = e;
    c.vertex_edges[fill[c.edge_vertex[2 * e + 1]]++] = e;
  }

  // Geometry. An edge's length is |to(2e) - from(2e)|, as Mesh::calc_edge_length computes it.
  c.edge_length.resize(c.n_edges);
  for (int e = 0; e < c.n_edges; ++e) {
    const Vec3& to = mesh.point(OpenMesh::VertexHandle(c.halfedge_to[2 * e]));
    const Vec3& from = mesh.point(OpenMesh::VertexHandle(c.halfedge_to[2 * e + 1]));
    c.edge_length[e] = (to - from).norm();
  }
  c.corner_angle.assign(nh, 0.0);
  for (int h = 0; h < nh; ++h) {
    if (c.halfedge_face[h] < 0) continue;
    const Vec3& apex = mesh.point(OpenMesh::VertexHandle(c.halfedge_to[c.halfedge_next[h]]));
    const Vec3 u = mesh.point(OpenMesh::VertexHandle(c.from(h))) - apex;
    const Vec3 w = mesh.point(OpenMesh::VertexHandle(c.halfedge_to[h])) - apex;
    c.corner_angle[h] = std::atan2((u % w).norm(), u | w);
  }
  return c;
}

}  // namespace hcut
