// The exact engines' shared checks: see detail/reach_check.h.
#include "geodesic/detail/reach_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "geodesic/detail/tolerances.h"
#include "mesh/errors.h"

namespace hcut::geodesic_detail {
namespace {

// The vertex farthest from the per-coordinate median of the vertices: the likeliest stray one.
int farthest_from_median(const Mesh& mesh) {
  const int n = static_cast<int>(mesh.n_vertices());
  Vec3 median;
  for (int c = 0; c < 3; ++c) {
    std::vector<double> x(n);
    for (int v = 0; v < n; ++v) x[v] = mesh.point(mesh.vertex_handle(v))[c];
    std::nth_element(x.begin(), x.begin() + n / 2, x.end());
    median[c] = x[n / 2];
  }
  int far = 0;
  double best = -1;
  for (int v = 0; v < n; ++v) {
    const double d = (mesh.point(mesh.vertex_handle(v)) - median).norm();
    if (d > best) best = d, far = v;
  }
  return far;
}

}  // namespace

void check_source_vertex(const Mesh& mesh, int source) {
  if (source < 0 || source >= static_cast<int>(mesh.n_vertices()))
    throw InputError("geodesic: source vertex " + std::to_string(source) + " out of range [0, " +
                     std::to_string(mesh.n_vertices()) + ")");
}

void check_triangles(const Mesh& mesh) {
  for (const auto f : mesh.faces())
    if (mesh.valence(f) != 3) throw InputError("geodesic: face " + std::to_string(f.idx()) + " is not a triangle");
}

void check_connectivity(const Mesh& mesh, const MeshConnectivity& connectivity, const char* function) {
  if (connectivity.n_vertices != static_cast<int>(mesh.n_vertices()) ||
      connectivity.n_edges != static_cast<int>(mesh.n_edges()) ||
      connectivity.n_faces != static_cast<int>(mesh.n_faces()))
    throw std::invalid_argument(std::string(function) + ": the connectivity was not built from this mesh");
}

// Every vertex of the source's component must have a distance (unless a stop radius ends the run
// early). One that has none is blamed on the input when its spread is beyond what the engine's
// relative tolerances resolve (tolerances.h), and is an internal error otherwise.
void check_reached(const Mesh& mesh, const Geometry& g, const std::vector<double>& distance,
                   int source) {
  if (std::all_of(distance.begin(), distance.end(), [](double d) { return std::isfinite(d); })) return;
  std::vector<uint8_t> seen(g.nv, 0);
  std::vector<int> stack{source};
  seen[source] = 1;
  int unreached = -1;
  while (!stack.empty() && unreached < 0) {
    const int v = stack.back();
    stack.pop_back();
    if (!std::isfinite(distance[v])) unreached = v;
    for (uint32_t k = g.v_begin[v]; k < g.v_begin[v + 1]; ++k) {
      const int w = g.he[g.v_out[k]].to;
      if (!seen[w]) seen[w] = 1, stack.push_back(w);
    }
  }
  if (unreached < 0) return;  // only other components are unreached
  const double median = median_edge_length(g);
  char text[512];
  if (!(g.diagonal <= kMaxSpread * median)) {
    const int far = farthest_from_median(mesh);
    const Vec3 p = mesh.point(mesh.vertex_handle(far));
    std::snprintf(text, sizeof text,
                  "geodesic: vertex %d got no distance: the mesh spans %.3g (bounding-box diagonal), %.3g times "
                  "its median edge length %.3g (at most %.0e), a spread its distances cannot be resolved across "
                  "in double precision; vertex %d at (%.3g, %.3g, %.3g) is the farthest from the others",
                  unreached, g.diagonal, g.diagonal / median, median, kMaxSpread, far, p[0], p[1],
                  p[2]);
    throw InputError(text);
  }
  std::snprintf(text, sizeof text, "geodesic: vertex %d, connected to the source %d, got no distance", unreached,
                source);
  throw AlgorithmError(text);
}

}  // namespace hcut::geodesic_detail
