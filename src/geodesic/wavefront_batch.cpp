// Trimming the windows of one list against each other before they are carried (detail/wavefront.h):
// where another window of the list is shorter at a point of the edge, every point beyond reached
// through that point is reached shorter through the other window (its path to the point, then the
// first one's segment from there: a real path, bent unless the two coincide). Windows are only cut
// at their ends, so each stays one interval; one shorter everywhere on its range is dropped. An end
// that the other window does not beat is left alone. Every cut is safe on its own, so which pairs
// meet is a matter of cost: sorted by start, each window meets the last one kept before it (a
// stack), not every window it overlaps; those it misses are beaten later, if at all, by the
// filters downstream.
#include <algorithm>

#include "geodesic/detail/wavefront.h"
#include "geodesic/detail/window_math.h"

namespace hcut::geodesic_detail {

namespace {

// cut_fired takes the tangent of a at an end only where a's distance there minus sigma is at least
// this times the overlap's length (so the slope's round-off, times the overlap, stays far below
// kBetterTol).
constexpr double kSteepGuard = 1e-3;

// Where an end test of cut_by fired: the part of the overlap [lo, hi] at that end where b is
// certainly shorter, cut off a. Both distances are convex in x, so b lies below its chord over
// [lo, hi] and a above its tangent at each of its ends; where b's chord is below a's tangent by the
// margin kBetterTol max(a.d0, a.d1) (a's largest on its range), b is shorter than a by more than
// kBetterTol times a's distance, and a's paths through those points are beaten. Chord and tangent
// are lines, so that part is an interval from the end, found by one division (a lower bound of the
// exact crossing: cutting less is always safe; when the gap never closes, the whole overlap goes).
// The tangent's slope is taken from a's distance at the end minus sigma; where that is tiny against
// the overlap (a window close to its pseudo-source) round-off could tilt it, and the exact
// crossings (better_parts) decide.
[[gnu::noinline]] bool cut_fired(WaveWindow& a, const WaveWindow& b, double L, bool at0, bool at1, double b_lo,
                                 double b_hi, PieceList& pieces) {
  const double lo = std::max(a.b0, b.b0), hi = std::min(a.b1, b.b1), w = hi - lo;
  double cut0 = lo, cut1 = hi;  // b is shorter on [lo, cut0] when at0, on [cut1, hi] when at1
  const double r0 = a.d0 - a.sigma, r1 = a.d1 - a.sigma;
  if ((at0 && !(r0 > kSteepGuard * w)) || (at1 && !(r1 > kSteepGuard * w))) {
    Win wa{}, wb{};
    wa.sx = a.sx, wa.sy = a.sy, wb.sx = b.sx, wb.sy = b.sy;
    pieces.clear();
    better_parts(wb, b.sigma, wa, a.sigma, lo, hi, pieces);
    if (pieces.empty()) return true;
    const Piece first = pieces[0], last = pieces[pieces.size() - 1];
    if (first.b0 <= lo) cut0 = first.b1;
    if (last.b1 >= hi) cut1 = last.b0;
  } else {
    const double mb = w > 0 ? (b_hi - b_lo) / w : 0;  // the chord's slope
    const double margin = kBetterTol * std::max(a.d0, a.d1);
    if (at0) {
      // a(lo + t) >= a.d0 + sa t, b(lo + t) <= b_lo + mb t: the gap c + k t stays above the margin.
      const double sa = (lo - a.sx) / r0, c = a.d0 - b_lo - margin, k = sa - mb;
      if (c > 0) cut0 = k >= 0 ? hi : lo + std::min(w, c / -k);
    }
    if (at1) {
      const double sa = (hi - a.sx) / r1, c = a.d1 - b_hi - margin, k = mb - sa;
      if (c > 0) cut1 = k >= 0 ? lo : hi - std::min(w, c / -k);
    }
  }
  // at0 means lo = a.b0 and at1 hi = a.b1.
  if (at0 && cut0 > lo) {
    if (cut0 >= a.b1 || (at1 && cut1 <= cut0)) return false;
    a.b0 = cut0;
    a.d0 = a.sigma + hyp(a.b0 - a.sx, a.sy);
  }
  if (at1 && cut1 < hi && cut1 > a.b0) {
    a.b1 = cut1;
    a.d1 = a.sigma + hyp(a.b1 - a.sx, a.sy);
  }
  return a.b1 - a.b0 > kSliver * L;
}

// Cuts a by b where b beats a at an end of a that lies in b's range; false when nothing of a is left.
// The end tests are here (inlined into the loop), the cut in cut_fired.
inline bool cut_by(WaveWindow& a, const WaveWindow& b, double L, PieceList& pieces) {
  const bool in0 = a.b0 >= b.b0, in1 = a.b1 <= b.b1;
  // b's distances at the overlap's ends (b's own ends where those are the overlap's).
  const double b_lo = in0 ? b.sigma + hyp(a.b0 - b.sx, b.sy) : b.d0;
  const double b_hi = in1 ? b.sigma + hyp(a.b1 - b.sx, b.sy) : b.d1;
  const bool at0 = in0 && b_lo < a.d0 - kBetterTol * a.d0;
  const bool at1 = in1 && b_hi < a.d1 - kBetterTol * a.d1;
  if (!(at0 | at1)) return true;
  return cut_fired(a, b, L, at0, at1, b_lo, b_hi, pieces);
}

}  // namespace

void Wavefront::trim_batch(double L) {
  const std::size_t n = batch_.size();
  if (n < 2) return;
  // By start, so that neighbours along the edge meet. A list
  // holds runs its windows were put down in (each carried list puts its children down in order
  // along the edge, and a list is built by prepending): reversed, the runs ascend, and an
  // insertion sort merges them in close to linear time.
  std::reverse(batch_.begin(), batch_.end());
  for (std::size_t i = 1; i < n; ++i) {
    if (!(batch_[i].b0 < batch_[i - 1].b0)) continue;
    const WaveWindow w = batch_[i];
    std::size_t j = i;
    for (; j > 0 && w.b0 < batch_[j - 1].b0; --j) batch_[j] = batch_[j - 1];
    batch_[j] = w;
  }
  // Each window against the last one kept before it (and, when that one is dropped, the one
  // kept before that): batch_[0, top) holds the windows kept so far, by start.
  std::size_t top = 0;
  for (std::size_t i = 0; i < n; ++i) {
    WaveWindow& w = batch_[i];  // stays in place until it is kept (top <= i)
    bool alive = true;
    while (top > 0) {
      WaveWindow& a = batch_[top - 1];
      if (!(w.b0 < a.b1)) break;
      const bool a_alive = cut_by(a, w, L, pieces_);
      alive = cut_by(w, a, L, pieces_);
      if (!a_alive) --top;
      if (a_alive || !alive) break;
    }
    if (!alive) continue;
    if (top != i) batch_[top] = w;
    ++top;
  }
  pruned_ += static_cast<long long>(n - top);
  batch_.resize(top);
}

}  // namespace hcut::geodesic_detail
