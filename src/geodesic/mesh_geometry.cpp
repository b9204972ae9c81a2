// build_geometry: see detail/mesh_geometry.h.
#include "geodesic/detail/mesh_geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geodesic/detail/tolerances.h"
#include "mesh/errors.h"

namespace hcut::geodesic_detail {

Geometry build_geometry(const Mesh& mesh, const MeshConnectivity& c) {
  Geometry g;
  g.nv = c.n_vertices;
  g.ne = c.n_edges;
  g.nf = c.n_faces;
  const int nh = 2 * g.ne;
  g.he.assign(nh, Geometry::Halfedge{-1, -1, -1, -1, 0.0, 0.0});
  for (int h = 0; h < nh; ++h) {
    g.he[h].to = c.halfedge_to[h];
    g.he[h].face = c.halfedge_face[h];
    g.he[h].next = c.halfedge_next[h];
  }
  for (int h = 0; h < nh; ++h)
    if (const int n = g.he[h].next; n >= 0) g.he[h].next2 = g.he[n].next;
  BulkVector<Vec3> p(g.nv);
  for (int v = 0; v < g.nv; ++v) p[v] = mesh.point(OpenMesh::VertexHandle(v));
  if (g.nv > 0) {
    Vec3 lo = p[0], hi = p[0];
    for (const Vec3& q : p) {
      lo.minimize(q);
      hi.maximize(q);
    }
    g.diagonal = (hi - lo).norm();
  }
  g.len.resize(g.ne);
  for (int e = 0; e < g.ne; ++e) g.len[e] = c.edge_length[e];

  g.v_begin.assign(g.nv + 1, 0);
  for (int h = 0; h < nh; ++h) ++g.v_begin[g.from(h) + 1];
  for (int v = 0; v < g.nv; ++v) g.v_begin[v + 1] += g.v_begin[v];
  g.v_out.resize(nh);
  std::vector<uint32_t> fill(g.v_begin.begin(), g.v_begin.end() - 1);
  for (int h = 0; h < nh; ++h) g.v_out[fill[g.from(h)]++] = h;

  g.pseudo.assign(g.nv, 0);
  g.boundary.assign(g.nv, 0);
  for (int h = 0; h < nh; ++h) {
    if (g.he[h].face < 0) {
      g.boundary[g.he[h].to] = g.boundary[g.from(h)] = 1;
      continue;
    }
    const int e = h >> 1;
    const Vec3& a = p[g.he[2 * e + 1].to];
    const Vec3& b = p[g.he[2 * e].to];
    const int apex = g.he[g.he[h].next].to;
    const Vec3 ab = b - a, ac = p[apex] - a;
    const double L = g.len[e];
    if (L > 0) {
      g.he[h].apex_x = (ab | ac) / L;
      g.he[h].apex_y = (ab % ac).norm() / L;
    } else {
      g.he[h].apex_x = 0;
      g.he[h].apex_y = ac.norm();
    }
    const double lu = g.len[g.he[g.he[h].next].next >> 1], lw = g.len[g.he[h].next >> 1];
    const double longest = std::max({L, lu, lw});
    if (std::min({L, lu, lw, g.he[h].apex_y}) <= kThinFace * longest) g.thin_faces = true;
    if (L <= kDegenerate * longest || g.he[h].apex_y <= kDegenerate * longest || lu <= kDegenerate * longest ||
        lw <= kDegenerate * longest) {
      g.pseudo[apex] = g.pseudo[g.from(h)] = g.pseudo[g.he[h].to] = 1;
    }
  }
  // Saddles: total angle above 2π. The corner at v in the face of an outgoing halfedge h is the one
  // opposite next(h).
  const double threshold = 2 * std::numbers::pi * (1 - kFlatTol);
  for (int v = 0; v < g.nv; ++v) {
    if (g.boundary[v]) {
      g.pseudo[v] = 1;
      continue;
    }
    if (g.v_begin[v] == g.v_begin[v + 1]) continue;  // no face
    double angle = 0;
    for (uint32_t k = g.v_begin[v]; k < g.v_begin[v + 1]; ++k) angle += c.corner_angle[g.he[g.v_out[k]].next];
    if (angle > threshold) g.pseudo[v] = 1;
    g.sharpest_cone = std::min(g.sharpest_cone, angle);
  }
  return g;
}

BulkVector<ApexFrame> build_apex_frames(const Mesh& mesh, const Geometry& g) {
  const int nh = 2 * g.ne;
  BulkVector<ApexFrame> frames(nh);
  for (int h = 0; h < nh; ++h) {
    frames[h] = ApexFrame{0, 0, 0};
    if (g.he[h].face < 0) continue;
    const Vec3 a = mesh.point(OpenMesh::VertexHandle(g.from(h)));
    const Vec3 b = mesh.point(OpenMesh::VertexHandle(g.he[h].to));
    const Vec3 c = mesh.point(OpenMesh::VertexHandle(g.he[g.he[h].next].to));
    const Vec3 ab = b - a, ac = c - a, bc = c - b;
    const double L = g.len[h >> 1];
    if (!(L > 0)) {
      frames[h].y = ac.norm();
      continue;
    }
    frames[h].x_from = (ab | ac) / L;
    frames[h].x_to = -(ab | bc) / L;
    frames[h].y = (ac.sqrnorm() <= bc.sqrnorm() ? (ab % ac).norm() : (ab % bc).norm()) / L;
  }
  return frames;
}

double median_edge_length(const Geometry& g) {
  std::vector<double> len;
  len.reserve(g.len.size());
  for (double l : g.len)
    if (l > 0 && std::isfinite(l)) len.push_back(l);
  if (len.empty()) return 1.0;
  const auto mid = len.begin() + len.size() / 2;
  std::nth_element(len.begin(), mid, len.end());
  return *mid;
}

}  // namespace hcut::geodesic_detail
