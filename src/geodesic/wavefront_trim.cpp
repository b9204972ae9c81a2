// Trimming a window against the known paths to its edge's two vertices (detail/wavefront.h).
//
// Why it is safe. Let y be an end of the edge with a real path of length U to it, and w's distance
// D(x) = sigma + |x - s|. U + |x - y| is the length of a real path (to y, then along the edge), and
// where it is below D(x) every point that w reaches through x is reached shorter (or, at equality,
// by a bent path, which is not shortest either): that part of w can go. D(x) - x is non-increasing
// and D(x) + x non-decreasing (|D'| <= 1), so the part of [b0, b1] that A (y = 0) dominates is an
// interval [b0, x**] when b0 is dominated, with D(x**) = U + x**, and the part B (y = L) dominates
// is [x*, b1] when b1 is, with D(x*) = U + L - x*. Both solve a linear equation (the squares
// cancel). When x** reaches b1 (or x* b0) this is Xin & Wang's filter. Each test is strict by
// kPruneMargin (relative), so round-off cannot make it fire on a tie.
#include <cmath>

#include "geodesic/detail/wavefront.h"

namespace hcut::geodesic_detail {

bool Wavefront::trim_ends(double L, double ua, double ub, WaveWindow& w) {
  const bool at_a = ua + w.b0 < w.d0 - kPruneMargin * w.d0;
  const bool at_b = ub + (L - w.b1) < w.d1 - kPruneMargin * w.d1;
  if (!(at_a | at_b)) return true;  // the usual case: neither end is beaten
  const double sx = w.sx, sy2 = w.sy * w.sy, r2 = sx * sx + sy2;
  if (at_a) {
    // D(x) = ua + x: sqrt((x - sx)^2 + sy^2) = x + c with c = ua - sigma.
    const double c = ua - w.sigma, den = 2 * (sx + c);
    const double x = den > 0 ? (r2 - c * c) / den : w.b1;
    if (x >= w.b1) return false;
    if (x > w.b0) {
      w.b0 = x;
      w.d0 = w.sigma + std::sqrt((x - sx) * (x - sx) + sy2);
    }
  }
  if (at_b) {
    // D(x) = ub + L - x: sqrt((x - sx)^2 + sy^2) = c - x with c = ub + L - sigma.
    const double c = ub + L - w.sigma, den = 2 * (c - sx);
    const double x = den > 0 ? (c * c - r2) / den : w.b0;
    if (x <= w.b0) return false;
    if (x < w.b1) {
      w.b1 = x;
      w.d1 = w.sigma + std::sqrt((x - sx) * (x - sx) + sy2);
    }
  }
  return w.b1 - w.b0 > kSliver * L;
}

}  // namespace hcut::geodesic_detail
