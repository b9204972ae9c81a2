#include "cut/cut_open.h"

#include <algorithm>
#include <array>
#include <numeric>
#include <stdexcept>
#include <string>

#include "mesh/detail/halfedge_builder.h"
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
  // The faces in input order, as add_face per face would add them (halfedge_builder.h). Each
  // corner's edge is named by the input edge and, for a cut or boundary edge, the side: the two
  // sides of a cut edge are two disk edges unless both ends stayed joined (then add_face finds the
  // first side's edge for the second, so they share a name). The input has one edge per vertex
  // pair, so no two input edges meet in one disk edge.
  const int nf = static_cast<int>(mesh.n_faces()), ne = static_cast<int>(mesh.n_edges());
  std::vector<int> disk_vertex(mesh.n_halfedges());  // of the corner at from_vertex(h), for face halfedges
  for (auto fh : mesh.faces())
    for (auto hh : mesh.fh_range(fh)) disk_vertex[hh.idx()] = root_id[corners.find(hh.idx())];
  std::vector<std::array<int, 3>> triangles(nf);
  std::vector<int> edge_of_corner(3 * static_cast<std::size_t>(nf));
  for (auto fh : mesh.faces()) {
    int k = 0;
    for (auto hh : mesh.fh_range(fh)) {
      const int h = hh.idx(), e = h >> 1;
      triangles[fh.idx()][k] = disk_vertex[h];
      int name = e;
      if ((h & 1) && edge_is_cut(mesh, cut.in_cut, OpenMesh::EdgeHandle(e))) {
        const int o = h ^ 1;  // the other side, when it has a face: same ends iff both stayed joined
        const bool joined = !mesh.is_boundary(Mesh::HalfedgeHandle(o)) &&
                            disk_vertex[h] == disk_vertex[mesh.next_halfedge_handle(Mesh::HalfedgeHandle(o)).idx()] &&
                            disk_vertex[o] == disk_vertex[mesh.next_halfedge_handle(hh).idx()];
        if (!joined) name = ne + e;
      }
      edge_of_corner[3 * static_cast<std::size_t>(fh.idx()) + k++] = name;
    }
  }
  const detail::HalfedgeBuildResult built = detail::build_halfedges(out.mesh, triangles, edge_of_corner, 2 * ne);
  if (!built.ok)
    throw AlgorithmError("cut_open: face " + std::to_string(built.refused_triangle) +
                         " could not be added to the opened mesh (non-manifold result)");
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
