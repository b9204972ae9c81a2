#include "cut/classify_edges_locus.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>

#include "mesh/mesh_connectivity.h"

namespace hcut {

namespace {

// ---- Crossing cocycles -------------------------------------------------------------------------
// c(e) in Z2^n, one bit per loop of a homology basis: bit l is set when e lies on the primal
// generator cycle gamma_l (tree-cotree: T a spanning forest of the edges, T* one of the dual graph
// on the other edges, gamma_l = l + the T path between l's ends for each edge l left over). For a
// closed curve crossing edges transversally, the sum of c over the crossed edges is its vector of
// Z2 intersection numbers with the gamma_l, which is zero exactly when the curve is null-homologous
// on a closed surface (the intersection form is non-degenerate). Around a vertex the sum is zero
// (gamma_l meets it in an even number of edges), so the sum along a path does not change when the
// path is pushed across a vertex.
struct Cocycles {
  int words = 0;               // 64-bit words per class (0 on a sphere: nothing to compare)
  std::vector<uint64_t> bits;  // words per edge
  const uint64_t* of(int e) const { return bits.data() + static_cast<std::size_t>(e) * words; }
};

Cocycles crossing_cocycles(const MeshConnectivity& a) {
  const int nv = a.n_vertices, ne = a.n_edges, nf = a.n_faces;
  std::vector<int> parent_edge(nv, -2), depth(nv, 0);
  std::vector<uint8_t> in_tree(ne, 0), in_cotree(ne, 0);
  std::vector<int> queue;
  queue.reserve(std::max(nv, nf));
  for (int r = 0; r < nv; ++r) {
    if (parent_edge[r] != -2) continue;
    parent_edge[r] = -1;
    queue.assign(1, r);
    for (std::size_t i = 0; i < queue.size(); ++i) {
      const int v = queue[i];
      for (int k = a.vertex_begin[v]; k < a.vertex_begin[v + 1]; ++k) {
        const int e = a.vertex_edges[k], w = a.other_vertex(e, v);
        if (parent_edge[w] != -2) continue;
        parent_edge[w] = e, depth[w] = depth[v] + 1, in_tree[e] = 1;
        queue.push_back(w);
      }
    }
  }
  std::vector<uint8_t> seen(nf, 0);
  for (int r = 0; r < nf; ++r) {
    if (seen[r]) continue;
    seen[r] = 1;
    queue.assign(1, r);
    for (std::size_t i = 0; i < queue.size(); ++i) {
      const int f = queue[i];
      for (int k = 0; k < 3; ++k) {
        const int e = a.face_edge[3 * f + k];
        if (in_tree[e] || a.is_boundary_edge(e)) continue;
        const int g = a.edge_face[2 * e] == f ? a.edge_face[2 * e + 1] : a.edge_face[2 * e];
        if (seen[g]) continue;
        seen[g] = 1, in_cotree[e] = 1;
        queue.push_back(g);
      }
    }
  }
  std::vector<int> loops;
  for (int e = 0; e < ne; ++e)
    if (!in_tree[e] && !in_cotree[e]) loops.push_back(e);
  Cocycles c;
  c.words = static_cast<int>((loops.size() + 63) / 64);
  c.bits.assign(static_cast<std::size_t>(ne) * c.words, 0);
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const uint64_t bit = uint64_t{1} << (l % 64);
    const std::size_t word = l / 64;
    auto flip = [&](int e) { c.bits[static_cast<std::size_t>(e) * c.words + word] ^= bit; };
    flip(loops[l]);
    int u = a.edge_vertex[2 * loops[l]], v = a.edge_vertex[2 * loops[l] + 1];
    auto up = [&](int& x) {
      flip(parent_edge[x]);
      x = a.other_vertex(parent_edge[x], x);
    };
    while (depth[u] > depth[v]) up(u);
    while (depth[v] > depth[u]) up(v);
    while (u != v) up(u), up(v);
  }
  return c;
}

// One shortest path reaching a vertex v: its polar angle in v's star (corner angles summed
// counter-clockwise from v's first outgoing halfedge), the window carrying it and how: the path
// arrives at v inside face `face`, having crossed `cross_edge` (-1: none) after the window's edge.
struct ArrivalRef {
  double phi;
  int window;
  int face;
  int cross_edge;
};

// ---- Path classes of the windows ---------------------------------------------------------------
// Every window stands for a family of geodesics from v_s; its class is the sum of c over the edges
// those paths cross before reaching the window's edge (the same for the whole family). Paths
// through a pseudo-source vertex p are pushed off p on one side: leaving p into face f adds the
// crossings of p's incident edges met going counter-clockwise from p's first face to f (prefix(p,
// f)); base(p) is the arrival class at p normalised the same way, so a path via p into f has class
// base(p) + prefix(p, f) whichever side p's own path arrived from. Two paths to one point whose
// classes differ (after normalising to one side of the edge) go round the surface differently:
// their loop is not null-homologous, so the point is on the cut locus however small the angle
// between their directions, and on the part of it that carries the handle loops.
class PathClasses {
 public:
  PathClasses(const Mesh& mesh, const GeodesicField& field, const MeshConnectivity& a)
      : mesh_(mesh), field_(field), a_(a), coc_(crossing_cocycles(a)), words_(coc_.words) {
    if (words_ == 0) return;
    const std::size_t nw = field.windows.size();
    edge_of_.resize(nw);
    for (int e = 0; e < a.n_edges; ++e)
      for (uint32_t i = field.edge_begin[e]; i < field.edge_begin[e + 1]; ++i) edge_of_[i] = e;
    state_.assign(nw, 0);
    parent_.assign(nw, -1);
    cls_.assign(nw * words_, 0);
    base_.assign(static_cast<std::size_t>(a.n_vertices) * words_, 0);
    base_ok_.assign(a.n_vertices, 0);
  }

