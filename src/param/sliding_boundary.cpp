#include "param/sliding_boundary.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "mesh/errors.h"
#include "param/boundary_map.h"
#include "param/detail/stretch_descent.h"
#include "param/detail/stretch_reweighting.h"
#include "param/mean_value_weights.h"
#include "param/stretch.h"
#include "param/stretch_minimizing.h"

namespace hcut {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const Vec2 kCorner[5] = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1), Vec2(0, 0)};

// Yoshizawa's update w_ij <- w_ij / sigma(v_j)^eta, each row rescaled to sum 1 (a row whose sum
// under- or overflows keeps its weights), as in stretch_minimizing.cpp.
// How each boundary vertex may move. Square: side k runs from corner k to corner k + 1; the
// corners are fixed, a vertex on its side's line slides along it, a vertex on a lifted arc (off
// the line, outside the square) moves freely on the outer side of its side's line, between its
// two boundary neighbours in the side's coordinate (the boundary stays a simple polygon). Circle:
// all but the start vertex slide round the circle.
struct SlidingSet {
  std::vector<char> frozen;  // per loop index
  std::vector<char> lifted;  // square: per loop index, on a lifted arc
  std::vector<int> side;     // square: per loop index, 0..3 (corners: the side they start)
};

SlidingSet sliding_set(const BoundaryMap& map) {
  const int n = static_cast<int>(map.loop.size());
  SlidingSet s;
  s.frozen.assign(n, 0);
  s.lifted.assign(n, 0);
  s.side.assign(n, 0);
  if (map.shape == BoundaryShape::Circle) {
    s.frozen[0] = 1;
    return s;
  }
  int corner[5];
  for (int k = 0; k < 4; ++k)
    corner[k] = static_cast<int>(std::find(map.loop.begin(), map.loop.end(), map.corners[k]) - map.loop.begin());
  corner[4] = n;
  for (int k = 0; k < 4; ++k) {
    const int fixed_axis = k % 2 == 0 ? 1 : 0;  // bottom/top keep v, right/left keep u
    s.frozen[corner[k]] = 1;
    for (int i = corner[k]; i < corner[k + 1]; ++i) {
      s.side[i] = k;
      if (i != corner[k] && std::abs(map.position[i][fixed_axis] - kCorner[k][fixed_axis]) > 1e-12) s.lifted[i] = 1;
    }
  }
  return s;
}

// The faces around each vertex v, as what L2(T)^2 A3D(T) needs with v's UV p as the only unknown:
// with e_a, e_b the 3D edges from v to the face's other corners a, b (in face order),
//   L2(T)^2 A3D(T) = A3D / (8 A^2) * (|e_a|^2 (α² + α'²) + 2 e_a.e_b (αβ + α'β') + |e_b|^2 (β² + β'²))
// where A is the UV area of (p, uv_a, uv_b), α = t_b - t_p, β = t_p - t_a, α' = s_p - s_b,
// β' = s_a - s_p (Sander's formula of stretch.h with q_v as the origin). A face degenerate in 3D
// has weight 0, as in stretch.h.
struct StarFace {
  int a, b;
  double gaa, gab, gbb;  // |e_a|^2, e_a.e_b, |e_b|^2
  double area3d;         // 0 when degenerate
};

struct Stars {
  std::vector<int> begin;  // per vertex, into faces; begin[v + 1] ends it
  std::vector<StarFace> faces;
};

