// The propagation of the distances-only wavefront engine (wavefront_distances.h); the loop, the
// emissions and the carrying of one list across its face are in wavefront_propagation.cpp.
//
// A window lies on a halfedge h and waits to enter face(h). In h's frame A = from(h) = (0, 0),
// B = to(h) = (L, 0), the apex C of face(h) has y > 0 and the pseudo-source s = (sx, sy) has sy <= 0;
// the window gives sigma + |x - s| for x in [b0, b1]. d(v) is a vertex's current distance: always
// the length of a real path from the source, so every rule below stays valid however it improves.
//
// Why each discarding rule never loses a shortest path (each rule discards only windows or parts
// of windows through which every point beyond is reached by some real path that is shorter, or of
// equal length but bent, hence not shortest):
//  - Vertex trimming (Xin & Wang's filter, and a cut at the ends: wavefront_trim.cpp). A path to
//    an end of the edge followed along the edge beats the window on an interval at that end; it is
//    cut away, the whole window when nothing is left. Applied to each child (against its edge's
//    ends) and again to each window when its list is carried (the ends may have improved).
//  - List trimming (wavefront_batch.cpp). Where another window of the same list is shorter at a
//    point of the edge, the first one's paths through that point are beaten by the other's path
//    to it followed by the first one's segment: the first is cut at that end (or dropped). The cut
//    goes as far as b is certainly shorter by a line bound (b below its chord, a above its tangent:
//    both are convex), short of the exact crossing, which only keeps more. Which pairs are compared
//    is free (each cut is safe on its own): each window with the last one kept before it by start.
//  - Apex rule ("one angle, two sides", Qin et al.). Of the paths to C through AB found so far
//    (by this list's windows and those of the lists this side of AB carried before), let P* be the
//    shortest: from its window straight to C, or bent at the window's nearer end when the ray to C
//    misses it (a real path either way), crossing AB at c*. A path of any window w of the
//    list entering at y < c* and leaving through CB at r must cross the segment c*C at some z.
//    If w reached z shorter than P* does, w would give C a shorter path (w to z, then straight to
//    C, no shorter than w's own candidate for C) than P*, the best; so P* to z then w's segment z r
//    is a real path to r no longer than w's, and bent at z unless the two coincide. So the parts of
//    the list's windows with y < c* are not carried onto CB, and those with y > c* not onto AC.
//    The cut is made a small tolerance (kSnap min(L, median edge)) on the safe side of c*.
// Windows are compared only with the windows of the same list, never with those an edge held
// before, so they may overlap; a vertex keeps the smallest distance offered to it, offers within
// round-off of it counting as ties (by a list's windows for its apex, by a child reaching one of
// its edge's ends, along an edge from a pseudo-source). A pseudo-source is (re-)emitted when the queue
// reaches its distance, and again if that distance improves afterwards (the queue orders lists by
// their smallest key only up to a bucket width, and a list is carried whole).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "geodesic/detail/bucket_queue.h"
#include "geodesic/detail/mesh_geometry.h"
#include "geodesic/detail/tolerances.h"
#include "geodesic/detail/window_math.h"
#include "geodesic/wavefront_distances.h"

namespace hcut::geodesic_detail {

// One window of a list (a cache line): pseudo-source, offset, range, and the distances at its ends.
struct WaveWindow {
  double sx, sy, sigma, b0, b1, d0, d1;
  uint32_t next;  // next window of the same list, or of the free list
  uint32_t pad;
};

class Wavefront {
 public:
  // frames: build_apex_frames(mesh, g); median: g's median edge length (median_edge_length);
  // budget: the resolved memory budget in bytes (memory_budget.h).
  Wavefront(const Geometry& g, const BulkVector<ApexFrame>& frames, double median,
            const WavefrontDistanceOptions& opts, std::size_t budget);

