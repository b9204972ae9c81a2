// summarize_edge_windows and distance_on_windows: see edge_summary.h.
#include "geodesic/edge_summary.h"

#include <algorithm>
#include <limits>

#include "geodesic/detail/summarize_parents.h"

namespace hcut {

EdgeSummary summarize_edge_windows(const Window* w, const Window* end, const EdgeNeighbours& nb) {
  return geodesic_detail::summarize_parents(static_cast<std::size_t>(end - w), nb, [w](std::size_t i) {
    return geodesic_detail::WindowParent{w[i].face_p, w[i].edge_p};
  });
}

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
