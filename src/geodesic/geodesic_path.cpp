// Tracing geodesic paths back to the source through the windows (see geodesic_path.h).
#include "geodesic/geodesic_path.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hcut {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Tracer {
  const Mesh& m;
  const GeodesicField& f;
  std::vector<Vec3> out;

  Vec3 pos(int v) const { return m.point(m.vertex_handle(v)); }
  Vec3 edge_point(int e, double x) const {
    const Vec3 a = pos(f.edge_vertex[2 * e]), b = pos(f.edge_vertex[2 * e + 1]);
    const double L = f.edge_length[e];
    return L > 0 ? a + (b - a) * (x / L) : a;
  }
  // Best window at x on edge e whose paths do not come through face `not_face`.
  const Window* best_window(int e, double x, int not_face, int not_source, double* d) const {
    const double tol = 1e-9 * f.edge_length[e];
    const Window* best = nullptr;
    *d = kInf;
    for (const Window* w = f.edge_windows_begin(e); w != f.edge_windows_end(e); ++w) {
      if (x < w->b0 - tol || x > w->b1 + tol) continue;
      if (not_face >= 0 && w->face_p == not_face) continue;
      if (w->pseudo_source == not_source) continue;
      const double v = w->distance_at(x);
      if (v < *d) *d = v, best = w;
    }
    return best;
  }

  void from_vertex(int v, int budget) {
    struct Candidate {
      double key;
      const Window* w;
      int e;
      double x;
    };
    std::vector<Candidate> cands;
    while (budget-- > 0) {
      out.push_back(pos(v));
      if (v == f.source || !std::isfinite(f.vertex_distance[v])) return;
      // Windows on the incident edges that reach v, best first; on a tie a radial window (straight
      // along the edge) first. A window that only grazes v (its face does not hold the path) fails
      // to lead anywhere and the next one is tried.
      cands.clear();
      for (const auto h : m.voh_range(m.vertex_handle(v))) {
        const int e = m.edge_handle(h).idx();
        const double x = f.edge_vertex[2 * e] == v ? 0.0 : f.edge_length[e];
        const double tol = 1e-9 * f.edge_length[e];
        for (const Window* w = f.edge_windows_begin(e); w != f.edge_windows_end(e); ++w) {
          if (x < w->b0 - tol || x > w->b1 + tol || w->pseudo_source == v) continue;
          const double d = w->distance_at(x);
          cands.push_back({d - (w->face_p < 0 ? 1e-12 * d : 0.0), w, e, x});
        }
      }
      std::sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) { return a.key < b.key; });
      int next = -1;
      const std::size_t keep = out.size();
      for (const Candidate& c : cands) {
        if (c.key > f.vertex_distance[v] * (1 + 1e-9) + 1e-300) break;
        if (c.w->face_p < 0) {
          next = c.w->pseudo_source;
        } else {
          int b = budget;
          next = across(c.e, c.x, c.w, b);
        }
        if (next >= 0 && next != v) break;
        out.resize(keep);
        next = -1;
      }
      if (next < 0) return;
      v = next;
    }
  }

  // Follows window w from x on edge e through its face f_p, window after window; returns the vertex
  // where the path reaches a pseudo-source (or passes through a vertex), -1 at the end or on failure.
  int across(int e, double x, const Window* w, int& budget) {
    while (budget-- > 0) {
      if (w->face_p < 0) return w->pseudo_source;
      const int g = w->face_p;
      const int va = f.edge_vertex[2 * e], vb = f.edge_vertex[2 * e + 1];
      int vc = -1;
      for (const auto u : m.fv_range(m.face_handle(g)))
        if (u.idx() != va && u.idx() != vb) vc = u.idx();
      if (vc < 0) return -1;
      if (w->pseudo_source == vc) return vc;  // straight to the apex, the pseudo-source
      const double L = f.edge_length[e];
      const Vec3 A = pos(va), B = pos(vb), C = pos(vc);
      const double cx = L > 0 ? ((C - A) | (B - A)) / L : 0, cy = L > 0 ? ((B - A) % (C - A)).norm() / L : 0;
      // Segment (x, 0) -> s; exits G through A-C or C-B.
      const double dx = w->sx - x, dy = w->sy;
      double best_t = kInf, best_u = 0;
      int which = -1;
      auto hit = [&](double px, double py, double qx, double qy, int k) {
        const double ex = qx - px, ey = qy - py;
        const double den = dx * ey - dy * ex;
        if (den == 0) return;
        const double rx = px - x, ry = py;
        const double t = (rx * ey - ry * ex) / den, u = (rx * dy - ry * dx) / den;
        if (t > 1e-12 && u >= -1e-9 && u <= 1 + 1e-9 && t < best_t)
          best_t = t, best_u = std::clamp(u, 0.0, 1.0), which = k;
      };
      hit(0, 0, cx, cy, 0);  // A -> C
      hit(cx, cy, L, 0, 1);  // C -> B
      if (which < 0 || best_t > 1 + 1e-9) {
        // The pseudo-source lies in G: it is a vertex of G.
        return (w->pseudo_source == va || w->pseudo_source == vb) ? w->pseudo_source : -1;
      }
      const int v0 = which == 0 ? va : vc, v1 = which == 0 ? vc : vb;
      if (best_u <= 1e-9) return v0;  // through a vertex
      if (best_u >= 1 - 1e-9) return v1;
      // The edge v0-v1 and the exit's parameter in its frame.
      int e2 = -1;
      for (const auto eh : m.fe_range(m.face_handle(g))) {
        const int a = f.edge_vertex[2 * eh.idx()], b = f.edge_vertex[2 * eh.idx() + 1];
        if ((a == v0 && b == v1) || (a == v1 && b == v0)) e2 = eh.idx();
      }
      if (e2 < 0) return -1;
      const double x2 = (f.edge_vertex[2 * e2] == v0 ? best_u : 1 - best_u) * f.edge_length[e2];
      out.push_back(edge_point(e2, x2));
      double d;
      const Window* w2 = best_window(e2, x2, g, -1, &d);
      if (!w2) return -1;
      e = e2;
      x = x2;
      w = w2;
    }
    return -1;
  }
};

}  // namespace