  bool enabled() const { return words_ > 0; }
  int words() const { return words_; }

  // Pseudo-sources in increasing distance: the arrivals at p come from windows rooted at
  // pseudo-sources strictly closer than p, which are then done.
  void compute_bases(const std::vector<std::vector<ArrivalRef>>& arrivals);

  // Class of window i normalised to face 0 of its edge (false when unknown).
  bool edge_class(int i, uint64_t* out) {
    if (!window_class(i)) return false;
    const Window& w = field_.windows[i];
    const int e = edge_of_[i];
    std::memcpy(out, cls(i), sizeof(uint64_t) * words_);
    if (w.face_p >= 0 && w.face_p != side0(e)) add(out, coc_.of(e));
    return true;
  }

  // Class of window i (false when unknown: no parent found, or rooted at a pseudo-source with none).
  bool window_class(int i);
  // Class of the path that arrival r carries to v, normalised to v's first face.
  bool arrival_class(int v, const ArrivalRef& r, uint64_t* out);

 private:
  void add(uint64_t* x, const uint64_t* y) const {
    for (int k = 0; k < words_; ++k) x[k] ^= y[k];
  }
  // prefix(p, f): see the class comment; f must be a face around p.
  void add_prefix(int p, int f, uint64_t* x) const {
    const auto vh = mesh_.vertex_handle(p);
    const auto h0 = mesh_.halfedge_handle(vh);
    auto h = h0;
    bool first = true;
    do {
      if (!first) add(x, coc_.of(mesh_.edge_handle(h).idx()));  // crossed to reach face(h)
      first = false;
      if (mesh_.face_handle(h).idx() == f) return;
      h = mesh_.opposite_halfedge_handle(mesh_.prev_halfedge_handle(h));
    } while (h != h0);
  }
  void set_base(int p, const uint64_t* x) {
    std::memcpy(base_.data() + static_cast<std::size_t>(p) * words_, x, sizeof(uint64_t) * words_);
    base_ok_[p] = 1;
  }

  uint64_t* cls(int i) { return cls_.data() + static_cast<std::size_t>(i) * words_; }
  // The face a radial window (along edge e, from neither face) is counted on.
  int side0(int e) const { return a_.edge_face[2 * e] >= 0 ? a_.edge_face[2 * e] : a_.edge_face[2 * e + 1]; }
  int parent(int i) const;

