// What the cut pipeline reads of one edge's windows, so that it can run without the whole window
// field: the per-edge facts of the paper's edge classes (NOTES.md §1 "Edge classes": through which
// of its faces the edge's windows arrived, and which of its neighbour edges held the parents of its
// windows) and the peeling key (the exact distance at the edge's midpoint).
//
// compute_exact_geodesic with keep_field = false (exact_geodesic.h) writes one EdgeSummary per edge
// as soon as the edge is final and frees its windows; summarize_edge_windows computes the same
// summary from a whole field's windows, so both paths read one definition.
#pragma once

#include <cstdint>

#include "geodesic/geodesic_field.h"

namespace hcut {

// EdgeSummary itself is in geodesic_field.h (a field without its windows holds one per edge).

// The neighbour edges of summarize_edge_windows for edge e, from halfedge faces and next pointers
// (-2 where a face is missing; no edge_p is -2).
struct EdgeNeighbours {
  int face[2];
  int edge[4];
};

// The summary of one edge's windows [begin, end) (sorted along the edge, as in a GeodesicField),
// without the midpoint distance (set to 0: see distance_on_windows).
EdgeSummary summarize_edge_windows(const Window* begin, const Window* end, const EdgeNeighbours& nb);

// The exact distance at x (clamped to [0, L]) on an edge of length L whose windows are [begin, end)
// and whose endpoints A (x = 0) and B are at distances da and db: the minimum over the windows
// covering x and the paths along the edge, da + x and db + L - x. GeodesicField::distance_on_edge
// is this on the field's windows.
double distance_on_windows(const Window* begin, const Window* end, double L, double da, double db, double x);

}  // namespace hcut
