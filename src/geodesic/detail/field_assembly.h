// The field from what the propagation leaves: each edge's surviving pool windows in order along it,
// converted to hcut::Window (offset, pseudo-source vertex, f_p and e_p written out), with the
// radial windows of its endpoints merged in and round-off gaps closed.
#pragma once

#include <cstddef>

#include "geodesic/detail/mesh_geometry.h"
#include "geodesic/detail/pool_window.h"
#include "geodesic/detail/window_math.h"
#include "geodesic/detail/window_store.h"
#include "geodesic/geodesic_field.h"

namespace hcut::geodesic_detail {

struct PropagationResult {
  const BulkVector<double>& vertex_distance;
  const BulkVector<double>& emitted_at;  // per vertex: the distance it emitted at, kInf if never
  const EmissionTable& emissions;
  bool stopped = false;  // the stop radius cut the propagation short
  double stop_radius = 0;
  double merge_tolerance = 0;  // absolute; 0: exact
};

// One edge's windows as the field holds them: its surviving pool windows in order along it,
// converted to hcut::Window, with the radial windows of its endpoints merged in and round-off gaps
// closed. What assemble_field writes per edge, and what the propagation summarizes an edge from
// when it is final (keep_field = false).
class EdgeAssembler {
 public:
  // The three are read, not copied: they must outlive the EdgeAssembler.
  EdgeAssembler(const Geometry& g, const WindowStore& store, const PropagationResult& r)
      : g_(g), store_(store), r_(r) {}

  // Appends edge e's windows to `out`; keys[0..n) are its pool windows' ids, sorted along e.
  void append(int e, const uint32_t* keys, std::size_t n, BulkVector<Window>& out);
  // The same before round-off gaps are closed (append = this, then close_gaps).
  void edge_windows(int e, const uint32_t* keys, std::size_t n, BulkVector<Window>& out);

 private:
  const Geometry& g_;
  const WindowStore& store_;
  const PropagationResult& r_;
  PieceList scratch_, local_;
};

// Builds the field, freeing `store`'s pool group by group as its edges are copied (its blocks go
// back to the system at once when there are several groups). *peak_bytes (optional): the most this
// held at once in pool blocks, field and its own arrays. Throws hcut::AlgorithmError when an edge's
// list does not hold exactly its live windows, hcut::MemoryBudgetError before a group's windows
// are copied when the pool left, the field so far and the group's windows would pass budget_bytes.
GeodesicField assemble_field(const Geometry& g, WindowStore& store, const PropagationResult& result, int source,
                             std::size_t budget_bytes, std::size_t* peak_bytes = nullptr);

// Closes gaps of at most kGapClose * L between consecutive windows w[0..n) of an edge of length L
// (at the middle of the gap) and at the edge's two ends.
void close_gaps(Window* w, std::size_t n, double L);

}  // namespace hcut::geodesic_detail
