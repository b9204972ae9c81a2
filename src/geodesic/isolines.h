// Isolines of a geodesic field: polylines where the distance equals a value, exact at the edges
// (crossings solved on the windows) and straight inside each face (isoline_crossings.h has the
// definition, shared by both entry points). Closed isolines repeat their first point at the end.
#pragma once

#include <span>
#include <vector>

#include "geodesic/exact_geodesic.h"
#include "geodesic/geodesic_field.h"
#include "geodesic/isoline_crossings.h"
#include "mesh/mesh.h"
#include "mesh/mesh_connectivity.h"

namespace hcut {

// From a whole field (field.windows_kept; std::logic_error otherwise).
std::vector<std::vector<Vec3>> geodesic_isolines(const Mesh& mesh, const GeodesicField& field, double value);

struct GeodesicWithIsolines {
  GeodesicField field;         // as compute_exact_geodesic returns it
  std::vector<double> values;  // the isovalues
  double range = 0;            // compute_geodesic_with_spaced_isolines: the range the values are spaced on
  std::vector<std::vector<std::vector<Vec3>>> lines;  // per value (in that order): its polylines
  // Per value, per polyline: the face and barycentric ends of each segment (IsolineChord;
  // chords[k][i][j] is lines[k][i][j] to lines[k][i][j + 1]), to map the isolines onto a cut disk's UV.
  std::vector<std::vector<std::vector<IsolineChord>>> chords;
  // compute_geodesic_with_spaced_isolines without the field: the bytes of the windows it kept
  // while the propagation ran (counted against opts.memory_budget with the propagation's).
  std::size_t held_bytes = 0;
};

// compute_exact_geodesic (exact_geodesic.h: same preconditions, throws and options) and the
// isolines of `values` on its field. With opts.keep_field = false they are read from each edge's
// windows while the edge is final (ExactGeodesicOptions::on_final_edge), so the whole field is never
// held; they equal geodesic_isolines on the whole field. opts.on_final_edge must be empty
// (std::invalid_argument).
GeodesicWithIsolines compute_geodesic_with_isolines(const Mesh& mesh, const MeshConnectivity& connectivity, int source,
                                                    std::span<const double> values,
                                                    const ExactGeodesicOptions& opts = {},
                                                    ExactGeodesicStats* stats = nullptr);

// The same for `count` values evenly spaced on the field's own largest finite vertex distance M:
// k * M / count for k = 1 .. count + 1. M is known only once the propagation ends, so with
// opts.keep_field = false the windows that meet k * R / count * (1 -+ band) are kept while edges
// are final, for an estimate R of M (an approximate field's), and the crossings are solved on them
// at the end. When |M - R| > band * R those windows cannot hold the crossings of k * M / count: the
// values are then k * R / count (GeodesicWithIsolines::values says which). The kept windows count
// against opts.memory_budget with the propagation's: MemoryBudgetError (memory_budget.h) when both
// together would pass it, before the memory is taken. Preconditions: R > 0, count >= 1, band >= 0
// (std::invalid_argument); opts.budget_share null (std::invalid_argument: the windows take it).
GeodesicWithIsolines compute_geodesic_with_spaced_isolines(const Mesh& mesh, const MeshConnectivity& connectivity,
                                                           int source, int count, double range_estimate, double band,
                                                           const ExactGeodesicOptions& opts = {},
                                                           ExactGeodesicStats* stats = nullptr);

}  // namespace hcut
