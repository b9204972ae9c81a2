// Isolines of a piecewise-linear function given by its values at the vertices (for instance the
// vertex distances of a geodesic field without the field itself): polylines where the linearly
// interpolated function equals a value.
//
// A vertex counts as above the value when f(v) >= value, so every face is crossed by 0 or 2 of its
// edges and the curve is the segment between those two crossings; segments are joined across the
// shared edges into polylines. Closed isolines repeat their first point at the end. Faces with a
// non-finite corner value (unreached vertices, +inf) are left out.
// Preconditions: triangle mesh; f.size() == n_vertices (std::invalid_argument otherwise); no NaN
// (std::invalid_argument).
#pragma once

#include <span>
#include <vector>

#include "mesh/mesh.h"

namespace hcut {

// f is read in place (a vector, or a caller's array: no copy is made).
std::vector<std::vector<Vec3>> linear_isolines(const Mesh& mesh, std::span<const double> f, double value);

}  // namespace hcut
