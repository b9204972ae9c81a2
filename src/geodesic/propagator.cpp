// The propagation loop, vertex emissions, unfolding a window across a face, and the pruning
// filter; see detail/propagator.h.
//
// The pruning filter (why it never drops a shortest path). Let w be a window with distance
// d_w(q) = sigma + |q - s|, and v a vertex whose current estimate d(v) is the length of a real path.
// On w's own edge AB (A at x = 0): d_w(x) - x is non-increasing in x (|d/dx d_w| <= 1), so
// d(A) + b1 < d_w(b1) implies d(A) + x < d_w(x) on all of [b0, b1]; for any point r that w would
// reach through x, d_w(r) = d_w(x) + |x r| > d(A) + |A x| + |x r|, the length of a real path
// (along the edge to x, then w's own segment). So no point is reached strictly shortest through w,
// and points it would reach at equal length are reached through the other path, whose windows the
// same argument never removes. Symmetrically for B with d_w(x) + x, tested at b0.
// It is applied to every new window before it is inserted (a child on an edge PQ of the face, tested
// at its far end from P and from Q, and a vertex's emission onto an opposite edge). The tests are
// strict with a relative margin of kPruneMargin, so round-off cannot make them fire on a tie.
// Left out (they hardly ever fire and cost more than they save; docs/performance.md): the same test
// again when a window is popped, and Xin & Wang's test against the face's third vertex.
#include "geodesic/detail/propagator.h"

#include <algorithm>
#include <cmath>

#include "geodesic/detail/tolerances.h"

