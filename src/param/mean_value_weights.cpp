#include "param/mean_value_weights.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace hcut {

double tan_half_angle(const Vec3& a, const Vec3& b, double short_edge) {
  static const double lo = std::tan(kMinAngle / 2);
  static const double hi = std::tan((std::numbers::pi - kMinAngle) / 2);
  const double la = a.norm(), lb = b.norm();
  if (la <= short_edge || lb <= short_edge) return 1.0;
  const double cross = OpenMesh::cross(a, b).norm();
  const double denom = la * lb + OpenMesh::dot(a, b);  // = la lb (1 + cos), >= 0
  if (!(denom > cross / hi)) return hi;                // angle within kMinAngle of pi
  return std::clamp(cross / denom, lo, hi);
}

std::vector<double> mean_value_weights(const Mesh& mesh) { return mean_value_weights(mesh, detail::PassThreads{}); }

std::vector<double> mean_value_weights(const Mesh& mesh, const detail::PassThreads& threads) {
  // Each edge's length, computed in halves of the edges (so that no long serial pass comes before
  // the first split one: the worker would sleep through it), then summed here in edge order.
  const long ne = static_cast<long>(mesh.n_edges());
  std::vector<double> edge_length(ne);
  detail::for_halves(
      ne,
      [&](long begin, long end) {
        for (long e = begin; e < end; ++e)
          edge_length[e] = mesh.calc_edge_length(mesh.edge_handle(static_cast<int>(e)));
      },
      threads);
  double mean_edge = 0;
  for (const double l : edge_length) mean_edge += l;
  if (ne > 0) mean_edge /= static_cast<double>(ne);
  const double short_edge = 1e-4 * mean_edge;

  // tan(angle/2) at the tail of each face halfedge, inside that halfedge's face; a face writes
  // only its own halfedges' corners. The first non-triangle face of each half is reported after
  // the pass (the first in face order).
  const long nf = static_cast<long>(mesh.n_faces());
  std::vector<double> corner(mesh.n_halfedges(), 0.0);
  long not_triangle[2] = {nf, nf};
  detail::for_halves(
      nf,
      [&](long begin, long end) {
        for (long i = begin; i < end; ++i) {
          const auto f = mesh.face_handle(static_cast<int>(i));
          if (mesh.valence(f) != 3) {
            not_triangle[begin == 0 ? 0 : 1] = i;
            return;
          }
          for (auto h : mesh.fh_range(f)) {
            const auto prev = mesh.prev_halfedge_handle(h);
            const Vec3 xi = mesh.point(mesh.from_vertex_handle(h));
            corner[h.idx()] = tan_half_angle(mesh.point(mesh.to_vertex_handle(h)) - xi,
                                             mesh.point(mesh.from_vertex_handle(prev)) - xi, short_edge);
          }
        }
      },
      threads);
  if (const long f = std::min(not_triangle[0], not_triangle[1]); f < nf)
    throw std::invalid_argument("mean_value_weights: face " + std::to_string(f) + " is not a triangle");
  std::vector<double> w(mesh.n_halfedges(), 0.0);
  detail::for_halves(
      static_cast<long>(mesh.n_halfedges()),
      [&](long begin, long end) {
        for (long i = begin; i < end; ++i) {
          const auto h = mesh.halfedge_handle(static_cast<int>(i));
          // The two angles at i = from(h) next to edge ij: in h's face (between ij and ik) and in
          // the opposite face, where the corner at i belongs to the halfedge after the opposite one.
          double t = 0;
          if (!mesh.is_boundary(h)) t += corner[h.idx()];
          const auto o = mesh.opposite_halfedge_handle(h);
          if (!mesh.is_boundary(o)) t += corner[mesh.next_halfedge_handle(o).idx()];
          // Both halfedges of an edge have its length (the norm of opposite vectors).
          const double len = std::max(edge_length[mesh.edge_handle(h).idx()], short_edge);
          w[h.idx()] = t / len;
        }
      },
      threads);
  return w;
}

}  // namespace hcut
