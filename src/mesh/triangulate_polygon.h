// Triangulation of one (possibly concave) polygon in 3D, by ear clipping in its best-fit plane.
#pragma once

#include <array>
#include <vector>

#include "mesh/mesh.h"

namespace hcut {

// Triangulates the polygon corners[0..n-1] (n >= 3), given as positions, and returns n-2 triangles as
// indices into `corners`, each oriented like the polygon (its normal agrees with the polygon's Newell
// normal, so no triangle is flipped). The plane is the Newell plane. Polygons of up to 128 corners get
// the triangulation (by interior diagonals) that maximizes the smallest angle, by dynamic programming,
// so collinear corners do not produce zero-area triangles when the polygon allows otherwise. Larger
// ones, and polygons that are not simple in the plane, are ear-clipped: among the valid ears (convex
// corner, no other corner inside) the one with the largest smallest angle is cut first. When no valid
// ear is left (self-intersecting or degenerate polygon) the most convex corner is cut and *degenerate
// is set (when given).
std::vector<std::array<int, 3>> triangulate_polygon(const std::vector<Vec3>& corners, bool* degenerate = nullptr);

}  // namespace hcut
