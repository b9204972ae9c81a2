#include "cut/classify_edges.h"

#include <stdexcept>
#include <string>

#include "cut/homology_rank.h"
#include "cut/prune_dangling.h"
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

// What the windows of one edge say (see classify_edges): mask bit k set when some window's
// edge_p == nb[k]; count[j] = the number of windows with face_p == fs[j].
struct WindowScan {
  unsigned mask;
  int count[3];
};

#if defined(__GNUC__) || defined(__clang__)
// Four lanes at once (GCC / Clang vector extensions, SSE2 or NEON): the loop has no branch but
// its exit, and is the inner loop of the whole classification.
typedef int Int4 __attribute__((vector_size(16)));
inline WindowScan scan_windows(const Window* w, const Window* end, const int nb[4], const int fs[3]) {
  const Int4 nbv = {nb[0], nb[1], nb[2], nb[3]}, fsv = {fs[0], fs[1], fs[2], fs[2]};
  Int4 hit = {0, 0, 0, 0}, cnt = {0, 0, 0, 0};
  for (; w != end; ++w) {
    const int ep = w->edge_p, fp = w->face_p;
    const Int4 epv = {ep, ep, ep, ep}, fpv = {fp, fp, fp, fp};
    hit |= epv == nbv;  // lanes are 0 or -1
    cnt -= fpv == fsv;
  }
  const Int4 bits = hit & Int4{1, 2, 4, 8};
  return {unsigned(bits[0] | bits[1] | bits[2] | bits[3]), {cnt[0], cnt[1], cnt[2]}};
}
#else
inline WindowScan scan_windows(const Window* w, const Window* end, const int nb[4], const int fs[3]) {
  WindowScan r{0, {0, 0, 0}};
  for (; w != end; ++w) {
    const int ep = w->edge_p, fp = w->face_p;
    r.mask |=
        unsigned(ep == nb[0]) | unsigned(ep == nb[1]) << 1 | unsigned(ep == nb[2]) << 2 | unsigned(ep == nb[3]) << 3;
    for (int j = 0; j < 3; ++j) r.count[j] += fp == fs[j];
  }
  return r;
}
#endif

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
  // One pass over the windows, reading only face_p and edge_p. For each edge e:
  //  - green: some window came through face f0 and some through f1 (face_p == -1, emitted from a
  //    vertex, counts for neither);
  //  - fed[e]: bit k set when a window on e has edge_p == the k-th of e's four face neighbours
  //    (the two other edges of f0 in face order after e, then of f1), i.e. that edge's window went
  //    on across the shared face onto e. Missing neighbours are -2, which no edge_p equals;
  //  - side[e]: 1 (2) when every window with a face came through f0 (f1) only: e may be blue.
  std::vector<uint8_t> fed_side(2 * static_cast<std::size_t>(ne));
  uint8_t *const fed = fed_side.data(), *const side = fed + ne;
  const Window* const windows = field.windows.data();
  const uint32_t* const begin = field.edge_begin.data();
  for (int e = 0; e < ne; ++e) {
    int f[2], nb[4];
    for (int s = 0; s < 2; ++s) {
      const int h = 2 * e + s;
      f[s] = mesh.face(h);
      nb[2 * s] = nb[2 * s + 1] = -2;
      if (f[s] < 0) continue;
      nb[2 * s] = mesh.next(h) >> 1, nb[2 * s + 1] = mesh.prev_in_face(h) >> 1;
    }
    const int fs[3] = {f[0], f[1], -1};
    const Window *w = windows + begin[e], *end = windows + begin[e + 1];
    const WindowScan r = scan_windows(w, end, nb, fs);
    fed[e] = static_cast<uint8_t>(r.mask);
    // Boundary edges are never green or blue (there f0 or f1 is -1, like the vertex windows'
    // face_p: the counts mean nothing). On an interior edge f0 != f1 >= 0, so the three counts are
    // of disjoint sets, and a window with another face makes their sum fall short.
    if (f[0] < 0 || f[1] < 0) continue;
    const bool from0 = r.count[0] > 0, from1 = r.count[1] > 0;
    const bool foreign = r.count[0] + r.count[1] + r.count[2] != static_cast<int>(end - w);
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