  const Mesh& mesh_;
  const GeodesicField& field_;
  const MeshConnectivity& a_;
  Cocycles coc_;
  int words_;
  std::vector<int> edge_of_;
  std::vector<uint8_t> state_;  // 0 not yet, 1 on the stack, 2 known, 3 unknown
  std::vector<uint64_t> cls_, base_;
  std::vector<uint8_t> base_ok_;
  std::vector<int> stack_, parent_;
};

// The window on w's edge_p whose paths w continues: the same pseudo-source and sigma, and an image
// that, unfolded across face_p into w's edge frame, is w's image. -1 when there is none (then w's
// class stays unknown and only the angle rule judges it).
int PathClasses::parent(int i) const {
  const Window& w = field_.windows[i];
  const int e = edge_of_[i], ep = w.edge_p, f = w.face_p;
  if (ep < 0 || f < 0) return -1;
  // Face f laid out in e's frame: A = (0, 0), B = (L, 0), third vertex C with y > 0 (f's side).
  const double L = field_.edge_length[e];
  const int va = field_.edge_vertex[2 * e], vb = field_.edge_vertex[2 * e + 1];
  const int* fe = &a_.face_edge[3 * f];
  int e_ac = -1, e_bc = -1;
  for (int k = 0; k < 3; ++k) {
    const int x = fe[k];
    if (x == e) continue;
    (field_.edge_vertex[2 * x] == va || field_.edge_vertex[2 * x + 1] == va ? e_ac : e_bc) = x;
  }
  if (e_ac < 0 || e_bc < 0 || (ep != e_ac && ep != e_bc)) return -1;
  const double lac = field_.edge_length[e_ac], lbc = field_.edge_length[e_bc];
  const double cx = (L * L + lac * lac - lbc * lbc) / (2 * L);
  const double cy = std::sqrt(std::max(0.0, lac * lac - cx * cx));
  auto pos = [&](int v) { return v == va ? Vec2(0, 0) : v == vb ? Vec2(L, 0) : Vec2(cx, cy); };
  const Vec2 A = pos(field_.edge_vertex[2 * ep]), B = pos(field_.edge_vertex[2 * ep + 1]);
  const Vec2 other = ep == e_ac ? Vec2(L, 0) : Vec2(0, 0);  // f's vertex not on ep
  const double lp = (B - A).norm();
  if (!(lp > 0)) return -1;
  const Vec2 t = (B - A) / lp;
  Vec2 n(-t[1], t[0]);
  if (((other - A) | n) > 0) n = -n;  // away from f: the parent's paths came from there
  const Vec2 target(w.sx, w.sy);
  const double tol = 1e-7 * (target.norm() + L + lp);
  auto match = [&](uint32_t j, double& best_d) {
    const Window& u = field_.windows[j];
    if (u.pseudo_source != w.pseudo_source || u.face_p == f) return false;
    if (std::fabs(u.sigma - w.sigma) > 1e-9 * (w.sigma + L)) return false;
    const double d = (A + t * u.sx + n * u.sy - target).norm();
    if (d > best_d) return false;
    best_d = d;
    return true;
  };
  int best = -1;
  double best_d = tol;
  // The parent covers the point where the ray from w's image to the middle of w's range crosses
  // edge_p: look there first (windows are sorted along the edge), then anywhere on edge_p.
  const uint32_t jb = field_.edge_begin[ep], je = field_.edge_begin[ep + 1];
  const Vec2 d = Vec2(0.5 * (w.b0 + w.b1), 0) - target, g = B - A;
  const double den = g[0] * d[1] - g[1] * d[0];
  if (std::fabs(den) > 1e-300) {
    const Vec2 q = target - A;
    const double x = lp * (q[0] * d[1] - q[1] * d[0]) / den;
    uint32_t lo = jb, hi = je;  // first window with b1 >= x
    while (lo < hi) {
      const uint32_t mid = lo + (hi - lo) / 2;
      if (field_.windows[mid].b1 < x)
        lo = mid + 1;
      else
        hi = mid;
    }
    for (uint32_t j = lo > jb + 2 ? lo - 2 : jb; j < std::min(je, lo + 3); ++j)
      if (match(j, best_d)) best = static_cast<int>(j);
  }
  if (best < 0)
    for (uint32_t j = jb; j < je; ++j)
      if (match(j, best_d)) best = static_cast<int>(j);
  return best;
}

// Memoised, with an explicit stack (parent chains are as long as the paths are in faces). A window
// is pushed at most once: state 1 marks it on the stack, with its parent found.
bool PathClasses::window_class(int i0) {
  if (state_[i0] >= 2) return state_[i0] == 2;
  std::vector<int>& stack = stack_;
  stack.assign(1, i0);
  while (!stack.empty()) {
    const int i = stack.back();
    const Window& w = field_.windows[i];
    if (state_[i] == 0 && w.edge_p < 0) {  // emitted at its pseudo-source p
      const int p = w.source_vertex >= 0 ? w.source_vertex : w.pseudo_source;
      if (p < 0 || !base_ok_[p]) {
        state_[i] = 3;
      } else {
        uint64_t* x = cls(i);
        std::memcpy(x, base_.data() + static_cast<std::size_t>(p) * words_, sizeof(uint64_t) * words_);
        add_prefix(p, w.face_p >= 0 ? w.face_p : side0(edge_of_[i]), x);  // radial: leaves into side 0
        state_[i] = 2;
      }
      stack.pop_back();
      continue;
    }
    if (state_[i] == 0) {
      const int j = parent(i);
      if (j < 0 || state_[j] == 1 || state_[j] == 3) {  // no parent, a cycle, or unknown
        state_[i] = 3;
        stack.pop_back();
        continue;
      }
      parent_[i] = j;
      state_[i] = 1;
      if (state_[j] == 0) {
        stack.push_back(j);
        continue;
      }
    }
    // state 1, parent resolved: the parent's paths cross edge_p into face_p (a radial parent runs
    // along edge_p, on its side 0).
    const int j = parent_[i];
    if (state_[j] == 3) {
      state_[i] = 3;
    } else {
      uint64_t* x = cls(i);
      std::memcpy(x, cls(j), sizeof(uint64_t) * words_);
      const Window& u = field_.windows[j];
      if ((u.face_p >= 0 ? u.face_p : side0(w.edge_p)) != w.face_p) add(x, coc_.of(w.edge_p));
      state_[i] = 2;
    }
    stack.pop_back();
  }
  return state_[i0] == 2;
}

// ---- Arrivals at vertices ----------------------------------------------------------------------

// The shortest paths that reach v (distance d(v) within 1e-9 relative), read from the windows that
// can carry them: the windows at v's end of its incident edges (paths along or beside the edge) and
// the windows on the edge opposite v in each face whose straight ray to v crosses their range
// (paths through the face's interior). Windows whose pseudo-source is v itself carry no direction.
// `total` gets the total angle of v's star.
void vertex_arrivals(const Mesh& mesh, const GeodesicField& field, OpenMesh::VertexHandle vh,
                     std::vector<ArrivalRef>& out, double& total) {
  out.clear();
  const int v = vh.idx();
  const double dv = field.vertex_distance[v];
  const auto h_start = mesh.halfedge_handle(vh);
  auto h = h_start;
  double theta = 0;
  do {
    const int fh = mesh.face_handle(h).idx();
    const int e = mesh.edge_handle(h).idx();
    const double L = field.edge_length[e];
    const double scale = dv + L;
    // (a) Incident edge e = (v, to(h)).
    const bool v_is_a = (h.idx() & 1) == 0;  // halfedge(e, 0) starts at A
    const Window* begin = field.edge_windows_begin(e);
    const Window* end = field.edge_windows_end(e);
    if (begin != end) {
      const Window& w = v_is_a ? *begin : *(end - 1);
      const double x = v_is_a ? 0.0 : L;
      if (w.distance_at(x) <= dv + 1e-9 * scale) {
        const double dx = v_is_a ? w.sx : L - w.sx;  // source relative to v, along v -> other end
        if (dx * dx + w.sy * w.sy > 1e-24 * scale * scale) {
          const double alpha = std::atan2(w.sy, dx);
          const int wi = static_cast<int>(&w - field.windows.data());
          const auto eh = mesh.edge_handle(h);
          const int f0 = mesh.face_handle(mesh.halfedge_handle(eh, 0)).idx();
          if (w.face_p < 0)  // along the edge: counted on its side 0, as PathClasses does
            out.push_back({theta, wi, f0 >= 0 ? f0 : mesh.face_handle(mesh.halfedge_handle(eh, 1)).idx(), -1});
          else
            out.push_back({w.face_p == fh ? theta + alpha : theta - alpha, wi, w.face_p, -1});
        }
      }
    }
    // Face (v, u1, u2) with u1 = to(h), u2 = from(prev(h)), laid out with v at the origin, u1 on
    // the positive x axis and u2 at the corner angle c counter-clockwise.
    const auto hn = mesh.next_halfedge_handle(h);
    const auto p0 = mesh.point(vh), p1 = mesh.point(mesh.to_vertex_handle(h)),
               p2 = mesh.point(mesh.to_vertex_handle(hn));
    const auto g1 = p1 - p0, g2 = p2 - p0;
    const double c = fh < 0 ? 0.0 : std::atan2(OpenMesh::cross(g1, g2).norm(), OpenMesh::dot(g1, g2));
    if (fh >= 0) {
      // (b) The opposite edge (u1, u2): windows that came across it from the neighbouring face.
      const int eo = mesh.edge_handle(hn).idx();
      const Window* ob = field.edge_windows_begin(eo);
      const Window* oe = field.edge_windows_end(eo);
      if (ob != oe) {
        const double r1 = g1.norm(), r2 = g2.norm();
        const Vec2 u1(r1, 0), u2(r2 * std::cos(c), r2 * std::sin(c));
        const bool u1_is_a = field.edge_vertex[2 * eo] == mesh.to_vertex_handle(h).idx();
        const Vec2 A = u1_is_a ? u1 : u2, B = u1_is_a ? u2 : u1;
        const double Lo = field.edge_length[eo];
        const Vec2 t = (B - A) / (B - A).norm();
        Vec2 n(-t[1], t[0]);  // unit normal towards v (the origin)
        if ((n | A) > 0) n = -n;
        const double oscale = dv + Lo;
        for (const Window* w = ob; w != oe; ++w) {
          if (w->face_p < 0 || w->face_p == fh) continue;  // radial, or its paths went through this face
          const Vec2 img = A + t * w->sx - n * w->sy;      // beyond the edge, away from v
          if (w->sigma + img.norm() > dv + 1e-9 * oscale) continue;
          const double den = img | n;  // < 0: the image is on the far side
          if (!(den < 0)) continue;
          const Vec2 hit = img - img * (((img - A) | n) / den);  // where the ray img -> v meets the edge
          const double x = (hit - A) | t, tol = 1e-9 * Lo;
          if (x < w->b0 - tol || x > w->b1 + tol) continue;
          out.push_back({theta + std::atan2(img[1], img[0]), static_cast<int>(w - field.windows.data()), fh, eo});
        }
      }
    }
    theta += c;
    h = mesh.opposite_halfedge_handle(mesh.prev_halfedge_handle(h));
  } while (h != h_start);
  total = theta;
}

void PathClasses::compute_bases(const std::vector<std::vector<ArrivalRef>>& arrivals) {
  const int nv = a_.n_vertices;
  std::vector<uint8_t> is_ps(nv, 0);
  for (const Window& w : field_.windows)
    if (w.pseudo_source >= 0) is_ps[w.pseudo_source] = 1;
  std::vector<int> order;
  for (int v = 0; v < nv; ++v)
    if (is_ps[v] && v != field_.source) order.push_back(v);
  std::stable_sort(order.begin(), order.end(),
                   [&](int x, int y) { return field_.vertex_distance[x] < field_.vertex_distance[y]; });
  std::vector<uint64_t> zero(words_, 0), x(words_);
  if (field_.source >= 0) set_base(field_.source, zero.data());
  for (int p : order)
    for (const ArrivalRef& r : arrivals[p])
      if (arrival_class(p, r, x.data())) {
        set_base(p, x.data());
        break;
      }
}

bool PathClasses::arrival_class(int v, const ArrivalRef& r, uint64_t* out) {
  if (!window_class(r.window)) return false;
  std::memcpy(out, cls(r.window), sizeof(uint64_t) * words_);
  if (r.cross_edge >= 0) add(out, coc_.of(r.cross_edge));
  add_prefix(v, r.face, out);
  return true;
}

}  // namespace

