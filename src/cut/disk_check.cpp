// The disk check: see disk_check.h.
#include "cut/disk_check.h"

#include <stdexcept>
#include <string>

#include "mesh/detail/union_find.h"

namespace hcut {

namespace {

// The counts of the opened mesh, and the number of vertices that split into several wedges.
DiskCheck opened_counts(const MeshConnectivity& a, const std::vector<uint8_t>& in_cut, int& split_vertices) {
  const int ne = a.n_edges, nh = 2 * ne;
  std::vector<uint8_t> cut(ne);
  for (int e = 0; e < ne; ++e) cut[e] = in_cut[e] || a.is_boundary_edge(e);
  // Corners are face halfedges (the corner at from(h)); two corners of one vertex are in the same
  // wedge when joined across an uncut edge: with h0 = A->B in f0 and h1 = B->A in f1, A's corners
  // are h0 and next(h1), B's are next(h0) and h1.
  UnionFind corners(nh);
  for (int e = 0; e < ne; ++e) {
    if (cut[e]) continue;
    corners.unite(2 * e, a.next(2 * e + 1));
    corners.unite(a.next(2 * e), 2 * e + 1);
  }
  DiskCheck c;
  std::vector<int> wedges_at(a.n_vertices, 0);
  int wedges = 0;
  for (int h = 0; h < nh; ++h) {
    if (a.face(h) < 0 || corners.find(h) != h) continue;
    ++wedges, ++wedges_at[a.from(h)];
  }
  int isolated = 0;
  split_vertices = 0;
  for (int v = 0; v < a.n_vertices; ++v) {
    isolated += wedges_at[v] == 0;
    split_vertices += wedges_at[v] > 1;
  }
  c.vertices = wedges + isolated;
  int cut_interior = 0;
  for (int e = 0; e < ne; ++e) cut_interior += in_cut[e] && !a.is_boundary_edge(e);
  c.edges = ne + cut_interior;
  c.faces = a.n_faces;
  c.euler = c.vertices - c.edges + c.faces;

  UnionFind faces(c.faces);
  for (int e = 0; e < ne; ++e)
    if (!cut[e]) faces.unite(a.edge_face[2 * e], a.edge_face[2 * e + 1]);
  c.components = isolated;
  for (int f = 0; f < c.faces; ++f) c.components += faces.find(f) == f;

  // Boundary loops: from a face halfedge of a cut edge, the next one around the opened face's side
  // is found by turning around the vertex across uncut edges.
  std::vector<uint8_t> seen(nh, 0);
  for (int h0 = 0; h0 < nh; ++h0) {
    if (a.face(h0) < 0 || seen[h0] || !cut[h0 >> 1]) continue;
    ++c.boundary_loops;
    for (int h = h0; !seen[h];) {
      seen[h] = 1;
      int n = a.next(h);
      while (!cut[n >> 1]) n = a.next(n ^ 1);
      h = n;
    }
  }

  // A cut interior edge whose two ends lie on no other cut edge would open into a 2-gon.
  std::vector<int> valence(a.n_vertices, 0);
  for (int e = 0; e < ne; ++e)
    if (cut[e]) ++valence[a.edge_vertex[2 * e]], ++valence[a.edge_vertex[2 * e + 1]];
  c.manifold = true;
  for (int e = 0; e < ne; ++e)
    if (in_cut[e] && !a.is_boundary_edge(e) && valence[a.edge_vertex[2 * e]] == 1 &&
        valence[a.edge_vertex[2 * e + 1]] == 1)
      c.manifold = false;
  return c;
}

}  // namespace

DiskCheck check_cut_opens_to_disk(const MeshConnectivity& mesh, const std::vector<uint8_t>& in_cut) {
  if (in_cut.size() != static_cast<std::size_t>(mesh.n_edges))
    throw std::invalid_argument("check_cut_opens_to_disk: cut has " + std::to_string(in_cut.size()) +
                                " edge flags for " + std::to_string(mesh.n_edges) + " edges");
  int split = 0;
  return opened_counts(mesh, in_cut, split);
}

DiskCheck check_cut_opens_to_disk(const Mesh& mesh, const std::vector<uint8_t>& in_cut) {
  if (in_cut.size() != mesh.n_edges())
    throw std::invalid_argument("check_cut_opens_to_disk: cut has " + std::to_string(in_cut.size()) +
                                " edge flags for " + std::to_string(mesh.n_edges()) + " edges");
  return check_cut_opens_to_disk(build_mesh_connectivity(mesh), in_cut);
}

DiskCheck check_disk(const Mesh& disk) {
  const MeshConnectivity a = build_mesh_connectivity(disk);
  int split = 0;
  DiskCheck c = opened_counts(a, std::vector<uint8_t>(a.n_edges, 0), split);
  c.vertices = a.n_vertices;
  c.euler = c.vertices - c.edges + c.faces;
  if (split > 0) c.manifold = false;
  return c;
}

}  // namespace hcut
