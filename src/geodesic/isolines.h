// Isolines of a geodesic field: polylines where the distance equals a value.
//
// The crossing points on the edges are exact (solved on each window: sigma + |x - s| = value);
// inside a face the curve between two crossings is replaced by its chord. A face with four crossings
// (a saddle of the distance inside the face) pairs them consecutively along its boundary, starting
// where the distance rises through the value. Closed isolines repeat their first point at the end.
#pragma once

#include <vector>

#include "geodesic/geodesic_field.h"
#include "mesh/mesh.h"

namespace hcut {

std::vector<std::vector<Vec3>> geodesic_isolines(const Mesh& mesh, const GeodesicField& field, double value);

}  // namespace hcut
