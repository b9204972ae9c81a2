// The window propagation of the exact engine (MMP in the form of Surazhsky et al. 2005): a queue
// of windows and vertex emissions ordered by distance, each popped window propagated across the
// face on its far side, its children filtered and inserted on their edges. Its pieces:
// propagator.cpp (the loop, emissions, unfolding across a face, the pruning filter),
// window_insertion.cpp (a new window against the windows already on its edge, and the approximate
// algorithm's merging), field_assembly.cpp (the field from what is left), edge_finalization.cpp
// (keep_field = false: each edge summarized and its windows freed as soon as it is final),
// final_edge_summary.cpp (a final edge's summary).
#pragma once

#include <algorithm>
#include <cstddef>
#include <functional>
#include <cstdint>
#include <utility>
#include <vector>

#include "geodesic/detail/bucket_queue.h"
#include "geodesic/detail/edge_index.h"
#include "geodesic/detail/field_assembly.h"
#include "geodesic/detail/mesh_geometry.h"
#include "geodesic/detail/pool_window.h"
#include "geodesic/detail/window_math.h"
#include "geodesic/detail/window_store.h"
#include "geodesic/edge_summary.h"
#include "geodesic/exact_geodesic.h"

namespace hcut::geodesic_detail {

class Propagator {
 public:
  Propagator(const Geometry& g, const ExactGeodesicOptions& opts);

  // Propagates from vertex `source` until the queue is empty (or the stop radius is passed); throws
  // hcut::Cancelled when opts.progress says so. Fills the propagation's part of `st`.
  void run(int source, ExactGeodesicStats& st);

  // What the field is assembled from (valid while this Propagator lives).
  PropagationResult result() const;
  WindowStore& store() { return store_; }
  // keep_field = false: the field without windows, with every edge's summary (after run()).
  GeodesicField summary_field(int source);

 private:
  // propagator.cpp
  void propagate(int id);
  void make_child(const Win& w, double w_sigma, int h, double px, double py, double qx, double qy, double t0, double t1,
                  int vp);
  void update_vertex(int v, double d);
  void emit(int v);
  [[gnu::always_inline]] inline void filter_and_insert(const Win& c, double sc);
  // edge_finalization.cpp
  void finalize_ready(double threshold);
  void try_finalize(int e, double threshold);
  void finalize(int e, const uint32_t* ids, std::size_t n);
  // final_edge_summary.cpp
  EdgeNeighbours neighbours(int e) const;
  void write_summary(int e);
  void write_pool_summary(int e, const uint32_t* ids, std::size_t n);
  void finalize_rest();
  void schedule(int e, double key) {
    final_queue_.emplace_back(key, e);
    std::push_heap(final_queue_.begin(), final_queue_.end(), std::greater<>());
  }
  // A window with distances up to d may be put on edge e: its bound grows, and it is scheduled.
  void note_window(int e, double d) {
    edge_bound_[e] = std::max(edge_bound_[e], d);
    if (edge_state_[e] == kEdgeOpen) {
      edge_state_[e] = kEdgeScheduled;
      schedule(e, edge_bound_[e]);
    }
  }
  void remember_gaps(int e, bool radial);
  void add_late_windows(int e);
  void insert_on_final(const Win& c, double sc, double d0, double d1);
  // window_insertion.cpp
  void insert_into(const Win& c, double sc, double d0, double d1);
  void merge_around(int e, int before, int after);
  bool try_merge(int ia, int ib);

  Win& win(int i) { return store_.win(i); }
  double sigma(const Win& w) const { return emissions_.sigma[w.src]; }
  double min_dist(const Win& w) const { return win_min_dist_on(w, sigma(w), w.b0, w.b1); }
  [[gnu::always_inline]] void push_window(int id) {
    Win& w = win(id);
    queue_.push(QueueEntry{min_dist(w), uint32_t(id), w.version});
  }

  static constexpr uint32_t kVertexBit = 0x80000000u;  // queue id of a vertex emission: kVertexBit | vertex

  const Geometry& g_;
  const ExactGeodesicOptions& opts_;
  WindowStore store_;
  BulkVector<double> dist_;
  BulkVector<double> emitted_at_;
  EmissionTable emissions_;
  BucketQueue queue_;
  PieceList local_, scratch_;
  long long propagated_ = 0, pruned_ = 0, vertex_emissions_ = 0, merged_ = 0;
  long long inserted_ = 0, kept_nothing_ = 0;
  const double merge_tol_;  // absolute; 0: exact
  int reached_ = 0;
  bool stopped_ = false;

  // keep_field = false (edge_finalization.cpp). Edges move from open to scheduled (in
  // final_queue_, keyed by an upper bound of their distances) to final (summary written, windows
  // freed); in the approximate algorithm (merges lower keys) only at the end.
  static constexpr uint8_t kEdgeOpen = 0, kEdgeScheduled = 1, kEdgeFinal = 2;
  const bool summarize_;
  const bool finalize_early_;
  // With summarize_: each final edge's summary is written (else only field_windows_ is counted).
  const bool write_summaries_;
  long long finalized_early_ = 0;
  std::size_t field_windows_ = 0;  // the whole field's windows on final edges (without summaries)
  BulkVector<double> edge_bound_;  // per edge: at least every distance its pool windows have had
  BulkVector<uint8_t> edge_state_;
  std::vector<std::pair<double, int>> final_queue_;  // min-heap of (bound, edge)
  std::vector<EdgeSummary> summary_;
  // The parts of final edges that no pool window covered (radial windows hold them in the field),
  // in order along each edge: the whole field's insertion would put later windows there, so these
  // parts still take them. gap_at_[e]: index of e's first in gaps_ + 1, 0 when none.
  struct Gap {
    double b0, b1;
    int edge;
    bool radial;  // the field's radial windows hold it (else nothing does)
  };
  std::vector<Gap> gaps_;
  std::vector<Gap> pool_gaps_;  // try_finalize: the gaps of the edge it looks at
  BulkVector<uint32_t> gap_at_;
  BulkVector<uint32_t> final_ids_;
  BulkVector<Window> final_windows_;
  const PropagationResult view_;
  EdgeAssembler edges_;
  // With finalize_early_: every edge's windows in order, beside the lists (edge_index.h).
  EdgeIndex index_;
  std::vector<EdgeIndex::Entry> index_buf_;  // insert_into: the entries of the stretch it rewrote
};

}  // namespace hcut::geodesic_detail
