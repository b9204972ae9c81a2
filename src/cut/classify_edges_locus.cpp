#include "cut/classify_edges_locus.h"

#include <cmath>
#include <stdexcept>

#include "cut/mesh_arrays.h"

namespace hcut {

namespace {

// Vertex rule: v is a locus vertex when two windows on its incident edges reach v with the exact
// distance d(v) from directions that differ by more than the threshold (two distinct shortest
// paths). Directions are polar angles in v's star (corner angles summed counter-clockwise), so
// windows on different edges compare. An edge joining two locus vertices is marked: this is where
// the cut locus runs along edges and through vertices (symmetric meshes), which no window boundary
// inside an edge shows.
void mark_locus_vertex_edges(const Mesh& mesh, const GeodesicField& field, const LocusOptions& options,
                             std::vector<uint8_t>& jump) {
  const int nv = static_cast<int>(mesh.n_vertices());
  std::vector<uint8_t> locus(nv, 0);
  std::vector<double> phis;
  for (auto vh : mesh.vertices()) {
    const int v = vh.idx();
    if (mesh.is_boundary(vh) || v == field.source) continue;
    const double dv = field.vertex_distance[v];
    if (!std::isfinite(dv)) continue;
    // Polar angle of each outgoing halfedge, counter-clockwise: h -> opposite(prev(h)).
    phis.clear();
    const auto h_start = mesh.halfedge_handle(vh);
    auto h = h_start;
    double theta = 0;
    do {
      const int e = mesh.edge_handle(h).idx();
      const bool v_is_a = (h.idx() & 1) == 0;  // halfedge(e, 0) starts at A
      const double L = field.edge_length[e];
      const Window* begin = field.edge_windows_begin(e);
      const Window* end = field.edge_windows_end(e);
      if (begin != end) {
        const Window& w = v_is_a ? *begin : *(end - 1);
        const double x = v_is_a ? 0.0 : L;
        const double scale = dv + L;
        if (w.distance_at(x) <= dv + 1e-9 * scale) {
          const double dx = v_is_a ? w.sx : L - w.sx;  // source relative to v, along v -> other end
          if (dx * dx + w.sy * w.sy > 1e-24 * scale * scale) {
            const double alpha = std::atan2(w.sy, dx);
            const int fh = mesh.face_handle(h).idx();
            phis.push_back(w.face_p < 0 ? theta : (w.face_p == fh ? theta + alpha : theta - alpha));
          }
        }
      }
      // Corner angle at v in face(h) = (v, to(h), from(prev(h))).
      const auto p0 = mesh.point(vh), p1 = mesh.point(mesh.to_vertex_handle(h)),
                 p2 = mesh.point(mesh.from_vertex_handle(mesh.prev_halfedge_handle(h)));
      const auto u1 = p1 - p0, u2 = p2 - p0;
      theta += std::atan2(OpenMesh::cross(u1, u2).norm(), OpenMesh::dot(u1, u2));
      h = mesh.opposite_halfedge_handle(mesh.prev_halfedge_handle(h));
    } while (h != h_start);
    const double total = theta;
    for (std::size_t i = 0; i < phis.size() && !locus[v]; ++i)
      for (std::size_t j = i + 1; j < phis.size(); ++j) {
        double d = std::fmod(std::fabs(phis[i] - phis[j]), total);
        d = std::min(d, total - d);
        if (d > options.angle_threshold) { locus[v] = 1; break; }
      }
  }
  // Where the locus passes through v between two faces, the jump edges on either side are the
  // edges opposite v: join them to v (in each face whose opposite edge jumps) so the detected set
  // stays connected through v.
  std::vector<uint8_t> add(jump.size(), 0);
  for (auto eh : mesh.edges()) {
    const auto h = mesh.halfedge_handle(eh, 0);
    if (locus[mesh.from_vertex_handle(h).idx()] && locus[mesh.to_vertex_handle(h).idx()] && !mesh.is_boundary(eh))
      add[eh.idx()] = 1;
  }
  for (auto fh : mesh.faces())
    for (auto h : mesh.fh_range(fh)) {
      const int v = mesh.from_vertex_handle(mesh.prev_halfedge_handle(h)).idx();  // opposite h
      if (!locus[v] || !jump[mesh.edge_handle(h).idx()]) continue;
      add[mesh.edge_handle(mesh.next_halfedge_handle(h)).idx()] = 1;
      add[mesh.edge_handle(mesh.prev_halfedge_handle(h)).idx()] = 1;
    }
  for (std::size_t e = 0; e < jump.size(); ++e) jump[e] |= add[e];
}

}  // namespace

EdgeClasses classify_edges_locus(const Mesh& mesh, const GeodesicField& field, const LocusOptions& options) {
  if (field.n_edges() != mesh.n_edges())
    throw std::invalid_argument("classify_edges_locus: the geodesic field was not computed on this mesh");
  if (!(options.angle_threshold > 0 && options.angle_threshold < 3.14159265358979323846))
    throw std::invalid_argument("classify_edges_locus: angle_threshold must be in (0, pi)");
  // The paper's green edges first (and the blue flags, which the locus rule does not use).
  EdgeClasses c = classify_edges(mesh, field, {.compute_homology = false});
  const auto a = detail::build_mesh_arrays(mesh);
  const int ne = a.n_edges;
  c.blue.assign(ne, 0);
  c.jump.assign(ne, 0);
  const double cos_threshold = std::cos(options.angle_threshold);
  for (int e = 0; e < ne; ++e) {
    if (a.is_boundary_edge(e)) continue;
    const int f0 = a.edge_face[2 * e];
    const Window* begin = field.edge_windows_begin(e);
    const Window* end = field.edge_windows_end(e);
    const double L = field.edge_length[e];
    // Windows narrower than 1e-9 L are skipped (the neighbours either side are compared): such a
    // sliver, e.g. from a pseudo-source at the edge's endpoint, ties with its neighbours only up to
    // rounding and has no meaningful direction. So is a narrow window (< 1e-6 L) whose distance at
    // its middle is above a neighbour's distance function there (a non-minimal sliver left by
    // propagation): it is not where the shortest paths come from.
    const double min_width = 1e-9 * L;
    auto suspect = [&](const Window* v) {
      if (v->b1 - v->b0 < min_width) return true;
      // Only narrow windows: a neighbour's formula may legitimately be lower beyond its own range
      // (behind a saddle, where its straight line is not a path), so wide windows are never judged.
      if (v->b1 - v->b0 > 1e-6 * L) return false;
      const double m = 0.5 * (v->b0 + v->b1), d = v->distance_at(m), tol = 1e-9 * (d + L);
      if (v != begin && (v - 1)->distance_at(m) < d - tol) return true;
      if (v + 1 != end && (v + 1)->distance_at(m) < d - tol) return true;
      return false;
    };
    const Window* prev = nullptr;
    for (const Window* v = begin; v != end && !c.jump[e]; ++v) {
      if (suspect(v)) continue;
      const Window* w = prev;
      prev = v;
      if (!w) continue;
      const double x = 0.5 * (w->b1 + v->b0);
      // Arrival directions at (x, 0) in the frame whose y axis points to face 0.
      const double wy = w->face_p == f0 ? w->sy : -w->sy, vy = v->face_p == f0 ? v->sy : -v->sy;
      const double ux = x - w->sx, uy = -wy, tx = x - v->sx, ty = -vy;
      const double nu = std::sqrt(ux * ux + uy * uy), nt = std::sqrt(tx * tx + ty * ty);
      // A pseudo-source at the meeting point itself (an endpoint vertex): no direction there;
      // the meeting is at a vertex (the vertex rule below).
      const double tiny = 1e-9 * L;
      if (nu <= tiny || nt <= tiny) continue;
      const double cosang = (ux * tx + uy * ty) / (nu * nt);
      if (cosang < cos_threshold) c.jump[e] = 1;
    }
  }
  if (options.vertex_rule) mark_locus_vertex_edges(mesh, field, options, c.jump);
  std::vector<uint8_t> detected(ne, 0);
  c.n_jump = 0;
  for (int e = 0; e < ne; ++e) {
    c.n_jump += c.jump[e];
    detected[e] = c.jump[e] || (options.include_green && c.green[e]);
  }
  EdgeClasses out = c;
  if (!options.include_green) out.green.assign(ne, 0);
  finish_edge_classes(mesh, out, detected, options.classify);
  if (!options.include_green) out.green = c.green;  // report the paper's green regardless
  out.n_green = 0;
  for (int e = 0; e < ne; ++e) out.n_green += out.green[e];
  return out;
}

}  // namespace hcut
