// linear_isolines (see linear_isolines.h).
#include "geodesic/linear_isolines.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hcut {

std::vector<std::vector<Vec3>> linear_isolines(const Mesh& mesh, std::span<const double> f, double value) {
  if (f.size() != mesh.n_vertices())
    throw std::invalid_argument("linear_isolines: " + std::to_string(f.size()) + " values for " +
                                std::to_string(mesh.n_vertices()) + " vertices");
  for (std::size_t v = 0; v < f.size(); ++v)
    if (std::isnan(f[v]))
      throw std::invalid_argument("linear_isolines: the value at vertex " + std::to_string(v) + " is NaN");
  auto finite_face = [&](Mesh::FaceHandle fh) {
    for (auto v : mesh.fv_range(fh))
      if (!std::isfinite(f[v.idx()])) return false;
    return true;
  };
  auto above = [&](Mesh::VertexHandle v) { return f[v.idx()] >= value; };
  auto crosses = [&](Mesh::HalfedgeHandle h) {
    return above(mesh.from_vertex_handle(h)) != above(mesh.to_vertex_handle(h));
  };
  auto crossing_point = [&](Mesh::EdgeHandle e) {
    const auto h = mesh.halfedge_handle(e, 0);
    const auto a = mesh.from_vertex_handle(h), b = mesh.to_vertex_handle(h);
    const double t = (value - f[a.idx()]) / (f[b.idx()] - f[a.idx()]);
    return mesh.point(a) + (mesh.point(b) - mesh.point(a)) * t;
  };

  // Per face the two crossed halfedges; a face is used once.
  std::vector<uint8_t> used(mesh.n_faces(), 0);
  auto crossed_halfedges = [&](Mesh::FaceHandle fh) {
    std::array<Mesh::HalfedgeHandle, 2> hs;
    int n = 0;
    for (auto h : mesh.fh_range(fh))
      if (crosses(h) && n < 2) hs[n++] = h;
    return std::pair(hs, n);
  };
  // Walks from face fh entering through halfedge `in` (in face fh), appending crossing points, until
  // the curve leaves the mesh, reaches a face left out or closes up.
  auto walk = [&](Mesh::FaceHandle fh, Mesh::HalfedgeHandle in, std::vector<Vec3>& line) {
    for (;;) {
      used[fh.idx()] = 1;
      const auto [hs, n] = crossed_halfedges(fh);
      const auto out = hs[0] == in ? hs[1] : hs[0];
      line.push_back(crossing_point(mesh.edge_handle(out)));
      const auto opp = mesh.opposite_halfedge_handle(out);
      const auto next = mesh.face_handle(opp);
      if (!next.is_valid() || used[next.idx()] || !finite_face(next)) return;
      fh = next;
      in = opp;
    }
  };

  std::vector<std::vector<Vec3>> lines;
  // Open curves first (they start on a boundary edge or at a face left out), then closed loops.
  for (int pass = 0; pass < 2; ++pass) {
    for (auto fh : mesh.faces()) {
      if (used[fh.idx()] || !finite_face(fh)) continue;
      const auto [hs, n] = crossed_halfedges(fh);
      if (n != 2) continue;
      Mesh::HalfedgeHandle start;
      if (pass == 0) {
        for (auto h : hs) {
          const auto other = mesh.face_handle(mesh.opposite_halfedge_handle(h));
          if (!other.is_valid() || !finite_face(other)) start = h;
        }
        if (!start.is_valid()) continue;
      } else {
        start = hs[0];
      }
      std::vector<Vec3> line{crossing_point(mesh.edge_handle(start))};
      walk(fh, start, line);  // a closed loop ends on its first crossing again
      lines.push_back(std::move(line));
    }
  }
  return lines;
}

}  // namespace hcut
