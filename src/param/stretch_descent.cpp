// L-BFGS descent of the mesh L2 stretch: see detail/stretch_descent.h.
#include "param/detail/stretch_descent.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>
#include <string>

#include "param/stretch.h"

namespace hcut::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One face: its corners, its 3D corners 1 and 2 relative to corner 0, and A3D / 2 (0 when the face
// is degenerate in 3D: weight 0, as in stretch.h).
struct DescentFace {
  int v[3];
  Vec3 q1, q2;
  double c;
};

// E * S as a function of the free coordinates x, with its gradient. With a face's UV corners
// (s_i, t_i) and 3D corners q_i, D = 2 A2D = sum s_i ds_i where ds_i = t_{i+1} - t_{i+2} and
// dt_i = s_{i+2} - s_{i+1} (= dD/ds_i, dD/dt_i); Sander's S_s = a / D, S_t = b / D with
// a = sum q_i ds_i, b = sum q_i dt_i, so L2(T)^2 A3D = (A3D / 2) (|a|^2 + |b|^2) / D^2, whose
// derivatives follow from da/dt_i = e_i and db/ds_i = -e_i, e_i = q_{i+2} - q_{i+1}.
class StretchObjective {
 public:
  StretchObjective(const Mesh& disk, const std::vector<VertexFreedom>& freedom, const std::vector<Vec2>& uv0)
      : freedom_(freedom), uv0_(uv0), uv_(uv0), grad_e_(uv0.size()), grad_s_(uv0.size()) {
    first_.resize(uv0.size());
    for (std::size_t v = 0; v < uv0.size(); ++v) {
      first_[v] = n_;
      n_ += dofs(freedom[v]);
    }
    for (auto f : disk.faces()) {
      DescentFace df{};
      int k = 0;
      Vec3 q[3];
      for (auto v : disk.fv_range(f)) {
        if (k == 3) break;
        df.v[k] = v.idx();
        q[k++] = disk.point(v);
      }
      if (k != 3) throw std::invalid_argument("descend_stretch: face " + std::to_string(f.idx()) + " is not a triangle");
      const TriangleStretch t = triangle_stretch(q[0], q[1], q[2], Vec2(0, 0), Vec2(1, 0), Vec2(0, 1));
      df.q1 = q[1] - q[0];
      df.q2 = q[2] - q[0];
      df.c = t.degenerate3d ? 0.0 : t.area3d / 2;
      sum_a3_ += t.degenerate3d ? 0.0 : t.area3d;
      faces_.push_back(df);
    }
  }

  int size() const { return n_; }

  std::vector<double> start() const {
    std::vector<double> x(n_);
    for (std::size_t v = 0; v < uv0_.size(); ++v) {
      const int k = first_[v];
      switch (freedom_[v]) {
        case VertexFreedom::Fixed: break;
        case VertexFreedom::Free: x[k] = uv0_[v][0], x[k + 1] = uv0_[v][1]; break;
        case VertexFreedom::AlongU: x[k] = uv0_[v][0]; break;
        case VertexFreedom::AlongV: x[k] = uv0_[v][1]; break;
        case VertexFreedom::OnCircle: x[k] = std::atan2(uv0_[v][1], uv0_[v][0]); break;
      }
    }
    return x;
  }

  void to_uv(const std::vector<double>& x, std::vector<Vec2>& uv) const {
    for (std::size_t v = 0; v < uv0_.size(); ++v) {
      const int k = first_[v];
      switch (freedom_[v]) {
        case VertexFreedom::Fixed: uv[v] = uv0_[v]; break;
        case VertexFreedom::Free: uv[v] = Vec2(x[k], x[k + 1]); break;
        case VertexFreedom::AlongU: uv[v] = Vec2(x[k], uv0_[v][1]); break;
        case VertexFreedom::AlongV: uv[v] = Vec2(uv0_[v][0], x[k]); break;
        case VertexFreedom::OnCircle: uv[v] = Vec2(std::cos(x[k]), std::sin(x[k])); break;
      }
    }
  }

  // E * S at x and (when grad is given) its gradient; +inf, the gradient untouched, when a face has
  // no positive UV area.
  double value(const std::vector<double>& x, std::vector<double>* grad) {
    to_uv(x, uv_);
    if (grad) {
      std::fill(grad_e_.begin(), grad_e_.end(), Vec2(0, 0));
      std::fill(grad_s_.begin(), grad_s_.end(), Vec2(0, 0));
    }
    double e = 0, s = 0;
    for (const DescentFace& f : faces_) {
      const Vec2 &p0 = uv_[f.v[0]], &p1 = uv_[f.v[1]], &p2 = uv_[f.v[2]];
      const double ds[3] = {p1[1] - p2[1], p2[1] - p0[1], p0[1] - p1[1]};
      const double dt[3] = {p2[0] - p1[0], p0[0] - p2[0], p1[0] - p0[0]};
      const double d = p0[0] * ds[0] + p1[0] * ds[1] + p2[0] * ds[2];
      if (!(d > 0)) return kInf;
      s += 0.5 * d;
      if (grad)
        for (int i = 0; i < 3; ++i) grad_s_[f.v[i]] += Vec2(0.5 * ds[i], 0.5 * dt[i]);
      if (f.c == 0) continue;
      const Vec3 a = f.q1 * ds[1] + f.q2 * ds[2], b = f.q1 * dt[1] + f.q2 * dt[2];
      const double n = a.sqrnorm() + b.sqrnorm(), inv_d2 = 1 / (d * d);
      e += f.c * n * inv_d2;
      if (!grad) continue;
      const Vec3 edge[3] = {f.q2 - f.q1, -f.q2, f.q1};
      const double k = 2 * n / d, w = f.c * inv_d2;
      for (int i = 0; i < 3; ++i)
        grad_e_[f.v[i]] += Vec2(w * (-2 * OpenMesh::dot(b, edge[i]) - k * ds[i]),
                                w * (2 * OpenMesh::dot(a, edge[i]) - k * dt[i]));
    }
    if (grad) {
      grad->assign(n_, 0.0);
      for (std::size_t v = 0; v < uv_.size(); ++v) {
        const Vec2 g = grad_e_[v] * s + grad_s_[v] * e;
        const int k = first_[v];
        switch (freedom_[v]) {
          case VertexFreedom::Fixed: break;
          case VertexFreedom::Free: (*grad)[k] = g[0], (*grad)[k + 1] = g[1]; break;
          case VertexFreedom::AlongU: (*grad)[k] = g[0]; break;
          case VertexFreedom::AlongV: (*grad)[k] = g[1]; break;
          case VertexFreedom::OnCircle: (*grad)[k] = -g[0] * uv_[v][1] + g[1] * uv_[v][0]; break;
        }
      }
    }
    return e * s;
  }

  // The smallest t > 0 at which some face's UV area reaches zero moving from x along d (circle
  // vertices along their tangent), +inf if none. The area is quadratic in t.
  double first_flip(const std::vector<double>& x, const std::vector<double>& d) {
    to_uv(x, uv_);
    std::vector<Vec2>& dp = grad_e_;  // scratch: the UV velocity of each vertex
    for (std::size_t v = 0; v < uv_.size(); ++v) {
      const int k = first_[v];
      switch (freedom_[v]) {
        case VertexFreedom::Fixed: dp[v] = Vec2(0, 0); break;
        case VertexFreedom::Free: dp[v] = Vec2(d[k], d[k + 1]); break;
        case VertexFreedom::AlongU: dp[v] = Vec2(d[k], 0); break;
        case VertexFreedom::AlongV: dp[v] = Vec2(0, d[k]); break;
        case VertexFreedom::OnCircle: dp[v] = Vec2(-uv_[v][1], uv_[v][0]) * d[k]; break;
      }
    }
    const auto cross = [](const Vec2& a, const Vec2& b) { return a[0] * b[1] - a[1] * b[0]; };
    double t = kInf;
    for (const DescentFace& f : faces_) {
      const Vec2 u = uv_[f.v[1]] - uv_[f.v[0]], w = uv_[f.v[2]] - uv_[f.v[0]];
      const Vec2 du = dp[f.v[1]] - dp[f.v[0]], dw = dp[f.v[2]] - dp[f.v[0]];
      const double c0 = cross(u, w), c1 = cross(u, dw) + cross(du, w), c2 = cross(du, dw);
      // Smallest positive root of c0 + c1 t + c2 t^2 (c0 > 0).
      if (std::abs(c2) <= 1e-14 * (std::abs(c1) + c0)) {
        if (c1 < 0) t = std::min(t, -c0 / c1);
        continue;
      }
      const double disc = c1 * c1 - 4 * c2 * c0;
      if (disc < 0) continue;
      const double sq = std::sqrt(disc);
      const double q = -0.5 * (c1 + (c1 >= 0 ? sq : -sq));
      for (const double r : {q / c2, q != 0 ? c0 / q : kInf})
        if (r > 0) t = std::min(t, r);
    }
    return t;
  }

  // The normalized mesh L2 stretch of the value E * S.
  double l2(double value) const { return sum_a3_ > 0 ? std::sqrt(value) / sum_a3_ : 0.0; }

 private:
  static int dofs(VertexFreedom f) {
    switch (f) {
      case VertexFreedom::Fixed: return 0;
      case VertexFreedom::Free: return 2;
      default: return 1;
    }
  }

  const std::vector<VertexFreedom>& freedom_;
  const std::vector<Vec2>& uv0_;
  std::vector<int> first_;  // per vertex: its first coordinate in x
  int n_ = 0;
  std::vector<DescentFace> faces_;
  double sum_a3_ = 0;
  std::vector<Vec2> uv_, grad_e_, grad_s_;
};

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

}  // namespace

