// Isolines of a geodesic field: polylines where the distance equals a value, exact at the edges
// (crossings solved on the windows) and straight inside each face (isoline_crossings.h has the
// definition, shared by both entry points). Closed isolines repeat their first point at the end.
#pragma once

#include <span>
#include <vector>

#include "geodesic/exact_geodesic.h"
#include "geodesic/geodesic_field.h"
#include "mesh/mesh.h"
#include "mesh/mesh_connectivity.h"

namespace hcut {

// From a whole field (field.windows_kept; std::logic_error otherwise).
std::vector<std::vector<Vec3>> geodesic_isolines(const Mesh& mesh, const GeodesicField& field, double value);

struct GeodesicWithIsolines {
  GeodesicField field;                              // as compute_exact_geodesic returns it
  std::vector<std::vector<std::vector<Vec3>>> lines;  // per value (in the order given): its polylines
};

// compute_exact_geodesic (exact_geodesic.h: same preconditions, throws and options) and the
// isolines of `values` on its field. With opts.keep_field = false they are read from each edge's
// windows while the edge is final (ExactGeodesicOptions::on_final_edge), so the whole field is never
// held; they equal geodesic_isolines on the whole field. opts.on_final_edge must be empty
// (std::invalid_argument).
GeodesicWithIsolines compute_geodesic_with_isolines(const Mesh& mesh, const MeshConnectivity& connectivity,
                                                    int source, std::span<const double> values,
                                                    const ExactGeodesicOptions& opts = {},
                                                    ExactGeodesicStats* stats = nullptr);

}  // namespace hcut
