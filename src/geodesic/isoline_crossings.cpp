// IsolineCrossings (see isoline_crossings.h).
#include "geodesic/isoline_crossings.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "geodesic/surface_point.h"

namespace hcut {

IsolineCrossings::IsolineCrossings(std::vector<double> values, int n_edges)
    : values_(std::move(values)), order_(values_.size()), n_edges_(n_edges) {
  std::iota(order_.begin(), order_.end(), 0u);
  std::stable_sort(order_.begin(), order_.end(), [&](uint32_t a, uint32_t b) { return values_[a] < values_[b]; });
}

void IsolineCrossings::add(int e, std::span<const Window> windows) {
  if (values_.empty()) return;
  for (const Window& w : windows) {
    // Only values between the window's least and largest distance can cross it (a little slack
    // for round-off: the exact test below decides).
    const double lo = w.distance_at(std::clamp(w.sx, w.b0, w.b1));
    const double hi = std::max(w.distance_at(w.b0), w.distance_at(w.b1));
    const double slack = 1e-9 * (std::fabs(hi) + (w.b1 - w.b0));
    auto it = std::lower_bound(order_.begin(), order_.end(), lo - slack,
                               [&](uint32_t i, double v) { return values_[i] < v; });
    for (; it != order_.end() && values_[*it] <= hi + slack; ++it) {
      const double r = values_[*it] - w.sigma;
      if (!(r >= w.sy)) continue;
      const double dx = std::sqrt(std::max(0.0, r * r - w.sy * w.sy));
      const double x0 = w.sx - dx, x1 = w.sx + dx;
      if (x0 >= w.b0 && x0 < w.b1) crossings_.push_back({*it, e, x0, int8_t(x0 < w.sx ? -1 : 0)});
      if (x1 != x0 && x1 >= w.b0 && x1 < w.b1) crossings_.push_back({*it, e, x1, int8_t(x1 > w.sx ? 1 : 0)});
    }
  }
}

std::vector<std::vector<Vec3>> IsolineCrossings::polylines(const Mesh& mesh, const GeodesicField& field,
                                                           std::size_t k) const {
  return paths(mesh, field, k, false).lines;
}

IsolinePolylines IsolineCrossings::paths(const Mesh& mesh, const GeodesicField& field, std::size_t k,
                                         bool with_chords) const {
  if (k >= values_.size())
    throw std::out_of_range("IsolineCrossings::polylines: value " + std::to_string(k) + " of " +
                            std::to_string(values_.size()));
  if (int(field.edge_length.size()) != n_edges_ || int(mesh.n_edges()) != n_edges_)
    throw std::invalid_argument("IsolineCrossings::polylines: the crossings are of another mesh");
  const int ne = n_edges_;
  // This value's crossings per edge, sorted by x: CSR.
  std::vector<uint32_t> begin(ne + 1, 0);
  for (const Crossing& c : crossings_)
    if (c.value == k) ++begin[c.edge + 1];
  for (int e = 0; e < ne; ++e) begin[e + 1] += begin[e];
  std::vector<double> xs(begin[ne]);
  std::vector<int8_t> rise(begin[ne]);
  {
    std::vector<uint32_t> fill(begin.begin(), begin.end() - 1);
    std::vector<std::pair<double, int8_t>> tmp(begin[ne]);
    for (const Crossing& c : crossings_)
      if (c.value == k) tmp[fill[c.edge]++] = {c.x, c.rise};
    for (int e = 0; e < ne; ++e)
      std::stable_sort(tmp.begin() + begin[e], tmp.begin() + begin[e + 1],
                       [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t i = 0; i < tmp.size(); ++i) xs[i] = tmp[i].first, rise[i] = tmp[i].second;
  }
  std::vector<int> edge_of(xs.size());
  for (int e = 0; e < ne; ++e)
    for (uint32_t i = begin[e]; i < begin[e + 1]; ++i) edge_of[i] = e;
  auto point = [&](int i) {
    const int e = edge_of[i];
    const Vec3 a = mesh.point(mesh.vertex_handle(field.edge_vertex[2 * e]));
    const Vec3 b = mesh.point(mesh.vertex_handle(field.edge_vertex[2 * e + 1]));
    return a + (b - a) * (xs[i] / field.edge_length[e]);
  };

  // Crossing i in barycentric coordinates of face f (one of its edge's faces).
  auto bary = [&](int i, int f) {
    const int e = edge_of[i];
    const double t = xs[i] / field.edge_length[e];
    const std::array<int, 3> corner = face_corners(mesh, f);
    std::array<double, 3> b{0, 0, 0};
    for (int c = 0; c < 3; ++c) {
      if (corner[c] == field.edge_vertex[2 * e]) b[c] = 1 - t;
      if (corner[c] == field.edge_vertex[2 * e + 1]) b[c] = t;
    }
    return b;
  };

  // Per face: crossings in boundary order, paired; each crossing gets up to two neighbours, each
  // with the face of the chord to it.
  std::vector<std::array<int, 2>> link(xs.size(), {-1, -1});
  std::vector<std::array<int, 2>> link_face(with_chords ? xs.size() : 0);
  auto connect = [&](int a, int b, int f) {
    const int sa = link[a][0] < 0 ? 0 : 1, sb = link[b][0] < 0 ? 0 : 1;
    link[a][sa] = b;
    link[b][sb] = a;
    if (with_chords) link_face[a][sa] = link_face[b][sb] = f;
  };
  std::vector<std::pair<int, bool>> ring;  // crossing, distance rises through it along the boundary
  for (const auto fh : mesh.faces()) {
    ring.clear();
    for (const auto h : mesh.fh_range(fh)) {
      const int e = mesh.edge_handle(h).idx();
      const bool forward = (h.idx() & 1) == 0;  // halfedge(e, 0) runs along x
      const int n = int(begin[e + 1] - begin[e]);
      for (int i = 0; i < n; ++i) {
        const int c = int(forward ? begin[e] + i : begin[e + 1] - 1 - i);
        ring.push_back({c, forward ? rise[c] > 0 : rise[c] < 0});
      }
    }
    const int n = int(ring.size());
    if (n < 2) continue;
    int start = 0;
    while (start < n && !ring[start].second) ++start;
    if (start == n) start = 0;
    for (int i = 0; i + 1 < n; i += 2) connect(ring[(start + i) % n].first, ring[(start + i + 1) % n].first, fh.idx());
  }

  // Chain the chords into polylines: open chains from their ends first, then loops.
  IsolinePolylines out;
  std::vector<char> used(xs.size(), 0);
  auto walk = [&](int first) {
    std::vector<Vec3> line;
    std::vector<IsolineChord> chords;
    int prev = -1, cur = first;
    while (cur >= 0 && !used[cur]) {
      used[cur] = 1;
      line.push_back(point(cur));
      const int s = link[cur][0] != prev ? 0 : 1;
      const int next = link[cur][s];
      if (with_chords && next >= 0 && (!used[next] || next == first) && !(next == first && line.size() <= 2)) {
        const int f = link_face[cur][s];
        chords.push_back(IsolineChord{f, {bary(cur, f), bary(next, f)}});
      }
      prev = cur;
      cur = next;
    }
    if (cur == first && line.size() > 2) line.push_back(line.front());
    if (line.size() > 1) {
      out.lines.push_back(std::move(line));
      if (with_chords) out.chords.push_back(std::move(chords));
    }
  };
  for (int i = 0; i < int(xs.size()); ++i)
    if (!used[i] && link[i][0] >= 0 && link[i][1] < 0) walk(i);
  for (int i = 0; i < int(xs.size()); ++i)
    if (!used[i] && link[i][0] >= 0) walk(i);
  return out;
}

}  // namespace hcut