double polyline_length(const std::vector<Vec3>& p) {
  double s = 0;
  for (std::size_t i = 1; i < p.size(); ++i) s += (p[i] - p[i - 1]).norm();
  return s;
}

std::vector<Vec3> trace_geodesic_path_from_vertex(const Mesh& mesh, const GeodesicField& field, int vertex) {
  Tracer t{mesh, field, {}};
  if (!std::isfinite(field.vertex_distance.at(vertex))) return {};
  t.from_vertex(vertex, 8 * int(mesh.n_edges() + mesh.n_vertices()) + 16);
  if (t.out.empty() || !(t.out.back() == mesh.point(mesh.vertex_handle(field.source)))) return {};
  return t.out;
}

std::vector<Vec3> trace_geodesic_path(const Mesh& mesh, const GeodesicField& field, const SurfacePoint& p) {
  const auto corners = face_corners(mesh, p.face);
  const Vec3 q = surface_point_position(mesh, p);
  // The best way into the face, as in geodesic_distance_at.
  double best = kInf;
  int best_v = -1, best_e = -1;
  double best_x = 0;
  const Window* best_w = nullptr;
  for (const int v : corners) {
    const double d = field.vertex_distance[v] + (q - mesh.point(mesh.vertex_handle(v))).norm();
    if (d < best) best = d, best_v = v;
  }
  for (const auto eh : mesh.fe_range(mesh.face_handle(p.face))) {
    const int e = eh.idx();
    const double L = field.edge_length[e];
    if (!(L > 0)) continue;
    const Vec3 a = mesh.point(mesh.vertex_handle(field.edge_vertex[2 * e]));
    const Vec3 b = mesh.point(mesh.vertex_handle(field.edge_vertex[2 * e + 1]));
    const double qx = ((q - a) | (b - a)) / L, qy = ((b - a) % (q - a)).norm() / L;
    const double tol = 1e-12 * L;
    for (const Window* w = field.edge_windows_begin(e); w != field.edge_windows_end(e); ++w) {
      if (w->face_p == p.face || w->face_p < 0) continue;
      const double den = w->sy + qy;
      const double xc = den > 0 ? w->sx + (qx - w->sx) * w->sy / den : qx;
      if (xc < w->b0 - tol || xc > w->b1 + tol) continue;
      const double d = w->sigma + std::sqrt((qx - w->sx) * (qx - w->sx) + (qy + w->sy) * (qy + w->sy));
      if (d < best) best = d, best_v = -1, best_e = e, best_x = std::clamp(xc, 0.0, L), best_w = w;
    }
  }
  if (!std::isfinite(best)) return {};
  Tracer t{mesh, field, {q}};
  int budget = 8 * int(mesh.n_edges() + mesh.n_vertices()) + 16;
  if (best_w) {
    t.out.push_back(t.edge_point(best_e, best_x));
    best_v = t.across(best_e, best_x, best_w, budget);
    if (best_v < 0) return {};
  }
  t.from_vertex(best_v, budget);
  if (t.out.empty() || !(t.out.back() == mesh.point(mesh.vertex_handle(field.source)))) return {};
  return t.out;
}

}  // namespace hcut
