#include "pipeline/geometry_image.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>

#include "mesh/errors.h"

namespace hcut {
namespace {

double cross2(const Vec2& a, const Vec2& b) { return a[0] * b[1] - a[1] * b[0]; }

// The UV triangles of the disk in a uniform bucket grid, for point location.
class UvLocator {
 public:
  UvLocator(const Mesh& disk, const std::vector<Vec2>& uv) : disk_(disk), uv_(uv) {
    lo_ = Vec2(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
    hi_ = -lo_;
    for (const Vec2& p : uv) lo_.minimize(p), hi_.maximize(p);
    cells_ = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(disk.n_faces()))));
    bucket_.assign(static_cast<std::size_t>(cells_) * cells_, {});
    for (auto f : disk.faces()) {
      const auto c = corners(f.idx());
      Vec2 a = uv[c[0]], b = a;
      for (int k = 1; k < 3; ++k) a.minimize(uv[c[k]]), b.maximize(uv[c[k]]);
      const int x0 = cell(a[0], 0), x1 = cell(b[0], 0), y0 = cell(a[1], 1), y1 = cell(b[1], 1);
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) bucket_[static_cast<std::size_t>(y) * cells_ + x].push_back(f.idx());
    }
  }

  // The face holding p and p's barycentric coordinates in it (see the header for ties and misses).
  std::pair<int, std::array<double, 3>> locate(const Vec2& p, bool* snapped = nullptr) const {
    int best = -1;
    double best_min = -std::numeric_limits<double>::infinity();
    std::array<double, 3> best_l{};
    const int x = cell(p[0], 0), y = cell(p[1], 1);
    for (int f : bucket_[static_cast<std::size_t>(y) * cells_ + x]) {
      const auto l = barycentric(f, p);
      const double m = std::min({l[0], l[1], l[2]});
      if (m > best_min) best = f, best_min = m, best_l = l;
    }
    if (best >= 0 && best_min >= -1e-9) return {best, clamp(best_l)};
    if (snapped) *snapped = true;
    // Outside every triangle: the nearest one's closest point (scan; rare).
    double best_d = std::numeric_limits<double>::infinity();
    for (auto f : disk_.faces()) {
      const auto c = corners(f.idx());
      for (int k = 0; k < 3; ++k) {
        const Vec2 a = uv_[c[k]], b = uv_[c[(k + 1) % 3]];
        const Vec2 ab = b - a;
        const double t = ab.sqrnorm() > 0 ? std::clamp(OpenMesh::dot(p - a, ab) / ab.sqrnorm(), 0.0, 1.0) : 0.0;
        const double d = (a + ab * t - p).sqrnorm();
        if (d < best_d) {
          best_d = d, best = f.idx();
          best_l = {0, 0, 0};
          best_l[k] = 1 - t, best_l[(k + 1) % 3] = t;
        }
      }
    }
    return {best, best_l};
  }

  std::array<int, 3> corners(int f) const {
    std::array<int, 3> c{};
    int k = 0;
    for (auto v : disk_.fv_range(disk_.face_handle(f))) c[k++] = v.idx();
    return c;
  }

 private:
  int cell(double x, int axis) const {
    const double span = hi_[axis] - lo_[axis];
    const int c = span > 0 ? static_cast<int>((x - lo_[axis]) / span * cells_) : 0;
    return std::clamp(c, 0, cells_ - 1);
  }
  std::array<double, 3> barycentric(int f, const Vec2& p) const {
    const auto c = corners(f);
    const Vec2 a = uv_[c[0]], b = uv_[c[1]], d = uv_[c[2]];
    const double area = cross2(b - a, d - a);
    if (!(std::abs(area) > 0)) return {-1, -1, -1};
    const double l1 = cross2(p - a, d - a) / area, l2 = cross2(b - a, p - a) / area;
    return {1 - l1 - l2, l1, l2};
  }
  static std::array<double, 3> clamp(std::array<double, 3> l) {
    double sum = 0;
    for (double& x : l) sum += (x = std::max(0.0, x));
    for (double& x : l) x /= sum;
    return l;
  }

  const Mesh& disk_;
  const std::vector<Vec2>& uv_;
  Vec2 lo_, hi_;
  int cells_ = 1;
  std::vector<std::vector<int>> bucket_;
};

// What point of the cut a boundary point is: a mesh vertex, or (mesh edge, t from its smaller
// vertex). Welding is by this key.
using CutPointKey = std::tuple<int, int, double>;  // (vertex or -1, edge or -1, t)