EdgeClasses classify_edges_locus(const Mesh& mesh, const GeodesicField& field, const LocusOptions& options) {
  if (field.n_edges() != mesh.n_edges())
    throw std::invalid_argument("classify_edges_locus: the geodesic field was not computed on this mesh");
  return classify_edges_locus(mesh, build_mesh_connectivity(mesh), field, options);
}

EdgeClasses classify_edges_locus(const Mesh& mesh, const MeshConnectivity& a, const GeodesicField& field,
                                 const LocusOptions& options) {
  if (field.n_edges() != mesh.n_edges() || a.n_edges != static_cast<int>(mesh.n_edges()))
    throw std::invalid_argument("classify_edges_locus: the geodesic field was not computed on this mesh");
  if (!field.windows_kept)
    throw std::invalid_argument("classify_edges_locus: needs the whole window field (computed with keep_field = true)");
  if (!(options.angle_threshold > 0 && options.angle_threshold < std::numbers::pi))
    throw std::invalid_argument("classify_edges_locus: angle_threshold must be in (0, pi)");
  // The paper's green edges first (and the blue flags, which the locus rule does not use).
  EdgeClasses c = classify_edges(a, field, {.compute_homology = false});
  const int ne = a.n_edges, nv = a.n_vertices;
  c.blue.assign(ne, 0);
  c.jump.assign(ne, 0);

  // Arrivals at every interior vertex reached (the vertex rule and the pseudo-sources' classes).
  std::vector<std::vector<ArrivalRef>> arrivals(nv);
  std::vector<double> total_angle(nv, 0);
  for (int v = 0; v < nv; ++v) {
    const auto vh = mesh.vertex_handle(v);
    if (v == field.source || !std::isfinite(field.vertex_distance[v])) continue;
    vertex_arrivals(mesh, field, vh, arrivals[v], total_angle[v]);
  }
  PathClasses classes(mesh, field, a);
  if (classes.enabled() && options.class_rule) classes.compute_bases(arrivals);
  const bool use_classes = classes.enabled() && options.class_rule;
  const int words = classes.words();
  std::vector<uint64_t> k1(words), k2(words);

  // Locus vertices: two arrivals whose directions differ by more than the threshold, or whose
  // classes differ (compared in the vertex's first face).
  std::vector<uint8_t> locus(nv, 0);
  for (int v = 0; v < nv; ++v) {
    const auto& arr = arrivals[v];
    if (arr.size() < 2 || mesh.is_boundary(mesh.vertex_handle(v))) continue;
    const double total = total_angle[v];
    bool two = false;
    for (std::size_t i = 0; i < arr.size() && !two; ++i)
      for (std::size_t j = i + 1; j < arr.size(); ++j) {
        double d = std::fmod(std::fabs(arr[i].phi - arr[j].phi), total);
        d = std::min(d, total - d);
        if (d > options.angle_threshold) {
          two = true;
          break;
        }
      }
    if (!two && use_classes) {
      bool have = false;
      for (const ArrivalRef& r : arr) {
        std::vector<uint64_t>& x = have ? k2 : k1;
        if (!classes.arrival_class(v, r, x.data())) continue;
        if (have && k1 != k2) {
          two = true;
          break;
        }
        have = true;
      }
    }
    locus[v] = two;
  }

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
      if (nu > tiny && nt > tiny && (ux * tx + uy * ty) / (nu * nt) < cos_threshold) {
        c.jump[e] = 1;
        break;
      }
      if (use_classes) {
        const int wi = static_cast<int>(w - field.windows.data()), vi = static_cast<int>(v - field.windows.data());
        if (classes.edge_class(wi, k1.data()) && classes.edge_class(vi, k2.data()) && k1 != k2) c.jump[e] = 1;
      }
    }
  }
  std::vector<uint8_t> add(ne, 0);
  if (options.vertex_rule) {
    // An edge joining two locus vertices is marked (the locus runs along edges and through vertices
    // on symmetric meshes, which no window boundary inside an edge shows); and where the locus
    // passes through v into a face whose opposite edge jumps, the face's two edges at v are marked,
    // so the detected set stays connected through v.
    for (int e = 0; e < ne; ++e)
      if (!a.is_boundary_edge(e) && locus[a.edge_vertex[2 * e]] && locus[a.edge_vertex[2 * e + 1]]) add[e] = 1;
    for (int f = 0; f < a.n_faces; ++f)
      for (int k = 0; k < 3; ++k) {
        const int e = a.face_edge[3 * f + k];
        const int opposite = a.face_vertex[3 * f + (k + 2) % 3];
        if (!locus[opposite] || !c.jump[e]) continue;
        add[a.face_edge[3 * f + (k + 1) % 3]] = 1;
        add[a.face_edge[3 * f + (k + 2) % 3]] = 1;
      }
  }
  std::vector<uint8_t> detected(ne, 0);
  c.n_jump = 0;
  for (int e = 0; e < ne; ++e) {
    c.jump[e] |= add[e];
    c.n_jump += c.jump[e];
    detected[e] = c.jump[e] || (options.include_green && c.green[e]);
  }
  EdgeClasses out = c;
  if (!options.include_green) out.green.assign(ne, 0);
  finish_edge_classes(a, out, detected, options.classify);
  if (!options.include_green) out.green = c.green;  // report the paper's green regardless
  out.n_green = 0;
  for (int e = 0; e < ne; ++e) out.n_green += out.green[e];
  return out;
}

}  // namespace hcut
