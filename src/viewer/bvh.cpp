#include "viewer/bvh.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hcut::view {
namespace {
constexpr uint32_t kLeafSize = 4;

// Slab test; returns the entry distance or +inf when the ray misses the box before t_max.
double ray_box(const Ray& ray, const glm::dvec3& inv_dir, const glm::dvec3& lo, const glm::dvec3& hi, double t_max) {
  double t0 = 0.0, t1 = t_max;
  for (int a = 0; a < 3; ++a) {
    double near = (lo[a] - ray.origin[a]) * inv_dir[a];
    double far = (hi[a] - ray.origin[a]) * inv_dir[a];
    if (near > far) std::swap(near, far);
    // NaN (0 * inf on a slab plane) compares false and leaves the interval unchanged.
    if (near > t0) t0 = near;
    if (far < t1) t1 = far;
    if (t0 > t1) return std::numeric_limits<double>::infinity();
  }
  return t0;
}

// Möller–Trumbore, two-sided.
bool ray_triangle(const Ray& ray, const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2, double& t,
                  double& u, double& v) {
  const glm::dvec3 e1 = p1 - p0, e2 = p2 - p0;
  const glm::dvec3 pv = glm::cross(ray.direction, e2);
  const double det = glm::dot(e1, pv);
  const double scale = glm::length(e1) * glm::length(e2);
  if (std::abs(det) <= 1e-14 * scale) return false;  // parallel or degenerate
  const double inv = 1.0 / det;
  const glm::dvec3 tv = ray.origin - p0;
  u = glm::dot(tv, pv) * inv;
  if (u < 0.0 || u > 1.0) return false;
  const glm::dvec3 qv = glm::cross(tv, e1);
  v = glm::dot(ray.direction, qv) * inv;
  if (v < 0.0 || u + v > 1.0) return false;
  t = glm::dot(e2, qv) * inv;
  return t > 0.0;
}
}  // namespace

TriangleBVH::TriangleBVH(std::vector<glm::dvec3> positions, std::vector<std::array<int, 3>> triangles)
    : positions_(std::move(positions)), triangles_(std::move(triangles)) {
  if (triangles_.empty()) return;
  std::vector<glm::dvec3> centroids(triangles_.size());
  order_.resize(triangles_.size());
  for (std::size_t i = 0; i < triangles_.size(); ++i) {
    const auto& t = triangles_[i];
    centroids[i] = (positions_[t[0]] + positions_[t[1]] + positions_[t[2]]) / 3.0;
    order_[i] = static_cast<uint32_t>(i);
  }
  nodes_.reserve(2 * triangles_.size() / kLeafSize + 1);
  build(0, static_cast<uint32_t>(order_.size()), centroids);
}

uint32_t TriangleBVH::build(uint32_t begin, uint32_t end, std::vector<glm::dvec3>& centroids) {
  const uint32_t index = static_cast<uint32_t>(nodes_.size());
  nodes_.push_back({});
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  glm::dvec3 clo = lo, chi = hi;
  for (uint32_t i = begin; i < end; ++i) {
    for (int c : triangles_[order_[i]]) {
      lo = glm::min(lo, positions_[c]);
      hi = glm::max(hi, positions_[c]);
    }
    clo = glm::min(clo, centroids[order_[i]]);
    chi = glm::max(chi, centroids[order_[i]]);
  }
  nodes_[index].lo = lo;
  nodes_[index].hi = hi;
  if (end - begin <= kLeafSize) {
    nodes_[index].first = begin;
    nodes_[index].count = end - begin;
    return index;
  }
  // Median split on the longest axis of the centroids' box (ties by index: deterministic).
  const glm::dvec3 ext = chi - clo;
  const int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : (ext.y >= ext.z ? 1 : 2);
  const uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end, [&](uint32_t a, uint32_t b) {
    const double ca = centroids[a][axis], cb = centroids[b][axis];
    return ca < cb || (ca == cb && a < b);
  });
  build(begin, mid, centroids);
  const uint32_t right = build(mid, end, centroids);
  nodes_[index].first = right;
  nodes_[index].count = 0;
  return index;
}

std::optional<RayHit> TriangleBVH::intersect(const Ray& ray) const {
  if (nodes_.empty()) return std::nullopt;
  const glm::dvec3 inv_dir(1.0 / ray.direction.x, 1.0 / ray.direction.y, 1.0 / ray.direction.z);
  RayHit best;
  double best_t = std::numeric_limits<double>::infinity();
  uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (ray_box(ray, inv_dir, node.lo, node.hi, best_t) == std::numeric_limits<double>::infinity()) continue;
    if (node.count > 0) {
      for (uint32_t i = node.first; i < node.first + node.count; ++i) {
        const auto& tri = triangles_[order_[i]];
        double t, u, v;
        if (ray_triangle(ray, positions_[tri[0]], positions_[tri[1]], positions_[tri[2]], t, u, v) &&
            (t < best_t || (t == best_t && static_cast<int>(order_[i]) < best.face))) {
          best_t = t;
          best = {static_cast<int>(order_[i]), t, u, v};
        }
      }
    } else {
      const uint32_t self = static_cast<uint32_t>(&node - nodes_.data());
      // Visit the nearer child first so best_t shrinks early.
      uint32_t a = self + 1, b = node.first;
      const double ta = ray_box(ray, inv_dir, nodes_[a].lo, nodes_[a].hi, best_t);
      const double tb = ray_box(ray, inv_dir, nodes_[b].lo, nodes_[b].hi, best_t);
      if (ta < tb) std::swap(a, b);
      if (top + 2 <= 128) {
        stack[top++] = a;
        stack[top++] = b;
      }
    }
  }
  if (best.face < 0) return std::nullopt;
  return best;
}

int TriangleBVH::nearest_vertex(const RayHit& hit) const {
  const auto& tri = triangles_[hit.face];
  // The largest barycentric coordinate is the nearest corner in the triangle's own metric; use
  // true distance instead so the choice matches what the user sees on stretched triangles.
  const glm::dvec3 p =
      (1.0 - hit.u - hit.v) * positions_[tri[0]] + hit.u * positions_[tri[1]] + hit.v * positions_[tri[2]];
  int best = tri[0];
  double best_d = glm::length(p - positions_[tri[0]]);
  for (int c = 1; c < 3; ++c) {
    const double d = glm::length(p - positions_[tri[c]]);
    if (d < best_d) {
      best_d = d;
      best = tri[c];
    }
  }
  return best;
}

}  // namespace hcut::view
