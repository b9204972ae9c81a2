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
#include "geodesic/detail/tolerances.h"
#include "mesh/errors.h"

namespace hcut {

namespace {

void check_source(const Mesh& mesh, int source) {
  if (source < 0 || source >= static_cast<int>(mesh.n_vertices()))
    throw InputError("geodesic: source vertex " + std::to_string(source) + " out of range [0, " +
                     std::to_string(mesh.n_vertices()) + ")");
}

// The vertex farthest from the per-coordinate median of the vertices: the likeliest stray one.
int farthest_from_median(const Mesh& mesh) {
  const int n = static_cast<int>(mesh.n_vertices());
  Vec3 median;
  for (int c = 0; c < 3; ++c) {
    std::vector<double> x(n);
    for (int v = 0; v < n; ++v) x[v] = mesh.point(mesh.vertex_handle(v))[c];
    std::nth_element(x.begin(), x.begin() + n / 2, x.end());
    median[c] = x[n / 2];
  }
  int far = 0;
  double best = -1;
  for (int v = 0; v < n; ++v) {
    const double d = (mesh.point(mesh.vertex_handle(v)) - median).norm();
    if (d > best) best = d, far = v;
  }
  return far;
}

// Every vertex of the source's component must have a distance (unless a stop radius ends the run
// early). One that has none is blamed on the input when its spread is beyond what the engine's
// relative tolerances resolve (tolerances.h), and is an internal error otherwise.
void check_reached(const Mesh& mesh, const geodesic_detail::Geometry& g, const std::vector<double>& distance,
                   int source) {
  if (std::all_of(distance.begin(), distance.end(), [](double d) { return std::isfinite(d); })) return;
  std::vector<uint8_t> seen(g.nv, 0);
  std::vector<int> stack{source};
  seen[source] = 1;
  int unreached = -1;
  while (!stack.empty() && unreached < 0) {
    const int v = stack.back();
    stack.pop_back();
    if (!std::isfinite(distance[v])) unreached = v;
    for (uint32_t k = g.v_begin[v]; k < g.v_begin[v + 1]; ++k) {
      const int w = g.he[g.v_out[k]].to;
      if (!seen[w]) seen[w] = 1, stack.push_back(w);
    }
  }
  if (unreached < 0) return;  // only other components are unreached
  const double median = geodesic_detail::median_edge_length(g);
  char text[512];
  if (!(g.diagonal <= geodesic_detail::kMaxSpread * median)) {
    const int far = farthest_from_median(mesh);
    const Vec3 p = mesh.point(mesh.vertex_handle(far));
    std::snprintf(text, sizeof text,
                  "geodesic: vertex %d got no distance: the mesh spans %.3g (bounding-box diagonal), %.3g times "
                  "its median edge length %.3g (at most %.0e), a spread its distances cannot be resolved across "
                  "in double precision; vertex %d at (%.3g, %.3g, %.3g) is the farthest from the others",
                  unreached, g.diagonal, g.diagonal / median, median, geodesic_detail::kMaxSpread, far, p[0], p[1],
                  p[2]);
    throw InputError(text);
  }
  std::snprintf(text, sizeof text, "geodesic: vertex %d, connected to the source %d, got no distance", unreached,
                source);
  throw AlgorithmError(text);
}

}  // namespace

GeodesicField compute_exact_geodesic(const Mesh& mesh, int source, const ExactGeodesicOptions& opts,
                                     ExactGeodesicStats* stats) {
  check_source(mesh, source);
  for (const auto f : mesh.faces())
    if (mesh.valence(f) != 3) throw InputError("geodesic: face " + std::to_string(f.idx()) + " is not a triangle");
  return compute_exact_geodesic(mesh, build_mesh_connectivity(mesh), source, opts, stats);
}

GeodesicField compute_exact_geodesic(const Mesh& mesh, const MeshConnectivity& connectivity, int source,
                                     const ExactGeodesicOptions& opts, ExactGeodesicStats* stats) {
  using namespace geodesic_detail;
  check_source(mesh, source);
  if (connectivity.n_vertices != static_cast<int>(mesh.n_vertices()) ||
      connectivity.n_edges != static_cast<int>(mesh.n_edges()) ||
      connectivity.n_faces != static_cast<int>(mesh.n_faces()))
    throw std::invalid_argument("compute_exact_geodesic: the connectivity was not built from this mesh");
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
    check_reached(mesh, g, field.vertex_distance, source);
  const auto t3 = Clock::now();
  st.geometry_seconds = std::chrono::duration<double>(t1 - t0).count();
  st.propagation_seconds = std::chrono::duration<double>(t2 - t1).count();
  st.field_seconds = std::chrono::duration<double>(t3 - t2).count();
  if (stats) *stats = st;
  return field;
}

}  // namespace hcut
