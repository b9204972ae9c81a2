// Floater's shape-preserving parameterization with mean-value weights onto a fixed convex boundary
// (M. S. Floater, "Mean value coordinates", CAGD 20(1), 2003; boundary: boundary_map.h).
// One sparse LU solve; the starting point of the stretch-minimizing iteration and the floor the
// benchmark compares it against.
//
// Preconditions and errors: those of map_boundary() (hcut::InputError for a loop that is not the
// disk's one boundary, a boundary too small for the shape), std::invalid_argument for a face that
// is not a triangle, hcut::AlgorithmError if the factorization fails.
#pragma once

#include <vector>

#include "mesh/mesh.h"
#include "param/boundary_map.h"
#include "param/param_result.h"

namespace hcut {

// Result: uv, stretch, iterations = 0, l2_history = {stretch.l2}.
ParamResult parameterize_mean_value(const Mesh& disk, const std::vector<int>& boundary_loop,
                                    const std::vector<int>& input_vertex, const BoundaryMapOptions& boundary = {});

}  // namespace hcut
