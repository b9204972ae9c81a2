#include "param/stretch.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "param/detail/face_stretch.h"

namespace hcut {

bool degenerate_in_3d(const Vec3& q1, const Vec3& q2, const Vec3& q3) {
  const Vec3 e1 = q2 - q1, e2 = q3 - q1, e3 = q3 - q2;
  const double longest2 = std::max({e1.sqrnorm(), e2.sqrnorm(), e3.sqrnorm()});
  return OpenMesh::cross(e1, e2).norm() / 2 <= kDegenerateArea * longest2;
}

TriangleStretch triangle_stretch(const Vec3& q1, const Vec3& q2, const Vec3& q3, const Vec2& p1, const Vec2& p2,
                                 const Vec2& p3) {
  TriangleStretch r;
  const double s1 = p1[0], t1 = p1[1], s2 = p2[0], t2 = p2[1], s3 = p3[0], t3 = p3[1];
  r.area2d = ((s2 - s1) * (t3 - t1) - (s3 - s1) * (t2 - t1)) / 2;
  const Vec3 e1 = q2 - q1, e2 = q3 - q1, e3 = q3 - q2;
  r.area3d = OpenMesh::cross(e1, e2).norm() / 2;
  const double longest2 = std::max({e1.sqrnorm(), e2.sqrnorm(), e3.sqrnorm()});
  r.degenerate3d = r.area3d <= kDegenerateArea * longest2;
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

namespace detail {

void face_stretches(const Mesh& disk, const std::vector<Vec2>& uv, const char* caller,
                    std::vector<TriangleStretch>& tri, const PassThreads& threads) {
  if (uv.size() != disk.n_vertices())
    throw std::invalid_argument(std::string(caller) + ": " + std::to_string(uv.size()) + " UVs for " +
                                std::to_string(disk.n_vertices()) + " vertices");
  const long nf = static_cast<long>(disk.n_faces());
  tri.resize(nf);
  long not_triangle[2] = {nf, nf};  // the first non-triangle face of each half
  for_halves(
      nf,
      [&](long begin, long end) {
        for (long i = begin; i < end; ++i) {
          const auto f = disk.face_handle(static_cast<int>(i));
          int k = 0;
          Vec3 q[3];
          Vec2 p[3];
          for (auto v : disk.fv_range(f)) {
            if (k == 3) {
              k = 4;
              break;
            }
            q[k] = disk.point(v);
            p[k] = uv[v.idx()];
            ++k;
          }
          if (k != 3) {
            not_triangle[begin == 0 ? 0 : 1] = i;
            return;
          }
          tri[i] = triangle_stretch(q[0], q[1], q[2], p[0], p[1], p[2]);
        }
      },
      threads);
  if (const long f = std::min(not_triangle[0], not_triangle[1]); f < nf)
    throw std::invalid_argument(std::string(caller) + ": face " + std::to_string(f) + " is not a triangle");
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
