#include "param/stretch.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "param/detail/face_stretch.h"

namespace hcut {

namespace detail {

void triangle_surface(const Vec3& q1, const Vec3& q2, const Vec3& q3, double& area3d, bool& degenerate3d) {
  const Vec3 e1 = q2 - q1, e2 = q3 - q1, e3 = q3 - q2;
  area3d = OpenMesh::cross(e1, e2).norm() / 2;
  const double longest2 = std::max({e1.sqrnorm(), e2.sqrnorm(), e3.sqrnorm()});
  degenerate3d = area3d <= kDegenerateArea * longest2;
}

TriangleStretch triangle_stretch_on_surface(const Vec3& q1, const Vec3& q2, const Vec3& q3, const Vec2& p1,
                                            const Vec2& p2, const Vec2& p3, double area3d, bool degenerate3d) {
  TriangleStretch r;
  const double s1 = p1[0], t1 = p1[1], s2 = p2[0], t2 = p2[1], s3 = p3[0], t3 = p3[1];
  r.area2d = ((s2 - s1) * (t3 - t1) - (s3 - s1) * (t2 - t1)) / 2;
  r.area3d = area3d;
  r.degenerate3d = degenerate3d;
  if (!(r.area2d > 0)) {
    r.flipped = true;
    r.l2 = r.linf = std::numeric_limits<double>::infinity();
    return r;
  }
  const double inv = 1 / (2 * r.area2d);
  const Vec3 Ss = (q1 * (t2 - t3) + q2 * (t3 - t1) + q3 * (t1 - t2)) * inv;
  const Vec3 St = (q1 * (s3 - s2) + q2 * (s1 - s3) + q3 * (s2 - s1)) * inv;
  const double a = OpenMesh::dot(Ss, Ss), b = OpenMesh::dot(Ss, St), c = OpenMesh::dot(St, St);
  r.l2 = std::sqrt((a + c) / 2);
  r.linf = std::sqrt(((a + c) + std::sqrt((a - c) * (a - c) + 4 * b * b)) / 2);
  return r;
}

}  // namespace detail

bool degenerate_in_3d(const Vec3& q1, const Vec3& q2, const Vec3& q3) {
  double area3d = 0;
  bool degenerate3d = false;
  detail::triangle_surface(q1, q2, q3, area3d, degenerate3d);
  return degenerate3d;
}

TriangleStretch triangle_stretch(const Vec3& q1, const Vec3& q2, const Vec3& q3, const Vec2& p1, const Vec2& p2,
                                 const Vec2& p3) {
  double area3d = 0;
  bool degenerate3d = false;
  detail::triangle_surface(q1, q2, q3, area3d, degenerate3d);
  return detail::triangle_stretch_on_surface(q1, q2, q3, p1, p2, p3, area3d, degenerate3d);
}

namespace detail {

void face_stretches(const Mesh& disk, const DiskTables& tables, const std::vector<Vec2>& uv, const char* caller,
                    std::vector<TriangleStretch>& tri, const PassThreads& threads) {
  if (uv.size() != disk.n_vertices())
    throw std::invalid_argument(std::string(caller) + ": " + std::to_string(uv.size()) + " UVs for " +
                                std::to_string(disk.n_vertices()) + " vertices");
  if (tables.non_triangle >= 0)
    throw std::invalid_argument(std::string(caller) + ": face " + std::to_string(tables.non_triangle) +
                                " is not a triangle");
  const long nf = static_cast<long>(disk.n_faces());
  if (tables.face_vertex.size() != static_cast<std::size_t>(nf))
    throw std::invalid_argument(std::string(caller) + ": the face tables are not this disk's");
  tri.resize(nf);
  const Vec3* point = disk.points();
  for_halves(
      nf,
      [&](long begin, long end) {
        for (long i = begin; i < end; ++i) {
          const std::array<int, 3>& v = tables.face_vertex[i];
          tri[i] = triangle_stretch_on_surface(point[v[0]], point[v[1]], point[v[2]], uv[v[0]], uv[v[1]], uv[v[2]],
                                               tables.face_area3d[i], tables.face_degenerate3d[i] != 0);
        }
      },
      threads);
}

void face_stretches(const Mesh& disk, const std::vector<Vec2>& uv, const char* caller,
                    std::vector<TriangleStretch>& tri, const PassThreads& threads) {
  face_stretches(disk, disk_tables(disk, true, false), uv, caller, tri, threads);
}

std::vector<TriangleStretch> face_stretches(const Mesh& disk, const std::vector<Vec2>& uv, const char* caller,
                                            const PassThreads& threads) {
  std::vector<TriangleStretch> tri;
  face_stretches(disk, uv, caller, tri, threads);
  return tri;
}

StretchMetrics stretch_metrics(const std::vector<TriangleStretch>& tri, bool per_face) {
  const size_t nf = tri.size();
  double sum_a2 = 0, sum_a3 = 0, sum_l2a3 = 0, max_linf = 0;
  StretchMetrics m;
  for (const TriangleStretch& t : tri) {
    sum_a2 += std::abs(t.area2d);
    if (t.flipped) ++m.flipped;
    if (t.flipped || t.degenerate3d) continue;
    sum_a3 += t.area3d;
    sum_l2a3 += t.l2 * t.l2 * t.area3d;
    max_linf = std::max(max_linf, t.linf);
  }
  const double scale = sum_a3 > 0 ? std::sqrt(sum_a2 / sum_a3) : 1.0;
  m.face_l2.resize(per_face ? nf : 0);
  m.face_linf.resize(per_face ? nf : 0);
  for (size_t i = 0; i < m.face_l2.size(); ++i) {
    m.face_l2[i] = tri[i].l2 * scale;
    m.face_linf[i] = tri[i].linf * scale;
  }
  if (m.flipped > 0) {
    m.l2 = m.linf = std::numeric_limits<double>::infinity();
  } else if (sum_a3 > 0) {
    m.l2 = std::sqrt(sum_l2a3 / sum_a3) * scale;
    m.linf = max_linf * scale;
  }
  return m;
}

}  // namespace detail

StretchMetrics compute_stretch(const Mesh& disk, const std::vector<Vec2>& uv) {
  return detail::stretch_metrics(detail::face_stretches(disk, uv, "compute_stretch"));
}

}  // namespace hcut
