#include "cut/cut_open.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include "mesh/errors.h"
#include "mesh/detail/union_find.h"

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
    throw std::invalid_argument(std::string(who) + ": cut has " + std::to_string(in_cut.size()) + " edge flags for " +
                                std::to_string(mesh.n_edges()) + " edges");
}

std::string describe(const DiskCheck& c) {
  return "V=" + std::to_string(c.vertices) + " E=" + std::to_string(c.edges) + " F=" + std::to_string(c.faces) +
         " euler=" + std::to_string(c.euler) + " boundary_loops=" + std::to_string(c.boundary_loops) +
         " components=" + std::to_string(c.components) + (c.manifold ? "" : " non-manifold");
}

}  // namespace

DiskMesh cut_open(const Mesh& mesh, const CutGraph& cut, const CutOpenOptions& options) {
  check_sizes(mesh, cut.in_cut, "cut_open");
  const int nv = static_cast<int>(mesh.n_vertices());
  UnionFind corners = wedge_corners(mesh, cut.in_cut);
  // Number the wedges: first wedge of each vertex (smallest face index) keeps the vertex index.
  std::vector<int> root_id(mesh.n_halfedges(), -1);
  std::vector<uint8_t> vertex_used(nv, 0);
  struct Extra {
    int vertex, face, root;
  };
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
    const DiskCheck c = out.check = check_disk(out.mesh);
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
        if (out.mesh.is_boundary(hh)) {
          h0 = hh;
          break;
        }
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
