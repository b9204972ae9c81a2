#include "mesh/component.h"

#include "mesh/errors.h"
#include "mesh/topology.h"

namespace hcut {

Submesh extract_component(const Mesh& mesh, int vertex) {
  if (vertex < 0 || vertex >= static_cast<int>(mesh.n_vertices()))
    throw InputError("vertex " + std::to_string(vertex) + " is out of range (the mesh has " +
                     std::to_string(mesh.n_vertices()) + " vertices)");
  const ComponentLabels labels = label_components(mesh);
  const int c = labels.vertex[vertex];
  if (c < 0) throw InputError("vertex " + std::to_string(vertex) + " is used by no face (it is part of no component)");
  Submesh sub;
  std::vector<int> new_index(mesh.n_vertices(), -1);
  for (auto v : mesh.vertices())
    if (labels.vertex[v.idx()] == c) {
      new_index[v.idx()] = static_cast<int>(sub.input_vertex.size());
      sub.input_vertex.push_back(v.idx());
      sub.mesh.add_vertex(mesh.point(v));
    }
  std::vector<Mesh::VertexHandle> vh;
  for (auto f : mesh.faces()) {
    if (labels.face[f.idx()] != c) continue;
    vh.clear();
    for (auto v : mesh.fv_range(f)) vh.push_back(Mesh::VertexHandle(new_index[v.idx()]));
    const auto nf = sub.mesh.add_face(vh);
    if (!nf.is_valid()) throw AlgorithmError("extract_component: could not copy face " + std::to_string(f.idx()));
    sub.input_face.push_back(f.idx());
  }
  return sub;
}

}  // namespace hcut
