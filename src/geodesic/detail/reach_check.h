// Checks shared by the exact engines (exact_geodesic.h, wavefront_distances.h): the source vertex,
// and that every vertex of the source's component got a distance.
#pragma once

#include <vector>

#include "geodesic/detail/mesh_geometry.h"
#include "mesh/mesh.h"

namespace hcut::geodesic_detail {

// InputError unless source is a vertex index of `mesh`.
void check_source_vertex(const Mesh& mesh, int source);

// A vertex connected to `source` without a finite distance: an InputError naming the farthest
// vertex when the bounding box spans more than kMaxSpread median edge lengths (the relative
// tolerances cannot resolve that spread), an AlgorithmError otherwise. Other components' vertices
// may stay +inf.
void check_reached(const Mesh& mesh, const Geometry& g, const std::vector<double>& distance, int source);

}  // namespace hcut::geodesic_detail
