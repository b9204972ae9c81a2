// The distances-only wavefront propagation: the loop, vertex emissions, and carrying one list of
// windows across its face (detail/wavefront.h has the rules and why they are safe).
#include <algorithm>
#include <cmath>

#include "geodesic/detail/wavefront.h"
#include "geodesic/memory_budget.h"

namespace hcut::geodesic_detail {
namespace {

// Buckets a tenth of the median edge length wide (the MMP engine's queue), enough of them for
// distances up to twice the bounding-box diagonal, between 256 and 65,536.
BucketQueue make_queue(const Geometry& g, double median) {
  const double width = kBucketWidth * median;
  const double need = 2 * g.diagonal / width;
  std::size_t n = 256;
  while (n < 65536 && double(n) < need) n *= 2;
  return BucketQueue(width, n);
}

}  // namespace

Wavefront::Wavefront(const Geometry& g, const BulkVector<ApexFrame>& frames, double median,
                     const WavefrontDistanceOptions& opts, std::size_t budget)
    : g_(g), frames_(frames), opts_(opts), budget_(budget), median_(median), queue_(make_queue(g, median)) {
  head_.assign(2 * std::size_t(g.ne), kNil);
  list_key_.assign(2 * std::size_t(g.ne), kInf);
  apex_best_.assign(2 * std::size_t(g.ne), kInf);
  apex_cross_.assign(2 * std::size_t(g.ne), 0.0);
  dist_.assign(g.nv, kInf);
  emitted_at_.assign(g.nv, kInf);
  fixed_bytes_ = g.bytes() + frames.capacity() * sizeof(ApexFrame) + head_.capacity() * 4 + list_key_.capacity() * 24 +
                 dist_.capacity() * 16;
  if (fixed_bytes_ > budget_) throw MemoryBudgetError(fixed_bytes_, budget_);
}

uint32_t Wavefront::alloc_new() {
  if (pool_.size() == pool_.capacity()) {
    // Growing holds the old and the new block at once.
    const std::size_t grown = std::max<std::size_t>(4096, 2 * pool_.capacity());
    const std::size_t need = fixed_bytes_ + (pool_.capacity() + grown) * sizeof(WaveWindow) + queue_.capacity_bytes();
    if (need > budget_) throw MemoryBudgetError(need, budget_);
    pool_.reserve(grown);
  }
  pool_.emplace_back();
  return uint32_t(pool_.size() - 1);
}

void Wavefront::run(int source, WavefrontDistanceStats& st) {
  dist_[source] = 0;
  reached_ = 1;
  emit(source);
  long long pops = 0;
  while (!queue_.empty()) {
    const QueueEntry top = queue_.pop();
    if ((++pops & 4095) == 0) {
      opts_.progress.poll();
      opts_.progress.report("geodesic", double(reached_) / std::max(1, g_.nv));
    }
    if (top.id & kVertexBit) {
      const int v = int(top.id & ~kVertexBit);
      if (top.key != dist_[v] || emitted_at_[v] <= top.key) continue;
      emit(v);
      continue;
    }
    // An entry whose key is no longer its list's is stale (the list was carried, or queued again
    // with a smaller key).
    if (top.key != list_key_[top.id]) continue;
    carry(int(top.id));
  }
  opts_.progress.poll();
  st.windows_created = created_;
  st.windows_propagated = propagated_;
  st.windows_pruned = pruned_;
  st.windows_split_cut = cut_;
  st.lists_propagated = lists_;
  st.pseudo_sources = emissions_;
  st.peak_windows = peak_alive_;
  st.peak_bytes = fixed_bytes_ + pool_.capacity() * sizeof(WaveWindow) + queue_.capacity_bytes() +
                  batch_.capacity() * sizeof(WaveWindow) + batch_xc_.capacity() * 8;
}

// Vertex v at distance dist_[v]: paths along its edges, and a window onto the opposite edge of
// each face around it, seen from v over the whole edge.
void Wavefront::emit(int v) {
  const double s = dist_[v];
  emitted_at_[v] = s;
  ++emissions_;
  for (uint32_t k = g_.v_begin[v]; k < g_.v_begin[v + 1]; ++k) {
    const int h = g_.v_out[k];
    update_vertex(g_.he[h].to, s + g_.len[h >> 1]);
  }
  for (uint32_t k = g_.v_begin[v]; k < g_.v_begin[v + 1]; ++k) {
    const int h = g_.v_out[k];
    if (g_.he[h].face < 0) continue;
    // v is the apex of face(h) across ho = next(h); the window waits on ho's twin, whose frame is
    // ho's turned by a half turn.
    const int ho = g_.he[h].next;
    const ApexFrame& apex = frames_[ho];
    offer(ho ^ 1, g_.he[ho].to, g_.he[h].to, apex.x_to, -apex.y, s, 0, g_.len[ho >> 1]);
  }
}

// Inlined into carry, its caller for all but the emissions' windows.
[[gnu::always_inline]] inline void Wavefront::offer(int t, int vf, int vt, double sx, double sy, double sigma,
                                                    double lo, double hi) {
  const double L = g_.len[t >> 1];
  sy = std::min(sy, 0.0);
  // Ends within round-off of a vertex are that vertex, so it gets its distance (D is 1-Lipschitz:
  // that moves it by at most the snap). The snap is relative to the edge but at most to the median
  // edge: on the few very long edges of a far outlier a snap of kSnap L would be whole edges of
  // the rest of the mesh.
  const double snap = kSnap * std::min(L, median_);
  if (lo <= snap) lo = 0;
  if (hi >= L - snap) hi = L;
  if (!(hi >= lo)) return;  // also NaN
  const double d0 = sigma + hyp(lo - sx, sy), d1 = sigma + hyp(hi - sx, sy);
  if (lo == 0) update_vertex(vf, d0);
  if (hi == L) update_vertex(vt, d1);
  if (g_.he[t].face < 0) return;
  if (!(hi - lo > kSliver * L)) return;  // also zero-length edges
  // Put down in the pool at once and trimmed there; given back when nothing is left.
  const uint32_t id = alloc();
  WaveWindow& w = pool_[id];
  w = WaveWindow{sx, sy, sigma, lo, hi, d0, d1, head_[t], 0};
  if (!trim(L, dist_[vf], dist_[vt], w)) {
    release(id);
    ++pruned_;
    return;
  }
  const double key = (sx > w.b0 && sx < w.b1) ? sigma - sy : std::min(w.d0, w.d1);
  head_[t] = id;
  ++created_;
  if (key < list_key_[t]) {
    list_key_[t] = key;
    queue_.push(QueueEntry{key, uint32_t(t), 0});
  }
}

// Carries the list of halfedge h across face(h): the vertex filter again, the apex's distance and
// the best crossing c*, then each window's children on AC and CB, cut at c* (apex rule).
void Wavefront::carry(int h) {
  list_key_[h] = kInf;
  uint32_t id = head_[h];
  head_[h] = kNil;
  const Geometry::Halfedge& he = g_.he[h];
  const double L = g_.len[h >> 1];
  const int n1 = he.next, n2 = g_.he[n1].next;
  const int vb = he.to, vc = g_.he[n1].to, va = g_.he[n2].to;
  const ApexFrame& apex = frames_[h];
  const double cx = apex.x_from, cy = apex.y;
  const double da = dist_[va], db = dist_[vb];
  batch_.clear();
  while (id != kNil) {
    WaveWindow& w = pool_[id];
    const uint32_t next = w.next;
    batch_.push_back(w);
    if (!trim(L, da, db, batch_.back())) {
      batch_.pop_back();
      ++pruned_;
    }
    release(id);
    id = next;
  }
  trim_batch(L);
  if (batch_.empty()) return;
  ++lists_;
  const std::size_t n = batch_.size();
  batch_xc_.resize(n);
  double best = kInf, cstar = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const WaveWindow& w = batch_[i];
    const double den = cy - w.sy;
    const double xc = den > 0 ? w.sx + (cx - w.sx) * (-w.sy / den) : cx;
    batch_xc_[i] = xc;
    double d, cross;
    if (xc < w.b0) {
      d = w.d0 + hyp(cx - w.b0, cy), cross = w.b0;
    } else if (xc > w.b1) {
      d = w.d1 + hyp(cx - w.b1, cy), cross = w.b1;
    } else {
      d = w.sigma + hyp(cx - w.sx, cy - w.sy), cross = xc;
    }
    if (d < best) best = d, cstar = cross;
  }
  update_vertex(vc, best);
  // The best path into C through AB so far, over every list this side of AB has carried: the
  // apex rule needs a real path no longer than each window's own, not one of this list.
  if (best < apex_best_[h]) {
    apex_best_[h] = best;
    apex_cross_[h] = cstar;
  } else {
    best = apex_best_[h];
    cstar = apex_cross_[h];
  }
  // The apex rule's limits: rays onto AC up to c*, onto CB from c* (none without a best path).
  const double eps = kSnap * std::min(L, median_);
  const bool has_best = best < kInf;
  const double left_limit = has_best ? cstar + eps : kInf, right_limit = has_best ? cstar - eps : -kInf;

