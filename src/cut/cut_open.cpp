#include "cut/cut_open.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include "mesh/errors.h"
#include "mesh/union_find.h"

namespace hcut {

namespace {

bool edge_is_cut(const Mesh& mesh, const std::vector<uint8_t>& in_cut, OpenMesh::EdgeHandle eh) {
  return in_cut[eh.idx()] || mesh.is_boundary(eh);
}

// Corners are face halfedges (a corner at from_vertex(h)); two corners of one vertex are in the same
// wedge when joined across a non-cut edge. Returns the union-find over halfedge indices.
UnionFind wedge_corners(const Mesh& mesh, const std::vector<uint8_t>& in_cut) {
  UnionFind uf(static_cast<int>(mesh.n_halfedges()));
  for (auto eh : mesh.edges()) {
    if (edge_is_cut(mesh, in_cut, eh)) continue;
    const auto h0 = mesh.halfedge_handle(eh, 0), h1 = mesh.halfedge_handle(eh, 1);
    // h0: A->B in f0, h1: B->A in f1. Corner of A: h0 and next(h1); corner of B: next(h0) and h1.
    uf.unite(h0.idx(), mesh.next_halfedge_handle(h1).idx());
    uf.unite(mesh.next_halfedge_handle(h0).idx(), h1.idx());
  }
  return uf;
}

void check_sizes(const Mesh& mesh, const std::vector<uint8_t>& in_cut, const char* who) {
  if (in_cut.size() != mesh.n_edges())
    throw std::invalid_argument(std::string(who) + ": cut has " + std::to_string(in_cut.size()) +
                                " edge flags for " + std::to_string(mesh.n_edges()) + " edges");
}

std::string describe(const DiskCheck& c) {
  return "V=" + std::to_string(c.vertices) + " E=" + std::to_string(c.edges) + " F=" +
         std::to_string(c.faces) + " euler=" + std::to_string(c.euler) + " boundary_loops=" +
         std::to_string(c.boundary_loops) + " components=" + std::to_string(c.components) +
         (c.manifold ? "" : " non-manifold");
}

}  // namespace

DiskCheck check_cut_opens_to_disk(const Mesh& mesh, const std::vector<uint8_t>& in_cut) {
  check_sizes(mesh, in_cut, "check_cut_opens_to_disk");
  DiskCheck c;
  UnionFind corners = wedge_corners(mesh, in_cut);
  int wedges = 0;
  std::vector<uint8_t> has_face(mesh.n_vertices(), 0);
  for (auto hh : mesh.halfedges()) {
    if (mesh.is_boundary(hh)) continue;
    has_face[mesh.from_vertex_handle(hh).idx()] = 1;
    wedges += corners.find(hh.idx()) == hh.idx();
  }
  int isolated = 0;
  for (uint8_t b : has_face) isolated += !b;
  c.vertices = wedges + isolated;
  int cut_interior = 0;
  for (auto eh : mesh.edges()) cut_interior += in_cut[eh.idx()] && !mesh.is_boundary(eh);
  c.edges = static_cast<int>(mesh.n_edges()) + cut_interior;
  c.faces = static_cast<int>(mesh.n_faces());
  c.euler = c.vertices - c.edges + c.faces;
  // Components: faces joined across non-cut edges, plus isolated vertices.
  UnionFind faces(c.faces);
  for (auto eh : mesh.edges())
    if (!edge_is_cut(mesh, in_cut, eh))
      faces.unite(mesh.face_handle(mesh.halfedge_handle(eh, 0)).idx(),
                  mesh.face_handle(mesh.halfedge_handle(eh, 1)).idx());
  c.components = isolated;
  for (int f = 0; f < c.faces; ++f) c.components += faces.find(f) == f;
  // Boundary loops of the opened mesh, traced along face halfedges of cut edges.
  std::vector<uint8_t> seen(mesh.n_halfedges(), 0);
  for (auto hh : mesh.halfedges()) {
    if (mesh.is_boundary(hh) || seen[hh.idx()] || !edge_is_cut(mesh, in_cut, mesh.edge_handle(hh)))
      continue;
    ++c.boundary_loops;
    auto h = hh;
    while (!seen[h.idx()]) {
      seen[h.idx()] = 1;
      auto n = mesh.next_halfedge_handle(h);
      while (!edge_is_cut(mesh, in_cut, mesh.edge_handle(n)))
        n = mesh.next_halfedge_handle(mesh.opposite_halfedge_handle(n));
      h = n;
    }
  }
  // Wedge splitting yields a manifold with boundary; but an edge whose ends both lie on no other
  // cut edge would be doubled between the same two vertices (a 2-gon), which no triangle mesh can
  // represent: the opened mesh is then not a valid (simple) disk.
  std::vector<int> valence(mesh.n_vertices(), 0);
  for (auto eh : mesh.edges())
    if (edge_is_cut(mesh, in_cut, eh)) {
      const auto h = mesh.halfedge_handle(eh, 0);
      ++valence[mesh.from_vertex_handle(h).idx()], ++valence[mesh.to_vertex_handle(h).idx()];
    }
  c.manifold = true;
  for (auto eh : mesh.edges()) {
    const auto h = mesh.halfedge_handle(eh, 0);
    if (in_cut[eh.idx()] && !mesh.is_boundary(eh) && valence[mesh.from_vertex_handle(h).idx()] == 1 &&
        valence[mesh.to_vertex_handle(h).idx()] == 1)
      c.manifold = false;
  }
  return c;
}

DiskCheck check_disk(const Mesh& disk) {
  DiskCheck c;
  c.vertices = static_cast<int>(disk.n_vertices());
  c.edges = static_cast<int>(disk.n_edges());
  c.faces = static_cast<int>(disk.n_faces());
  c.euler = c.vertices - c.edges + c.faces;
  UnionFind uf(c.vertices);
  for (auto eh : disk.edges()) {
    const auto h = disk.halfedge_handle(eh, 0);
    uf.unite(disk.from_vertex_handle(h).idx(), disk.to_vertex_handle(h).idx());
  }
  for (int v = 0; v < c.vertices; ++v) c.components += uf.find(v) == v;
  std::vector<uint8_t> seen(disk.n_halfedges(), 0);
  for (auto hh : disk.halfedges()) {
    if (!disk.is_boundary(hh) || seen[hh.idx()]) continue;
    ++c.boundary_loops;
    for (auto h = hh; !seen[h.idx()]; h = disk.next_halfedge_handle(h)) seen[h.idx()] = 1;
  }
  // Manifold: the faces reached by circulating around each vertex are all its faces, and it has at
  // most one boundary gap.
  std::vector<int> incident(c.vertices, 0);
  for (auto fh : disk.faces())
    for (auto vh : disk.fv_range(fh)) ++incident[vh.idx()];
  for (auto vh : disk.vertices()) {
    int fan = 0, gaps = 0;
    for (auto hh : disk.voh_range(vh)) {
      if (disk.is_boundary(hh)) ++gaps;
      else ++fan;
    }
    if (fan != incident[vh.idx()] || gaps > 1) c.manifold = false;
  }
  return c;
}

DiskMesh cut_open(const Mesh& mesh, const CutGraph& cut, const CutOpenOptions& options) {
  check_sizes(mesh, cut.in_cut, "cut_open");
  const int nv = static_cast<int>(mesh.n_vertices());
  UnionFind corners = wedge_corners(mesh, cut.in_cut);
  // Number the wedges: first wedge of each vertex (smallest face index) keeps the vertex index.
  std::vector<int> root_id(mesh.n_halfedges(), -1);
  std::vector<uint8_t> vertex_used(nv, 0);
  struct Extra { int vertex, face, root; };
  std::vector<Extra> extras;
  for (auto fh : mesh.faces())
    for (auto hh : mesh.fh_range(fh)) {
      const int r = corners.find(hh.idx());
      if (root_id[r] != -1) continue;
      const int v = mesh.from_vertex_handle(hh).idx();
      if (!vertex_used[v]) {
        vertex_used[v] = 1;
        root_id[r] = v;
      } else {
        root_id[r] = -2;  // numbered below
        extras.push_back({v, fh.idx(), r});
      }
    }
  std::stable_sort(extras.begin(), extras.end(), [](const Extra& x, const Extra& y) {
    return x.vertex != y.vertex ? x.vertex < y.vertex : x.face < y.face;
  });
  DiskMesh out;
  out.input_vertex.resize(nv + extras.size());
  for (int v = 0; v < nv; ++v) out.input_vertex[v] = v;
  for (std::size_t i = 0; i < extras.size(); ++i) {
    root_id[extras[i].root] = nv + static_cast<int>(i);
    out.input_vertex[nv + i] = extras[i].vertex;
  }
  out.mesh.reserve(out.input_vertex.size(), mesh.n_edges() + cut.edge_count(), mesh.n_faces());
  for (int i : out.input_vertex) out.mesh.add_vertex(mesh.point(mesh.vertex_handle(i)));
  std::vector<Mesh::VertexHandle> fv;
  for (auto fh : mesh.faces()) {
    fv.clear();
    for (auto hh : mesh.fh_range(fh)) fv.push_back(out.mesh.vertex_handle(root_id[corners.find(hh.idx())]));
    const auto added = out.mesh.add_face(fv);
    if (!added.is_valid() || added.idx() != fh.idx())
      throw AlgorithmError("cut_open: face " + std::to_string(fh.idx()) +
                           " could not be added to the opened mesh (non-manifold result)");
  }
  if (options.verify) {
    const DiskCheck c = check_disk(out.mesh);
    if (!c.is_disk())
      throw AlgorithmError("cut_open: the cut (" + std::to_string(cut.edge_count()) +
                           " edges) does not open the mesh into a disk: " + describe(c));
  }
  // Boundary loop in face direction: reverse of OpenMesh's boundary halfedge order.
  int start = -1;
  for (auto hh : out.mesh.halfedges()) {
    if (!out.mesh.is_boundary(hh)) continue;
    const int v = out.mesh.from_vertex_handle(hh).idx();
    if (start < 0 || out.input_vertex[v] < out.input_vertex[start] ||
        (out.input_vertex[v] == out.input_vertex[start] && v < start))
      start = v;
  }
  if (start >= 0) {
    auto h0 = out.mesh.halfedge_handle(out.mesh.vertex_handle(start));  // boundary for a boundary vertex
    if (!out.mesh.is_boundary(h0))
      for (auto hh : out.mesh.voh_range(out.mesh.vertex_handle(start)))
        if (out.mesh.is_boundary(hh)) { h0 = hh; break; }
    // Boundary halfedges run opposite to the faces: walking prev from h0 goes the face way.
    auto h = h0;
    do {
      out.boundary_loop.push_back(out.mesh.from_vertex_handle(h).idx());
      h = out.mesh.prev_halfedge_handle(h);
    } while (h != h0);
  }
  return out;
}

}  // namespace hcut