Stars build_stars(const Mesh& disk) {
  Stars st;
  st.begin.push_back(0);
  for (auto v : disk.vertices()) {
    const Vec3 q = disk.point(v);
    for (auto h : disk.voh_range(v)) {
      if (disk.is_boundary(h)) continue;
      const auto h1 = disk.next_halfedge_handle(h);
      const int a = disk.to_vertex_handle(h).idx(), b = disk.to_vertex_handle(h1).idx();
      const Vec3 ea = disk.point(disk.vertex_handle(a)) - q, eb = disk.point(disk.vertex_handle(b)) - q;
      const TriangleStretch t = triangle_stretch(q, q + ea, q + eb, Vec2(0, 0), Vec2(1, 0), Vec2(0, 1));
      st.faces.push_back({a, b, ea.sqrnorm(), OpenMesh::dot(ea, eb), eb.sqrnorm(), t.degenerate3d ? 0.0 : t.area3d});
    }
    st.begin.push_back(static_cast<int>(st.faces.size()));
  }
  return st;
}

// Sum of L2(T)^2 A3D(T) over the faces around v with v at p (+inf with a flip): the part of the
// mesh L2 that v's position changes.
double local_energy(const Stars& st, const std::vector<Vec2>& uv, int v, const Vec2& p) {
  double e = 0;
  for (int k = st.begin[v]; k < st.begin[v + 1]; ++k) {
    const StarFace& f = st.faces[k];
    const Vec2 &pa = uv[f.a], &pb = uv[f.b];
    const double A = 0.5 * ((pa[0] - p[0]) * (pb[1] - p[1]) - (pb[0] - p[0]) * (pa[1] - p[1]));
    if (!(A > 0)) return kInf;
    const double al = pb[1] - p[1], be = p[1] - pa[1], al2 = p[0] - pb[0], be2 = pa[0] - p[0];
    e += f.area3d / (8 * A * A) *
         (f.gaa * (al * al + al2 * al2) + 2 * f.gab * (al * be + al2 * be2) + f.gbb * (be * be + be2 * be2));
  }
  return e;
}

// Golden-section search for the least f on [a, b]; returns t and f(t) (f may be +inf past a flip).
template <class F>
std::pair<double, double> golden_search(F f, double a, double b, int steps) {
  constexpr double kGolden = 0.6180339887498949;
  double x1 = b - kGolden * (b - a), x2 = a + kGolden * (b - a);
  double f1 = f(x1), f2 = f(x2);
  for (int k = 0; k < steps; ++k) {
    if (f1 < f2) {
      b = x2, x2 = x1, f2 = f1;
      x1 = b - kGolden * (b - a), f1 = f(x1);
    } else {
      a = x1, x1 = x2, f1 = f2;
      x2 = a + kGolden * (b - a), f2 = f(x2);
    }
  }
  return f1 < f2 ? std::pair{x1, f1} : std::pair{x2, f2};
}

constexpr int kSearchSteps = 12;
constexpr double kMinGain =
    1e-6;  // a move must lower its local energy by this fraction  // golden-section steps per move (the bracket shrinks 300-fold)

double signed_area(const Vec2& p, const Vec2& a, const Vec2& b) {
  return 0.5 * ((a[0] - p[0]) * (b[1] - p[1]) - (a[1] - p[1]) * (b[0] - p[0]));
}

// Moves boundary loop vertex i along its side (or round the circle) to the place of least
// `objective` between 0.9 of the way to each boundary neighbour (so the order is kept).
template <class Objective>
bool slide_boundary_vertex(const BoundaryMap& map, const SlidingSet& s, int i, std::vector<Vec2>& uv,
                           Objective objective) {
  const int n = static_cast<int>(map.loop.size());
  const bool circle = map.shape == BoundaryShape::Circle;
  const int v = map.loop[i];
  const Vec2 p0 = uv[v], prev = uv[map.loop[(i + n - 1) % n]], next = uv[map.loop[(i + 1) % n]];
  Vec2 dir(0, 0);
  double lo, hi, angle0 = 0;
  if (circle) {
    auto angle_between = [](const Vec2& a, const Vec2& b) {
      return std::atan2(a[0] * b[1] - a[1] * b[0], a[0] * b[0] + a[1] * b[1]);
    };
    angle0 = std::atan2(p0[1], p0[0]);
    lo = -0.9 * angle_between(prev, p0);
    hi = 0.9 * angle_between(p0, next);
  } else {
    dir = kCorner[s.side[i] + 1] - kCorner[s.side[i]];
    lo = -0.9 * OpenMesh::dot(p0 - prev, dir);
    hi = 0.9 * OpenMesh::dot(next - p0, dir);
  }
  if (!(lo < 0 && hi > 0)) return false;
  const int fixed_axis = s.side[i] % 2 == 0 ? 1 : 0;
  auto at = [&](double t) {
    if (circle) return Vec2(std::cos(angle0 + t), std::sin(angle0 + t));
    Vec2 p = p0 + dir * t;
    p[fixed_axis] = p0[fixed_axis];  // exactly on the side
    return p;
  };
  const double e0 = objective(p0);
  const auto [t, e] = golden_search([&](double x) { return objective(at(x)); }, lo, hi, kSearchSteps);
  if (!(e < e0 * (1 - kMinGain))) return false;
  uv[v] = at(t);
  return true;
}

