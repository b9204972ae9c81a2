// compute_wavefront_distances (wavefront_distances.h): the MMP engine's mesh preparation
// (detail/mesh_geometry.h), the propagation (detail/wavefront.h), the shared checks
// (detail/reach_check.h).
#include "geodesic/wavefront_distances.h"

#include <chrono>
#include <stdexcept>
#include <string>

#include "geodesic/detail/mesh_geometry.h"
#include "geodesic/detail/tolerances.h"
#include "geodesic/detail/reach_check.h"
#include "geodesic/detail/wavefront.h"
#include "geodesic/exact_geodesic.h"
#include "geodesic/memory_budget.h"
#include "mesh/errors.h"

namespace hcut {

std::vector<double> compute_wavefront_distances(const Mesh& mesh, int source, const WavefrontDistanceOptions& opts,
                                                WavefrontDistanceStats* stats) {
  geodesic_detail::check_source_vertex(mesh, source);
  geodesic_detail::check_triangles(mesh);
  return compute_wavefront_distances(mesh, build_mesh_connectivity(mesh), source, opts, stats);
}

std::vector<double> compute_wavefront_distances(const Mesh& mesh, const MeshConnectivity& connectivity, int source,
                                                const WavefrontDistanceOptions& opts,
                                                WavefrontDistanceStats* stats) {
  using namespace geodesic_detail;
  check_source_vertex(mesh, source);
  check_connectivity(mesh, connectivity, "compute_wavefront_distances");
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const Geometry g = build_geometry(mesh, connectivity);
  const auto t1 = Clock::now();
  WavefrontDistanceStats st;
  std::vector<double> distance;
  const double median = median_edge_length(g);
  if (g.thin_faces || g.sharpest_cone < kSharpCone || !(g.diagonal <= kMaxSpread * median)) {
    // The MMP engine, which trims windows against each other, answers (or refuses the mesh) instead
    // where the wavefront's rules are not safe: beyond the spread the relative tolerances resolve (a
    // far outlier), overlapping windows can circle the rest of the mesh below the filters' margins
    // for very long; across a degenerate face (zero-length edge or zero height) the unfolding has
    // no frame, and across a face thinner than the tolerances (kThinFace, degenerate ones included)
    // the windows carried over it can lose their shortest paths or give shorter than any path;
    // around a very sharp cone tip (kSharpCone) windows wind for very long.
    ExactGeodesicOptions mmp;
    mmp.progress = opts.progress;
    mmp.memory_budget = opts.memory_budget;
    mmp.keep_field = false;
    mmp.edge_summaries = false;
    ExactGeodesicStats ms;
    distance = compute_exact_geodesic(mesh, connectivity, source, mmp, &ms).vertex_distance;
    st.windows_created = ms.windows_created;
    st.windows_propagated = ms.windows_propagated;
    st.windows_pruned = ms.windows_pruned;
    st.pseudo_sources = ms.pseudo_sources;
    st.peak_windows = ms.peak_windows;
    st.peak_bytes = ms.peak_bytes;
    st.delegated_to_mmp = true;
    if (stats) *stats = st;
    return distance;
  }
  {
    const BulkVector<ApexFrame> frames = build_apex_frames(mesh, g);
    Wavefront wave(g, frames, median, opts, resolve_memory_budget(opts.memory_budget));
    wave.run(source, st);
    distance = std::move(wave.distances());
  }
  const auto t2 = Clock::now();
  check_reached(mesh, g, distance, source);
  st.geometry_seconds = std::chrono::duration<double>(t1 - t0).count();
  st.propagation_seconds = std::chrono::duration<double>(t2 - t1).count();
  if (stats) *stats = st;
  return distance;
}

}  // namespace hcut
