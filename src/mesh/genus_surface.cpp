#include "mesh/genus_surface.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "mesh/errors.h"
#include "mesh/polygon_soup.h"
#include "mesh/topology.h"

namespace hcut {
namespace {

// The implicit function: negative inside, ~ signed distance near the surface.
class ChainOfRings {
 public:
  ChainOfRings(int genus, double tube, double blend) : genus_(genus), tube_(tube), blend_(blend) {}

  double operator()(const Vec3& p) const {
    if (genus_ == 0) return p.norm() - 1.0;
    double f = 0;
    for (int k = 0; k < genus_; ++k) {
      const double dx = p[0] - 2.0 * k;
      const double d = std::hypot(std::hypot(dx, p[1]) - 1.0, p[2]);
      f = k == 0 ? d : smooth_min(f, d);
    }
    return f - tube_;
  }

  Vec3 gradient(const Vec3& p, double step) const {
    Vec3 g;
    for (int c = 0; c < 3; ++c) {
      Vec3 a = p, b = p;
      a[c] += step, b[c] -= step;
      g[c] = ((*this)(a) - (*this)(b)) / (2 * step);
    }
    return g;
  }

  // Bounding box of the solid, with a margin.
  void bounds(double margin, Vec3& lo, Vec3& hi) const {
    if (genus_ == 0) {
      lo = Vec3(-1 - margin, -1 - margin, -1 - margin), hi = -lo;
      return;
    }
    const double out = 1.0 + tube_ + margin;
    lo = Vec3(-out, -out, -tube_ - margin);
    hi = Vec3(2.0 * (genus_ - 1) + out, out, tube_ + margin);
  }

