#include "mesh/detail/halfedge_builder.h"

#include <utility>

namespace hcut::detail {
namespace {

// The connectivity being built: halfedge h and its opposite h ^ 1 make edge h / 2.
struct Halfedges {
  std::vector<int> to, next, prev, face;
  std::vector<int> vertex_halfedge;  // outgoing, -1 while the vertex is isolated
  std::vector<int> face_halfedge;

  int opposite(int h) const { return h ^ 1; }
  bool boundary_halfedge(int h) const { return face[h] < 0; }
  // add_face's notion: isolated, or its outgoing halfedge lies on the boundary.
  bool boundary_vertex(int v) const {
    const int h = vertex_halfedge[v];
    return h < 0 || face[h] < 0;
  }
  int new_edge(int from, int towards) {
    const int h = static_cast<int>(to.size());
    to.push_back(towards), to.push_back(from);
    for (auto* a : {&next, &prev, &face}) a->push_back(-1), a->push_back(-1);
    return h;
  }
  void link(int h, int n) { next[h] = n, prev[n] = h; }
  // The first boundary halfedge leaving v in OpenMesh's outgoing circulation order (clockwise:
  // h -> next(opposite(h)), from v's halfedge), made v's halfedge.
  void adjust_outgoing(int v) {
    const int start = vertex_halfedge[v];
    if (start < 0) return;
    int h = start;
    do {
      if (face[h] < 0) {
        vertex_halfedge[v] = h;
        return;
      }
      h = next[opposite(h)];
    } while (h != start && h >= 0);
  }
};

}  // namespace

HalfedgeBuildResult build_halfedges(Mesh& mesh, const std::vector<std::array<int, 3>>& triangles,
                                    const std::vector<int>& edge_of_corner, int n_edge_ids) {
  HalfedgeBuildResult result;
  const int nt = static_cast<int>(triangles.size());
  Halfedges m;
  m.vertex_halfedge.assign(mesh.n_vertices(), -1);
  m.face_halfedge.reserve(nt);
  for (auto* a : {&m.to, &m.next, &m.prev, &m.face}) a->reserve(3 * static_cast<size_t>(nt) + 6);
  std::vector<int> halfedge_of_edge(n_edge_ids, -1);  // the edge's halfedge 2e, once created
  std::vector<std::pair<int, int>> links;             // (h, next) to set, in add_face's order
  links.reserve(18);

  for (int t = 0; t < nt; ++t) {
    const std::array<int, 3>& v = triangles[t];
    int he[3];
    bool is_new[3], needs_adjust[3] = {false, false, false};
    // The checks add_face makes: every corner on the boundary, every existing edge too.
    for (int i = 0; i < 3; ++i) {
      if (!m.boundary_vertex(v[i])) return result.ok = false, result.refused_triangle = t, result;
      const int h0 = halfedge_of_edge[edge_of_corner[3 * t + i]];
      he[i] = h0 < 0 ? -1 : (m.to[h0] == v[(i + 1) % 3] ? h0 : m.opposite(h0));
      is_new[i] = he[i] < 0;
      if (!is_new[i] && !m.boundary_halfedge(he[i])) return result.ok = false, result.refused_triangle = t, result;
    }
    links.clear();
    // Two existing edges at a corner that do not follow each other: move the patch between them
    // into another gap of the corner's boundary.
    for (int i = 0; i < 3; ++i) {
      const int ii = (i + 1) % 3;
      if (is_new[i] || is_new[ii]) continue;
      const int inner_prev = he[i], inner_next = he[ii];
      if (m.next[inner_prev] == inner_next) continue;
      int boundary_prev = m.opposite(inner_next);
      do
        boundary_prev = m.opposite(m.next[boundary_prev]);
      while (!m.boundary_halfedge(boundary_prev));
      const int boundary_next = m.next[boundary_prev];
      if (boundary_prev == inner_prev) return result.ok = false, result.refused_triangle = t, result;
      links.emplace_back(boundary_prev, m.next[inner_prev]);
      links.emplace_back(m.prev[inner_next], boundary_next);
      links.emplace_back(inner_prev, inner_next);
    }
    for (int i = 0; i < 3; ++i)
      if (is_new[i]) {
        he[i] = m.new_edge(v[i], v[(i + 1) % 3]);
        halfedge_of_edge[edge_of_corner[3 * t + i]] = he[i];
      }
    const int f = static_cast<int>(m.face_halfedge.size());
    m.face_halfedge.push_back(he[2]);
    for (int i = 0; i < 3; ++i) {
      const int ii = (i + 1) % 3;
      const int corner = v[ii];
      const int inner_prev = he[i], inner_next = he[ii];
      const int kind = (is_new[i] ? 1 : 0) | (is_new[ii] ? 2 : 0);
      if (kind) {
        const int outer_prev = m.opposite(inner_next), outer_next = m.opposite(inner_prev);
        if (kind == 1) {  // the edge into the corner is new, the one out of it existed
          links.emplace_back(m.prev[inner_next], outer_next);
          m.vertex_halfedge[corner] = outer_next;
        } else if (kind == 2) {  // the edge out of the corner is new
          const int boundary_next = m.next[inner_prev];
          links.emplace_back(outer_prev, boundary_next);
          m.vertex_halfedge[corner] = boundary_next;
        } else if (m.vertex_halfedge[corner] < 0) {  // both new, the corner was isolated
          m.vertex_halfedge[corner] = outer_next;
          links.emplace_back(outer_prev, outer_next);
        } else {  // both new, at a corner already on the boundary
          const int boundary_next = m.vertex_halfedge[corner];
          links.emplace_back(m.prev[boundary_next], outer_next);
          links.emplace_back(outer_prev, boundary_next);
        }
        links.emplace_back(inner_prev, inner_next);
      } else {
        needs_adjust[ii] = m.vertex_halfedge[corner] == inner_next;
      }
      m.face[he[i]] = f;
    }
    for (const auto& [h, n] : links) m.link(h, n);
    for (int i = 0; i < 3; ++i)
      if (needs_adjust[i]) m.adjust_outgoing(v[i]);
  }

  const int nh = static_cast<int>(m.to.size());
  mesh.resize(mesh.n_vertices(), static_cast<size_t>(nh / 2), static_cast<size_t>(nt));
  for (int h = 0; h < nh; ++h) {
    const Mesh::HalfedgeHandle hh(h);
    mesh.set_vertex_handle(hh, Mesh::VertexHandle(m.to[h]));
    mesh.set_next_halfedge_handle(hh, Mesh::HalfedgeHandle(m.next[h]));
    if (m.face[h] >= 0) mesh.set_face_handle(hh, Mesh::FaceHandle(m.face[h]));
  }
  for (int v = 0; v < static_cast<int>(m.vertex_halfedge.size()); ++v)
    if (m.vertex_halfedge[v] >= 0) mesh.set_halfedge_handle(Mesh::VertexHandle(v), Mesh::HalfedgeHandle(m.vertex_halfedge[v]));
  for (int f = 0; f < nt; ++f) mesh.set_halfedge_handle(Mesh::FaceHandle(f), Mesh::HalfedgeHandle(m.face_halfedge[f]));
  return result;
}

}  // namespace hcut::detail
