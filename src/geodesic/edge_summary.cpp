// summarize_edge_windows and distance_on_windows: see edge_summary.h.
#include "geodesic/edge_summary.h"

#include <algorithm>
#include <limits>

namespace hcut {

#if defined(__GNUC__) || defined(__clang__)
// Four lanes at once (GCC / Clang vector extensions, SSE2 or NEON): the loop has no branch but its
// exit, and is the inner loop of the paper rule's classification of a whole field.
EdgeSummary summarize_edge_windows(const Window* w, const Window* end, const EdgeNeighbours& nb) {
  typedef int Int4 __attribute__((vector_size(16)));
  const Int4 nbv = {nb.edge[0], nb.edge[1], nb.edge[2], nb.edge[3]};
  // Lanes 0, 1: the two faces; lane 2: face -1 ("from the source"); lane 3 unused.
  const Int4 fsv = {nb.face[0], nb.face[1], -1, -1};
  Int4 hit = {0, 0, 0, 0}, cnt = {0, 0, 0, 0};
  const std::size_t n = static_cast<std::size_t>(end - w);
  for (; w != end; ++w) {
    const int ep = w->edge_p, fp = w->face_p;
    const Int4 epv = {ep, ep, ep, ep}, fpv = {fp, fp, fp, fp};
    hit |= epv == nbv;  // lanes are 0 or -1
    cnt -= fpv == fsv;
  }
  const Int4 bits = hit & Int4{1, 2, 4, 8};
  EdgeSummary s;
  s.midpoint_distance = 0;
  s.windows = static_cast<uint32_t>(n);
  s.fed = static_cast<uint8_t>(bits[0] | bits[1] | bits[2] | bits[3]);
  // A window counted twice (face(h0) == face(h1), or a missing face equal to -1) makes the sum
  // exceed n only where the faces bits mean nothing (boundary edges are never green or blue).
  const bool other = std::size_t(cnt[0]) + std::size_t(cnt[1]) + std::size_t(cnt[2]) != n;
  s.faces = static_cast<uint8_t>((nb.face[0] >= 0 && cnt[0] > 0 ? 1 : 0) | (nb.face[1] >= 0 && cnt[1] > 0 ? 2 : 0) |
                                 (other ? 4 : 0));
  return s;
}
#else
EdgeSummary summarize_edge_windows(const Window* w, const Window* end, const EdgeNeighbours& nb) {
  unsigned mask = 0;
  std::size_t cnt[3] = {0, 0, 0};
  const std::size_t n = static_cast<std::size_t>(end - w);
  for (; w != end; ++w) {
    const int ep = w->edge_p, fp = w->face_p;
    for (int k = 0; k < 4; ++k) mask |= unsigned(ep == nb.edge[k]) << k;
    cnt[0] += fp == nb.face[0];
    cnt[1] += fp == nb.face[1];
    cnt[2] += fp == -1;
  }
  EdgeSummary s;
  s.midpoint_distance = 0;
  s.windows = static_cast<uint32_t>(n);
  s.fed = static_cast<uint8_t>(mask);
  const bool other = cnt[0] + cnt[1] + cnt[2] != n;
  s.faces = static_cast<uint8_t>((nb.face[0] >= 0 && cnt[0] > 0 ? 1 : 0) | (nb.face[1] >= 0 && cnt[1] > 0 ? 2 : 0) |
                                 (other ? 4 : 0));
  return s;
}
#endif

double distance_on_windows(const Window* begin, const Window* end, double L, double da, double db, double x) {
  x = std::clamp(x, 0.0, L);
  double best = std::numeric_limits<double>::infinity();
  // Windows are sorted by b0 and disjoint: binary search the first with b1 >= x.
  const Window* it = std::lower_bound(begin, end, x, [](const Window& w, double v) { return w.b1 < v; });
  for (; it != end && it->b0 <= x; ++it) best = std::min(best, it->distance_at(x));
  // Paths along the edge from its endpoints are real paths too (they matter only off the windows).
  best = std::min(best, da + x);
  best = std::min(best, db + (L - x));
  return best;
}

}  // namespace hcut
