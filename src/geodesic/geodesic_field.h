// The product of the exact geodesic computation: distances at the vertices and, on every edge,
// the windows (MMP "intervals") that survived propagation, with their pseudo-source face f_p and
// edge e_p as first-class data (the paths-crossing cut method reads them).
//
// Edge frame: for edge e, let h = halfedge(e, 0), A = from_vertex(h), B = to_vertex(h), L = |AB|.
// x runs along e from A (x = 0) to B (x = L). The y axis points to the side the window's paths come
// from (the side of face_p; for windows with no face, sy = 0 and the side does not matter).
// A window says: for x in [b0, b1], the distance is sigma + sqrt((x - sx)^2 + sy^2).
//
// Where windows come from (compute_exact_geodesic, exact_geodesic.h):
// - At v_s: every edge incident to v_s gets a "radial" window along itself (sx = 0 or L, sy = 0,
//   face_p = -1, edge_p = -1, source_vertex = pseudo_source = v_s): these are the only windows
//   "from the source". Every face f around v_s puts a window on its edge opposite v_s with
//   face_p = f, edge_p = -1, source_vertex = pseudo_source = v_s.
// - Propagating a window on e across face f makes windows on f's two other edges with face_p = f,
//   edge_p = e, source_vertex = -1 (the pseudo-source is an unfolded image of pseudo_source).
// - A saddle / boundary vertex p that becomes a pseudo-source emits exactly as v_s does: radial
//   windows along its incident edges (face_p = -1, edge_p = -1, source_vertex = p: they arrive from
//   neither side, like v_s's; cut classification must count them for neither face), and a window on
//   the opposite edge of each face f around p (face_p = f, edge_p = -1, source_vertex = p).
// So face_p == -1 exactly for radial windows (sy == 0, the pseudo-source is an endpoint of the edge);
// whether it is v_s's or a saddle's: source_vertex == field.source or not.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "geodesic/bulk_memory.h"

namespace hcut {

// Plain data without default member values, so that millions of them are not zeroed before the
// engine writes every field (bulk_memory.h); `Window w{}` still gives zeros.
struct Window {
  double b0, b1;      // covered range along the edge, 0 <= b0 < b1 <= L
  double sx, sy;      // pseudo-source position in the edge frame (sy >= 0)
  double sigma;       // distance from v_s to the pseudo-source
  int face_p;         // face whose processing created the window; -1 "from the source" (v_s itself)
  int edge_p;         // edge that held the parent window; -1 when emitted from a vertex / v_s
  int source_vertex;  // vertex that is this window's pseudo-source, or -1 when it is an image of one
                      // further back (set for windows emitted at v_s, saddle and boundary vertices)
  int pseudo_source;  // the vertex whose (unfolded) image is (sx, sy): v_s or a saddle/boundary vertex

  double distance_at(double x) const {
    const double dx = x - sx;
    return sigma + std::sqrt(dx * dx + sy * sy);
  }
};

// What the cut pipeline reads of one edge's windows (geodesic/edge_summary.h): written for every
// edge instead of the windows when the field is computed with keep_field = false.
struct EdgeSummary {
  double midpoint_distance;  // GeodesicField::edge_midpoint_distance
  uint32_t windows;          // how many windows the whole field holds on the edge
  // Bit k: some window's edge_p is the k-th neighbour edge, in the order edge(next(h0)),
  // edge(prev(h0)), edge(next(h1)), edge(prev(h1)) with h_s = halfedge 2e + s (missing faces give
  // no neighbour).
  uint8_t fed;
  // Bit s: some window came through face(h_s) (face_p == that face >= 0); bit 2: some window has a
  // face_p that is none of -1, face(h0), face(h1).
  uint8_t faces;
};

struct GeodesicField {
  int source = -1;         // v_s
  bool complete = false;   // false if propagation stopped early (radius) or was cancelled
  double stop_radius = 0;  // the radius used when complete == false because of it (0: none)
  // 0 for the exact algorithm; otherwise the approximate algorithm's per-merge tolerance (absolute,
  // in mesh units: ExactGeodesicOptions::merge_tolerance times the bounding-box diagonal).
  double merge_tolerance = 0;
  std::vector<double> vertex_distance;  // per vertex; +inf where not reached

  // Windows of edge e, sorted by b0 and partitioning [0, L] on every reached interior edge, are
  // windows[edge_begin[e] .. edge_begin[e + 1]). edge_begin has n_edges + 1 entries.
  std::vector<uint32_t> edge_begin;
  BulkVector<Window> windows;
  std::vector<double> edge_length;  // L per edge, as used for the edge frames
  std::vector<int> edge_vertex;     // 2 per edge: A = from_vertex(halfedge(e,0)), B = to_vertex(...)
  // false when computed with ExactGeodesicOptions::keep_field = false: `windows` is then empty
  // (edge_begin all 0) and edge_summary holds, per edge, what the cut pipeline reads of its windows.
  bool windows_kept = true;
  std::vector<EdgeSummary> edge_summary;
  // windows_kept = false without edge summaries (ExactGeodesicOptions::edge_summaries = false):
  // how many windows the whole field would hold.
  std::size_t counted_windows = 0;

  std::size_t n_edges() const { return edge_begin.empty() ? 0 : edge_begin.size() - 1; }
  const Window* edge_windows_begin(int e) const { return windows.data() + edge_begin[e]; }
  const Window* edge_windows_end(int e) const { return windows.data() + edge_begin[e + 1]; }
  std::size_t edge_window_count(int e) const { return edge_begin[e + 1] - edge_begin[e]; }
  // Windows of the whole field: kept, or counted in the edge summaries.
  std::size_t window_count() const {
    if (windows_kept) return windows.size();
    if (edge_summary.empty()) return counted_windows;
    std::size_t n = 0;
    for (const EdgeSummary& s : edge_summary) n += s.windows;
    return n;
  }

  // Exact distance at parameter x along edge e (min over the edge's windows covering x, and the
  // paths along the edge from its endpoints, d(A) + x and d(B) + L - x); +inf when nothing reaches
  // it. x is clamped to [0, L]. Defined in geodesic/distance_on_edge.cpp. Needs the windows
  // (std::logic_error when !windows_kept).
  double distance_on_edge(int e, double x) const;
  // Exact distance at the midpoint of edge e (the peeling key of both cut methods); also without
  // the windows (from edge_summary).
  double edge_midpoint_distance(int e) const {
    return windows_kept ? distance_on_edge(e, 0.5 * edge_length[e]) : edge_summary[e].midpoint_distance;
  }
};

}  // namespace hcut
