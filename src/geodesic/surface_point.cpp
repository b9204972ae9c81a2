// SurfacePoint helpers.
#include "geodesic/surface_point.h"

#include <stdexcept>
#include <string>

namespace hcut {

std::array<int, 3> face_corners(const Mesh& mesh, int face) {
  if (face < 0 || face >= static_cast<int>(mesh.n_faces()))
    throw std::out_of_range("surface point: face " + std::to_string(face) + " out of range");
  std::array<int, 3> c{-1, -1, -1};
  int k = 0;
  for (const auto v : mesh.fv_range(mesh.face_handle(face))) {
    if (k == 3) throw std::invalid_argument("surface point: face " + std::to_string(face) + " is not a triangle");
    c[k++] = v.idx();
  }
  return c;
}

Vec3 surface_point_position(const Mesh& mesh, const SurfacePoint& p) {
  const auto c = face_corners(mesh, p.face);
  Vec3 q(0, 0, 0);
  for (int k = 0; k < 3; ++k) q += p.bary[k] * mesh.point(mesh.vertex_handle(c[k]));
  return q;
}

}  // namespace hcut
