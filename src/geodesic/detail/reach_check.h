// Checks shared by the exact engines (exact_geodesic.h, wavefront_distances.h): the input (source
// vertex, triangles, connectivity), and that every vertex of the source's component got a distance.
#pragma once

#include <vector>

#include "geodesic/detail/mesh_geometry.h"
#include "mesh/mesh.h"
#include "mesh/mesh_connectivity.h"

namespace hcut::geodesic_detail {

// InputError unless source is a vertex index of `mesh`.
void check_source_vertex(const Mesh& mesh, int source);

// InputError naming the first face of `mesh` that is not a triangle.
void check_triangles(const Mesh& mesh);

// std::invalid_argument ("FUNCTION: the connectivity was not built from this mesh") unless
// `connectivity` has the mesh's numbers of vertices, edges and faces.
void check_connectivity(const Mesh& mesh, const MeshConnectivity& connectivity, const char* function);

// A vertex connected to `source` without a finite distance: an InputError naming the farthest
// vertex when the bounding box spans more than kMaxSpread median edge lengths (the relative
// tolerances cannot resolve that spread), an AlgorithmError otherwise. Other components' vertices
// may stay +inf.
void check_reached(const Mesh& mesh, const Geometry& g, const std::vector<double>& distance, int source);

}  // namespace hcut::geodesic_detail
