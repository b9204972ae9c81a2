// Edges summarized while the propagation runs (ExactGeodesicOptions::keep_field = false); see
// detail/propagator.h.
//
// Why a final edge never changes. Every key pushed later is at least the queue's lower bound lb up
// to round-off (a child's distances are at least its parent's, a vertex is emitted at a distance
// some window gave it). Let the edge's windows, as the field would hold them (pool windows with
// the radial windows of its endpoints merged in), cover [0, L] without a gap wider than a sliver (not
// even one the field's assembly would close: a later window would take it) with every distance below
// lb (1 - kFinalMargin). Then a later window on the edge is longer than what is there at every
// point by far more than kBetterTol, so it displaces nothing (filter_and_insert() drops it, after
// giving the endpoints their distances as before); a later radial window (an endpoint's emission) is longer
// everywhere too, so the merge of radial windows gives what it gives now, provided neither endpoint
// is a pseudo-source still to emit (whose first emission would split the edge's uncovered parts
// between the two endpoints anew): such edges wait. The midpoint distance also reads the endpoint
// distances, which later only fall to values above lb, where they lose against the windows.
// So the summary can be written and the windows freed: nothing needs them again (a window's
// propagation reads only the window itself, never its parent).
#include <algorithm>

#include "geodesic/detail/pool_window_parent.h"
#include "geodesic/detail/propagator.h"
#include "geodesic/detail/tolerances.h"

