// Trimming the windows of one list against each other before they are carried (detail/wavefront.h):
// where another window of the list is shorter at a point of the edge, every point beyond reached
// through that point is reached shorter through the other window (its path to the point, then the
// first one's segment from there: a real path, bent unless the two coincide). Windows are only cut
// at their ends, so each stays one interval; one shorter everywhere on its range is dropped. An end
// that the other window does not beat is left alone without solving for the crossings.
#include <algorithm>

#include "geodesic/detail/wavefront.h"
#include "geodesic/detail/window_math.h"

namespace hcut::geodesic_detail {

namespace {

// Cuts a by b where b beats a at an end of a that lies in b's range; false when nothing of a is left.
// Before solving for the crossings, a bound: both distances are convex in x, so b's largest on the
// overlap [lo, hi] is at lo or hi, and a's smallest is at its foot or the nearer end of the overlap.
// When b's largest is below a's smallest (by kBetterTol, relative), b is shorter at every point of
// the overlap and the whole overlap is the piece better_parts would return: the same cut, by the
// same argument, without the quadratic.
inline bool cut_by(WaveWindow& a, const WaveWindow& b, double L, PieceList& pieces) {
  const bool in0 = a.b0 >= b.b0, in1 = a.b1 <= b.b1;
  // b's distances at the overlap's ends (b's own ends where those are the overlap's).
  const double b_lo = in0 ? b.sigma + hyp(a.b0 - b.sx, b.sy) : b.d0;
  const double b_hi = in1 ? b.sigma + hyp(a.b1 - b.sx, b.sy) : b.d1;
  const bool at0 = in0 && b_lo < a.d0 - kBetterTol * a.d0;
  const bool at1 = in1 && b_hi < a.d1 - kBetterTol * a.d1;
  if (!(at0 | at1)) return true;
  const double lo = std::max(a.b0, b.b0), hi = std::min(a.b1, b.b1);
  const double a_min = a.sx <= lo   ? (in0 ? a.d0 : a.sigma + hyp(lo - a.sx, a.sy))
                       : a.sx >= hi ? (in1 ? a.d1 : a.sigma + hyp(hi - a.sx, a.sy))
                                    : a.sigma - a.sy;
  pieces.clear();
  if (std::max(b_lo, b_hi) < a_min - kBetterTol * a_min) {
    pieces.push_back(Piece{lo, hi, -1});
  } else {
    Win wa{}, wb{};
    wa.sx = a.sx, wa.sy = a.sy, wb.sx = b.sx, wb.sy = b.sy;
    better_parts(wb, b.sigma, wa, a.sigma, lo, hi, pieces);
  }
  if (pieces.empty()) return true;
  const Piece first = pieces[0], last = pieces[pieces.size() - 1];
  if (at0 && first.b0 <= a.b0) {
    if (first.b1 >= a.b1) return false;
    a.b0 = first.b1;
    a.d0 = a.sigma + hyp(a.b0 - a.sx, a.sy);
  }
  if (at1 && last.b1 >= a.b1 && last.b0 > a.b0) {
    a.b1 = last.b0;
    a.d1 = a.sigma + hyp(a.b1 - a.sx, a.sy);
  }
  return a.b1 - a.b0 > kSliver * L;
}

}  // namespace

void Wavefront::trim_batch(double L) {
  const std::size_t n = batch_.size();
  if (n < 2) return;
  // By start, so that each window meets only the later ones that begin before it ends. A list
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
  alive_mark_.assign(n, 1);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n && alive_mark_[i]; ++j) {
      WaveWindow& a = batch_[i];
      WaveWindow& b = batch_[j];
      if (!(b.b0 < a.b1)) break;  // and every later one starts further on
      if (!alive_mark_[j]) continue;
      if (!cut_by(a, b, L, pieces_)) alive_mark_[i] = 0;
      if (!cut_by(b, a, L, pieces_)) alive_mark_[j] = 0;
    }
  }
  // Compacted from the first dropped window on (those before it stay where they are).
  std::size_t k = 0;
  while (k < n && alive_mark_[k]) ++k;
  for (std::size_t i = k; i < n; ++i)
    if (alive_mark_[i]) batch_[k++] = batch_[i];
  pruned_ += static_cast<long long>(n - k);
  batch_.resize(k);
}

}  // namespace hcut::geodesic_detail