// Moves vertex v down the gradient of `objective` (forward differences) to the place of least
// objective before 0.9 of the first flip, at most a ring's size away (+inf where not allowed).
template <class Objective>
bool move_vertex_freely(const Mesh& disk, int v, std::vector<Vec2>& uv, Objective objective) {
  const Vec2 p0 = uv[v];
  const double e0 = objective(p0);
  if (!std::isfinite(e0) || !(e0 > 0)) return false;
  double ring = 0;
  const auto vh = disk.vertex_handle(v);
  for (auto w : disk.vv_range(vh)) ring = std::max(ring, (uv[w.idx()] - p0).norm());
  if (!(ring > 0)) return false;
  const double h = 1e-4 * ring;
  auto E = [&](const Vec2& p) { return objective(p); };
  Vec2 g((E(p0 + Vec2(h, 0)) - e0) / h, (E(p0 + Vec2(0, h)) - e0) / h);
  if (!std::isfinite(g[0]) || !std::isfinite(g[1]) || !(g.norm() > 0)) return false;
  const Vec2 d = -g / g.norm();
  // Largest step before a face around v reaches zero area (its area is linear in the step).
  double tmax = ring;
  for (auto he : disk.voh_range(vh)) {
    if (disk.is_boundary(he)) continue;
    const int a = disk.to_vertex_handle(he).idx();
    const int b = disk.to_vertex_handle(disk.next_halfedge_handle(he)).idx();
    const double A0 = signed_area(p0, uv[a], uv[b]), A1 = signed_area(p0 + d, uv[a], uv[b]);
    if (A1 < A0) tmax = std::min(tmax, A0 / (A0 - A1));
  }
  if (!(tmax > 0)) return false;
  const auto [t, e] = golden_search([&](double x) { return E(p0 + d * x); }, 0.0, 0.9 * tmax, kSearchSteps);
  if (!(e < e0 * (1 - kMinGain))) return false;
  uv[v] = p0 + d * t;
  return true;
}

