// Window maths on one edge: see detail/window_math.h.
#include "geodesic/detail/window_math.h"

#include "geodesic/detail/tolerances.h"

namespace hcut::geodesic_detail {

// Where window `a` is shorter than window `b` by more than the tolerance, on [lo, hi]: appends
// the maximal sub-intervals to `out`. The two distance functions are equal at the roots of a
// quadratic (squaring twice); between consecutive roots the sign is read at the midpoint.
void better_parts(const Win& a, double sa, const Win& b, double sb, double lo, double hi, PieceList& out) {
  // u = x - b.sx; d_a = sa + sqrt((u-p)^2 + ha^2), d_b = sb + sqrt(u^2 + hb^2). With
  // delta = sb - sa: sqrt((u-p)^2 + ha^2) = delta + sqrt(u^2 + hb^2); squaring once gives
  // alpha u + beta = 2 delta sqrt(u^2 + hb^2), twice a quadratic. For delta = 0 the root of the
  // linear equation is the only one (and the quadratic's double root, which round-off can lose),
  // so it is always added as a candidate cut: extra cuts are harmless, the midpoint test decides.
  const double p = a.sx - b.sx;
  const double delta = sb - sa;
  const double alpha = -2 * p;
  const double beta = p * p + a.sy * a.sy - b.sy * b.sy - delta * delta;
  const double qa = alpha * alpha - 4 * delta * delta;
  const double qb = 2 * alpha * beta;
  const double qc = beta * beta - 4 * delta * delta * b.sy * b.sy;
  double roots[3];
  int nr = 0;
  if (alpha != 0) roots[nr++] = -beta / alpha;
  if (qa != 0) {
    const double disc = qb * qb - 4 * qa * qc;
    if (disc >= 0) {
      const double sq = std::sqrt(disc);
      const double q = -0.5 * (qb + (qb >= 0 ? sq : -sq));
      roots[nr++] = q / qa;
      if (q != 0) roots[nr++] = qc / q;
    }
  } else if (qb != 0) {
    roots[nr++] = -qc / qb;
  }
  // At most three roots: sorted by compare-exchange, not a call to std::sort.
  const auto order = [&](int i, int j) {
    const double x = std::min(roots[i], roots[j]), y = std::max(roots[i], roots[j]);
    roots[i] = x;
    roots[j] = y;
  };
  if (nr >= 2) order(0, 1);
  if (nr == 3) {
    order(1, 2);
    order(0, 1);
  }
  double cut[5];
  int nc = 0;
  cut[nc++] = lo;
  for (int i = 0; i < nr; ++i) {
    const double x = roots[i] + b.sx;
    cut[nc] = x;  // kept when it is inside and increasing (no branch: the roots fall anywhere)
    nc += int(x > cut[nc - 1]) & int(x < hi);
  }
  cut[nc++] = hi;
  for (int i = 0; i + 1 < nc; ++i) {
    const double s = cut[i], t = cut[i + 1];
    if (!(t > s)) continue;
    const double m = 0.5 * (s + t);
    const double da = win_dist(a, sa, m), db = win_dist(b, sb, m);
    if (da < db - kBetterTol * db) {
      if (!out.empty() && out.back().b1 >= s)
        out.back().b1 = t;
      else
        out.push_back(Piece{s, t, -1});
    }
  }
}

// better_parts, answered from bounds when one window clearly dominates on [lo, hi] (three in four
// overlaps: the new window loses everywhere). Distances are convex along the edge, so a window's
// minimum on [lo, hi] is at its foot clamped to the range and its maximum at an end. When the new
// window's minimum is at least the old one's maximum, no midpoint test of better_parts can pass
// (it needs a margin of kBetterTol, far above round-off); when its maximum is below the old one's
// minimum by the margin, every one passes and the pieces merge into [lo, hi]. So the answer is the
// same as better_parts', bit for bit. c_lo and c_hi are c's distances at lo and hi (the caller
// often knows them already).
void compare_on(const Win& c, double sc, const Win& w, double sw, double lo, double hi, double c_lo, double c_hi,
                PieceList& out) {
  // (sigma + sy is the distance at the foot, bit for bit: the correctly rounded root of a
  // correctly rounded square is the number itself.)
  const double c_min = c.sx <= lo ? c_lo : c.sx >= hi ? c_hi : sc + c.sy;
  const double w_lo = win_dist(w, sw, lo), w_hi = win_dist(w, sw, hi);
  if (c_min >= std::max(w_lo, w_hi)) return;
  const double w_min = win_min_dist_on(w, sw, lo, hi);
  const double c_max = std::max(c_lo, c_hi);
  if (c_max < w_min - kBetterTol * w_min) {
    out.push_back(Piece{lo, hi, -1});
    return;
  }
  better_parts(c, sc, w, sw, lo, hi, out);
}

}  // namespace hcut::geodesic_detail
