#include "mesh/topology.h"

#include <algorithm>

namespace hcut {

ComponentLabels label_components(const Mesh& mesh) {
  ComponentLabels labels;
  labels.face.assign(mesh.n_faces(), -1);
  labels.vertex.assign(mesh.n_vertices(), -1);
  std::vector<int> stack;
  for (auto start : mesh.faces()) {
    if (labels.face[start.idx()] >= 0) continue;
    const int c = labels.count++;
    labels.face[start.idx()] = c;
    stack.assign(1, start.idx());
    while (!stack.empty()) {
      const auto f = Mesh::FaceHandle(stack.back());
      stack.pop_back();
      for (auto h : mesh.fh_range(f)) {
        labels.vertex[mesh.to_vertex_handle(h).idx()] = c;
        const auto g = mesh.opposite_face_handle(h);
        if (g.is_valid() && labels.face[g.idx()] < 0) {
          labels.face[g.idx()] = c;
          stack.push_back(g.idx());
        }
      }
    }
  }
  return labels;
}

std::vector<std::vector<int>> boundary_loops(const Mesh& mesh) {
  std::vector<std::vector<int>> loops;
  std::vector<char> seen(mesh.n_halfedges(), 0);
  for (auto h : mesh.halfedges()) {
    if (!mesh.is_boundary(h) || seen[h.idx()]) continue;
    std::vector<int> loop;
    auto g = h;
    do {
      seen[g.idx()] = 1;
      loop.push_back(g.idx());
      g = mesh.next_halfedge_handle(g);
    } while (g != h && !seen[g.idx()] && loop.size() <= mesh.n_halfedges());
    loops.push_back(std::move(loop));
  }
  return loops;  // h runs in increasing order, so each loop starts at its smallest halfedge
}

Topology compute_topology(const Mesh& mesh) {
  Topology t;
  t.vertices = static_cast<int>(mesh.n_vertices());
  t.edges = static_cast<int>(mesh.n_edges());
  t.faces = static_cast<int>(mesh.n_faces());
  t.euler = t.vertices - t.edges + t.faces;
  const ComponentLabels labels = label_components(mesh);
  t.components = labels.count;
  std::vector<long long> chi(labels.count, 0), loops(labels.count, 0);
  for (auto v : mesh.vertices())
    if (labels.vertex[v.idx()] >= 0) ++chi[labels.vertex[v.idx()]];
  for (auto f : mesh.faces()) ++chi[labels.face[f.idx()]];
  for (auto e : mesh.edges()) {
    const auto h = mesh.halfedge_handle(e, 0);
    auto f = mesh.face_handle(h);
    if (!f.is_valid()) f = mesh.opposite_face_handle(h);
    if (f.is_valid()) --chi[labels.face[f.idx()]];
  }
  for (const auto& loop : boundary_loops(mesh)) {
    ++t.boundary_loops;
    const auto f = mesh.opposite_face_handle(Mesh::HalfedgeHandle(loop[0]));
    if (f.is_valid()) ++loops[labels.face[f.idx()]];
  }
  for (int c = 0; c < labels.count; ++c) t.genus += static_cast<int>((2 - chi[c] - loops[c]) / 2);
  return t;
}

}  // namespace hcut
