// GeodesicField::distance_on_edge: the exact distance at a point of an edge, read from its windows.
#include <algorithm>
#include <limits>

#include "geodesic/geodesic_field.h"

namespace hcut {

double GeodesicField::distance_on_edge(int e, double x) const {
  const double L = edge_length[e];
  x = std::clamp(x, 0.0, L);
  double best = std::numeric_limits<double>::infinity();
  // Windows are sorted by b0 and disjoint: binary search the first with b1 >= x.
  const Window* begin = edge_windows_begin(e);
  const Window* end = edge_windows_end(e);
  const Window* it = std::lower_bound(begin, end, x, [](const Window& w, double v) { return w.b1 < v; });
  for (; it != end && it->b0 <= x; ++it) best = std::min(best, it->distance_at(x));
  // Paths along the edge from its endpoints are real paths too (they matter only off the windows).
  if (!edge_vertex.empty()) {
    best = std::min(best, vertex_distance[edge_vertex[2 * e]] + x);
    best = std::min(best, vertex_distance[edge_vertex[2 * e + 1]] + (L - x));
  }
  return best;
}

}  // namespace hcut
