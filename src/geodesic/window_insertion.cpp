// Inserting a window on its edge, where other windows may already lie (each point keeps the
// shorter), and the approximate algorithm's merging of neighbours; see detail/propagator.h.
#include <algorithm>

#include "geodesic/detail/approximate_merge.h"
#include "geodesic/detail/propagator.h"
#include "geodesic/detail/tolerances.h"

namespace hcut::geodesic_detail {

// Inserts candidate window c on its edge (after filter_and_insert's filter, endpoint distances and
// sliver test): each point keeps the shorter of c and what is there. sc is c's offset sigma, d0 and
// d1 its distances at c.b0 and c.b1.
void Propagator::insert_into(const Win& c, double sc, double d0, double d1) {
  const int e = c.edge;
  const double minw = kSliver * g_.len[e];

  // Windows overlapping (c.b0, c.b1), between `before` (last one entirely left) and `after`.
  // The walk starts at the edge's finger (where the last insertion on it began) when that window
  // is still on the edge and left of c: on big meshes an edge holds dozens of windows, and a
  // walk from the head is a chain of cache misses.
  // With the edge index the walk reads the index instead (the same windows in the same order),
  // and the windows that may overlap c are fetched together.
  int before = -1, cur = store_.head(e);
  uint32_t at = 0;  // with the index: cur's position in it
  if (index_.enabled()) {
    const EdgeIndex::Entry* a = index_.begin(e);
    const uint32_t n = index_.size(e);
    while (at < n && a[at].b1 <= c.b0) ++at;
    if (at > 0) {
      before = int(a[at - 1].id);
      __builtin_prefetch(&win(before));  // its link is rewritten
    }
    cur = at < n ? int(a[at].id) : -1;
    for (uint32_t k = at; k < n && k < at + 8 && (k == at || a[k - 1].b1 < c.b1); ++k)
      __builtin_prefetch(&win(int(a[k].id)));
  } else {
    if (const int f = store_.finger(e); f >= 0) {
      const Win& fw = win(f);
      if (fw.state != kFree && fw.edge == e && fw.b1 <= c.b0) {
        before = f;
        cur = fw.next;
      }
    }
    while (cur >= 0 && win(cur).b1 <= c.b0) {
      before = cur;
      cur = win(cur).next;
    }
  }
  ++inserted_;
  if (cur < 0 || win(cur).b0 >= c.b1) {  // nothing overlaps: the common case after the first
    const int id = store_.alloc(e);
    Win& n = win(id);
    const uint32_t ver = n.version + 1;
    n = c;
    n.version = ver;
    n.state = kQueued;
    n.next = cur;
    if (before < 0)
      store_.head(e) = id;
    else
      win(before).next = id;
    push_window(id);
    if (index_.enabled()) {
      const EdgeIndex::Entry one{c.b1, uint32_t(id)};
      index_.replace(e, at, 0, &one, 1);
    }
    store_.finger(e) = before;
    if (merge_tol_ > 0) merge_around(e, before, cur);
    return;
  }
  // One sweep along the edge over the old windows overlapping c (sorted, disjoint): local_
  // collects, in order, what each part of the edge ends up holding: an old window (id >= 0, kept,
  // trimmed or split) or c (id = -1: gaps between old windows and where c is better). c's pieces
  // get their pool slots after the sweep, in order, as trimmed old windows do during it.
  local_.clear();
  const auto add_new = [&](double a, double b) {
    if (!(b > a)) return;
    if (!local_.empty() && local_.back().id == -1 && local_.back().b1 == a)
      local_.back().b1 = b;
    else
      local_.push_back(Piece{a, b, -1});
  };
  double x = c.b0;  // c's range left of x is settled
  int after = cur;
  uint32_t overlapped = 0;  // old windows the sweep went over
  while (after >= 0 && win(after).b0 < c.b1) {
    ++overlapped;
    const int o = after;
    after = win(o).next;
    Win& w = win(o);
    const double lo = std::max(w.b0, c.b0), hi = std::min(w.b1, c.b1);
    add_new(x, lo);  // the gap before w inside c's range
    scratch_.clear();
    if (hi > lo)
      compare_on(c, sc, w, sigma(w), lo, hi, lo == c.b0 ? d0 : win_dist(c, sc, lo),
                 hi == c.b1 ? d1 : win_dist(c, sc, hi), scratch_);
    if (scratch_.empty()) {
      local_.push_back(Piece{w.b0, w.b1, o});
      x = std::max(x, hi);
      continue;
    }
    // w keeps [w.b0, w.b1] minus scratch_ (parts no wider than a sliver are dropped); c takes scratch_.
    const bool queued = w.state == kQueued;
    int kept = 0;
    const auto keep_old = [&](double a, double b) {
      if (!(b - a > minw)) return;
      int id = o;
      if (kept++ == 0) {
        // A queued window whose smallest distance survives the trim keeps its queue entry (same
        // key, same id: the order of the queue is unchanged); otherwise it is queued again. A
        // propagated one has no entry left: its stamp need not change either (a later stamp of
        // the slot is still above every one its stale entries carry).
        if (!queued) {
          w.b0 = a;
          w.b1 = b;
          local_.push_back(Piece{a, b, id});
          return;
        }
        const double key_before = min_dist(w);
        w.b0 = a;
        w.b1 = b;
        if (min_dist(w) == key_before) {
          local_.push_back(Piece{a, b, id});
          return;
        }
        ++w.version;
      } else {
        id = store_.alloc(e);
        const uint32_t ver = win(id).version + 1;
        win(id) = win(o);
        win(id).version = ver;
        win(id).b0 = a;
        win(id).b1 = b;
      }
      if (queued) push_window(id);
      local_.push_back(Piece{a, b, id});
    };
    const double wb0 = w.b0, wb1 = w.b1;
    double start = wb0;
    for (const Piece& sp : scratch_) {
      keep_old(start, sp.b0);
      add_new(sp.b0, sp.b1);
      start = sp.b1;
    }
    keep_old(start, wb1);
    if (kept == 0) store_.release(o);
    x = std::max(x, hi);
  }
  add_new(x, c.b1);
  // One pass in order: c's pieces get their slots (slivers are dropped) and the edge is relinked.
  int prev = before;
  bool kept_any = false;
  index_buf_.clear();
  for (const Piece& p : local_) {
    int id = p.id;
    if (id == -1) {
      if (!(p.b1 - p.b0 > minw)) continue;  // a sliver of c: dropped
      kept_any = true;
      id = store_.alloc(e);
      Win& n = win(id);
      const uint32_t ver = n.version + 1;
      n = c;
      n.version = ver;
      n.b0 = p.b0;
      n.b1 = p.b1;
      n.state = kQueued;
      push_window(id);
    }
    if (prev < 0)
      store_.head(e) = id;
    else
      win(prev).next = id;
    prev = id;
    index_buf_.push_back(EdgeIndex::Entry{p.b1, uint32_t(id)});
  }
  if (index_.enabled()) index_.replace(e, at, overlapped, index_buf_.data(), uint32_t(index_buf_.size()));
  if (prev < 0)
    store_.head(e) = after;
  else
    win(prev).next = after;
  kept_nothing_ += !kept_any;
  store_.finger(e) = before;
  if (merge_tol_ > 0) merge_around(e, before, after);
}

// Approximate algorithm (merge_tolerance > 0): tries to merge each pair of neighbours on edge e
// from `before` (or the edge's first window) up to and including `after`, the stretch insert_into()
// just rewrote.
void Propagator::merge_around(int e, int before, int after) {
  int cur = before >= 0 ? before : store_.head(e);
  while (cur >= 0 && cur != after) {
    const int nxt = win(cur).next;
    if (nxt < 0) break;
    if (try_merge(cur, nxt)) {
      if (nxt == after) break;
      continue;  // cur grew: try it with its new neighbour
    }
    cur = nxt;
  }
}

// Surazhsky et al. 2005, window merging (merge_windows, detail/approximate_merge.h) of windows a
// and b, adjacent on one edge, both queued, both through the same face: a takes b's range and the
// merged pseudo-source, b is freed.
bool Propagator::try_merge(int ia, int ib) {
  Win& a = win(ia);
  Win& b = win(ib);
  if (a.state != kQueued || b.state != kQueued || a.side != b.side || a.b1 != b.b0) return false;
  MergedSource m;
  if (!merge_windows(a, sigma(a), b, sigma(b), merge_tol_, m)) return false;
  // Provenance: the face is the same; the parent edge and pseudo-source vertex of the wider part.
  const bool a_wider = (a.b1 - a.b0) >= (b.b1 - b.b0);
  a.ep = a_wider ? a.ep : b.ep;  // codes of the same face: comparable
  a.src = emissions_.add(m.sigma, emissions_.vertex[m.from_a ? a.src : b.src]);
  a.emitted = false;
  a.b1 = b.b1;
  a.sx = m.sx;
  a.sy = m.sy;
  a.next = b.next;
  ++a.version;
  store_.release(ib);
  push_window(ia);
  ++merged_;
  return true;
}

}  // namespace hcut::geodesic_detail