namespace hcut::geodesic_detail {
namespace {

// Enough buckets for distances up to twice the bounding-box diagonal (farther keys wait in the
// queue's heap until the buckets are rebased), at least 256, at most 65,536: a small mesh should
// not clear a quarter megabyte of bucket heads per run.
std::size_t bucket_count(const Geometry& g, double width) {
  const double need = 2 * g.diagonal / width;
  std::size_t n = 256;
  while (n < 65536 && double(n) < need) n *= 2;
  return n;
}

BucketQueue make_queue(const Geometry& g) {
  const double width = kBucketWidth * median_edge_length(g);
  return BucketQueue(width, bucket_count(g, width));
}

}  // namespace

Propagator::Propagator(const Geometry& g, const ExactGeodesicOptions& opts)
    : g_(g), opts_(opts), store_(g.ne, opts.keep_field ? opts.pool_groups : 1), queue_(make_queue(g)),
      merge_tol_(std::max(0.0, opts.merge_tolerance) * g.diagonal), summarize_(!opts.keep_field),
      finalize_early_(summarize_ && merge_tol_ == 0),
      write_summaries_(summarize_ && (opts.edge_summaries || opts.on_final_edge)), view_{dist_, emitted_at_, emissions_, false, 0, merge_tol_},
      edges_(g_, store_, view_) {
  dist_.assign(g.nv, kInf);
  emitted_at_.assign(g.nv, kInf);
  if (summarize_) {
    edge_bound_.assign(g.ne, 0.0);
    edge_state_.assign(g.ne, kEdgeOpen);
    gap_at_.assign(g.ne, 0);
    if (write_summaries_) summary_.resize(g.ne);
  }
  if (finalize_early_) index_ = EdgeIndex(g.ne);
}

PropagationResult Propagator::result() const {
  return PropagationResult{dist_, emitted_at_, emissions_, stopped_, stopped_ ? opts_.stop_radius : 0, merge_tol_};
}

void Propagator::run(int source, ExactGeodesicStats& st) {
  dist_[source] = 0;
  reached_ = 1;
  emit(source);
  long long pops = 0;
  while (!queue_.empty()) {
    const QueueEntry top = queue_.pop();
    // Every later key is at least the queue's lower bound (up to round-off): edges whose distances
    // all lie below it are final.
    if (finalize_early_ && !final_queue_.empty()) {
      const double lb = queue_.lower_bound();
      const double threshold = lb - kFinalMargin * lb;
      if (final_queue_.front().first < threshold) finalize_ready(threshold);
    }
    // The next window to pop is usually known now: start fetching it (a cache miss per window
    // otherwise) while this one is processed.
    if (const QueueEntry* next = queue_.peek(); next && !(next->id & kVertexBit)) __builtin_prefetch(&win(next->id));
    if ((++pops & 4095) == 0) {
      opts_.progress.poll();
      opts_.progress.report("geodesic", double(reached_) / std::max(1, g_.nv));
    }
    if (top.key > opts_.stop_radius) {
      // Within a bucket keys are not sorted: stop only when the whole bucket is beyond the radius.
      stopped_ = true;
      if (queue_.lower_bound() > opts_.stop_radius) break;
      continue;
    }
    if (top.id & kVertexBit) {
      const int v = int(top.id & ~kVertexBit);
      if (top.key != dist_[v] || emitted_at_[v] <= top.key) continue;
      emit(v);
      continue;
    }
    Win& w = win(top.id);
    if (w.state != kQueued || w.version != top.version) continue;
    w.state = kDone;
    propagate(top.id);
  }
  opts_.progress.poll();
  if (summarize_) finalize_rest();
  st.windows_created = store_.created();
  st.windows_propagated = propagated_;
  st.windows_pruned = pruned_;
  st.windows_inserted = inserted_;
  st.insertions_kept_nothing = kept_nothing_;
  st.pseudo_sources = vertex_emissions_;
  st.windows_merged = merged_;
  st.peak_windows = store_.peak_alive();
  st.edges_finalized_early = finalized_early_;
  st.queue = queue_.work();
  // The pool's slots ever used (a block's untouched tail costs no memory: its pages are never
  // faulted in), the queue, the per-edge, per-vertex and per-mesh arrays, the emission table.
  st.peak_bytes = store_.pool_bytes() + queue_.capacity_bytes() + store_.edge_bytes() + dist_.capacity() * 16 +
                  g_.bytes() + scratch_.capacity() * sizeof(Piece) * 2 + emissions_.bytes() +
                  edge_bound_.capacity() * 9 + final_queue_.capacity() * sizeof(final_queue_[0]) +
                  summary_.capacity() * sizeof(EdgeSummary) + final_ids_.capacity() * 4 +
                  gaps_.capacity() * sizeof(Gap) + gap_at_.capacity() * 4 + final_windows_.capacity() * sizeof(Window) +
                  index_.bytes();
}

// Propagates window id across the face on the side away from its pseudo-source.
void Propagator::propagate(int id) {
  const Win w = win(id);
  const int e = w.edge;
  const int ht = 2 * e + 1 - w.side;
  const int face = g_.he[ht].face;
  if (face < 0) return;
  const double L = g_.len[e];
  const int va = g_.from(2 * e);
  ++propagated_;
  // Target face in this frame: A = (0, 0), B = (L, 0), C = (cx, -cy) with cy >= 0.
  const double cx = g_.he[ht].apex_x, cy = g_.he[ht].apex_y;
  const int n1 = g_.he[ht].next, n2 = g_.he[ht].next2;
  const int vc = g_.he[n1].to;
  // Halfedges of the target face on AC and CB.
  const int after_ht[2] = {n2, n1};  // selected by index: ht's parity is a coin toss
  const int hac = after_ht[ht & 1];
  const int hcb = after_ht[1 - (ht & 1)];
  // The children's insertions start their walks at these windows: fetch them while the geometry
  // is worked out (each is a cache miss on big meshes).
  for (const int hc : {hac, hcb}) {
    const int ec = hc >> 1;
    if (index_.enabled()) {
      __builtin_prefetch(index_.begin(ec));
      continue;
    }
    if (const int f = store_.finger(ec); f >= 0) __builtin_prefetch(&win(f));
    if (const int f = store_.head(ec); f >= 0) __builtin_prefetch(&win(f));
  }
  const double sx = w.sx, sy = w.sy, sw = sigma(w);
  const bool flat = cy <= kDegenerate * std::max(L, std::fabs(cx));
  const double snap = kSnap * L;
  double xc;             // where the ray from s through C crosses AB
  bool on_edge = false;  // s lies on AB inside [b0, b1]: it sees the whole face
  if (flat) {
    xc = cx;
  } else if (sy > kDegenerate * L) {
    xc = sx + (cx - sx) * sy / (sy + cy);
  } else if (sx > w.b0 && sx < w.b1) {
    xc = sx;
    on_edge = true;
  } else {
    return;  // s on the edge's line outside the window: its rays graze the face
  }
  // Rays that miss C by round-off still give C its distance (the distance is 1-Lipschitz).
  if (xc >= w.b0 - snap && xc <= w.b1 + snap) update_vertex(vc, sw + hyp(cx - sx, cy + sy));
  if (on_edge) {
    make_child(w, sw, hac, 0, 0, cx, -cy, 0.0, 1.0, va);
    make_child(w, sw, hcb, cx, -cy, L, 0, 0.0, 1.0, vc);
    return;
  }

  // Edge AC: t in [0, 1] from A to C; rays through b in [b0, min(b1, xc)].
  if (w.b0 < xc) {
    const double lo = w.b0, hi = std::min(w.b1, xc);
    auto t_ac = [&](double b) {
      if (flat) return cx != 0 ? std::clamp(b / cx, 0.0, 1.0) : 0.0;
      const double den = sy * cx + cy * (sx - b);
      if (!(den > 0)) return 1.0;
      return std::clamp(sy * b / den, 0.0, 1.0);
    };
    make_child(w, sw, hac, 0, 0, cx, -cy, t_ac(lo), t_ac(hi), va);
  }
  // Edge CB: t in [0, 1] from C to B; rays through b in [max(b0, xc), b1].
  if (w.b1 > xc) {
    const double lo = std::max(w.b0, xc), hi = w.b1;
    auto t_cb = [&](double b) {
      if (flat) return (L - cx) != 0 ? std::clamp((b - cx) / (L - cx), 0.0, 1.0) : 1.0;
      const double den = sy * (L - cx) + cy * (b - sx);
      if (!(den > 0)) return 0.0;
      return std::clamp((sy * (b - cx) + cy * (b - sx)) / den, 0.0, 1.0);
    };
    make_child(w, sw, hcb, cx, -cy, L, 0, t_cb(lo), t_cb(hi), vc);
  }
}

// Child window of w on the edge of halfedge h (in the target face), whose segment runs from P=(px,py)
// (vertex vp) to Q=(qx,qy) in w's frame; [t0, t1] is the part seen, as fractions from P to Q.
// w_sigma is w's offset (its children share it).
void Propagator::make_child(const Win& w, double w_sigma, int h, double px, double py, double qx, double qy, double t0,
                            double t1, int vp) {
  const int e = h >> 1;
  const double L = g_.len[e];
  // Canonical frame of e: origin at from(2e). Is P that origin?
  const bool p_is_origin = g_.from(2 * e) == vp;
  // Selected by index, not by branches: which end is the origin is a coin toss per child.
  const double ends[2][2] = {{px, py}, {qx, qy}};
  const int io = p_is_origin ? 0 : 1;
  const double ox = ends[io][0], oy = ends[io][1];
  const double ex = ends[1 - io][0], ey = ends[1 - io][1];
  double ux = ex - ox, uy = ey - oy;
  const double ul = hyp(ux, uy);
  if (!(ul > 0)) return;
  ux /= ul;
  uy /= ul;
  Win c{};
  const double rx = w.sx - ox, ry = w.sy - oy;
  c.sx = rx * ux + ry * uy;
  c.sy = std::fabs(ux * ry - uy * rx);
  c.src = w.src;
  c.edge = e;
  // h is c's halfedge in the target face; w's edge is one of that face's other two.
  c.ep = (g_.he[h].next >> 1) == w.edge ? kParentNext : kParentPrev;
  c.side = h & 1;
  c.emitted = 0;
  // Snapped by index selects: whether a child starts or ends at a vertex is a coin toss.
  const double t0s[2] = {t0, 0.0}, t1s[2] = {t1, 1.0};
  t0 = t0s[int(t0 <= kSnap)];
  t1 = t1s[int(t1 >= 1 - kSnap)];
  // A snapped end is exactly its vertex: 0 * L = 0 and 1 * L = L.
  const double xs[2][2] = {{t0 * L, t1 * L}, {(1 - t1) * L, (1 - t0) * L}};
  c.b0 = std::max(0.0, xs[io][0]);
  c.b1 = std::min(L, xs[io][1]);
  if (!(c.b1 > c.b0)) {
    // A single point: it can still be a vertex (the apex).
    if (c.b0 <= 0) update_vertex(g_.from(2 * e), win_dist(c, w_sigma, 0));
    if (c.b1 >= L) update_vertex(g_.he[2 * e].to, win_dist(c, w_sigma, L));
    return;
  }
  filter_and_insert(c, w_sigma);
}

void Propagator::update_vertex(int v, double d) {
  if (!(d < dist_[v])) return;
  if (dist_[v] == kInf) ++reached_;
  dist_[v] = d;
  // A pseudo-source is (re-)emitted only for a real improvement since its last emission.
  if (g_.pseudo[v] && (emitted_at_[v] == kInf || d < emitted_at_[v] - 1e-13 * emitted_at_[v])) {
    queue_.push(QueueEntry{d, kVertexBit | uint32_t(v), 0});
  }
}

// Vertex v at distance dist_[v] sends a window onto the opposite edge of each face around it
// (and paths along its edges: radial windows, added by the field's assembly).
void Propagator::emit(int v) {
  const double s = dist_[v];
  emitted_at_[v] = s;
  ++vertex_emissions_;
  const int src = emissions_.add(s, v);
  for (uint32_t k = g_.v_begin[v]; k < g_.v_begin[v + 1]; ++k) {
    const int h = g_.v_out[k];
    // The path along the edge: its radial window is added to the field at the end
    // (edge_windows), where it is compared only with the windows that survived.
    update_vertex(g_.he[h].to, s + g_.len[h >> 1]);
    if (g_.he[h].face < 0) continue;
    const int ho = g_.he[h].next;
    const int eo = ho >> 1;
    Win o{};
    o.b0 = 0;
    o.b1 = g_.len[eo];
    o.sx = g_.he[ho].apex_x;
    o.sy = g_.he[ho].apex_y;
    o.src = src;
    o.edge = eo;
    o.ep = kNoParent;
    o.side = ho & 1;
    o.emitted = 1;
    // Most emissions reach faces the wavefront has already swept: the filter drops most of
    // these windows before they are compared with the edge's windows.
    filter_and_insert(o, s);
  }
}

// The filter of the comment at the top, then the insertion: window c is dropped when it is beaten
// on its whole range by the path along its edge from one of the edge's endpoints (its endpoints'
// distances still count for the vertices); else, unless it is a sliver, it is inserted on its edge
// (insert_into), where each point keeps the shorter of c and what is there. sc is c's offset sigma.
// (One function, not a call per step: it runs for every child.)
void Propagator::filter_and_insert(const Win& c, double sc) {
  const int e = c.edge;
  const double L = g_.len[e];
  const double d0 = win_dist(c, sc, c.b0), d1 = win_dist(c, sc, c.b1);
  const int a = g_.from(2 * e), b = g_.he[2 * e].to;
  const bool pruned =
      opts_.prune && (dist_[a] + c.b1 < d1 - kPruneMargin * d1 || dist_[b] + (L - c.b0) < d0 - kPruneMargin * d0);
  pruned_ += pruned;
  if (c.b0 <= 0) update_vertex(a, d0);
  if (c.b1 >= L) update_vertex(b, d1);
  if (pruned) return;
  if (!(c.b1 - c.b0 > kSliver * L)) return;  // also zero-length edges and NaN ranges
  if (summarize_) {
    // On a final edge c is longer than every window that was there: it can only take the parts no
    // pool window covered (edge_finalization.cpp).
    if (edge_state_[e] == kEdgeFinal) {
      insert_on_final(c, sc, d0, d1);
      return;
    }
    if (finalize_early_) note_window(e, std::max(d0, d1));
  }
  insert_into(c, sc, d0, d1);
}

}  // namespace hcut::geodesic_detail
