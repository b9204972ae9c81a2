// The exact geodesic distance at any surface point, read from a GeodesicField.
//
// Inside face F, a shortest path arrives either straight from one of F's corners (d(v) + |v q|) or
// through one of F's edges along a window whose paths enter F (f_p != F): then it is
// sigma + |s - q| with s unfolded into F's plane, valid when the segment s-q crosses the edge inside
// the window's range. The minimum over these candidates is the exact distance (MMP's query).
// Preconditions: p.face is a face of the mesh the field was computed on (else std::out_of_range).
#pragma once

#include "geodesic/geodesic_field.h"
#include "geodesic/surface_point.h"
#include "mesh/mesh.h"

namespace hcut {

double geodesic_distance_at(const Mesh& mesh, const GeodesicField& field, const SurfacePoint& p);

}  // namespace hcut
