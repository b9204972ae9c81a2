// Bounding-volume hierarchy over a triangle set, for picking v_s with a CPU ray cast (fast on
// software OpenGL, where a GPU pick pass would cost a full redraw). GL-free and unit-tested.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "viewer/camera.h"

namespace hcut::view {

struct RayHit {
  int face = -1;
  double t = 0;         // ray parameter of the hit point
  double u = 0, v = 0;  // barycentric coordinates of corners 1 and 2 (corner 0 has 1 - u - v)
};

class TriangleBVH {
 public:
  TriangleBVH() = default;
  // Triangles index into positions; both are copied.
  TriangleBVH(std::vector<glm::dvec3> positions, std::vector<std::array<int, 3>> triangles);

  // The nearest hit with t > 0, both sides of the triangles count.
  std::optional<RayHit> intersect(const Ray& ray) const;
  // The corner of the hit face nearest to the hit point: the vertex index picking selects.
  int nearest_vertex(const RayHit& hit) const;

  bool empty() const { return triangles_.empty(); }
  std::size_t node_count() const { return nodes_.size(); }
  const std::vector<glm::dvec3>& positions() const { return positions_; }
  const std::vector<std::array<int, 3>>& triangles() const { return triangles_; }

 private:
  struct Node {
    glm::dvec3 lo, hi;
    uint32_t first = 0;  // leaf: first index into order_; inner: index of the right child
    uint32_t count = 0;  // leaf: number of triangles (> 0); inner: 0 (left child is this + 1)
  };
  uint32_t build(uint32_t begin, uint32_t end, std::vector<glm::dvec3>& centroids);

  std::vector<glm::dvec3> positions_;
  std::vector<std::array<int, 3>> triangles_;
  std::vector<uint32_t> order_;  // triangle indices, leaves own contiguous ranges
  std::vector<Node> nodes_;
};

}  // namespace hcut::view
