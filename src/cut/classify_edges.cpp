#include "cut/classify_edges.h"

#include <stdexcept>

#include "cut/homology_rank.h"
#include "cut/mesh_arrays.h"
#include "cut/prune_dangling.h"

namespace hcut {

void finish_edge_classes(const Mesh& mesh, EdgeClasses& c, const std::vector<uint8_t>& extra,
                         const ClassifyOptions& options) {
  const auto a = detail::build_mesh_arrays(mesh);
  const int ne = a.n_edges;
  c.red.assign(ne, 0);
  for (int e = 0; e < ne; ++e)
    c.red[e] = (c.green[e] || c.blue[e] || (!extra.empty() && extra[e])) ? 1 : 0;
  detail::prune_dangling_edges(a, c.red, /*keep_boundary=*/false);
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

EdgeClasses classify_edges(const Mesh& mesh, const GeodesicField& field, const ClassifyOptions& options) {
  if (field.n_edges() != mesh.n_edges())
    throw std::invalid_argument("classify_edges: the geodesic field was not computed on this mesh");
  const auto a = detail::build_mesh_arrays(mesh);
  const int ne = a.n_edges;
  EdgeClasses c;
  c.green.assign(ne, 0);
  c.blue.assign(ne, 0);
  // single_face[e]: the one face all of e's faced windows came through; -1 none, -2 several.
  std::vector<int> single_face(ne, -1);
  for (int e = 0; e < ne; ++e) {
    if (a.is_boundary_edge(e)) continue;
    const int f0 = a.edge_face[2 * e], f1 = a.edge_face[2 * e + 1];
    bool from0 = false, from1 = false;
    int face = -1;
    for (const Window* w = field.edge_windows_begin(e); w != field.edge_windows_end(e); ++w) {
      if (w->face_p < 0) continue;
      from0 |= w->face_p == f0;
      from1 |= w->face_p == f1;
      face = face == -1 ? w->face_p : (face == w->face_p ? face : -2);
    }
    c.green[e] = from0 && from1;
    single_face[e] = face;
  }
  for (int e = 0; e < ne; ++e) {
    if (a.is_boundary_edge(e) || c.green[e] || single_face[e] < 0) continue;
    const int f0 = a.edge_face[2 * e], f1 = a.edge_face[2 * e + 1];
    if (single_face[e] != f0 && single_face[e] != f1) continue;  // not a face of e: not this rule
    const int fbar = single_face[e] == f0 ? f1 : f0;
    bool blue = true;
    for (int k = 0; k < 3 && blue; ++k) {
      const int ek = a.face_edge[3 * fbar + k];
      if (ek == e || c.green[ek]) continue;
      for (const Window* w = field.edge_windows_begin(ek); w != field.edge_windows_end(ek); ++w)
        if (w->edge_p == e) { blue = false; break; }
    }
    c.blue[e] = blue;
  }
  finish_edge_classes(mesh, c, {}, options);
  return c;
}

std::vector<uint8_t> crossing_queue_class(const EdgeClasses& classes) {
  std::vector<uint8_t> q(classes.red.size(), 0);
  for (std::size_t e = 0; e < q.size(); ++e)
    q[e] = classes.red[e] ? 2 : (classes.yellow[e] ? 1 : 0);
  return q;
}

}  // namespace hcut
