#include "geodesic/vertex_arrival.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hcut {
namespace {

struct Candidate {
  double key;  // the window's distance at v (radial windows first on a tie)
  const Window* w;
  int e;
  double x;    // v's position along e
};

}  // namespace

std::vector<VertexArrival> geodesic_vertex_arrivals(const Mesh& mesh, const GeodesicField& f) {
  const int nv = static_cast<int>(mesh.n_vertices());
  if (f.vertex_distance.size() != mesh.n_vertices() || f.n_edges() != mesh.n_edges())
    throw std::invalid_argument("geodesic_vertex_arrivals: the field was not computed on this mesh");
  std::vector<VertexArrival> out(nv);
  std::vector<Candidate> cands;
  auto pos = [&](int v) { return mesh.point(OpenMesh::VertexHandle(v)); };
  for (int v = 0; v < nv; ++v) {
    if (v == f.source || !std::isfinite(f.vertex_distance[v])) continue;
    // Windows on the edges at v that reach v with its distance, best first, as the path tracer
    // ranks them; a window that only grazes v (its face does not hold the path) is skipped.
    cands.clear();
    for (const auto h : mesh.voh_range(OpenMesh::VertexHandle(v))) {
      const int e = h.idx() >> 1;
      const double L = f.edge_length[e];
      const double x = f.edge_vertex[2 * e] == v ? 0.0 : L, tol = 1e-9 * L;
      for (const Window* w = f.edge_windows_begin(e); w != f.edge_windows_end(e); ++w) {
        if (x < w->b0 - tol || x > w->b1 + tol || w->pseudo_source == v) continue;
        const double d = w->distance_at(x);
        if (d > f.vertex_distance[v] * (1 + 1e-9) + 1e-300) continue;
        cands.push_back({d - (w->face_p < 0 ? 1e-12 * d : 0.0), w, e, x});
      }
    }
    std::sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) {
      return a.key < b.key || (a.key == b.key && (a.e < b.e || (a.e == b.e && a.w < b.w)));
    });
    VertexArrival& r = out[v];
    for (const Candidate& c : cands) {
      const int va = f.edge_vertex[2 * c.e], vb = f.edge_vertex[2 * c.e + 1];
      const int other = va == v ? vb : va;
      if (c.w->face_p < 0) {  // radial: straight along e from its other end
        if (c.w->pseudo_source == other) r.vertex = other;
        if (r.found()) break;
        continue;
      }
      const int g = c.w->face_p;
      int vc = -1;
      for (const auto u : mesh.fv_range(OpenMesh::FaceHandle(g)))
        if (u.idx() != va && u.idx() != vb) vc = u.idx();
      if (vc < 0) continue;
      if (c.w->pseudo_source == vc) {
        r.vertex = vc, r.face = g;
        break;
      }
      // In e's frame (v at x, the face on the side y > 0): the segment from v towards the
      // pseudo-source (sx, sy) leaves g through the edge from `other` to vc, opposite v.
      const double L = f.edge_length[c.e];
      if (!(L > 0)) continue;
      const Vec3 A = pos(va), B = pos(vb), C = pos(vc);
      const double cx = ((C - A) | (B - A)) / L, cy = ((B - A) % (C - A)).norm() / L;
      const double ox = va == v ? L : 0.0;  // `other`, at (ox, 0)
      const double dx = c.w->sx - c.x, dy = c.w->sy, ex = cx - ox, ey = cy;
      const double den = dx * ey - dy * ex;
      if (den == 0) continue;
      const double rx = ox - c.x;
      const double s = (rx * ey) / den, u = (rx * dy) / den;  // along the segment, along other -> vc
      if (!(s > 1e-12) || u < -1e-9 || u > 1 + 1e-9) continue;
      if (s > 1 + 1e-9) {  // the pseudo-source is inside g: one of its corners
        if (c.w->pseudo_source == other) r.vertex = other, r.face = g;
        if (r.found()) break;
        continue;
      }
      r.face = g;
      if (u <= 1e-9) {
        r.vertex = other;
      } else if (u >= 1 - 1e-9) {
        r.vertex = vc;
      } else {
        for (const auto eh : mesh.fe_range(OpenMesh::FaceHandle(g))) {
          const int a = f.edge_vertex[2 * eh.idx()], b = f.edge_vertex[2 * eh.idx() + 1];
          if ((a == other && b == vc) || (a == vc && b == other)) r.edge = eh.idx(), r.t = a == other ? u : 1 - u;
        }
      }
      if (r.found()) break;
      r.face = -1;
    }
  }
  return out;
}

}  // namespace hcut
