#include "geodesic/vertex_arrival.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hcut {
namespace {

// A window reaching a vertex v at one end of its edge e, ranked as the path tracer ranks them: by
// its distance at v (a radial window first on a tie), then edge, then position on the edge.
struct Candidate {
  double key = std::numeric_limits<double>::infinity();
  int e = -1;
  const Window* w = nullptr;
  bool before(const Candidate& o) const { return key < o.key || (key == o.key && (e < o.e || (e == o.e && w < o.w))); }
};

}  // namespace

std::vector<VertexArrival> geodesic_vertex_arrivals(const Mesh& mesh, const GeodesicField& f) {
  using HH = OpenMesh::HalfedgeHandle;
  const int nv = static_cast<int>(mesh.n_vertices()), ne = static_cast<int>(mesh.n_edges());
  if (f.vertex_distance.size() != mesh.n_vertices() || f.n_edges() != mesh.n_edges())
    throw std::invalid_argument("geodesic_vertex_arrivals: the field was not computed on this mesh");
  if (!f.windows_kept)
    throw std::invalid_argument(
        "geodesic_vertex_arrivals: needs the field's windows (computed with keep_field = true)");
  std::vector<VertexArrival> out(nv);
  std::vector<Candidate> best(nv);
  auto pos = [&](int v) { return mesh.point(OpenMesh::VertexHandle(v)); };
  // Edge e has halfedges 2e, 2e + 1 in OpenMesh's array kernel; h_in(e, g) is the one inside g.
  auto h_in = [&](int e, int g) { return mesh.face_handle(HH(2 * e)).idx() == g ? HH(2 * e) : HH(2 * e + 1); };

  // Does window w on edge e (v at one end, `other` at the far one) carry the path to v? A radial
  // window does when its pseudo-source is `other`; a window made across its face g when its parent
  // was on g's edge opposite v (the path from v crosses that edge), or when it was emitted from g's
  // corner opposite e (the path goes straight there). Any other window only grazes v: its paths
  // came into g across g's other edge at v.
  auto carries = [&](int v, int e, const Window& w) {
    const int va = f.edge_vertex[2 * e], vb = f.edge_vertex[2 * e + 1], other = va == v ? vb : va;
    if (w.face_p < 0) return w.pseudo_source == other;
    const HH h = h_in(e, w.face_p);
    if (mesh.face_handle(h).idx() != w.face_p) return false;
    const HH hn = mesh.next_halfedge_handle(h);
    if (w.edge_p < 0) return w.pseudo_source == mesh.to_vertex_handle(hn).idx();
    const HH opposite = mesh.from_vertex_handle(h).idx() == v ? hn : mesh.prev_halfedge_handle(h);
    return w.edge_p == (opposite.idx() >> 1);
  };

  // Where the path from v (at x on edge e) along a window that carries it goes first.
  auto arrival_of = [&](int v, int e, double x, const Window& w) {
    const int va = f.edge_vertex[2 * e], vb = f.edge_vertex[2 * e + 1], other = va == v ? vb : va;
    VertexArrival r;
    if (w.face_p < 0) {  // radial: straight along e from its other end
      r.vertex = other;
      return r;
    }
    const int g = w.face_p;
    r.face = g;
    const HH h = h_in(e, g), hn = mesh.next_halfedge_handle(h);
    const int vc = mesh.to_vertex_handle(hn).idx();
    if (w.edge_p < 0) {  // emitted from vc
      r.vertex = vc;
      return r;
    }
    // In e's frame (the face on the side y > 0): the segment from v towards the pseudo-source
    // (sx, sy) crosses the edge from `other` to vc at u (0 at other, 1 at vc).
    const double L = f.edge_length[e];
    const Vec3 A = pos(va), B = pos(vb), C = pos(vc);
    const double cx = L > 0 ? ((C - A) | (B - A)) / L : 0, cy = L > 0 ? ((B - A) % (C - A)).norm() / L : 0;
    const double ox = va == v ? L : 0.0;
    const double dx = w.sx - x, dy = w.sy, ex = cx - ox, ey = cy;
    const double den = dx * ey - dy * ex;
    const double u = den != 0 ? std::clamp((ox - x) * dy / den, 0.0, 1.0) : 0.0;
    if (u <= 1e-9) {
      r.vertex = other;
    } else if (u >= 1 - 1e-9) {
      r.vertex = vc;
    } else {
      const HH hx = mesh.from_vertex_handle(h).idx() == v ? hn : mesh.prev_halfedge_handle(h);
      r.edge = hx.idx() >> 1;
      r.t = f.edge_vertex[2 * r.edge] == other ? u : 1 - u;
    }
    return r;
  };

  // Only the windows at an edge's two ends can reach its vertices: the first ones from x = 0 on,
  // the last ones back from x = L (the windows are sorted and partition the edge). The best one
  // per vertex that carries its path, as the path tracer ranks them, gives the arrival.
  auto consider = [&](int v, int e, double x, const Window* w) {
    if (v == f.source || w->pseudo_source == v) return;
    const double d = w->distance_at(x);
    if (!(d <= f.vertex_distance[v] * (1 + 1e-9) + 1e-300)) return;
    const Candidate c{d - (w->face_p < 0 ? 1e-12 * d : 0.0), e, w};
    if (c.before(best[v]) && carries(v, e, *w)) best[v] = c;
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
  for (int v = 0; v < nv; ++v)
    if (const Candidate& b = best[v]; b.w)
      out[v] = arrival_of(v, b.e, f.edge_vertex[2 * b.e] == v ? 0.0 : f.edge_length[b.e], *b.w);
  return out;
}

}  // namespace hcut
