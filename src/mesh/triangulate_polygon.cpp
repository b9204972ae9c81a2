#include "mesh/triangulate_polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hcut {
namespace {

constexpr int kMaxOptimalCorners = 128;

struct P2 {
  double x, y;
};

double cross(const P2& o, const P2& a, const P2& b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

// Smallest angle of triangle abc (radians); 0 for a degenerate one.
double min_angle(const P2& a, const P2& b, const P2& c) {
  auto ang = [](const P2& o, const P2& p, const P2& q) {
    const double ux = p.x - o.x, uy = p.y - o.y, vx = q.x - o.x, vy = q.y - o.y;
    return std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy);
  };
  return std::min({ang(a, b, c), ang(b, c, a), ang(c, a, b)});
}

// True when p is inside or on triangle abc (counter-clockwise).
bool in_triangle(const P2& p, const P2& a, const P2& b, const P2& c) {
  return cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, a, p) >= 0;
}

bool left(const P2& a, const P2& b, const P2& c) { return cross(a, b, c) > 0; }
bool left_on(const P2& a, const P2& b, const P2& c) { return cross(a, b, c) >= 0; }

// Closed segments ab and cd intersect (touching counts).
bool segments_meet(const P2& a, const P2& b, const P2& c, const P2& d) {
  const double d1 = cross(a, b, c), d2 = cross(a, b, d), d3 = cross(c, d, a), d4 = cross(c, d, b);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  auto on = [](const P2& p, const P2& q, const P2& r) {  // r on segment pq, given collinear
    return std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y &&
           r.y <= std::max(p.y, q.y);
  };
  return (d1 == 0 && on(a, b, c)) || (d2 == 0 && on(a, b, d)) || (d3 == 0 && on(c, d, a)) || (d4 == 0 && on(c, d, b));
}

// Max-min-angle triangulation of a simple polygon (counter-clockwise p) by dynamic programming over
// its interior diagonals; empty when the polygon is not simple in this plane.
std::vector<std::array<int, 3>> best_triangulation(const std::vector<P2>& p) {
  const int n = static_cast<int>(p.size());
  std::vector<char> ok(n * n, 0);  // ok[i*n+j]: i-j is a polygon edge or an interior diagonal
  for (int i = 0; i < n; ++i) ok[i * n + (i + 1) % n] = ok[((i + 1) % n) * n + i] = 1;
  for (int i = 0; i < n; ++i)
    for (int j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;
      const P2 &a = p[i], &b = p[j], &prev = p[(i + n - 1) % n], &next = p[(i + 1) % n];
      const bool in_cone =
          left_on(prev, a, next) ? left(a, b, prev) && left(b, a, next) : !(left_on(a, b, next) && left_on(b, a, prev));
      if (!in_cone) continue;
      bool clear = true;
      for (int k = 0; k < n && clear; ++k) {
        const int k1 = (k + 1) % n;
        if (k == i || k == j || k1 == i || k1 == j) continue;
        if (segments_meet(a, b, p[k], p[k1])) clear = false;
      }
      ok[i * n + j] = ok[j * n + i] = clear;
    }
  const double none = -1;
  std::vector<double> best(n * n, none);
  std::vector<int> split(n * n, -1);
  for (int i = 0; i + 1 < n; ++i) best[i * n + i + 1] = std::numeric_limits<double>::infinity();
  for (int len = 2; len < n; ++len)
    for (int i = 0; i + len < n; ++i) {
      const int j = i + len;
      if (!ok[i * n + j]) continue;
      for (int k = i + 1; k < j; ++k) {
        if (best[i * n + k] == none || best[k * n + j] == none) continue;
        const double q = std::min({best[i * n + k], best[k * n + j], min_angle(p[i], p[k], p[j])});
        if (q > best[i * n + j]) best[i * n + j] = q, split[i * n + j] = k;
      }
    }
  std::vector<std::array<int, 3>> tris;
  if (best[n - 1] == none) return tris;
  std::vector<std::pair<int, int>> todo{{0, n - 1}};
  while (!todo.empty()) {
    const auto [i, j] = todo.back();
    todo.pop_back();
    if (j - i < 2) continue;
    const int k = split[i * n + j];
    tris.push_back({i, k, j});
    todo.push_back({i, k});
    todo.push_back({k, j});
  }
  std::sort(tris.begin(), tris.end());
  return tris;
}

}  // namespace

