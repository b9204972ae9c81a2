// A triangle corner's angle from the sine and cosine parts of its two edge vectors, cheaply.
//
// The exact engine sums the corner angles around each vertex to find the saddles (total angle
// above 2π), which become pseudo-sources. std::atan2 per corner was 2-3% of a whole geodesic run on
// a small mesh; this is a short series with a proven error bound, and the engine calls std::atan2
// only for the vertices whose sum is too close to the threshold for the bound to decide.
#pragma once

#include <cmath>

namespace hcut {

// Bound on |approx_corner_angle(s, c) - atan2(s, c)| for finite s >= 0, c (rounding included).
constexpr double kCornerAngleError = 1e-8;

// atan2(s, c) for s >= 0: an angle in [0, π]; 0 when s = c = 0. Error at most kCornerAngleError.
// How: t = min(s, |c|) / max(s, |c|) is in [0, 1]; for t > tan(π/12), atan t = π/6 + atan x with
// x = (√3 t - 1) / (t + √3), so the argument is always within |x| <= tan(π/12) = 0.268, where the
// alternating Taylor series to x^11 is off by at most |x|^13 / 13 < 3e-9.
inline double approx_corner_angle(double s, double c) {
  constexpr double kPi = 3.14159265358979323846;
  constexpr double kSqrt3 = 1.73205080756887729353;
  constexpr double kTan15 = 0.26794919243112270647;  // tan(π/12)
  const double ac = std::fabs(c);
  if (!(s > 0 || ac > 0)) return 0;
  // Written without branches on the data (selects only): which case a corner is in is random, and
  // mispredicted branches cost more than computing both sides.
  const bool steep = s > ac;
  const double t = (steep ? ac : s) / (steep ? s : ac);  // in [0, 1]
  const bool reduce = t > kTan15;
  const double reduced = (kSqrt3 * t - 1) / (t + kSqrt3);
  const double x = reduce ? reduced : t;
  const double x2 = x * x;
  const double series =
      x * (1 - x2 * (1.0 / 3 - x2 * (1.0 / 5 - x2 * (1.0 / 7 - x2 * (1.0 / 9 - x2 * (1.0 / 11))))));
  const double a = (reduce ? kPi / 6 : 0.0) + series;  // atan(min / max), in [0, π/4]
  const double b = steep ? kPi / 2 - a : a;             // atan(s / |c|)
  return c < 0 ? kPi - b : b;
}

}  // namespace hcut
