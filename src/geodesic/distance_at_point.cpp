// geodesic_distance_at: exact distance at a point of a face from the windows of its edges.
#include "geodesic/distance_at_point.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hcut {

double geodesic_distance_at(const Mesh& mesh, const GeodesicField& field, const SurfacePoint& p) {
  const auto corners = face_corners(mesh, p.face);
  const Vec3 q = surface_point_position(mesh, p);
  double best = std::numeric_limits<double>::infinity();
  for (const int v : corners)
    best = std::min(best, field.vertex_distance[v] + (q - mesh.point(mesh.vertex_handle(v))).norm());
  const auto fh = mesh.face_handle(p.face);
  for (const auto eh : mesh.fe_range(fh)) {
    const int e = eh.idx();
    const double L = field.edge_length[e];
    if (!(L > 0)) continue;
    const Vec3 a = mesh.point(mesh.vertex_handle(field.edge_vertex[2 * e]));
    const Vec3 b = mesh.point(mesh.vertex_handle(field.edge_vertex[2 * e + 1]));
    const Vec3 ab = b - a, aq = q - a;
    const double qx = (aq | ab) / L, qy = (ab % aq).norm() / L;  // q on the face's side, at -qy
    const double tol = 1e-12 * L;
    for (const Window* w = field.edge_windows_begin(e); w != field.edge_windows_end(e); ++w) {
      if (w->face_p == p.face) continue;  // its paths leave F through e
      if (w->face_p < 0) {
        // Radial window along the edge: it reaches only the edge's own points.
        if (qy <= tol && qx >= w->b0 - tol && qx <= w->b1 + tol) best = std::min(best, w->distance_at(qx));
        continue;
      }
      const double denom = w->sy + qy;
      const double xc = denom > 0 ? w->sx + (qx - w->sx) * w->sy / denom : qx;
      if (xc < w->b0 - tol || xc > w->b1 + tol) continue;
      const double dx = qx - w->sx, dy = qy + w->sy;
      best = std::min(best, w->sigma + std::sqrt(dx * dx + dy * dy));
    }
  }
  return best;
}

}  // namespace hcut
