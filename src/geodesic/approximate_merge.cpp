// merge_windows: see detail/approximate_merge.h.
#include "geodesic/detail/approximate_merge.h"

#include <algorithm>
#include <cmath>

#include "geodesic/detail/window_math.h"

namespace hcut::geodesic_detail {

bool merge_windows(const Win& a, double sa, const Win& b, double sb, double tolerance, MergedSource& out) {
  const double x0 = a.b0, xm = a.b1, x1 = b.b1;
  const auto da = [&](double x) { return win_dist(a, sa, x); };
  const auto db = [&](double x) { return win_dist(b, sb, x); };
  const double d0 = da(x0), d1 = db(x1);
  const double ma = 0.5 * (x0 + xm), mb = 0.5 * (xm + x1);
  const double da_m = da(ma), db_m = db(mb), dj = da(xm), dj_b = db(xm);
  double best_err = tolerance;
  bool found = false;
  for (int k = 0; k < 2; ++k) {
    const double sg = k == 0 ? sa : sb;
    const double r0 = d0 - sg, r1 = d1 - sg;
    if (!(r0 >= 0 && r1 >= 0)) continue;
    const double sx = (r0 * r0 - r1 * r1 + x1 * x1 - x0 * x0) / (2 * (x1 - x0));
    const double h2 = r0 * r0 - (sx - x0) * (sx - x0);
    if (!(h2 >= 0)) continue;
    Win m = a;
    m.sx = sx;
    m.sy = std::sqrt(h2);
    const auto dm = [&](double x) { return win_dist(m, sg, x); };
    // Coverage: beyond the edge, the merged window's outer rays must not turn inwards of the
    // originals' (ray through x0 at least as far left as a's, through x1 as far right as b's),
    // so the region its children cover contains what a's and b's would have covered. Otherwise
    // parts of the next faces can be left to no window at all.
    if ((x0 - m.sx) * a.sy > (x0 - a.sx) * m.sy || (x1 - m.sx) * b.sy < (x1 - b.sx) * m.sy) continue;
    double err = std::max(
        {std::fabs(dm(xm) - dj), std::fabs(dm(xm) - dj_b), std::fabs(dm(ma) - da_m), std::fabs(dm(mb) - db_m)});
    for (int q = 1; q < 4 && err <= best_err; q += 2) {  // quarter points of both windows
      const double xa = x0 + 0.25 * q * (xm - x0), xb = xm + 0.25 * q * (x1 - xm);
      err = std::max({err, std::fabs(dm(xa) - da(xa)), std::fabs(dm(xb) - db(xb))});
    }
    if (err <= best_err) {
      best_err = err;
      found = true;
      out = MergedSource{m.sx, m.sy, sg, k == 0};
    }
  }
  return found;
}

}  // namespace hcut::geodesic_detail