 private:
  // Polynomial smooth minimum (C1): equals min(a, b) when |a - b| >= blend.
  double smooth_min(double a, double b) const {
    const double h = std::max(blend_ - std::abs(a - b), 0.0) / blend_;
    return std::min(a, b) - h * h * blend_ * 0.25;
  }
  int genus_;
  double tube_, blend_;
};

double corner_angle(const Vec3& o, const Vec3& a, const Vec3& b) {
  const Vec3 u = a - o, v = b - o;
  return std::atan2(OpenMesh::cross(u, v).norm(), OpenMesh::dot(u, v));
}

// Marching tetrahedra on the grid lo + h*(i, j, k). Inside: f < 0.
PolygonSoup marching_tetrahedra(const ChainOfRings& f, const Vec3& lo, double h, int nx, int ny, int nz) {
  const int sx = nx + 1, sy = ny + 1, sz = nz + 1;
  auto gid = [&](int i, int j, int k) { return (static_cast<int64_t>(k) * sy + j) * sx + i; };
  std::vector<double> value(static_cast<size_t>(sx) * sy * sz);
  for (int k = 0; k < sz; ++k)
    for (int j = 0; j < sy; ++j)
      for (int i = 0; i < sx; ++i) {
        double v = f(lo + h * Vec3(i, j, k));
        if (v == 0) v = 1e-300;  // no grid point exactly on the surface: every crossing is proper
        value[gid(i, j, k)] = v;
      }
  PolygonSoup soup;
  std::unordered_map<uint64_t, int> edge_vertex;
  auto point_of = [&](int64_t g) {
    const int i = static_cast<int>(g % sx), j = static_cast<int>((g / sx) % sy),
              k = static_cast<int>(g / (int64_t(sx) * sy));
    return lo + h * Vec3(i, j, k);
  };
  auto crossing = [&](int64_t a, int64_t b) {
    if (a > b) std::swap(a, b);
    const uint64_t key = static_cast<uint64_t>(a) << 32 | static_cast<uint64_t>(b);
    auto [it, added] = edge_vertex.try_emplace(key, static_cast<int>(soup.points.size()));
    if (added) {
      const double fa = value[a], fb = value[b];
      // Kept off the grid points so that no two crossings coincide (no zero-area triangles).
      const double t = std::clamp(fa / (fa - fb), 0.01, 0.99);
      soup.points.push_back(point_of(a) * (1 - t) + point_of(b) * t);
    }
    return it->second;
  };
  // Orients triangle (a, b, c) so its normal points from inside to outside.
  auto emit = [&](int a, int b, int c, const Vec3& outward) {
    const Vec3 n = OpenMesh::cross(soup.points[b] - soup.points[a], soup.points[c] - soup.points[a]);
    if (OpenMesh::dot(n, outward) < 0) std::swap(b, c);
    soup.faces.push_back({a, b, c});
  };
  static const int kPerm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (const auto& perm : kPerm) {
          std::array<int, 3> c{i, j, k};
          std::array<int64_t, 4> t;
          t[0] = gid(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[perm[s]];
            t[s + 1] = gid(c[0], c[1], c[2]);
          }
          std::array<int64_t, 4> in, out;
          int n_in = 0, n_out = 0;
          for (int64_t g : t) (value[g] < 0 ? in[n_in++] : out[n_out++]) = g;
          if (n_in == 0 || n_out == 0) continue;
          Vec3 cin(0, 0, 0), cout(0, 0, 0);
          for (int s = 0; s < n_in; ++s) cin += point_of(in[s]);
          for (int s = 0; s < n_out; ++s) cout += point_of(out[s]);
          const Vec3 outward = cout / n_out - cin / n_in;
          if (n_in == 1 || n_out == 1) {
            const bool one_in = n_in == 1;
            const int64_t apex = one_in ? in[0] : out[0];
            const auto& others = one_in ? out : in;
            emit(crossing(apex, others[0]), crossing(apex, others[1]), crossing(apex, others[2]), outward);
          } else {
            // Quad: crossings on a-c, a-d, b-d, b-c (a, b inside; c, d outside) form a cycle.
            const int ac = crossing(in[0], out[0]), ad = crossing(in[0], out[1]);
            const int bd = crossing(in[1], out[1]), bc = crossing(in[1], out[0]);
            emit(ac, ad, bd, outward);
            emit(ac, bd, bc, outward);
          }
        }
  return soup;
}

// Delaunay flips between nearly coplanar faces; returns the number of flips.
int improve_by_flips(Mesh& mesh) {
  int flips = 0;
  for (auto e : mesh.edges()) {
    if (!mesh.is_flip_ok(e)) continue;
    const auto h = mesh.halfedge_handle(e, 0), g = mesh.halfedge_handle(e, 1);
    const auto v0 = mesh.to_vertex_handle(h), v1 = mesh.to_vertex_handle(g);
    if (mesh.valence(v0) <= 4 || mesh.valence(v1) <= 4) continue;  // keep valence >= 4
    const auto a0 = mesh.to_vertex_handle(mesh.next_halfedge_handle(h));
    const auto a1 = mesh.to_vertex_handle(mesh.next_halfedge_handle(g));
    const Vec3 p0 = mesh.point(v0), p1 = mesh.point(v1), q0 = mesh.point(a0), q1 = mesh.point(a1);
    if (corner_angle(q0, p0, p1) + corner_angle(q1, p0, p1) <= std::numbers::pi + 1e-9) continue;  // already Delaunay
    // Old faces (v1, v0, a0), (v0, v1, a1); new ones (a0, v1, a1), (v0, a0, a1).
    const Vec3 n_h = OpenMesh::cross(p0 - p1, q0 - p1).normalized();
    const Vec3 n_g = OpenMesh::cross(p1 - p0, q1 - p0).normalized();
    if (OpenMesh::dot(n_h, n_g) < 0.94) continue;  // more than ~20 degrees apart: keep the shape
    const Vec3 n_a = OpenMesh::cross(p1 - q0, q1 - q0).normalized();
    const Vec3 n_b = OpenMesh::cross(q0 - p0, q1 - p0).normalized();
    const Vec3 n_old = (n_h + n_g).normalized();
    if (OpenMesh::dot(n_a, n_old) < 0.9 || OpenMesh::dot(n_b, n_old) < 0.9) continue;
    mesh.flip(e);
    ++flips;
  }
  return flips;
}

// One round of tangential smoothing (Jacobi: order independent) and projection onto f = 0.
void smooth_and_project(Mesh& mesh, const ChainOfRings& f, double step) {
  std::vector<Vec3> next(mesh.n_vertices());
  for (auto v : mesh.vertices()) {
    const Vec3 p = mesh.point(v);
    // Area-weighted centroid of the incident triangles' centroids: tends to equalize triangle areas.
    Vec3 c(0, 0, 0);
    double w = 0;
    for (auto fh : mesh.vf_range(v)) {
      Vec3 q[3];
      int k = 0;
      for (auto u : mesh.fv_range(fh)) q[k++] = mesh.point(u);
      const double area = OpenMesh::cross(q[1] - q[0], q[2] - q[0]).norm() * 0.5;
      c += area * (q[0] + q[1] + q[2]) / 3.0;
      w += area;
    }
    if (!(w > 0)) {
      c = Vec3(0, 0, 0);
      int n = 0;
      for (auto u : mesh.vv_range(v)) c += mesh.point(u), ++n;
      c /= n;
    } else {
      c /= w;
    }
    Vec3 n = f.gradient(p, step);
    const double len = n.norm();
    Vec3 d = c - p;
    if (len > 0) n /= len, d -= n * OpenMesh::dot(d, n);
    Vec3 q = p + 0.8 * d;
    for (int it = 0; it < 3; ++it) {
      const Vec3 g = f.gradient(q, step);
      const double gg = g.sqrnorm();
      if (!(gg > 0)) break;
      q -= g * (f(q) / gg);
    }
    next[v.idx()] = q;
  }
  for (auto v : mesh.vertices()) mesh.set_point(v, next[v.idx()]);
}

}  // namespace

double min_triangle_angle_deg(const Mesh& mesh, double* mean_min_angle_deg) {
  double smallest = 180, sum = 0;
  for (auto fh : mesh.faces()) {
    Vec3 q[3];
    int k = 0;
    for (auto u : mesh.fv_range(fh)) q[k++] = mesh.point(u);
    const double a =
        std::min({corner_angle(q[0], q[1], q[2]), corner_angle(q[1], q[2], q[0]), corner_angle(q[2], q[0], q[1])}) *
        180.0 / std::numbers::pi;
    smallest = std::min(smallest, a);
    sum += a;
  }
  if (mean_min_angle_deg) *mean_min_angle_deg = mesh.n_faces() ? sum / mesh.n_faces() : 0;
  return mesh.n_faces() ? smallest : 0;
}

GenusSurfaceResult make_genus_surface(const GenusSurfaceOptions& o) {
  if (o.genus < 0 || o.genus > GenusSurfaceOptions::kMaxGenus)
    throw std::invalid_argument("genus must be in 0.." + std::to_string(GenusSurfaceOptions::kMaxGenus));
  if (o.resolution < 6 || o.resolution > 2000) throw std::invalid_argument("resolution must be in 6..2000");
  if (!(o.tube_radius > 0.1 && o.tube_radius <= 0.6)) throw std::invalid_argument("tube radius must be in (0.1, 0.6]");
  if (!(o.blend > 0 && o.blend <= 0.5)) throw std::invalid_argument("blend must be in (0, 0.5]");
  if (o.improvement_rounds < 0) throw std::invalid_argument("improvement rounds must be >= 0");

  const ChainOfRings f(o.genus, o.tube_radius, o.blend);
  const double h = (o.genus == 0 ? 2.0 : 2.0 * (1.0 + o.tube_radius)) / o.resolution;
  Vec3 lo, hi;
  f.bounds(2.5 * h + 0.25 * o.blend, lo, hi);  // the smooth union bulges by up to blend/4
  if (o.seed != 0) {
    std::mt19937_64 rng(o.seed);
    for (int c = 0; c < 3; ++c) lo[c] -= h * static_cast<double>(rng() >> 11) / 9007199254740992.0;
  }
  const int nx = static_cast<int>(std::ceil((hi[0] - lo[0]) / h));
  const int ny = static_cast<int>(std::ceil((hi[1] - lo[1]) / h));
  const int nz = static_cast<int>(std::ceil((hi[2] - lo[2]) / h));
  const PolygonSoup soup = marching_tetrahedra(f, lo, h, nx, ny, nz);

  GenusSurfaceResult result;
  LoadReport report;
  result.mesh = mesh_from_soup(soup, "genus surface", &report);
  result.raw_faces = static_cast<int>(result.mesh.n_faces());
  const double step = 1e-3 * h;
  for (int round = 0; round < o.improvement_rounds; ++round) {
    result.flips += improve_by_flips(result.mesh);
    smooth_and_project(result.mesh, f, step);
  }
  if (o.improvement_rounds > 0) result.flips += improve_by_flips(result.mesh);
  for (auto v : result.mesh.vertices())
    result.max_level_error = std::max(result.max_level_error, std::abs(f(result.mesh.point(v))));
  result.min_angle_deg = min_triangle_angle_deg(result.mesh, &result.mean_min_angle_deg);

  const Topology t = compute_topology(result.mesh);
  if (t.components != 1 || t.boundary_loops != 0 || t.genus != o.genus)
    throw AlgorithmError("genus surface: expected one closed component of genus " + std::to_string(o.genus) + ", got " +
                         std::to_string(t.components) + " components, " + std::to_string(t.boundary_loops) +
                         " boundary loops, genus " + std::to_string(t.genus) + " (resolution too low?)");
  return result;
}

}  // namespace hcut
