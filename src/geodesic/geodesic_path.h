// The geodesic path from a surface point back to the source, as a polyline, traced through the
// windows of a GeodesicField: from the point, straight towards the window's pseudo-source image
// (unfolded face by face), across each face to the edge that holds the parent window, and at a
// pseudo-source vertex on to that vertex's own best window, until the source vertex.
// The polyline starts at the point and ends at the source vertex; its length is the distance (up
// to round-off). Empty when the point is not reached (another component).
#pragma once

#include <vector>

#include "geodesic/geodesic_field.h"
#include "geodesic/surface_point.h"
#include "mesh/mesh.h"

namespace hcut {

std::vector<Vec3> trace_geodesic_path(const Mesh& mesh, const GeodesicField& field, const SurfacePoint& p);
std::vector<Vec3> trace_geodesic_path_from_vertex(const Mesh& mesh, const GeodesicField& field, int vertex);

double polyline_length(const std::vector<Vec3>& polyline);

}  // namespace hcut