  const int t_ac = n2 ^ 1, t_cb = n1 ^ 1;
  const double lac = g_.len[n2 >> 1], lcb = g_.len[n1 >> 1];
  // AC's frame: origin A, x along A->C, y = (left normal) so that the face lies at y < 0.
  // The rotations are normalized by the apex's own distances, not by the edges' lengths, so that
  // they keep a window's distance to its source to round-off: windows circling a sharp cone tip
  // are turned over and over, and a scale off by an ulp each time would shrink them.
  const double rac = std::sqrt(cx * cx + cy * cy), rcb = std::sqrt(apex.x_to * apex.x_to + cy * cy);
  const double ux = rac > 0 ? cx / rac : 0, uy = rac > 0 ? cy / rac : 0;
  // CB's frame: origin C, x along C->B.
  const double vx = rcb > 0 ? apex.x_to / rcb : 0, vy = rcb > 0 ? -cy / rcb : 0;
  for (std::size_t i = 0; i < n; ++i) {
    const WaveWindow& w = batch_[i];  // batch_ stays as it is while the children are put down
    const double xc = batch_xc_[i];
    ++propagated_;
    // Onto AC: rays through [b0, min(b1, xc)], not past c*.
    const double hi_ray = std::min(w.b1, xc);
    const double lo_l = w.b0, hi_l = std::min(hi_ray, left_limit);
    if (hi_l < hi_ray) ++cut_;
    if (hi_l > lo_l && lac > 0) {
      const double px = w.sx * ux + w.sy * uy, py = w.sy * ux - w.sx * uy;
      auto image = [&](double y) {
        const double qx = y * ux, qy = -y * uy, den = py - qy;
        return den < 0 ? px + (qx - px) * (py / den) : qx;
      };
      const double a = lo_l == 0 ? 0 : image(lo_l);
      const double b = hi_l == xc ? lac : image(hi_l);
      offer(t_ac, va, vc, px, py, w.sigma, a, b);
    }
    // Onto CB: rays through [max(b0, xc), b1], not before c*.
    const double lo_ray = std::max(w.b0, xc);
    const double lo_r = std::max(lo_ray, right_limit), hi_r = w.b1;
    if (lo_r > lo_ray) ++cut_;
    if (hi_r > lo_r && lcb > 0) {
      const double rx = w.sx - cx, ry = w.sy - cy;
      const double px = rx * vx + ry * vy, py = ry * vx - rx * vy;
      auto image = [&](double y) {
        const double dx = y - cx;
        const double qx = dx * vx - cy * vy, qy = -cy * vx - dx * vy, den = py - qy;
        return den < 0 ? px + (qx - px) * (py / den) : qx;
      };
      const double a = lo_r == xc ? 0 : image(lo_r);
      const double b = hi_r == L ? lcb : image(hi_r);
      offer(t_cb, vc, vb, px, py, w.sigma, a, b);
    }
  }
}

}  // namespace hcut::geodesic_detail