StretchDescentResult descend_stretch(const Mesh& disk, const std::vector<VertexFreedom>& freedom, std::vector<Vec2>& uv,
                                     const StretchDescentOptions& options, const Progress& progress) {
  if (freedom.size() != disk.n_vertices() || uv.size() != disk.n_vertices())
    throw std::invalid_argument("descend_stretch: " + std::to_string(freedom.size()) + " freedoms and " +
                                std::to_string(uv.size()) + " UVs for " + std::to_string(disk.n_vertices()) +
                                " vertices");
  if (options.history < 1 || options.window < 1 || options.max_iterations < 0)
    throw std::invalid_argument("descend_stretch: history and window must be >= 1, max_iterations >= 0");
  const std::vector<Vec2> uv0 = uv;
  StretchObjective obj(disk, freedom, uv0);
  std::vector<double> x = obj.start(), g, trial(x.size()), g_trial;
  double f = obj.value(x, &g);
  if (!std::isfinite(f)) throw std::invalid_argument("descend_stretch: the starting map has a flipped face");
  StretchDescentResult r;
  r.l2_before = r.l2_after = obj.l2(f);
  if (x.empty()) return r;

  struct Pair {
    std::vector<double> s, y;
    double rho;    // 1 / (s.y)
    double gamma;  // (s.y) / (y.y): the scale of H0 while this is the newest pair
  };
  std::deque<Pair> pairs;
  const std::size_t n = x.size();
  std::vector<double> d(n), alpha(options.history);
  std::vector<double> values{f};
  for (int it = 0; it < options.max_iterations; ++it) {
    progress.poll();
    // d = -H g by the two-loop recursion, H0 = gamma I from the newest pair. Each pass over the
    // vectors updates d and forms the dot product the next pass needs (the same operations in the
    // same order as one loop per update and per product, in fewer passes over memory); the last
    // one leaves slope = g.d.
    double slope = 0;
    const int m = static_cast<int>(pairs.size());
    if (m == 0) {
      for (std::size_t i = 0; i < n; ++i) d[i] = -g[i], slope += g[i] * d[i];
    } else {
      double acc = 0;
      const double* s_top = pairs[m - 1].s.data();
      for (std::size_t i = 0; i < n; ++i) d[i] = -g[i], acc += s_top[i] * d[i];
      for (int k = m - 1; k > 0; --k) {
        alpha[k] = pairs[k].rho * acc;
        const double *y = pairs[k].y.data(), *s_next = pairs[k - 1].s.data();
        acc = 0;
        for (std::size_t i = 0; i < n; ++i) d[i] -= alpha[k] * y[i], acc += s_next[i] * d[i];
      }
      alpha[0] = pairs[0].rho * acc;
      const double gamma = pairs.back().gamma;
      const double* y0 = pairs[0].y.data();
      acc = 0;
      for (std::size_t i = 0; i < n; ++i) {
        d[i] -= alpha[0] * y0[i];
        d[i] *= gamma;
        acc += y0[i] * d[i];
      }
      for (int k = 0; k < m; ++k) {
        const double c = alpha[k] - pairs[k].rho * acc;
        const double *s = pairs[k].s.data(), *y_next = k + 1 < m ? pairs[k + 1].y.data() : g.data();
        acc = 0;
        for (std::size_t i = 0; i < n; ++i) d[i] += c * s[i], acc += y_next[i] * d[i];
      }
      slope = acc;
    }
    if (!(slope < 0)) {  // not a descent direction: start the memory afresh
      pairs.clear();
      for (std::size_t i = 0; i < x.size(); ++i) d[i] = -g[i];
      slope = dot(g, d);
      if (!(slope < 0)) break;  // a stationary point
    }
    // Quasi-Newton steps start at 1, steepest descent (no scale known) at half the way to the
    // first flip; then they halve until E * S falls enough (Armijo). A step whose end has a flipped
    // face has E * S = +inf and halves too, so every accepted map is flip-free.
    double t = 1.0;
    if (pairs.empty()) {
      const double flip = obj.first_flip(x, d);
      if (std::isfinite(flip)) t = 0.5 * flip;
    }
    bool accepted = false;
    for (int k = 0; k < 50 && !accepted; ++k, t *= 0.5) {
      for (std::size_t i = 0; i < x.size(); ++i) trial[i] = x[i] + t * d[i];
      const double ft = obj.value(trial, &g_trial);
      accepted = ft <= f + 1e-4 * t * slope && ft < f;
      if (accepted) {
        // The oldest pair's storage is reused once the memory is full.
        Pair p;
        if (int(pairs.size()) == options.history) {
          p = std::move(pairs.front());
          pairs.pop_front();
        }
        p.s.resize(n);
        p.y.resize(n);
        double sy = 0, ss = 0, yy = 0;
        for (std::size_t i = 0; i < n; ++i) {
          p.s[i] = trial[i] - x[i];
          p.y[i] = g_trial[i] - g[i];
          sy += p.s[i] * p.y[i], ss += p.s[i] * p.s[i], yy += p.y[i] * p.y[i];
        }
        if (sy > 1e-12 * std::sqrt(ss * yy)) {
          p.rho = 1 / sy;
          p.gamma = sy / yy;
          pairs.push_back(std::move(p));
        }
        x.swap(trial);
        g.swap(g_trial);
        f = ft;
      }
    }
    if (!accepted) {
      if (pairs.empty()) break;
      pairs.clear();  // the memory misled the search: retry from steepest descent
      continue;
    }
    ++r.iterations;
    values.push_back(f);
    const std::size_t nv = values.size();
    if (nv > std::size_t(options.window) &&
        values[nv - 1 - options.window] - f < options.tolerance * values[nv - 1 - options.window])
      break;
  }
  obj.to_uv(x, uv);
  r.l2_after = obj.l2(f);
  return r;
}

}  // namespace hcut::detail