// Gauss-Seidel sweeps of the moves above over every vertex, in index order, until a sweep lowers
// the mesh L2 by less than a relative 1e-4 or max_sweeps were run; each move must lower the
// normalized mesh L2 (E * S below), and a sweep that does not lower it after all (rounding) is
// undone. Returns the sweeps kept.
int polish(const Mesh& disk, const BoundaryMap& map, const SlidingSet& s, std::vector<Vec2>& uv, int max_sweeps,
           const Progress& progress) {
  const Stars stars = build_stars(disk);
  std::vector<int> loop_index(disk.n_vertices(), -1);
  const int n = static_cast<int>(map.loop.size());
  for (int i = 0; i < n; ++i) loop_index[map.loop[i]] = i;
  // A lifted vertex stays outside its side, strictly between its loop neighbours along it.
  auto off_side = [&](int i, const Vec2& p) {
    const int k = s.side[i];
    const Vec2 dir = kCorner[k + 1] - kCorner[k], outward(dir[1], -dir[0]);
    const double x = OpenMesh::dot(p - kCorner[k], dir);
    return OpenMesh::dot(p - kCorner[k], outward) > 0 &&
           x > OpenMesh::dot(uv[map.loop[(i + n - 1) % n]] - kCorner[k], dir) &&
           x < OpenMesh::dot(uv[map.loop[(i + 1) % n]] - kCorner[k], dir);
  };
  // The normalized mesh L2 squared is proportional to E * S, E = sum L2(T)^2 A3D(T) (not
  // normalized), S = sum A2D. Moving an interior vertex, or one along a straight side, keeps S;
  // moving a lifted or a circle vertex changes S by the change of its faces' areas.
  auto star_area = [&](int v, const Vec2& p) {
    double a = 0;
    for (int k = stars.begin[v]; k < stars.begin[v + 1]; ++k)
      a += signed_area(p, uv[stars.faces[k].a], uv[stars.faces[k].b]);
    return a;
  };
  double total_e = 0, total_a = 0;
  for (auto v : disk.vertices()) {
    total_e += local_energy(stars, uv, v.idx(), uv[v.idx()]) / 3;  // each face is in three stars
    total_a += star_area(v.idx(), uv[v.idx()]) / 3;
  }
  const bool circle = map.shape == BoundaryShape::Circle;
  // Moves vertex v with `move`, by the objective above; updates the totals.
  auto move_by = [&](int v, bool area_changes, const auto& allowed, const auto& move) {
    const Vec2 p0 = uv[v];
    const double e0 = local_energy(stars, uv, v, p0), a0 = star_area(v, p0);
    auto objective = [&](const Vec2& p) {
      if (!allowed(p)) return kInf;
      const double e = local_energy(stars, uv, v, p);
      if (!std::isfinite(e) || !area_changes) return e;
      return (total_e - e0 + e) * (total_a - a0 + star_area(v, p));
    };
    if (!move(objective)) return false;
    total_e += local_energy(stars, uv, v, uv[v]) - e0;
    total_a += star_area(v, uv[v]) - a0;
    return true;
  };
  auto anywhere = [](const Vec2&) { return true; };
  double l2 = compute_stretch(disk, uv).l2;
  int kept = 0;
  // A vertex is visited while it or a neighbour moved in the previous sweep (its energy is then
  // unchanged otherwise, and its last search found nothing).
  std::vector<char> active(disk.n_vertices(), 1), moved(disk.n_vertices(), 0);
  for (int sweep = 0; sweep < max_sweeps; ++sweep) {
    progress.poll();
    const std::vector<Vec2> before = uv;
    std::fill(moved.begin(), moved.end(), 0);
    for (auto v : disk.vertices()) {
      if (disk.is_isolated(v) || !active[v.idx()]) continue;
      const int i = loop_index[v.idx()];
      const int vi = v.idx();
      auto freely = [&](const auto& objective) { return move_vertex_freely(disk, vi, uv, objective); };
      auto slide = [&](const auto& objective) { return slide_boundary_vertex(map, s, i, uv, objective); };
      if (i < 0)
        moved[vi] = move_by(vi, false, anywhere, freely);
      else if (s.lifted[i])
        moved[vi] = move_by(
            vi, true, [&](const Vec2& p) { return off_side(i, p); }, freely);
      else if (!s.frozen[i])
        moved[vi] = move_by(vi, circle, anywhere, slide);
    }
    for (auto v : disk.vertices()) {
      char a = moved[v.idx()];
      for (auto w : disk.vv_range(v)) a |= moved[w.idx()];
      active[v.idx()] = a;
    }
    const double now = compute_stretch(disk, uv).l2;
    if (!(now < l2)) {  // rounding only: every move lowered E * S
      uv = before;
      break;
    }
    ++kept;
    const bool small = !(now < l2 * (1 - 1e-4));
    l2 = now;
    if (small) break;
  }
  return kept;
}

