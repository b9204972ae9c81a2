#include "pipeline/hausdorff_distance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

namespace hcut {
namespace {

// Closest point to p on triangle (a, b, c), by the Voronoi regions of its vertices, edges and face.
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = OpenMesh::dot(ab, ap), d2 = OpenMesh::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = OpenMesh::dot(ab, bp), d4 = OpenMesh::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Vec3 cp = p - c;
  const double d5 = OpenMesh::dot(ab, cp), d6 = OpenMesh::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double sum = va + vb + vc;
  if (!(std::abs(sum) > 0)) return a;  // degenerate triangle
  return a + ab * (vb / sum) + ac * (vc / sum);
}

// Triangles of one mesh in a uniform grid of cubic cells (each in the cells its box overlaps).
class TriangleGrid {
 public:
  explicit TriangleGrid(const Mesh& m) {
    for (auto f : m.faces()) {
      std::array<Vec3, 3> t;
      int k = 0;
      for (auto v : m.fv_range(f)) t[k++ % 3] = m.point(v);
      tri_.push_back(t);
    }
    lo_ = hi_ = tri_[0][0];
    for (const auto& t : tri_)
      for (const Vec3& p : t) lo_.minimize(p), hi_.maximize(p);
    const Vec3 span = hi_ - lo_;
    // Cells of about two mean edge lengths, so that a cell on the surface holds a few triangles
    // (sized by the box's volume, the cells of a thin or curved surface hold hundreds).
    double edge_sum = 0;
    for (const auto& t : tri_) edge_sum += (t[1] - t[0]).norm() + (t[2] - t[1]).norm() + (t[0] - t[2]).norm();
    cell_ = 2 * edge_sum / (3.0 * static_cast<double>(tri_.size()));
    cell_ = std::max(cell_, span.max() / 1024);  // at most 1024 cells per axis
    if (!(cell_ > 0)) cell_ = 1;
    // At most 4 cells per triangle in the whole box (a thin surface in a large box).
    const double cells = (span[0] / cell_ + 1) * (span[1] / cell_ + 1) * (span[2] / cell_ + 1);
    const double cap = 4.0 * static_cast<double>(tri_.size()) + 64;
    if (cells > cap) cell_ *= std::cbrt(cells / cap);
    for (int a = 0; a < 3; ++a) dims_[a] = std::clamp(static_cast<int>(span[a] / cell_) + 1, 1, 1024);
    cells_.resize(static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2]);
    for (std::size_t i = 0; i < tri_.size(); ++i) {
      Vec3 a = tri_[i][0], b = a;
      for (const Vec3& p : tri_[i]) a.minimize(p), b.maximize(p);
      const auto c0 = cell_of(a), c1 = cell_of(b);
      for (int z = c0[2]; z <= c1[2]; ++z)
        for (int y = c0[1]; y <= c1[1]; ++y)
          for (int x = c0[0]; x <= c1[0]; ++x) cells_[index(x, y, z)].push_back(static_cast<int>(i));
    }
  }

  // Distance from p to the nearest triangle: cells in growing shells around p's cell until the
  // best distance is within the shell already searched. Once a triangle within `enough` is found
  // the search stops and returns that (smaller) distance: the caller only needs to know that p is
  // not farther than `enough`.
  double distance(const Vec3& p, double enough = 0) const {
    const double enough2 = enough * enough;
    const auto c = cell_of(p);
    double best = std::numeric_limits<double>::infinity();
    const int max_ring = std::max({dims_[0], dims_[1], dims_[2]});
    for (int r = 0; r <= max_ring; ++r) {
      for (int z = c[2] - r; z <= c[2] + r; ++z)
        for (int y = c[1] - r; y <= c[1] + r; ++y)
          for (int x = c[0] - r; x <= c[0] + r; ++x) {
            if (std::max({std::abs(x - c[0]), std::abs(y - c[1]), std::abs(z - c[2])}) != r) continue;
            if (x < 0 || y < 0 || z < 0 || x >= dims_[0] || y >= dims_[1] || z >= dims_[2]) continue;
            for (int t : cells_[index(x, y, z)]) {
              const double d = (closest_on_triangle(p, tri_[t][0], tri_[t][1], tri_[t][2]) - p).sqrnorm();
              best = std::min(best, d);
            }
            if (best <= enough2) return std::sqrt(best);
          }
      // Everything within r cells of p's cell has been searched: any closer triangle would have
      // to touch a searched cell (p is at least its offset inside its own cell).
      const double searched = r * cell_;
      if (best <= searched * searched) break;
    }
    return std::sqrt(best);
  }

  double diagonal() const { return (hi_ - lo_).norm(); }

 private:
  std::array<int, 3> cell_of(const Vec3& p) const {
    std::array<int, 3> c{};
    for (int a = 0; a < 3; ++a) c[a] = std::clamp(static_cast<int>((p[a] - lo_[a]) / cell_), 0, dims_[a] - 1);
    return c;
  }
  std::size_t index(int x, int y, int z) const { return (static_cast<std::size_t>(z) * dims_[1] + y) * dims_[0] + x; }

  std::vector<std::array<Vec3, 3>> tri_;
  Vec3 lo_, hi_;
  double cell_ = 1;
  int dims_[3] = {1, 1, 1};
  std::vector<std::vector<int>> cells_;
};

// The largest distance from a sample of `from` to `to`, that sample and a face of `from` it is on.
struct Farthest {
  double distance = 0;
  Vec3 at{0, 0, 0};
  int face = -1;
};

Farthest one_sided(const Mesh& from, const TriangleGrid& to, bool edge_midpoints) {
  Farthest w;
  auto sample = [&](const Vec3& p, OpenMesh::FaceHandle f) {
    const double d = to.distance(p, w.distance);  // a sample nearer than the worst so far changes nothing
    if (d > w.distance) w.distance = d, w.at = p, w.face = f.is_valid() ? f.idx() : -1;
  };
  auto face_of = [&](OpenMesh::HalfedgeHandle h) {
    const auto f = from.face_handle(h);
    return f.is_valid() ? f : from.face_handle(from.opposite_halfedge_handle(h));
  };
  for (auto v : from.vertices())
    if (!from.is_isolated(v)) sample(from.point(v), face_of(from.halfedge_handle(v)));
  if (edge_midpoints)
    for (auto e : from.edges()) {
      const auto h = from.halfedge_handle(e, 0);
      sample((from.point(from.from_vertex_handle(h)) + from.point(from.to_vertex_handle(h))) / 2, face_of(h));
    }
  for (auto f : from.faces()) {
    Vec3 c(0, 0, 0);
    int k = 0;
    for (auto v : from.fv_range(f)) c += from.point(v), ++k;
    sample(c / k, f);
  }
  return w;
}

}  // namespace

HausdorffResult hausdorff_distance(const Mesh& a, const Mesh& b, const HausdorffOptions& options) {
  if (a.n_faces() == 0 || b.n_faces() == 0) throw std::invalid_argument("hausdorff_distance: a mesh has no face");
  const TriangleGrid ga(a), gb(b);
  HausdorffResult r;
  const Farthest ab = one_sided(a, gb, options.edge_midpoints), ba = one_sided(b, ga, options.edge_midpoints);
  r.a_to_b = ab.distance, r.a_to_b_at = ab.at, r.a_to_b_face = ab.face;
  r.b_to_a = ba.distance, r.b_to_a_at = ba.at, r.b_to_a_face = ba.face;
  r.distance = std::max(r.a_to_b, r.b_to_a);
  r.diagonal = gb.diagonal();
  return r;
}

}  // namespace hcut
