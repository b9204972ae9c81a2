// A point on the surface: a face and barycentric coordinates over its three corners, in the order of
// mesh.fv_range(face) (the face's halfedge cycle starting at mesh.halfedge_handle(face)).
#pragma once

#include <array>

#include "mesh/mesh.h"

namespace hcut {

struct SurfacePoint {
  int face = -1;
  std::array<double, 3> bary{1.0 / 3, 1.0 / 3, 1.0 / 3};  // non-negative, summing to 1
};

// The corners of `face` in SurfacePoint order, and the 3D position of a surface point.
std::array<int, 3> face_corners(const Mesh& mesh, int face);
Vec3 surface_point_position(const Mesh& mesh, const SurfacePoint& p);

}  // namespace hcut