std::vector<std::array<int, 3>> triangulate_polygon(const std::vector<Vec3>& corners, bool* degenerate) {
  const int n = static_cast<int>(corners.size());
  std::vector<std::array<int, 3>> tris;
  if (degenerate) *degenerate = false;
  if (n < 3) return tris;
  if (n == 3) return {{0, 1, 2}};

  // Newell normal: the polygon's orientation and best-fit plane.
  Vec3 normal(0, 0, 0), centre(0, 0, 0);
  for (int i = 0; i < n; ++i) {
    const Vec3& a = corners[i];
    const Vec3& b = corners[(i + 1) % n];
    normal[0] += (a[1] - b[1]) * (a[2] + b[2]);
    normal[1] += (a[2] - b[2]) * (a[0] + b[0]);
    normal[2] += (a[0] - b[0]) * (a[1] + b[1]);
    centre += a;
  }
  centre /= n;
  const double len = normal.norm();
  if (!(len > 0))
    normal = Vec3(0, 0, 1);
  else
    normal /= len;
  // Orthonormal frame (u, v, normal): u x v = normal, so the polygon is counter-clockwise in (u, v).
  Vec3 u = std::abs(normal[0]) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  u = (u - normal * OpenMesh::dot(u, normal)).normalized();
  const Vec3 v = OpenMesh::cross(normal, u);
  std::vector<P2> p(n);
  for (int i = 0; i < n; ++i) {
    const Vec3 d = corners[i] - centre;
    p[i] = {OpenMesh::dot(d, u), OpenMesh::dot(d, v)};
  }

  // Small polygons: the triangulation that maximizes the smallest angle (avoids zero-area
  // triangles whenever the polygon allows it, e.g. with collinear corners). Large ones: ear clipping.
  if (n <= kMaxOptimalCorners) {
    auto tris_opt = best_triangulation(p);
    if (!tris_opt.empty()) return tris_opt;
  }
  std::vector<int> ring(n);
  for (int i = 0; i < n; ++i) ring[i] = i;
  while (ring.size() > 3) {
    const int m = static_cast<int>(ring.size());
    int best = -1, most_convex = 0;
    double best_quality = -1, best_cross = -std::numeric_limits<double>::infinity();
    for (int k = 0; k < m; ++k) {
      const P2& a = p[ring[(k + m - 1) % m]];
      const P2& b = p[ring[k]];
      const P2& c = p[ring[(k + 1) % m]];
      const double cr = cross(a, b, c);
      if (cr > best_cross) best_cross = cr, most_convex = k;
      if (cr <= 0) continue;  // reflex or flat corner: not an ear
      bool empty = true;
      for (int j = 0; j < m && empty; ++j) {
        if (j == k || j == (k + 1) % m || j == (k + m - 1) % m) continue;
        const P2& q = p[ring[j]];
        // A corner at the same position as an ear corner does not block the ear.
        if ((q.x == a.x && q.y == a.y) || (q.x == c.x && q.y == c.y)) continue;
        if (in_triangle(q, a, b, c)) empty = false;
      }
      if (!empty) continue;
      const double quality = min_angle(a, b, c);
      if (quality > best_quality) best_quality = quality, best = k;
    }
    if (best < 0) {
      if (degenerate) *degenerate = true;
      best = most_convex;
    }
    tris.push_back({ring[(best + m - 1) % m], ring[best], ring[(best + 1) % m]});
    ring.erase(ring.begin() + best);
  }
  tris.push_back({ring[0], ring[1], ring[2]});
  return tris;
}

}  // namespace hcut