// What each vertex may do in the L-BFGS descent: the moves above, except that the vertices of
// lifted arcs stay (their moves, between their neighbours along the side, are left to polish()).
std::vector<detail::VertexFreedom> freedoms(const Mesh& disk, const BoundaryMap& map, const SlidingSet& s) {
  using detail::VertexFreedom;
  std::vector<VertexFreedom> f(disk.n_vertices(), VertexFreedom::Free);
  for (auto v : disk.vertices())
    if (disk.is_isolated(v)) f[v.idx()] = VertexFreedom::Fixed;
  for (std::size_t i = 0; i < map.loop.size(); ++i) {
    const int v = map.loop[i];
    if (s.frozen[i] || s.lifted[i])
      f[v] = VertexFreedom::Fixed;
    else if (map.shape == BoundaryShape::Circle)
      f[v] = VertexFreedom::OnCircle;
    else
      f[v] = s.side[i] % 2 == 0 ? VertexFreedom::AlongU : VertexFreedom::AlongV;
  }
  return f;
}

}  // namespace

ParamResult parameterize_sliding_boundary(const Mesh& disk, const std::vector<int>& boundary_loop,
                                          const std::vector<int>& input_vertex, const SlidingBoundaryOptions& options,
                                          const Progress& progress) {
  if (!(options.eta >= 0)) throw std::invalid_argument("sliding boundary: eta must be >= 0");
  if (options.max_iterations < 0) throw std::invalid_argument("sliding boundary: max_iterations must be >= 0");
  if (options.polish_sweeps < 0) throw std::invalid_argument("sliding boundary: polish_sweeps must be >= 0");
  if (options.descent_iterations < 0)
    throw std::invalid_argument("sliding boundary: descent_iterations must be >= 0");
  progress.poll();
  progress.report("param", 0.0);
  BoundaryMapOptions bo;
  bo.shape = options.shape;
  bo.side_sagitta = 0;  // straight sides: a true square
  const BoundaryMap map = map_boundary(disk, boundary_loop, input_vertex, bo);
  const SlidingSet sliding = sliding_set(map);
  std::vector<double> w = mean_value_weights(disk);

  ParamResult best;
  best.shape = options.shape;
  best.corners = map.corners;
  best.bulged_chords = map.bulged_chords;
  FixedBoundarySolver solver(disk, map.loop, map.position, options.solver);
  best.uv = solver.solve(w);
  best.stretch = compute_stretch(disk, best.uv);
  best.l2_history.push_back(best.stretch.l2);
  if (best.stretch.flipped > 0) {
    // Straight sides squeezed a thin part of the disk to zero area: the arc boundary's curved
    // sides do not (boundary_map.h).
    ParamOptions arc;
    arc.boundary_map.shape = options.shape;
    arc.eta = options.eta;
    arc.max_iterations = options.max_iterations;
    arc.solver = options.solver;
    return parameterize_stretch_minimizing(disk, boundary_loop, input_vertex, arc, progress);
  }
  best.boundary_optimized = true;

  detail::run_stretch_reweighting(disk, solver, w, options.eta, options.max_iterations, progress, best);
  if (options.descent_iterations > 0) {
    detail::StretchDescentOptions descent;
    descent.max_iterations = options.descent_iterations;
    best.descent_iterations =
        detail::descend_stretch(disk, freedoms(disk, map, sliding), best.uv, descent, progress).iterations;
  }
  best.polish_sweeps = polish(disk, map, sliding, best.uv, options.polish_sweeps, progress);
  best.stretch = compute_stretch(disk, best.uv);
  if (best.stretch.flipped > 0) throw AlgorithmError("sliding boundary: the polished map has flipped triangles");
  best.l2_history.push_back(best.stretch.l2);
  progress.report("param", 1.0);
  return best;
}

}  // namespace hcut
