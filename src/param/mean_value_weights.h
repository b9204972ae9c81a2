// Floater's mean-value weights (M. S. Floater, "Mean value coordinates", CAGD 20(1), 2003).
//
// For an interior vertex i and a neighbour j:
//   w_ij = (tan(alpha_ij / 2) + tan(beta_ij / 2)) / |x_j - x_i|
// where alpha_ij and beta_ij are the angles at x_i of the two triangles that share edge ij.
// The weights are positive, so with a convex fixed boundary the linear map is one-to-one
// (Floater 2003, "One-to-one piecewise linear mappings over triangulations").
//
// Degenerate triangles (documented choices, so that every weight stays finite and positive):
// - tan(alpha/2) is computed as |a x b| / (|a||b| + a.b), which has no cancellation near 0, and
//   clamped to [tan(kMinAngle/2), tan((pi - kMinAngle)/2)] (angles of 0 and pi become 1e-6 rad
//   away from them);
// - a corner with a (near) zero-length side has no angle: it takes tan(pi/4) = 1, the mean of the
//   two undefined angles of a triangle with two coincident points (their sum is pi);
// - |x_j - x_i| is floored at 1e-4 times the mean edge length, and so is the side length below
//   which a corner has no angle: a (near) zero-length edge would otherwise weigh so much more than
//   its neighbours that the solve could not tell its two ends apart, and they would land on one
//   UV point (a triangle of zero parametric area, a flip by NOTES.md's rule).
#pragma once

#include <vector>

#include "mesh/mesh.h"
#include "param/detail/pass_worker.h"

namespace hcut {

inline constexpr double kMinAngle = 1e-6;

// Weight per halfedge: result[h] for h = (i -> j) is w_ij, the weight of j in i's row. A halfedge
// that has no face (a boundary halfedge) gets only its opposite face's term. Throws
// std::invalid_argument for a non-triangle face.
std::vector<double> mean_value_weights(const Mesh& mesh);
// The same weights, with halves of the faces and of the halfedges on two threads when `threads`
// splits them (the same bits).
std::vector<double> mean_value_weights(const Mesh& mesh, const detail::PassThreads& threads);

// tan(angle/2) of the angle between a and b, with the clamping above (exposed for tests).
double tan_half_angle(const Vec3& a, const Vec3& b, double short_edge);

}  // namespace hcut
