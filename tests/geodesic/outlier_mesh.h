// A copy of a mesh with one vertex moved far away: the outlier of a scan (a stray vertex, a spike),
// for the tests and the benchmark of the geodesic's cost on distances and edge lengths of wide spread.
#pragma once

#include "mesh/mesh.h"

namespace hcut::test {

// `mesh` with vertex `v` moved from the centroid of the vertices by `factor` times its offset from
// it (factor 1e5: the vertex's edges become about 1e5 times longer than the others).
inline Mesh with_outlier_vertex(const Mesh& mesh, int v, double factor) {
  Mesh m = mesh;
  Mesh::Point c(0, 0, 0);
  for (const auto vh : m.vertices()) c += m.point(vh);
  c /= double(std::max<std::size_t>(1, m.n_vertices()));
  const auto vh = m.vertex_handle(v);
  m.point(vh) = c + (m.point(vh) - c) * factor;
  return m;
}

}  // namespace hcut::test
