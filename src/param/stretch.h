// Texture stretch of a parameterization (Sander, Snyder, Gortler, Hoppe 2001, "Texture Mapping
// Progressive Meshes", SIGGRAPH; the paper's Appendix), with the corrected S_t and the
// normalization of NOTES.md §1.
//
// Per triangle T with parameter points p_i = (s_i, t_i) and 3D points q_i, A = signed area of
// (p1, p2, p3):
//   S_s = (q1 (t2 - t3) + q2 (t3 - t1) + q3 (t1 - t2)) / 2A
//   S_t = (q1 (s3 - s2) + q2 (s1 - s3) + q3 (s2 - s1)) / 2A
//   a = S_s.S_s, b = S_s.S_t, c = S_t.S_t
//   L2(T) = sqrt((a + c) / 2),  Linf(T) = Gamma = sqrt(((a + c) + sqrt((a - c)^2 + 4 b^2)) / 2)
// Whole mesh: L2(M) = sqrt(sum L2(T)^2 A3D(T) / sum A3D(T)), Linf(M) = max Linf(T); both are then
// multiplied by sqrt(sum A2D / sum A3D), so 1.0 means an isometry up to a global scale.
//
// Conventions (documented choices):
// - A triangle with A <= 0 is flipped: its L2(T) and Linf(T) are +inf, and with any flipped
//   triangle the mesh l2 and linf are +inf.
// - sum A2D is the sum of |A| over all faces (the area of the parameter domain when nothing is
//   flipped).
// - A face is degenerate in 3D when A3D(T) <= kDegenerateArea * (its longest edge)^2 (collinear
//   or coincident points up to rounding). It carries weight 0 in L2(M) (its A3D is taken as 0),
//   is left out of Linf(M), and contributes neither to sum A3D. Its own per-face values are still
//   computed from the formula (they describe a set of measure zero on the surface). If every face
//   is degenerate, l2 = linf = 0 unless something is flipped.
#pragma once

#include <vector>

#include "mesh/mesh.h"
#include "param/param_result.h"

namespace hcut {

inline constexpr double kDegenerateArea = 1e-12;

// The 3D degeneracy test of the conventions above, for the triangle (q1, q2, q3).
bool degenerate_in_3d(const Vec3& q1, const Vec3& q2, const Vec3& q3);

// Stretch of one triangle, not normalized.
struct TriangleStretch {
  double area2d = 0;  // signed parametric area A
  double area3d = 0;  // surface area
  double l2 = 0;      // L2(T); +inf when A <= 0
  double linf = 0;    // Linf(T) = Gamma; +inf when A <= 0
  bool flipped = false;
  bool degenerate3d = false;  // see the conventions above
};

TriangleStretch triangle_stretch(const Vec3& q1, const Vec3& q2, const Vec3& q3, const Vec2& p1, const Vec2& p2,
                                 const Vec2& p3);

// Stretch of the whole disk for the UVs `uv` (one per disk vertex, by vertex index).
// face_l2 / face_linf are normalized like the mesh values. Throws std::invalid_argument when
// uv.size() != disk.n_vertices() or a face is not a triangle.
StretchMetrics compute_stretch(const Mesh& disk, const std::vector<Vec2>& uv);

}  // namespace hcut
