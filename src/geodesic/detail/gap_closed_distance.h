// distance_on_windows (edge_summary.h) on an edge's windows as close_gaps (field_assembly.h) would
// leave them, read from the windows before the gaps are closed, in whatever form they are stored.
//
// Why: close_gaps rewrites every window only so that the summary's midpoint distance sees the
// closed ends; each closed end depends on two values only (a window's end and its neighbour's),
// so the few windows the midpoint query looks at can be closed on the fly instead.
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>

#include "geodesic/detail/tolerances.h"

namespace hcut::geodesic_detail {

// Windows 0..n-1 of an edge of length L, sorted along it: b0(i), b1(i) their ends before closing,
// dist(i, x) window i's distance at x. The result is bit for bit distance_on_windows(w, w + n, L,
// da, db, x) after close_gaps(w, n, L).
template <class B0, class B1, class Dist>
double distance_on_gap_closed(std::size_t n, B0 b0, B1 b1, Dist dist, double L, double da, double db, double x) {
  const double tol = kGapClose * L;
  // The ends close_gaps gives window i (the same expressions, so the same rounding).
  const auto closed_b0 = [&](std::size_t i) {
    const double v = b0(i);
    if (i == 0) return v > 0 && v <= tol ? 0.0 : v;
    const double prev = b1(i - 1), gap = v - prev;
    return gap > 0 && gap <= tol ? 0.5 * (prev + v) : v;
  };
  const auto closed_b1 = [&](std::size_t i) {
    const double v = b1(i);
    if (i + 1 == n) return v < L && L - v <= tol ? L : v;
    const double next = b0(i + 1), gap = next - v;
    return gap > 0 && gap <= tol ? 0.5 * (v + next) : v;
  };
  x = std::clamp(x, 0.0, L);
  double best = std::numeric_limits<double>::infinity();
  // The first window with closed b1 >= x, by std::lower_bound's own halving (so that even an
  // unsorted list would give the same window).
  std::size_t first = 0, len = n;
  while (len > 0) {
    const std::size_t half = len >> 1, middle = first + half;
    if (closed_b1(middle) < x) {
      first = middle + 1;
      len = len - half - 1;
    } else {
      len = half;
    }
  }
  for (std::size_t i = first; i < n && closed_b0(i) <= x; ++i) best = std::min(best, dist(i, x));
  best = std::min(best, da + x);
  best = std::min(best, db + (L - x));
  return best;
}

}  // namespace hcut::geodesic_detail
