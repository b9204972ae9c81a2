// Random test meshes for the stress run: generated genus-g surfaces (genus_surface.h) with random
// vertex noise and random edge flips that keep the mesh manifold, oriented and non-degenerate.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>

#include "mesh/genus_surface.h"
#include "mesh/mesh.h"

namespace hcut::reliability {

struct StressMeshOptions {
  int genus = 2;
  int resolution = 12;
  uint64_t seed = 1;
  double noise = 0.15;         // vertex displacement, as a fraction of the shortest incident edge
  double flip_fraction = 0.1;  // flip attempts per edge
};

inline double tri_area2(const Vec3& a, const Vec3& b, const Vec3& c) { return ((b - a) % (c - a)).norm(); }

// Smallest angle (radians) of triangle abc; 0 for a degenerate one.
inline double min_angle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 p[3] = {a, b, c};
  double m = M_PI;
  for (int k = 0; k < 3; ++k) {
    const Vec3 u = p[(k + 1) % 3] - p[k], v = p[(k + 2) % 3] - p[k];
    const double nu = u.norm(), nv = v.norm();
    if (nu == 0 || nv == 0) return 0;
    m = std::min(m, std::acos(std::clamp((u | v) / (nu * nv), -1.0, 1.0)));
  }
  return m;
}

inline Mesh make_stress_mesh(const StressMeshOptions& o, std::string* description = nullptr) {
  GenusSurfaceOptions g;
  g.genus = o.genus;
  g.resolution = o.resolution;
  g.seed = o.seed;  // another sub-cell offset of the sampling grid: another triangulation
  g.improvement_rounds = 3;
  Mesh m = make_genus_surface(g).mesh;
  std::mt19937_64 rng(o.seed * 7919 + static_cast<uint64_t>(o.genus));
  std::uniform_real_distribution<double> u(-1.0, 1.0);

  // Noise: each vertex moves by up to noise * (shortest incident edge), kept only if no incident
  // face gets a smallest angle under 5 degrees or turns its normal by more than 60 degrees.
  for (auto v : m.vertices()) {
    double shortest = 1e300;
    for (auto h : m.voh_range(v)) shortest = std::min(shortest, m.calc_edge_length(h));
    const Vec3 old = m.point(v);
    std::vector<Vec3> normals;
    for (auto f : m.vf_range(v)) normals.push_back(m.calc_face_normal(f));
    const Vec3 d(u(rng), u(rng), u(rng));
    m.point(v) = old + d * (o.noise * shortest);
    bool ok = true;
    int i = 0;
    for (auto f : m.vf_range(v)) {
      auto it = m.cfv_iter(f);
      const Vec3 a = m.point(*it), b = m.point(*++it), c = m.point(*++it);
      if (min_angle(a, b, c) < 5 * M_PI / 180 || (m.calc_face_normal(f) | normals[i]) < 0.5) ok = false;
      ++i;
    }
    if (!ok) m.point(v) = old;
  }
  // Flips: legal (OpenMesh's is_flip_ok: the new edge does not exist), both ends keep valence >= 4,
  // the two new triangles keep a smallest angle >= 5 degrees and agree in normal with the old ones.
  const int attempts = static_cast<int>(o.flip_fraction * m.n_edges());
  std::uniform_int_distribution<int> pick(0, static_cast<int>(m.n_edges()) - 1);
  int flips = 0;
  for (int t = 0; t < attempts; ++t) {
    const auto e = m.edge_handle(pick(rng));
    if (m.is_boundary(e) || !m.is_flip_ok(e)) continue;
    const auto h0 = m.halfedge_handle(e, 0), h1 = m.halfedge_handle(e, 1);
    const auto a = m.to_vertex_handle(h0), b = m.to_vertex_handle(h1);  // the edge a-b
    const auto c = m.to_vertex_handle(m.next_halfedge_handle(h0));
    const auto d = m.to_vertex_handle(m.next_halfedge_handle(h1));
    if (m.valence(a) <= 4 || m.valence(b) <= 4) continue;
    const Vec3 pa = m.point(a), pb = m.point(b), pc = m.point(c), pd = m.point(d);
    const Vec3 n_old = (m.calc_face_normal(m.face_handle(h0)) + m.calc_face_normal(m.face_handle(h1))).normalized();
    // Pre-check with unsigned normals (both new faces roughly like n_old); the exact orientation is
    // checked on the flipped mesh below.
    const Vec3 n1 = (pa - pd) % (pc - pd), n2 = (pb - pc) % (pd - pc);
    if (min_angle(pc, pd, pa) < 5 * M_PI / 180 || min_angle(pd, pc, pb) < 5 * M_PI / 180) continue;
    if (n1.norm() == 0 || n2.norm() == 0) continue;
    const double s1 = (n1.normalized() | n_old), s2 = (n2.normalized() | n_old);
    if (std::fabs(s1) < 0.5 || std::fabs(s2) < 0.5 || (s1 > 0) != (s2 > 0)) continue;
    m.flip(e);
    // Check the orientation of the result the exact way: every new face agrees with n_old.
    bool ok = true;
    for (auto h : {m.halfedge_handle(e, 0), m.halfedge_handle(e, 1)})
      if ((m.calc_face_normal(m.face_handle(h)) | n_old) < 0.5) ok = false;
    if (!ok) {
      m.flip(e);  // flipping back restores the two faces
      continue;
    }
    ++flips;
  }
  if (description)
    *description = "genus " + std::to_string(o.genus) + " res " + std::to_string(o.resolution) + " seed " +
                   std::to_string(o.seed) + " (" + std::to_string(m.n_faces()) + " faces, " + std::to_string(flips) +
                   " flips)";
  return m;
}

}  // namespace hcut::reliability
