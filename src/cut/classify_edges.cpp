#include "cut/classify_edges.h"

#include <stdexcept>

#include "cut/homology_rank.h"
#include "cut/mesh_arrays.h"
#include "cut/prune_dangling.h"

namespace hcut {

namespace {

void finish(const detail::MeshArrays& a, const Mesh& mesh, EdgeClasses& c, const std::vector<uint8_t>& extra,
            const ClassifyOptions& options) {
  const int ne = a.n_edges;
  c.red.assign(ne, 0);
  for (int e = 0; e < ne; ++e)
    c.red[e] = (c.green[e] || c.blue[e] || (!extra.empty() && extra[e])) ? 1 : 0;
  detail::prune_dangling_edges(a, c.red, /*keep_boundary_edges=*/false);
  c.yellow.assign(ne, 0);
  for (int f = 0; f < a.n_faces; ++f) {
    const int* fe = &a.face_edge[3 * f];
    if (!(c.red[fe[0]] || c.red[fe[1]] || c.red[fe[2]])) continue;
    for (int k = 0; k < 3; ++k)
      if (!c.red[fe[k]]) c.yellow[fe[k]] = 1;
  }
  c.n_green = c.n_blue = c.n_red = c.n_yellow = 0;
  for (int e = 0; e < ne; ++e) {
    c.n_green += c.green[e] != 0;
    c.n_blue += c.blue[e] != 0;
    c.n_red += c.red[e] != 0;
    c.n_yellow += c.yellow[e] != 0;
  }
  c.h1_red = c.h1_rho = -1;
  if (options.compute_homology) {
    HomologyRanker ranker(mesh);
    c.h1_red = ranker.rank(c.red);
    std::vector<uint8_t> rho(ne);
    for (int e = 0; e < ne; ++e) rho[e] = c.red[e] || c.yellow[e];
    c.h1_rho = ranker.rank(rho);
  }
}

// The other two edges of face f besides e, in face order.
inline void other_edges(const detail::MeshArrays& a, int f, int e, int& x, int& y) {
  const int* fe = &a.face_edge[3 * f];
  if (fe[0] == e) x = fe[1], y = fe[2];
  else if (fe[1] == e) x = fe[2], y = fe[0];
  else x = fe[0], y = fe[1];
}

}  // namespace

void finish_edge_classes(const Mesh& mesh, EdgeClasses& c, const std::vector<uint8_t>& extra,
                         const ClassifyOptions& options) {
  const auto a = detail::build_mesh_arrays(mesh);
  if (c.green.size() != static_cast<std::size_t>(a.n_edges) || c.blue.size() != c.green.size())
    throw std::invalid_argument("finish_edge_classes: green/blue do not match the mesh");
  finish(a, mesh, c, extra, options);
}

EdgeClasses classify_edges(const Mesh& mesh, const GeodesicField& field, const ClassifyOptions& options) {
  if (field.n_edges() != mesh.n_edges())
    throw std::invalid_argument("classify_edges: the geodesic field was not computed on this mesh");
  const auto a = detail::build_mesh_arrays(mesh);
  const int ne = a.n_edges;
  EdgeClasses c;
  c.green.assign(ne, 0);
  c.blue.assign(ne, 0);
  // One pass over the windows. single_face[e]: the one face all of e's faced windows came through
  // (-1 none, -2 several). fed[e]: bit k set when a window on e has edge_p == the k-th of e's four
  // face neighbours (the two other edges of face 0, then of face 1), i.e. that edge's window went
  // on across the shared face onto e.
  std::vector<int> single_face(ne, -1);
  std::vector<uint8_t> fed(ne, 0);
  for (int e = 0; e < ne; ++e) {
    const bool boundary = a.is_boundary_edge(e);
    const int f0 = a.edge_face[2 * e], f1 = a.edge_face[2 * e + 1];
    int nb[4] = {-1, -1, -1, -1};
    if (f0 >= 0) other_edges(a, f0, e, nb[0], nb[1]);
    if (f1 >= 0) other_edges(a, f1, e, nb[2], nb[3]);
    bool from0 = false, from1 = false;
    int face = -1;
    uint8_t mask = 0;
    for (const Window* w = field.edge_windows_begin(e); w != field.edge_windows_end(e); ++w) {
      const int fp = w->face_p, ep = w->edge_p;
      if (ep >= 0) mask |= (ep == nb[0]) | (ep == nb[1]) << 1 | (ep == nb[2]) << 2 | (ep == nb[3]) << 3;
      if (fp < 0) continue;
      from0 |= fp == f0;
      from1 |= fp == f1;
      face = face == -1 ? fp : (face == fp ? face : -2);
    }
    fed[e] = mask;
    if (boundary) continue;  // boundary edges are never green or blue
    c.green[e] = from0 && from1;
    single_face[e] = face;
  }
  // Blue: every other edge ek of the far face f̄ is green or was not fed by e.
  for (int e = 0; e < ne; ++e) {
    if (a.is_boundary_edge(e) || c.green[e] || single_face[e] < 0) continue;
    const int f0 = a.edge_face[2 * e], f1 = a.edge_face[2 * e + 1];
    if (single_face[e] != f0 && single_face[e] != f1) continue;  // not a face of e: not this rule
    const int fbar = single_face[e] == f0 ? f1 : f0;
    int ek[2];
    other_edges(a, fbar, e, ek[0], ek[1]);
    bool blue = true;
    for (int i = 0; i < 2 && blue; ++i) {
      const int x = ek[i];
      if (c.green[x]) continue;
      // Which of x's neighbour slots is e (through face fbar)?
      const int side = a.edge_face[2 * x] == fbar ? 0 : 2;
      int n0, n1;
      other_edges(a, fbar, x, n0, n1);
      const int bit = side + (n0 == e ? 0 : 1);
      if (fed[x] >> bit & 1) blue = false;
    }
    c.blue[e] = blue;
  }
  finish(a, mesh, c, {}, options);
  return c;
}

std::vector<uint8_t> crossing_queue_class(const EdgeClasses& classes) {
  std::vector<uint8_t> q(classes.red.size(), 0);
  for (std::size_t e = 0; e < q.size(); ++e)
    q[e] = classes.red[e] ? 2 : (classes.yellow[e] ? 1 : 0);
  return q;
}

}  // namespace hcut
