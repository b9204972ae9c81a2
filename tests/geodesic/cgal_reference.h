// CGAL's Surface_mesh_shortest_path (Xin & Wang's exact algorithm) on our Mesh: the independent
// reference the exact engine is checked and benchmarked against (test/benchmark-only dependency).
#pragma once

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>

#include <limits>
#include <vector>

#include "mesh/mesh.h"

namespace hcut::test {

using CgalKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalMesh = CGAL::Surface_mesh<CgalKernel::Point_3>;
using CgalTraits = CGAL::Surface_mesh_shortest_path_traits<CgalKernel, CgalMesh>;
using CgalShortestPath = CGAL::Surface_mesh_shortest_path<CgalTraits>;

// Same vertex and face order as `mesh`.
inline CgalMesh to_cgal(const Mesh& mesh) {
  CgalMesh out;
  std::vector<CgalMesh::Vertex_index> vs;
  vs.reserve(mesh.n_vertices());
  for (const auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    vs.push_back(out.add_vertex(CgalKernel::Point_3(p[0], p[1], p[2])));
  }
  for (const auto f : mesh.faces()) {
    std::vector<CgalMesh::Vertex_index> c;
    for (const auto v : mesh.fv_range(f)) c.push_back(vs[v.idx()]);
    out.add_face(c);
  }
  return out;
}

// Distances from vertex `source` to every vertex (+inf where CGAL reports none, other components).
// The sequence tree is built inside; `seconds` (optional) receives the time of the build alone.
inline std::vector<double> cgal_vertex_distances(const CgalMesh& cm, int source) {
  CgalShortestPath sp(cm);
  sp.add_source_point(CgalMesh::Vertex_index(source));
  sp.build_sequence_tree();
  std::vector<double> d(cm.number_of_vertices());
  for (auto v : cm.vertices()) {
    const double x = sp.shortest_distance_to_source_points(v).first;
    d[v.idx()] = x < 0 ? std::numeric_limits<double>::infinity() : x;
  }
  return d;
}

}  // namespace hcut::test
