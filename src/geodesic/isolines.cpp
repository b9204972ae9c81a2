// geodesic_isolines and compute_geodesic_with_isolines (see isolines.h).
#include "geodesic/isolines.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "geodesic/isoline_crossings.h"

namespace hcut {

namespace {

void add_field_windows(const GeodesicField& field, IsolineCrossings& crossings) {
  for (int e = 0; e < int(field.n_edges()); ++e)
    crossings.add(e, {field.edge_windows_begin(e), field.edge_window_count(e)});
}

}  // namespace

std::vector<std::vector<Vec3>> geodesic_isolines(const Mesh& mesh, const GeodesicField& field, double value) {
  if (!field.windows_kept) throw std::logic_error("geodesic_isolines: the field was computed without its windows");
  IsolineCrossings crossings({value}, int(field.n_edges()));
  add_field_windows(field, crossings);
  return crossings.polylines(mesh, field, 0);
}

GeodesicWithIsolines compute_geodesic_with_isolines(const Mesh& mesh, const MeshConnectivity& connectivity, int source,
                                                    std::span<const double> values, const ExactGeodesicOptions& opts,
                                                    ExactGeodesicStats* stats) {
  if (opts.on_final_edge)
    throw std::invalid_argument("compute_geodesic_with_isolines: opts.on_final_edge is taken by the isolines");
  IsolineCrossings crossings(std::vector<double>(values.begin(), values.end()), int(mesh.n_edges()));
  ExactGeodesicOptions o = opts;
  if (!o.keep_field) o.on_final_edge = [&](int e, std::span<const Window> w) { crossings.add(e, w); };
  GeodesicWithIsolines out;
  out.field = compute_exact_geodesic(mesh, connectivity, source, o, stats);
  if (out.field.windows_kept) add_field_windows(out.field, crossings);
  out.values.assign(values.begin(), values.end());
  out.lines.resize(values.size());
  out.chords.resize(values.size());
  for (std::size_t k = 0; k < values.size(); ++k) {
    IsolinePolylines p = crossings.paths(mesh, out.field, k, true);
    out.lines[k] = std::move(p.lines);
    out.chords[k] = std::move(p.chords);
  }
  return out;
}

GeodesicWithIsolines compute_geodesic_with_spaced_isolines(const Mesh& mesh, const MeshConnectivity& connectivity,
                                                           int source, int count, double range_estimate, double band,
                                                           const ExactGeodesicOptions& opts,
                                                           ExactGeodesicStats* stats) {
  if (!(range_estimate > 0) || count < 1 || !(band >= 0))
    throw std::invalid_argument("compute_geodesic_with_spaced_isolines: needs range > 0, count >= 1, band >= 0");
  if (opts.on_final_edge || opts.budget_share)
    throw std::invalid_argument(
        "compute_geodesic_with_spaced_isolines: opts.on_final_edge and opts.budget_share are taken by the isolines");
  auto spaced = [&](double range) {
    std::vector<double> v;
    for (int k = 1; k <= count + 1; ++k) v.push_back(k * range / count);
    return v;
  };
  // The windows whose distances meet a band [c (1 - band), c (1 + band)] around a value c of the
  // estimate (the bands are in increasing order; a little slack for round-off as in
  // IsolineCrossings::add).
  const std::vector<double> centre = spaced(range_estimate);
  // The kept windows count against the memory budget with the propagation's (MemoryBudgetShare):
  // their storage grows by doubling, and each growth is checked first with the old and the new
  // storage held at once.
  std::vector<std::pair<int, Window>> kept;
  MemoryBudgetShare share;
  constexpr std::size_t kKeptBytes = sizeof(std::pair<int, Window>);
  auto keep = [&](int e, const Window& w) {
    if (kept.size() == kept.capacity()) {
      const std::size_t more = std::max<std::size_t>(1024, 2 * kept.capacity());
      share.hold((kept.capacity() + more) * kKeptBytes);
      kept.reserve(more);
      share.caller = kept.capacity() * kKeptBytes;
    }
    kept.emplace_back(e, w);
  };
  ExactGeodesicOptions o = opts;
  if (!o.keep_field) {
    o.budget_share = &share;
    o.on_final_edge = [&](int e, std::span<const Window> windows) {
      for (const Window& w : windows) {
        const double lo = w.distance_at(std::clamp(w.sx, w.b0, w.b1));
        const double hi = std::max(w.distance_at(w.b0), w.distance_at(w.b1));
        const double slack = 1e-9 * (std::fabs(hi) + (w.b1 - w.b0));
        // The first band whose top reaches lo: kept when its bottom is below hi.
        const auto it = std::lower_bound(centre.begin(), centre.end(), lo - slack,
                                         [&](double c, double x) { return c * (1 + band) < x; });
        if (it != centre.end() && *it * (1 - band) <= hi + slack) keep(e, w);
      }
    };
  }
  GeodesicWithIsolines out;
  out.field = compute_exact_geodesic(mesh, connectivity, source, o, stats);
  out.held_bytes = kept.capacity() * kKeptBytes;
  double most = 0;
  for (const double d : out.field.vertex_distance)
    if (std::isfinite(d)) most = std::max(most, d);
  const bool own = out.field.windows_kept || std::fabs(most - range_estimate) <= band * range_estimate;
  out.range = own && most > 0 ? most : range_estimate;
  out.values = own && most > 0 ? spaced(most) : centre;
  IsolineCrossings crossings(out.values, int(mesh.n_edges()));
  if (out.field.windows_kept)
    add_field_windows(out.field, crossings);
  else
    for (const auto& [e, w] : kept) crossings.add(e, {&w, 1});
  out.lines.resize(out.values.size());
  out.chords.resize(out.values.size());
  for (std::size_t k = 0; k < out.values.size(); ++k) {
    IsolinePolylines p = crossings.paths(mesh, out.field, k, true);
    out.lines[k] = std::move(p.lines);
    out.chords[k] = std::move(p.chords);
  }
  return out;
}

}  // namespace hcut
