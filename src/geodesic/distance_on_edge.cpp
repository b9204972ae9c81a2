// GeodesicField::distance_on_edge: the exact distance at a point of an edge, read from its windows.
#include <limits>
#include <stdexcept>

#include "geodesic/edge_summary.h"
#include "geodesic/geodesic_field.h"

namespace hcut {

double GeodesicField::distance_on_edge(int e, double x) const {
  if (!windows_kept)
    throw std::logic_error("GeodesicField::distance_on_edge: the field was computed without its windows");
  constexpr double inf = std::numeric_limits<double>::infinity();
  // Without edge_vertex (a hand-made field) only the windows count.
  const double da = edge_vertex.empty() ? inf : vertex_distance[edge_vertex[2 * e]];
  const double db = edge_vertex.empty() ? inf : vertex_distance[edge_vertex[2 * e + 1]];
  return distance_on_windows(edge_windows_begin(e), edge_windows_end(e), edge_length[e], da, db, x);
}

}  // namespace hcut