// A point on the boundary loop: on loop edge (loop[i], loop[i + 1]) at fraction f in [0, 1).
struct LoopPoint {
  int i = 0;
  double f = 0;
  CutPointKey key;
  bool operator<(const LoopPoint& o) const { return i != o.i ? i < o.i : f < o.f; }
};

// Points of a cut edge closer than this (in the edge's parameter t) are one point of the cut.
constexpr double kWeldTolerance = 1e-9;

const Vec2 kCorner[5] = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1), Vec2(0, 0)};

}  // namespace

bool valid_geometry_image_size(int size) {
  for (int n = 65; n <= 1025; n = 2 * n - 1)
    if (size == n) return true;
  return false;
}

GeometryImage make_geometry_image(const Mesh& mesh, const DiskMesh& disk, const ParamResult& square,
                                  const GeometryImageOptions& options) {
  const int N = options.size;
  if (!valid_geometry_image_size(N))
    throw std::invalid_argument("geometry image: size " + std::to_string(N) + " is not 2^k + 1 in 65..1025");
  const Mesh& D = disk.mesh;
  const std::vector<Vec2>& uv = square.uv;
  if (square.shape != BoundaryShape::Square || square.corners.size() != 4 || uv.size() != D.n_vertices() ||
      square.stretch.flipped > 0)
    throw std::invalid_argument("geometry image: needs a flip-free square parameterization of the disk");

  // The loop counter-clockwise in UV, from corner 0.
  std::vector<int> loop = disk.boundary_loop;
  const int n = static_cast<int>(loop.size());
  double area = 0;
  for (int i = 0; i < n; ++i) area += cross2(uv[loop[i]], uv[loop[(i + 1) % n]]);
  if (area < 0) std::reverse(loop.begin(), loop.end());
  std::rotate(loop.begin(), std::find(loop.begin(), loop.end(), square.corners[0]), loop.end());
  int corner[5];
  for (int k = 0; k < 4; ++k)
    corner[k] = static_cast<int>(std::find(loop.begin(), loop.end(), square.corners[k]) - loop.begin());
  corner[4] = n;
  for (int k = 0; k < 4; ++k)
    if (!(corner[k] < corner[k + 1])) throw std::invalid_argument("geometry image: the corners are not in loop order");

  auto mesh_vertex = [&](int loop_index) { return disk.input_vertex[loop[loop_index % n]]; };
  auto loop_point = [&](int i, double f) {
    LoopPoint p;
    p.i = i, p.f = f;
    const int a = mesh_vertex(i), b = mesh_vertex(i + 1);
    const double t = a < b ? f : 1 - f;  // from the edge's smaller vertex
    if (f <= kWeldTolerance || t <= kWeldTolerance || t >= 1 - kWeldTolerance) {
      // At an end of the edge (up to round-off): that cut vertex, so that every copy of it welds.
      const bool at_a = f <= 0 || (a < b ? t <= 0 : t >= 1);
      p.key = {at_a ? a : b, -1, 0.0};
      if (!at_a) p.i = (i + 1) % n, p.f = 0;
    } else {
      const auto h = mesh.find_halfedge(mesh.vertex_handle(a), mesh.vertex_handle(b));
      if (!h.is_valid()) throw AlgorithmError("geometry image: a boundary edge of the disk is no mesh edge");
      p.key = {-1, mesh.edge_handle(h).idx(), t};
    }
    return p;
  };
  auto point_3d = [&](const LoopPoint& p) {
    const Vec3 a = D.point(D.vertex_handle(loop[p.i % n])), b = D.point(D.vertex_handle(loop[(p.i + 1) % n]));
    return p.f == 0 ? a : a * (1 - p.f) + b * p.f;
  };

  // Boundary samples, counter-clockwise from (0, 0): sample b is on side b / (N - 1).
  const int M = 4 * (N - 1);
  std::vector<LoopPoint> sample(M);
  for (int k = 0; k < 4; ++k) {
    const Vec2 dir = kCorner[k + 1] - kCorner[k];
    int i = corner[k];
    for (int s = 0; s < N - 1; ++s) {
      const double target = static_cast<double>(s) / (N - 1);
      auto coord = [&](int j) {
        if (j == corner[k]) return 0.0;
        if (j == corner[k + 1]) return 1.0;
        return OpenMesh::dot(uv[loop[j]] - kCorner[k], dir);
      };
      while (i + 1 < corner[k + 1] && coord(i + 1) <= target) ++i;
      const double x0 = coord(i), x1 = coord(i + 1);
      const double f = s == 0 || !(x1 > x0) ? 0.0 : std::clamp((target - x0) / (x1 - x0), 0.0, 1.0);
      sample[k * (N - 1) + s] = f >= 1 ? loop_point(i + 1, 0.0) : loop_point(i, f);
    }
  }

  // Samples that fall on one point of a cut edge up to round-off (the two sides of the cut are
  // sampled apart) get one key, so that they weld; their places along the loop follow that key.
  {
    std::map<int, std::vector<double>> sample_t;  // mesh edge -> the samples' t on it, sorted
    for (const LoopPoint& s : sample)
      if (std::get<1>(s.key) >= 0) sample_t[std::get<1>(s.key)].push_back(std::get<2>(s.key));
    for (auto& [edge, ts] : sample_t) std::sort(ts.begin(), ts.end());
    for (LoopPoint& s : sample) {
      const auto [vertex, edge, t] = s.key;
      if (edge < 0) continue;
      const std::vector<double>& ts = sample_t[edge];
      // The first t of the run of values, each within the tolerance of the one before, that holds t.
      auto it = std::lower_bound(ts.begin(), ts.end(), t);
      while (it != ts.begin() && *it - *(it - 1) <= kWeldTolerance) --it;
      if (*it == t) continue;
      s.key = {-1, edge, *it};
      s.f = mesh_vertex(s.i) < mesh_vertex(s.i + 1) ? *it : 1 - *it;
    }
  }

  // Every point of the cut on the loop: the samples, their places on the other side of the cut,
  // and the loop vertices.
  std::map<int, std::vector<int>> loop_edges_of;  // mesh edge -> loop edge indices
  for (int i = 0; i < n; ++i) {
    const auto h = mesh.find_halfedge(mesh.vertex_handle(mesh_vertex(i)), mesh.vertex_handle(mesh_vertex(i + 1)));
    if (!h.is_valid()) throw AlgorithmError("geometry image: a boundary edge of the disk is no mesh edge");
    loop_edges_of[mesh.edge_handle(h).idx()].push_back(i);
  }
  std::vector<LoopPoint> points(sample.begin(), sample.end());
  for (int i = 0; i < n; ++i) points.push_back(loop_point(i, 0.0));
  for (const LoopPoint& s : sample) {
    const auto [vertex, edge, t] = s.key;
    if (edge < 0) continue;
    for (int j : loop_edges_of[edge]) {
      if (j == s.i) continue;
      LoopPoint m = s;
      m.i = j;
      m.f = mesh_vertex(j) < mesh_vertex(j + 1) ? t : 1 - t;
      points.push_back(m);
    }
  }
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end(),
                           [](const LoopPoint& a, const LoopPoint& b) { return a.i == b.i && a.f == b.f; }),
               points.end());

  GeometryImage gi;
  gi.size = N;
  gi.position.resize(static_cast<std::size_t>(N) * N);
  gi.sample_face.assign(static_cast<std::size_t>(N) * N, -1);
  // Remesh vertices: interior samples first, then the cut points by key.
  std::vector<int> grid_vertex(static_cast<std::size_t>(N) * N, -1);
  std::vector<Vec3> vertex_point;
  // Each side's outward offset of the boundary as a function of the side coordinate (piecewise
  // linear through the loop vertices), and the blend that stretches the square onto the map's
  // domain: q(x, y) = (x, y) + (1 - y) B0(x) n0 + x B1(y) n1 + y B2(1 - x) n2 + (1 - x) B3(1 - y) n3,
  // n_k the outward normals. On a side it is that side's boundary point (the other offsets vanish
  // at the corners), so the regions of lifted arcs are sampled too; with straight sides q is the
  // identity.
  std::vector<std::vector<std::pair<double, double>>> offset(4);
  for (int k = 0; k < 4; ++k) {
    const Vec2 dir = kCorner[k + 1] - kCorner[k], outward(dir[1], -dir[0]);
    for (int i = corner[k]; i <= corner[k + 1]; ++i) {
      const Vec2 p = uv[loop[i % n]];
      const double s = i == corner[k] ? 0.0 : i == corner[k + 1] ? 1.0 : OpenMesh::dot(p - kCorner[k], dir);
      const double o = i == corner[k] || i == corner[k + 1] ? 0.0 : OpenMesh::dot(p - kCorner[k], outward);
      offset[k].push_back({s, o});
    }
  }
  auto bulge = [&](int k, double s) {
    const auto& o = offset[k];
    auto it = std::upper_bound(o.begin(), o.end(), std::pair{s, std::numeric_limits<double>::infinity()});
    if (it == o.begin()) return o.front().second;
    if (it == o.end()) return o.back().second;
    const auto& [s1, o1] = *it;
    const auto& [s0, o0] = *(it - 1);
    return s1 > s0 ? o0 + (o1 - o0) * (s - s0) / (s1 - s0) : o0;
  };
  auto domain_point = [&](double x, double y) {
    return Vec2(x, y) + Vec2(0, -1) * ((1 - y) * bulge(0, x)) + Vec2(1, 0) * (x * bulge(1, y)) +
           Vec2(0, 1) * (y * bulge(2, 1 - x)) + Vec2(-1, 0) * ((1 - x) * bulge(3, 1 - y));
  };
  const UvLocator locator(D, uv);
  for (int j = 1; j < N - 1; ++j)
    for (int i = 1; i < N - 1; ++i) {
      const Vec2 p = domain_point(static_cast<double>(i) / (N - 1), static_cast<double>(j) / (N - 1));
      bool snapped = false;
      const auto [f, l] = locator.locate(p, &snapped);
      gi.snapped_samples += snapped ? 1 : 0;
      const auto c = locator.corners(f);
      Vec3 q(0, 0, 0);
      for (int k = 0; k < 3; ++k) q += D.point(D.vertex_handle(c[k])) * l[k];
      gi.position[static_cast<std::size_t>(j) * N + i] = q;
      gi.sample_face[static_cast<std::size_t>(j) * N + i] = f;
      grid_vertex[static_cast<std::size_t>(j) * N + i] = static_cast<int>(vertex_point.size());
      vertex_point.push_back(q);
    }
  std::map<CutPointKey, int> cut_vertex;
  auto weld = [&](const LoopPoint& p) {
    const auto [it, fresh] = cut_vertex.try_emplace(p.key, static_cast<int>(vertex_point.size()));
    if (fresh) vertex_point.push_back(point_3d(p));
    return it->second;
  };
  auto boundary_grid_index = [&](int b) {
    const int k = b / (N - 1), s = b % (N - 1);
    const int i = k == 0 ? s : k == 1 ? N - 1 : k == 2 ? N - 1 - s : 0;
    const int j = k == 0 ? 0 : k == 1 ? s : k == 2 ? N - 1 : N - 1 - s;
    return static_cast<std::size_t>(j) * N + i;
  };
  std::vector<int> boundary_of_grid(static_cast<std::size_t>(N) * N, -1);
  for (int b = 0; b < M; ++b) {
    const std::size_t gi_index = boundary_grid_index(b);
    boundary_of_grid[gi_index] = b;
    grid_vertex[gi_index] = weld(sample[b]);
    gi.position[gi_index] = vertex_point[grid_vertex[gi_index]];
  }
  for (const LoopPoint& p : points) weld(p);
  gi.stitched_points = static_cast<int>(cut_vertex.size());

  // The cut points strictly between boundary samples b and b + 1, in loop order.
  auto between = [&](int b) {
    const LoopPoint& a = sample[b];
    const LoopPoint& z = sample[(b + 1) % M];
    std::vector<int> out;
    auto it = std::upper_bound(points.begin(), points.end(), a);
    const bool wraps = b + 1 == M;
    for (;; ++it) {
      if (it == points.end()) {
        if (!wraps) break;
        it = points.begin();
        for (; it != points.end() && *it < z; ++it) out.push_back(weld(*it));
        break;
      }
      if (!wraps && !(*it < z)) break;
      out.push_back(weld(*it));
    }
    return out;
  };

  // The fan from grid vertex c over the boundary from sample `from` to sample `to` (counter-
  // clockwise, one or more grid edges), split at the cut points it spans. Where the boundary
  // comes back to a point it has passed, the part in between is dropped from the fan: a fold of
  // the cut round the tip of a branch (x, y, x: no area), or a whole hole of the input smaller
  // than the sample spacing (x, hole boundary, x; the hole closes to the point x). Their points
  // are left to the faces of other grid edges, or unused. A corner cell fans over both its
  // boundary edges at once, since a branch tip at the square's corner folds across them.
  std::vector<std::array<int, 3>> faces;
  std::vector<std::size_t> face_sample;  // per face: an interior grid sample of its cell
  auto fan = [&](int from, int to, std::size_t c) {
    std::vector<int> chain{grid_vertex[boundary_grid_index(from)]};
    for (int b = from; b != to; b = (b + 1) % M) {
      std::vector<int> spanned = between(b);
      spanned.push_back(grid_vertex[boundary_grid_index((b + 1) % M)]);
      for (int p : spanned) {
        const auto seen = std::find(chain.begin(), chain.end(), p);
        if (seen != chain.end())
          chain.erase(seen + 1, chain.end());
        else
          chain.push_back(p);
      }
    }
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
      faces.push_back({chain[k], chain[k + 1], grid_vertex[c]});
      face_sample.push_back(c);
    }
  };
  // The fans of the cells, as (first sample, last sample, centre); run after the cells, so that the
  // fans of neighbouring cells round one centre become one fan (a fold of the cut may span them).
  struct FanSpan {
    int from, to;
    std::size_t centre;
  };
  std::vector<FanSpan> fans;
  auto triangle = [&](std::size_t a, std::size_t b, std::size_t c) {
    for (auto [x, y, z] : {std::array{a, b, c}, std::array{b, c, a}, std::array{c, a, b}}) {
      const int bx = boundary_of_grid[x], by = boundary_of_grid[y];
      if (bx >= 0 && by >= 0 && by == (bx + 1) % M) return fans.push_back({bx, by, z});
    }
    faces.push_back({grid_vertex[a], grid_vertex[b], grid_vertex[c]});
    face_sample.push_back(boundary_of_grid[a] < 0 ? a : boundary_of_grid[b] < 0 ? b : c);
  };
  for (int j = 0; j < N - 1; ++j)
    for (int i = 0; i < N - 1; ++i) {
      const std::size_t p00 = static_cast<std::size_t>(j) * N + i, p10 = p00 + 1, p01 = p00 + N, p11 = p01 + 1;
      const bool left = i == 0, right = i == N - 2, bottom = j == 0, top = j == N - 2;
      const int corner_sample = bottom && left    ? 0
                                : bottom && right ? N - 1
                                : top && right    ? 2 * (N - 1)
                                : top && left     ? 3 * (N - 1)
                                                  : -1;
      if (corner_sample >= 0) {
        // The cell's one interior grid vertex fans over the two boundary edges at the corner.
        const std::size_t inner = bottom && left ? p11 : bottom && right ? p01 : top && right ? p00 : p10;
        fans.push_back({(corner_sample + M - 1) % M, (corner_sample + 1) % M, inner});
      } else if (left || right || bottom || top ||
                 (gi.position[p00] - gi.position[p11]).sqrnorm() <= (gi.position[p10] - gi.position[p01]).sqrnorm()) {
        triangle(p00, p10, p11);
        triangle(p00, p11, p01);
      } else {  // an interior cell is split along its shorter diagonal in 3D
        triangle(p00, p10, p01);
        triangle(p10, p11, p01);
      }
    }
  // Every boundary edge is in one span; join the spans that follow one another round one centre.
  std::sort(fans.begin(), fans.end(), [](const FanSpan& x, const FanSpan& y) { return x.from < y.from; });
  std::vector<FanSpan> joined;
  for (const FanSpan& s : fans)
    if (!joined.empty() && joined.back().to == s.from && joined.back().centre == s.centre)
      joined.back().to = s.to;
    else
      joined.push_back(s);
  if (joined.size() > 1 && joined.back().to == joined.front().from && joined.back().centre == joined.front().centre) {
    joined.front().from = joined.back().from;
    joined.pop_back();
  }
  for (const FanSpan& s : joined) fan(s.from, s.to, s.centre);

  // Only the points some face uses (a dropped fold leaves its tip unused), in their order.
  auto degenerate = [](const std::array<int, 3>& f) { return f[0] == f[1] || f[1] == f[2] || f[0] == f[2]; };
  std::vector<int> used(vertex_point.size(), -1);
  for (const auto& f : faces)
    if (!degenerate(f))  // two samples welded onto one cut point
      for (int v : f) used[v] = 0;
  for (std::size_t v = 0; v < vertex_point.size(); ++v)
    if (used[v] == 0) {
      used[v] = static_cast<int>(gi.remesh.n_vertices());
      gi.remesh.add_vertex(vertex_point[v]);
    }
  for (std::size_t k = 0; k < faces.size(); ++k) {
    const auto& f = faces[k];
    if (degenerate(f)) continue;
    gi.face_sample.push_back(static_cast<int>(face_sample[k]));
    const auto fh = gi.remesh.add_face(gi.remesh.vertex_handle(used[f[0]]), gi.remesh.vertex_handle(used[f[1]]),
                                       gi.remesh.vertex_handle(used[f[2]]));
    if (!fh.is_valid()) throw AlgorithmError("geometry image: the stitched remesh is not a manifold surface");
  }
  gi.box_min = gi.box_max = gi.position[0];
  for (const Vec3& p : gi.position) gi.box_min.minimize(p), gi.box_max.maximize(p);
  return gi;
}

}  // namespace hcut
