// compute_exact_geodesic (exact_geodesic.h): the mesh's geometry (detail/mesh_geometry.h), the
// propagation (detail/propagator.h), the field (detail/field_assembly.h) or, with keep_field =
// false, the per-edge summaries written during the propagation (edge_finalization.cpp).
//
// Layout: windows live in a pool of fixed blocks with a sorted list per edge
// (detail/window_store.h); a bucket queue of (key, id, version) entries (bucket_queue.h) orders
// windows and pseudo-source vertices by distance up to a tenth of an edge length; an entry whose
// version no longer matches its window is stale and skipped (lazy deletion). The maths of two
// windows on one edge is detail/window_math.h, the approximate algorithm's merging
// detail/approximate_merge.h. The paths along an edge from a vertex that emitted ("radial"
// windows) are not in the pool: they are never propagated, and the field's assembly merges them
// into each edge's survivors.
#include "geodesic/exact_geodesic.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "geodesic/detail/field_assembly.h"
#include "geodesic/detail/mesh_geometry.h"
#include "geodesic/detail/propagator.h"
#include "geodesic/detail/reach_check.h"
#include "geodesic/detail/tolerances.h"
#include "mesh/errors.h"

namespace hcut {

GeodesicField compute_exact_geodesic(const Mesh& mesh, int source, const ExactGeodesicOptions& opts,
                                     ExactGeodesicStats* stats) {
  geodesic_detail::check_source_vertex(mesh, source);
  geodesic_detail::check_triangles(mesh);
  return compute_exact_geodesic(mesh, build_mesh_connectivity(mesh), source, opts, stats);
}

GeodesicField compute_exact_geodesic(const Mesh& mesh, const MeshConnectivity& connectivity, int source,
                                     const ExactGeodesicOptions& opts, ExactGeodesicStats* stats) {
  using namespace geodesic_detail;
  check_source_vertex(mesh, source);
  check_connectivity(mesh, connectivity, "compute_exact_geodesic");
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const Geometry g = build_geometry(mesh, connectivity);
  const auto t1 = Clock::now();
  Propagator prop(g, opts);
  const std::size_t budget = resolve_memory_budget(opts.memory_budget);
  // What the pool's blocks come on top of: the packed geometry, the per-vertex and per-edge arrays
  // of the propagation (and the summaries without the field). The queue is left out: it follows
  // the front and is small against the pool.
  const std::size_t n_vertices = mesh.n_vertices(), n_edges = mesh.n_edges();
  const std::size_t summary_bytes = opts.keep_field ? 0 : n_edges * (9 + 4 + sizeof(EdgeSummary));
  prop.store().set_budget(budget, g.bytes() + prop.store().edge_bytes() + n_vertices * 16 + summary_bytes,
                          opts.budget_share);
  if (opts.budget_share) opts.budget_share->budget = budget;
  ExactGeodesicStats st;
  prop.run(source, st);
  const auto t2 = Clock::now();
  std::size_t field_bytes = 0;
  GeodesicField field;
  if (opts.keep_field) {
    field = assemble_field(g, prop.store(), prop.result(), source, budget, &field_bytes);
    st.total_peak_bytes = std::max(st.peak_bytes, st.peak_bytes - prop.store().pool_bytes() + field_bytes);
  } else {
    // The summaries are already counted in the propagation's peak; the field adds its per-vertex
    // and per-edge arrays.
    field = prop.summary_field(source);
    st.total_peak_bytes = st.peak_bytes + field.vertex_distance.capacity() * 8 + field.edge_length.capacity() * 8 +
                          field.edge_vertex.capacity() * 4 + field.edge_begin.capacity() * 4;
  }
  if (!(opts.stop_radius < std::numeric_limits<double>::infinity()))
    geodesic_detail::check_reached(mesh, g, field.vertex_distance, source);
  const auto t3 = Clock::now();
  st.geometry_seconds = std::chrono::duration<double>(t1 - t0).count();
  st.propagation_seconds = std::chrono::duration<double>(t2 - t1).count();
  st.field_seconds = std::chrono::duration<double>(t3 - t2).count();
  if (stats) *stats = st;
  return field;
}

}  // namespace hcut
