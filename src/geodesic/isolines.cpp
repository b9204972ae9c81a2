// geodesic_isolines and compute_geodesic_with_isolines (see isolines.h).
#include "geodesic/isolines.h"

#include <stdexcept>

#include "geodesic/isoline_crossings.h"

namespace hcut {

namespace {

void add_field_windows(const GeodesicField& field, IsolineCrossings& crossings) {
  for (int e = 0; e < int(field.n_edges()); ++e)
    crossings.add(e, {field.edge_windows_begin(e), field.edge_window_count(e)});
}

}  // namespace

std::vector<std::vector<Vec3>> geodesic_isolines(const Mesh& mesh, const GeodesicField& field, double value) {
  if (!field.windows_kept)
    throw std::logic_error("geodesic_isolines: the field was computed without its windows");
  IsolineCrossings crossings({value}, int(field.n_edges()));
  add_field_windows(field, crossings);
  return crossings.polylines(mesh, field, 0);
}

GeodesicWithIsolines compute_geodesic_with_isolines(const Mesh& mesh, const MeshConnectivity& connectivity,
                                                    int source, std::span<const double> values,
                                                    const ExactGeodesicOptions& opts, ExactGeodesicStats* stats) {
  if (opts.on_final_edge)
    throw std::invalid_argument("compute_geodesic_with_isolines: opts.on_final_edge is taken by the isolines");
  IsolineCrossings crossings(std::vector<double>(values.begin(), values.end()), int(mesh.n_edges()));
  ExactGeodesicOptions o = opts;
  if (!o.keep_field) o.on_final_edge = [&](int e, std::span<const Window> w) { crossings.add(e, w); };
  GeodesicWithIsolines out;
  out.field = compute_exact_geodesic(mesh, connectivity, source, o, stats);
  if (out.field.windows_kept) add_field_windows(out.field, crossings);
  out.lines.resize(values.size());
  for (std::size_t k = 0; k < values.size(); ++k) out.lines[k] = crossings.polylines(mesh, out.field, k);
  return out;
}

}  // namespace hcut