  // Propagates from `source` until no list is left; throws hcut::Cancelled when asked to.
  void run(int source, WavefrontDistanceStats& st);
  std::vector<double>& distances() { return dist_; }

 private:
  void carry(int h);
  void emit(int v);
  // A new window on halfedge t (ends: vertex vf at x = 0, vt at x = len) seen from (sx, sy) in t's
  // frame over [lo, hi]: the ends' vertices get their distances, then the filters, then the list.
  void offer(int t, int vf, int vt, double sx, double sy, double sigma, double lo, double hi);
  // Offers within round-off of the current distance are ties, not improvements: the paths winding
  // around a sharp cone tip (a far outlier's) all reach it at the same distance up to round-off,
  // and taking each one an ulp shorter would ratchet the distance down below every real path.
  void update_vertex(int v, double d) {
    if (!(d < dist_[v] * (1 - kTieUlps))) return;
    if (dist_[v] == kInf) ++reached_;
    dist_[v] = d;
    if (g_.pseudo[v] && (emitted_at_[v] == kInf || d < emitted_at_[v] - 1e-13 * emitted_at_[v]))
      queue_.push(QueueEntry{d, kVertexBit | uint32_t(v), 0});
  }
  uint32_t alloc() {
    peak_alive_ = std::max(peak_alive_, ++alive_);
    if (free_ == kNil) return alloc_new();
    const uint32_t id = free_;
    free_ = pool_[id].next;
    return id;
  }
  uint32_t alloc_new();  // a window from the end of the pool, which may grow
  // Gives window id back to the free list (its `next` is overwritten).
  void release(uint32_t id) {
    pool_[id].next = free_;
    free_ = id;
    --alive_;
  }
  // wavefront_batch.cpp: the list being carried (batch_, on an edge of length L) trimmed against
  // itself.
  void trim_batch(double L);
  // wavefront_trim.cpp: w (on an edge of length L whose ends have the distances ua at x = 0 and ub
  // at x = L) cut to what the paths through its ends do not beat; false when nothing is left.
  bool trim(double L, double ua, double ub, WaveWindow& w) {
    // The usual case, that neither end is beaten, decided here without a call.
    if (!(ua + w.b0 < w.d0 - kPruneMargin * w.d0) && !(ub + (L - w.b1) < w.d1 - kPruneMargin * w.d1)) return true;
    return trim_ends(L, ua, ub, w);
  }
  bool trim_ends(double L, double ua, double ub, WaveWindow& w);

  static constexpr double kTieUlps = 8 * std::numeric_limits<double>::epsilon();  // relative
  static constexpr uint32_t kNil = 0xffffffffu;
  static constexpr uint32_t kVertexBit = 0x80000000u;

  const Geometry& g_;
  const BulkVector<ApexFrame>& frames_;
  const WavefrontDistanceOptions& opts_;
  const std::size_t budget_;
  const double median_;  // median edge length
  std::size_t fixed_bytes_ = 0;
  std::vector<WaveWindow> pool_;
  uint32_t free_ = kNil;
  std::size_t alive_ = 0, peak_alive_ = 0;
  std::vector<uint32_t> head_;    // per halfedge: its list's first window
  std::vector<double> list_key_;  // per halfedge: the key its list is queued with (inf: none)
  // per halfedge: the shortest path into the apex of face(h) through h found so far, and where it
  // crosses h (the apex rule's c*)
  std::vector<double> apex_best_, apex_cross_;
  std::vector<double> dist_, emitted_at_;
  BucketQueue queue_;
  std::vector<WaveWindow> batch_;    // carry(): the list being carried
  PieceList pieces_;                 // trim_batch(): where one window beats another
  std::vector<double> batch_xc_;     // carry(): where each window's ray to the apex crosses AB
  long long created_ = 0, propagated_ = 0, pruned_ = 0, cut_ = 0, lists_ = 0, emissions_ = 0;
  int reached_ = 0;
};

}  // namespace hcut::geodesic_detail
