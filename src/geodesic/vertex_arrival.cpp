#include "geodesic/vertex_arrival.h"

#include <limits>
#include <cmath>
#include <stdexcept>

namespace hcut {
namespace {

// A window reaching a vertex v at one end of its edge e, ranked as the path tracer ranks them: by
// its distance at v (a radial window first on a tie), then edge, then position on the edge.
struct Candidate {
  double key = std::numeric_limits<double>::infinity();
  int e = -1;
  const Window* w = nullptr;
  bool before(const Candidate& o) const {
    return key < o.key || (key == o.key && (e < o.e || (e == o.e && w < o.w)));
  }
};

}  // namespace

std::vector<VertexArrival> geodesic_vertex_arrivals(const Mesh& mesh, const GeodesicField& f) {
  using HH = OpenMesh::HalfedgeHandle;
  const int nv = static_cast<int>(mesh.n_vertices()), ne = static_cast<int>(mesh.n_edges());
  if (f.vertex_distance.size() != mesh.n_vertices() || f.n_edges() != mesh.n_edges())
    throw std::invalid_argument("geodesic_vertex_arrivals: the field was not computed on this mesh");
  std::vector<VertexArrival> out(nv);
  std::vector<Candidate> best(nv);
  auto pos = [&](int v) { return mesh.point(OpenMesh::VertexHandle(v)); };

  // Where the path from v (at x on edge e, the far end `other`) along window w goes first; false
  // if w only grazes v (its face does not hold the path).
  auto arrival_of = [&](int v, int e, double x, const Window& w, VertexArrival& r) {
    const int va = f.edge_vertex[2 * e], vb = f.edge_vertex[2 * e + 1], other = va == v ? vb : va;
    r = {};
    if (w.face_p < 0) {  // radial: straight along e from its other end
      if (w.pseudo_source != other) return false;
      r.vertex = other;
      return true;
    }
    const int g = w.face_p;
    // g's corner opposite e: the halfedge of e inside g, then the next one's end. Edge e has
    // halfedges 2e, 2e + 1 in OpenMesh's array kernel.
    const HH h = mesh.face_handle(HH(2 * e)).idx() == g ? HH(2 * e) : HH(2 * e + 1);
    if (mesh.face_handle(h).idx() != g) return false;
    const HH hn = mesh.next_halfedge_handle(h);
    const int vc = mesh.to_vertex_handle(hn).idx();
    if (w.pseudo_source == vc) {
      r.vertex = vc, r.face = g;
      return true;
    }
    // In e's frame (the face on the side y > 0): the segment from v towards the pseudo-source
    // (sx, sy) leaves g across the edge from `other` to vc, opposite v.
    const double L = f.edge_length[e];
    if (!(L > 0)) return false;
    const Vec3 A = pos(va), B = pos(vb), C = pos(vc);
    const double cx = ((C - A) | (B - A)) / L, cy = ((B - A) % (C - A)).norm() / L;
    const double ox = va == v ? L : 0.0;
    const double dx = w.sx - x, dy = w.sy, ex = cx - ox, ey = cy;
    const double den = dx * ey - dy * ex;
    if (den == 0) return false;
    const double rx = ox - x;
    const double s = rx * ey / den, u = rx * dy / den;  // along the segment, along other -> vc
    if (!(s > 1e-12) || u < -1e-9 || u > 1 + 1e-9) return false;
    if (s > 1 + 1e-9) {  // the pseudo-source lies in g: one of its corners
      if (w.pseudo_source != other) return false;
      r.vertex = other, r.face = g;
      return true;
    }
    r.face = g;
    if (u <= 1e-9) {
      r.vertex = other;
    } else if (u >= 1 - 1e-9) {
      r.vertex = vc;
    } else {
      // The edge from `other` to vc is g's edge after or before e.
      const HH hp = mesh.prev_halfedge_handle(h);
      const HH hx = mesh.from_vertex_handle(hp).idx() == vc && mesh.to_vertex_handle(hp).idx() == other ? hp
                    : hn;
      const int ex_edge = hx.idx() >> 1;
      const int a = f.edge_vertex[2 * ex_edge], b = f.edge_vertex[2 * ex_edge + 1];
      if (!((a == other && b == vc) || (a == vc && b == other))) return false;
      r.edge = ex_edge, r.t = a == other ? u : 1 - u;
    }
    return true;
  };

  // Only the windows at an edge's two ends can reach its vertices: the first ones from x = 0 on,
  // the last ones back from x = L (the windows are sorted and partition the edge).
  auto consider = [&](int v, int e, double x, const Window* w) {
    if (v == f.source || w->pseudo_source == v) return;
    const double d = w->distance_at(x);
    if (!(d <= f.vertex_distance[v] * (1 + 1e-9) + 1e-300)) return;
    const Candidate c{d - (w->face_p < 0 ? 1e-12 * d : 0.0), e, w};
    if (!c.before(best[v])) return;
    VertexArrival r;
    if (!arrival_of(v, e, x, *w, r)) return;
    best[v] = c;
    out[v] = r;
  };
  for (int e = 0; e < ne; ++e) {
    const Window *begin = f.edge_windows_begin(e), *end = f.edge_windows_end(e);
    const double L = f.edge_length[e], tol = 1e-9 * L;
    for (const Window* w = begin; w != end && w->b0 <= tol; ++w) consider(f.edge_vertex[2 * e], e, 0.0, w);
    for (const Window* w = end; w != begin && (w - 1)->b1 >= L - tol;) {
      --w;
      consider(f.edge_vertex[2 * e + 1], e, L, w);
    }
  }
  return out;
}

}  // namespace hcut