namespace hcut::geodesic_detail {

// Pops every scheduled edge whose bound is below `threshold` and finalizes it, or schedules it
// again at a key of at least `threshold` (so this loop ends) when it is not final yet.
void Propagator::finalize_ready(double threshold) {
  while (!final_queue_.empty() && final_queue_.front().first < threshold) {
    std::pop_heap(final_queue_.begin(), final_queue_.end(), std::greater<>());
    const int e = final_queue_.back().second;
    final_queue_.pop_back();
    if (edge_state_[e] != kEdgeScheduled) continue;
    if (!(edge_bound_[e] < threshold)) {
      schedule(e, edge_bound_[e]);
      continue;
    }
    try_finalize(e, threshold);
  }
}

void Propagator::try_finalize(int e, double threshold) {
  const double L = g_.len[e];
  const double minw = kSliver * L;
  // One walk along the list: the ids, and the parts no pool window covers (gaps no wider than a
  // sliver can never be taken: insert_into() drops pieces that narrow).
  final_ids_.clear();
  pool_gaps_.clear();
  double x = 0;
  // false: a window is still queued (not expected below the bound; the edge waits all the same).
  const auto take = [&](int id) {
    const Win& pw = win(id);
    if (pw.state == kQueued) return false;
    if (pw.b0 - x > minw) pool_gaps_.push_back(Gap{x, pw.b0, e, false});
    x = std::max(x, pw.b1);
    final_ids_.push_back(uint32_t(id));
    return true;
  };
  bool ready = true;
  if (index_.enabled()) {  // the same windows in the same order, fetched ahead
    constexpr uint32_t kAhead = 8;
    const EdgeIndex::Entry* a = index_.begin(e);
    const uint32_t n = index_.size(e);
    for (uint32_t k = 0; k < n && k < kAhead; ++k) __builtin_prefetch(&win(int(a[k].id)));
    for (uint32_t k = 0; k < n && ready; ++k) {
      if (k + kAhead < n) __builtin_prefetch(&win(int(a[k + kAhead].id)));
      ready = take(int(a[k].id));
    }
  } else {
    for (int id = store_.head(e); id >= 0 && ready; id = win(id).next) ready = take(id);
  }
  if (!ready) {
    schedule(e, std::max(edge_bound_[e], threshold));
    return;
  }
  if (L - x > minw) pool_gaps_.push_back(Gap{x, L, e, false});
  const int va = g_.from(2 * e), vb = g_.he[2 * e].to;
  const bool no_radial = emitted_at_[va] == kInf && emitted_at_[vb] == kInf;
  const double mid = 0.5 * L;
  // Wider gaps can be taken, even those the field's assembly would close. With an endpoint that
  // emitted, the radial windows fill every gap of the pool, and the edge waits while one is left;
  // without, the field holds the pool windows as they are, and a later window that takes a gap
  // stays in the field: finalize_rest() adds it to the summary, which it cannot change otherwise
  // unless the midpoint lies in such a gap (then the edge waits). A later window may still fill a
  // gap: the edge is scheduled again by its next insertion, or summarized at the end.
  if (no_radial && final_ids_.empty()) {
    edge_state_[e] = kEdgeOpen;
    return;
  }
  if (no_radial)
    for (const Gap& gp : pool_gaps_)
      if (mid >= gp.b0 && mid <= gp.b1) {
        edge_state_[e] = kEdgeOpen;
        return;
      }
  // Without radial windows the field holds the pool windows as they are: their count is all that
  // is needed when no summary is written, and the summary is read from them directly unless a
  // caller wants their hcut::Window form.
  const bool from_pool = no_radial && !opts_.on_final_edge;
  std::size_t n = final_ids_.size();
  if (!no_radial || opts_.on_final_edge) {
    final_windows_.clear();
    edges_.edge_windows(e, final_ids_.data(), final_ids_.size(), final_windows_);
    n = final_windows_.size();
  }
  const Window* w = final_windows_.data();
  // Every distance of a pool window (or of a piece of one) is at most edge_bound_[e], which is
  // below the threshold (distances are convex along the edge, and so are their rounded values:
  // every operation of distance_at is monotone); only the radial windows can reach farther.
  double most = 0;
  if (!no_radial) {
    if (n == 0) {
      edge_state_[e] = kEdgeOpen;
      return;
    }
    for (std::size_t k = 0; k <= n; ++k) {
      const double x0 = k > 0 ? w[k - 1].b1 : 0, x1 = k < n ? w[k].b0 : L;
      if (x1 - x0 > minw) {
        edge_state_[e] = kEdgeOpen;
        return;
      }
      if (k < n && w[k].face_p == -1)
        most = std::max(most, std::max(w[k].distance_at(w[k].b0), w[k].distance_at(w[k].b1)));
    }
  }
  if (!(most < threshold)) {  // the radial windows reach farther than the pool's bound
    schedule(e, most);
    return;
  }
  for (const int v : {va, vb})
    if (g_.pseudo[v] && emitted_at_[v] == kInf) {
      schedule(e, std::max(threshold, dist_[v]));
      return;
    }
  remember_gaps(e, !no_radial);
  if (!write_summaries_)
    field_windows_ += n;
  else if (from_pool)
    write_pool_summary(e, final_ids_.data(), final_ids_.size());
  else
    write_summary(e);
  finalize(e, final_ids_.data(), final_ids_.size());
  ++finalized_early_;
}

// Keeps the gaps of edge e's pool windows found by try_finalize (pool_gaps_) for later windows.
void Propagator::remember_gaps(int e, bool radial) {
  if (pool_gaps_.empty()) return;
  gap_at_[e] = uint32_t(gaps_.size() + 1);
  for (Gap gp : pool_gaps_) {
    gp.radial = radial;
    gaps_.push_back(gp);
  }
}

// Final edge e had no radial windows and later windows took some of its gaps (its list holds what
// is left of them): the field keeps them, so the summary counts them too.
void Propagator::add_late_windows(int e) {
  EdgeSummary& s = summary_[e];
  const PoolWindowParents parents(g_, e);
  const EdgeNeighbours nb = neighbours(e);
  for (int id = store_.head(e); id >= 0; id = win(id).next) {
    const Win& w = win(id);
    ++s.windows;
    s.faces |= uint8_t(1u << w.side);  // face_p is face(2e + side)
    if (w.ep == kNoParent) continue;
    const int ep = parents.of(w).edge_p;
    for (int k = 0; k < 4; ++k)
      if (nb.edge[k] == ep) s.fed |= uint8_t(1u << k);
  }
}

// A window c on final edge e (d0, d1 its distances at its ends): the whole field's insertion
// compares it with the windows there, where it is longer and takes nothing, and puts it into the
// parts no pool window covered, against what later windows put there before. So each of those
// parts gets c's piece over it, inserted as usual.
void Propagator::insert_on_final(const Win& c, double sc, double d0, double d1) {
  const int e = c.edge;
  if (gap_at_[e] == 0) return;
  const double minw = kSliver * g_.len[e];
  for (std::size_t i = gap_at_[e] - 1; i < gaps_.size() && gaps_[i].edge == e; ++i) {
    const double lo = std::max(c.b0, gaps_[i].b0), hi = std::min(c.b1, gaps_[i].b1);
    if (!(hi - lo > minw)) continue;
    Win part = c;
    part.b0 = lo;
    part.b1 = hi;
    insert_into(part, sc, lo == c.b0 ? d0 : win_dist(c, sc, lo), hi == c.b1 ? d1 : win_dist(c, sc, hi));
  }
}

// Frees edge e's pool windows ids[0..n) (its summary or window count is written already).
void Propagator::finalize(int e, const uint32_t* ids, std::size_t n) {
  store_.release_edge(e, ids, n);
  store_.head(e) = -1;
  store_.finger(e) = -1;
  if (index_.enabled()) index_.clear(e);
  edge_state_[e] = kEdgeFinal;
}

// The queue is empty (or the stop radius was passed): every edge not final yet is summarized from
// what it holds now.
void Propagator::finalize_rest() {
  for (int e = 0; e < g_.ne; ++e) {
    if (edge_state_[e] == kEdgeFinal) {
      if (store_.head(e) >= 0 && gap_at_[e] > 0 && !gaps_[gap_at_[e] - 1].radial) {
        if (!write_summaries_) {
          for (int id = store_.head(e); id >= 0; id = win(id).next) ++field_windows_;
          continue;
        }
        add_late_windows(e);
        if (opts_.on_final_edge) {  // the late windows as the field holds them (no radial ones here)
          final_ids_.clear();
          for (int id = store_.head(e); id >= 0; id = win(id).next) final_ids_.push_back(uint32_t(id));
          final_windows_.clear();
          edges_.edge_windows(e, final_ids_.data(), final_ids_.size(), final_windows_);
          opts_.on_final_edge(e, {final_windows_.data(), final_windows_.size()});
        }
      }
      continue;
    }
    final_ids_.clear();
    for (int id = store_.head(e); id >= 0; id = win(id).next) final_ids_.push_back(uint32_t(id));
    final_windows_.clear();
    edges_.edge_windows(e, final_ids_.data(), final_ids_.size(), final_windows_);
    if (write_summaries_)
      write_summary(e);
    else
      field_windows_ += final_windows_.size();
    finalize(e, final_ids_.data(), final_ids_.size());
  }
  final_queue_.clear();
  final_queue_.shrink_to_fit();
}

GeodesicField Propagator::summary_field(int source) {
  GeodesicField f;
  f.source = source;
  f.complete = !stopped_;
  f.stop_radius = stopped_ ? opts_.stop_radius : 0;
  f.merge_tolerance = merge_tol_;
  f.vertex_distance.assign(dist_.begin(), dist_.end());
  f.edge_length.assign(g_.len.begin(), g_.len.end());
  f.edge_vertex.resize(2 * std::size_t(g_.ne));
  for (int e = 0; e < g_.ne; ++e) {
    f.edge_vertex[2 * e] = g_.from(2 * e);
    f.edge_vertex[2 * e + 1] = g_.he[2 * e].to;
  }
  f.edge_begin.assign(g_.ne + 1, 0);
  f.windows_kept = false;
  f.edge_summary = std::move(summary_);
  f.counted_windows = field_windows_;
  return f;
}

}  // namespace hcut::geodesic_detail
