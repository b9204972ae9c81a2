// geodesic_isolines (see isolines.h).
#include "geodesic/isolines.h"

#include <algorithm>
#include <cmath>

namespace hcut {

std::vector<std::vector<Vec3>> geodesic_isolines(const Mesh& mesh, const GeodesicField& field, double value) {
  const int ne = int(field.n_edges());
  // Exact crossings per edge, sorted by x: CSR.
  std::vector<uint32_t> begin(ne + 1, 0);
  std::vector<double> xs;
  for (int e = 0; e < ne; ++e) {
    begin[e] = uint32_t(xs.size());
    for (const Window* w = field.edge_windows_begin(e); w != field.edge_windows_end(e); ++w) {
      const double r = value - w->sigma;
      if (!(r >= w->sy)) continue;
      const double dx = std::sqrt(std::max(0.0, r * r - w->sy * w->sy));
      for (const double x : {w->sx - dx, w->sx + dx})
        if (x >= w->b0 && x < w->b1 && (xs.size() == begin[e] || xs.back() != x)) xs.push_back(x);
    }
    std::sort(xs.begin() + begin[e], xs.end());
  }
  begin[ne] = uint32_t(xs.size());
  auto point = [&](uint32_t k, int e) {
    const Vec3 a = mesh.point(mesh.vertex_handle(field.edge_vertex[2 * e]));
    const Vec3 b = mesh.point(mesh.vertex_handle(field.edge_vertex[2 * e + 1]));
    return a + (b - a) * (xs[k] / field.edge_length[e]);
  };
  std::vector<int> edge_of(xs.size());
  for (int e = 0; e < ne; ++e)
    for (uint32_t k = begin[e]; k < begin[e + 1]; ++k) edge_of[k] = e;

  // Per face: crossings in boundary order, paired; each crossing gets up to two neighbours.
  std::vector<std::array<int, 2>> link(xs.size(), {-1, -1});
  auto connect = [&](int a, int b) {
    (link[a][0] < 0 ? link[a][0] : link[a][1]) = b;
    (link[b][0] < 0 ? link[b][0] : link[b][1]) = a;
  };
  std::vector<std::pair<int, bool>> ring;  // crossing, distance rises through it along the boundary
  for (const auto fh : mesh.faces()) {
    ring.clear();
    for (const auto h : mesh.fh_range(fh)) {
      const int e = mesh.edge_handle(h).idx();
      const bool forward = (h.idx() & 1) == 0;  // halfedge(e, 0) runs along x
      const double L = field.edge_length[e];
      const int n = int(begin[e + 1] - begin[e]);
      for (int i = 0; i < n; ++i) {
        const uint32_t k = forward ? begin[e] + i : begin[e + 1] - 1 - i;
        const double x = xs[k], eps = 1e-7 * L;
        const double before = field.distance_on_edge(e, forward ? x - eps : x + eps);
        const double after = field.distance_on_edge(e, forward ? x + eps : x - eps);
        ring.push_back({int(k), after > before});
      }
    }
    const int n = int(ring.size());
    if (n < 2) continue;
    int start = 0;
    while (start < n && !ring[start].second) ++start;
    if (start == n) start = 0;
    for (int i = 0; i + 1 < n; i += 2) connect(ring[(start + i) % n].first, ring[(start + i + 1) % n].first);
  }

  // Chain the segments into polylines: open chains from their ends first, then loops.
  std::vector<std::vector<Vec3>> lines;
  std::vector<char> used(xs.size(), 0);
  auto walk = [&](int k) {
    std::vector<Vec3> line;
    int prev = -1, cur = k;
    while (cur >= 0 && !used[cur]) {
      used[cur] = 1;
      line.push_back(point(cur, edge_of[cur]));
      const int next = link[cur][0] != prev ? link[cur][0] : link[cur][1];
      prev = cur;
      cur = next;
    }
    if (cur == k && line.size() > 2) line.push_back(line.front());
    if (line.size() > 1) lines.push_back(std::move(line));
  };
  for (int k = 0; k < int(xs.size()); ++k)
    if (!used[k] && link[k][0] >= 0 && link[k][1] < 0) walk(k);
  for (int k = 0; k < int(xs.size()); ++k)
    if (!used[k] && link[k][0] >= 0) walk(k);
  return lines;
}

}  // namespace hcut
