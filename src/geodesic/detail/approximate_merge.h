// Window merging of Surazhsky et al. 2005's approximate algorithm ("Fast exact and approximate
// geodesics on meshes", SIGGRAPH 2005, section 4): two windows a (on [x0, xm]) and b (on [xm, x1]),
// adjacent on one edge and seen through the same face, replaced by one window on [x0, x1].
#pragma once

#include "geodesic/detail/pool_window.h"

namespace hcut::geodesic_detail {

// The merged window's pseudo-source and offset; from_a: the offset is a's (else b's).
struct MergedSource {
  double sx, sy, sigma;
  bool from_a;
};

// The pseudo-source lies at the distances d_a(x0) - sigma and d_b(x1) - sigma from the two outer
// ends (two circles meet), for sigma one of the two windows' offsets (sa, sb). Accepted when it
// changes the distance at the junction xm and at the midpoints and quarter points of both windows
// by at most `tolerance` (absolute), and its outer rays do not turn inwards of the originals'; of
// the two candidates the one with the smaller change. Preconditions: a.b1 == b.b0, a.b0 < a.b1,
// b.b0 < b.b1. Returns false when neither candidate is accepted.
bool merge_windows(const Win& a, double sa, const Win& b, double sb, double tolerance, MergedSource& out);

}  // namespace hcut::geodesic_detail
