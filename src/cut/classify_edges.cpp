#include "cut/classify_edges.h"

#include <stdexcept>
#include <string>

#include "cut/homology_rank.h"
#include "cut/prune_dangling.h"
#include "geodesic/edge_summary.h"
#include "mesh/errors.h"

namespace hcut {

namespace {

void finish(const MeshConnectivity& mesh, EdgeClasses& c, const std::vector<uint8_t>& extra,
            const ClassifyOptions& options) {
  const int ne = mesh.n_edges;
  c.red.resize(ne);
  {
    const uint8_t *green = c.green.data(), *blue = c.blue.data(), *more = extra.empty() ? nullptr : extra.data();
    uint8_t* red = c.red.data();
    if (!more)
      for (int e = 0; e < ne; ++e) red[e] = (green[e] | blue[e]) != 0;
    else
      for (int e = 0; e < ne; ++e) red[e] = (green[e] | blue[e] | more[e]) != 0;
  }
  detail::prune_dangling_edges(mesh, c.red, /*keep_boundary_edges=*/false);
  // Yellow: the edges that share a face with a red edge and are not red, found from the red
  // edges' two faces.
  c.yellow.assign(ne, 0);
  const uint8_t* red = c.red.data();
  uint8_t* yellow = c.yellow.data();
  for (int e = 0; e < ne; ++e) {
    if (!red[e]) continue;
    for (int s = 0; s < 2; ++s) {
      const int h = 2 * e + s;
      if (mesh.face(h) < 0) continue;
      const int x = mesh.next(h) >> 1, y = mesh.prev_in_face(h) >> 1;
      yellow[x] |= !red[x];
      yellow[y] |= !red[y];
    }
  }
  int n_green = 0, n_blue = 0, n_red = 0, n_yellow = 0;
  const uint8_t *green = c.green.data(), *blue = c.blue.data();
  for (int e = 0; e < ne; ++e) {
    n_green += green[e] != 0;
    n_blue += blue[e] != 0;
    n_red += red[e];
    n_yellow += yellow[e];
  }
  c.n_green = n_green, c.n_blue = n_blue, c.n_red = n_red, c.n_yellow = n_yellow;
  c.h1_red = c.h1_rho = -1;
  if (options.compute_homology) {
    HomologyRanker ranker(mesh);
    c.h1_red = ranker.rank(c.red);
    std::vector<uint8_t> rho(ne);
    for (int e = 0; e < ne; ++e) rho[e] = c.red[e] || c.yellow[e];
    c.h1_rho = ranker.rank(rho);
  }
}

}  // namespace

void finish_edge_classes(const MeshConnectivity& mesh, EdgeClasses& c, const std::vector<uint8_t>& extra,
                         const ClassifyOptions& options) {
  if (c.green.size() != static_cast<std::size_t>(mesh.n_edges) || c.blue.size() != c.green.size() ||
      (!extra.empty() && extra.size() != c.green.size()))
    throw std::invalid_argument("finish_edge_classes: green/blue do not match the mesh");
  finish(mesh, c, extra, options);
}

EdgeClasses classify_edges(const Mesh& mesh, const GeodesicField& field, const ClassifyOptions& options) {
  if (field.n_edges() != mesh.n_edges())
    throw std::invalid_argument("classify_edges: the geodesic field was not computed on this mesh");
  return classify_edges(build_mesh_connectivity(mesh), field, options);
}

EdgeClasses classify_edges(const MeshConnectivity& mesh, const GeodesicField& field, const ClassifyOptions& options) {
  if (field.n_edges() != static_cast<std::size_t>(mesh.n_edges))
    throw std::invalid_argument("classify_edges: the geodesic field was not computed on this mesh");
  const int ne = mesh.n_edges;
  EdgeClasses c;
  c.green.assign(ne, 0);
  c.blue.assign(ne, 0);
  // One pass over the edges' summaries (edge_summary.h: computed here from the windows, which it
  // reads only for face_p and edge_p, or as the engine wrote them when it kept no windows). For
  // each edge e:
  //  - green: some window came through face f0 and some through f1 (face_p == -1, emitted from a
  //    vertex, counts for neither);
  //  - fed[e]: bit k set when a window on e has edge_p == the k-th of e's four face neighbours
  //    (the two other edges of f0 in face order after e, then of f1), i.e. that edge's window went
  //    on across the shared face onto e;
  //  - side[e]: 1 (2) when every window with a face came through f0 (f1) only: e may be blue.
  std::vector<uint8_t> fed_side(2 * static_cast<std::size_t>(ne));
  uint8_t *const fed = fed_side.data(), *const side = fed + ne;
  const bool kept = field.windows_kept;
  if (!kept && field.edge_summary.size() != static_cast<std::size_t>(ne))
    throw std::invalid_argument("classify_edges: the field has neither windows nor edge summaries");
  const Window* const windows = field.windows.data();
  const uint32_t* const begin = field.edge_begin.data();
  for (int e = 0; e < ne; ++e) {
    EdgeNeighbours nb;
    for (int s = 0; s < 2; ++s) {
      const int h = 2 * e + s;
      nb.face[s] = mesh.face(h);
      nb.edge[2 * s] = nb.edge[2 * s + 1] = -2;
      if (nb.face[s] < 0) continue;
      nb.edge[2 * s] = mesh.next(h) >> 1, nb.edge[2 * s + 1] = mesh.prev_in_face(h) >> 1;
    }
    const EdgeSummary r =
        kept ? summarize_edge_windows(windows + begin[e], windows + begin[e + 1], nb) : field.edge_summary[e];
    fed[e] = r.fed;
    // Boundary edges are never green or blue (there f0 or f1 is -1, like the vertex windows'
    // face_p: the face bits mean nothing). On an interior edge f0 != f1 >= 0, and a window with
    // another face (faces bit 2) keeps e from being blue.
    if (nb.face[0] < 0 || nb.face[1] < 0) continue;
    const bool from0 = (r.faces & 1) != 0, from1 = (r.faces & 2) != 0;
    const bool foreign = (r.faces & 4) != 0;
    c.green[e] = from0 && from1;
    side[e] = (from0 != from1 && !foreign) ? (from0 ? 1 : 2) : 0;
  }
  // Blue: e's faced windows all came through one face; with f̄ its other face, each other edge x
  // of f̄ is green or was not fed by e. In f̄'s face order e comes after x0 = edge(next(h̄)), so e is
  // x0's second neighbour slot there, and before x1 = edge(prev(h̄)), its first slot; which pair of
  // slots (face 0 or face 1 of x) is the side of x's halfedge in f̄.
  for (int e = 0; e < ne; ++e) {
    if (!side[e]) continue;
    const int hbar = 2 * e + (side[e] == 1 ? 1 : 0);
    const int h0 = mesh.next(hbar), h1 = mesh.prev_in_face(hbar);
    const int x0 = h0 >> 1, x1 = h1 >> 1;
    const int bit0 = 2 * (h0 & 1) + 1, bit1 = 2 * (h1 & 1);
    const bool ok0 = c.green[x0] || !(fed[x0] >> bit0 & 1);
    const bool ok1 = c.green[x1] || !(fed[x1] >> bit1 & 1);
    c.blue[e] = ok0 && ok1;
  }
  finish(mesh, c, {}, options);
  return c;
}

std::vector<uint8_t> crossing_queue_class(const EdgeClasses& classes) {
  std::vector<uint8_t> q(classes.red.size(), 0);
  for (std::size_t e = 0; e < q.size(); ++e) q[e] = classes.red[e] ? 2 : (classes.yellow[e] ? 1 : 0);
  return q;
}

}  // namespace hcut
