#include "cut/shorten_cut.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <functional>
#include <stdexcept>
#include <string>

#include "cut/detail/cut_disk_state.h"
#include "cut/detail/vertex_heap.h"
#include "cut/disk_check.h"
#include "mesh/errors.h"
#include "mesh/mesh_connectivity.h"

namespace hcut {

namespace {

struct Branch {
  std::vector<int> vertices;  // a = vertices.front(), b = vertices.back()
  std::vector<int> edges;     // edges[i] joins vertices[i], vertices[i + 1]
};

class Shortener {
 public:
  Shortener(const MeshConnectivity& mesh, const CutGraph& cut, const std::vector<double>& vdist,
            const ShortenOptions& opt)
      : a_(mesh), vdist_(vdist), opt_(opt), state_(a_, cut.in_cut), heap_(mesh.n_vertices) {
    dist_.assign(a_.n_vertices, std::numeric_limits<double>::infinity());
    pred_.assign(a_.n_vertices, -1);
    vmark_.assign(a_.n_vertices, 0);
    fmark_.assign(a_.n_faces, 0);
    emark_.assign(a_.n_edges, 0);
    valence_.assign(a_.n_vertices, 0);
    used_.assign(a_.n_edges, 0);
    changed_at_.assign(a_.n_vertices, 0);
    attempt_by_first_edge_.assign(a_.n_edges, -1);
    state_.cross_check = opt.cross_check_disk_test;
    distance_bound_ = opt.distance_bound && distances_bound_paths();
  }

  // Does |d(u) - d(w)| <= |uw| hold on every edge, with a margin, for the distances d from v_s?
  // Then every edge path from w to t is at least |d(w) - d(t)| long (a lower bound that try_replace
  // uses to leave out vertices that cannot be on a shorter path). Geodesic and graph distances from
  // one source have it; the margin absorbs their rounding, and edges far shorter than the distances
  // (where rounding could exceed it) turn the bound off.
  bool distances_bound_paths() const {
    double dmax = 0;
    for (double d : vdist_) {
      if (!std::isfinite(d)) return false;
      dmax = std::max(dmax, std::abs(d));
    }
    for (int e = 0; e < a_.n_edges; ++e) {
      const double len = a_.edge_length[e];
      if (!(len >= 1e-5 * dmax)) return false;
      if (!(std::abs(vdist_[a_.edge_vertex[2 * e]] - vdist_[a_.edge_vertex[2 * e + 1]]) <= len * (1 + 1e-7)))
        return false;
    }
    return true;
  }

  bool opens_to_disk() { return state_.opens_to_disk_whole(); }
  const std::vector<uint8_t>& cut() const { return state_.in_cut(); }

  // Sum of the cut's edge lengths, in increasing edge index.
  double length() {
    double s = 0;
    for (int e : state_.cut_edges()) s += a_.edge_length[e];
    return s;
  }

  // The cut's branches: from every node (cut valence != 2) in increasing vertex index, its
  // unwalked edges in the vertex's edge order; then the loops with no node, each from its edge of
  // least index. They are the first (returned number of) branches_, whose buffers are reused.
  std::size_t branches() {
    const std::vector<uint8_t>& cut = state_.in_cut();
    const std::vector<int>& edges = state_.cut_edges();
    std::vector<int>& nodes = nodes_;
    nodes.clear();
    n_branches_ = 0;
    for (int e : edges)
      for (int v : {a_.edge_vertex[2 * e], a_.edge_vertex[2 * e + 1]}) {
        if (valence_[v]++ == 0) nodes.push_back(v);
      }
    // The nodes proper (valence != 2), in increasing index; `nodes` keeps every cut vertex for the reset.
    std::vector<int>& proper = proper_nodes_;
    proper.clear();
    for (int v : nodes)
      if (valence_[v] != 2) proper.push_back(v);
    std::sort(proper.begin(), proper.end());
    auto walk = [&](int start, int first_edge) {
      if (n_branches_ == branches_.size()) branches_.emplace_back();
      Branch& b = branches_[n_branches_++];
      b.vertices.assign(1, start);
      b.edges.clear();
      int v = start, e = first_edge;
      for (;;) {
        used_[e] = 1;
        b.edges.push_back(e);
        v = a_.other_vertex(e, v);
        b.vertices.push_back(v);
        if (valence_[v] != 2 || v == start) break;
        int next = -1;
        for (int k = a_.vertex_begin[v]; k < a_.vertex_begin[v + 1]; ++k) {
          const int ek = a_.vertex_edges[k];
          if (cut[ek] && !used_[ek]) {
            next = ek;
            break;
          }
        }
        if (next < 0) break;
        e = next;
      }
    };
    for (int v : proper) {
      for (int k = a_.vertex_begin[v]; k < a_.vertex_begin[v + 1]; ++k) {
        const int e = a_.vertex_edges[k];
        if (cut[e] && !used_[e]) walk(v, e);
      }
    }
    // Loops with no node: start at the vertex nearest v_s (ties: smallest index).
    for (int e : edges) {
      if (used_[e]) continue;
      int v0 = a_.edge_vertex[2 * e], v = v0, ee = e;
      int best = v0;
      do {
        v = a_.other_vertex(ee, v);
        if (vdist_[v] < vdist_[best] || (vdist_[v] == vdist_[best] && v < best)) best = v;
        int next = -1;
        for (int k = a_.vertex_begin[v]; k < a_.vertex_begin[v + 1]; ++k) {
          const int ek = a_.vertex_edges[k];
          if (cut[ek] && ek != ee) {
            next = ek;
            break;
          }
        }
        ee = next;
      } while (v != v0 && ee >= 0);
      int first = -1;
      for (int k = a_.vertex_begin[best]; k < a_.vertex_begin[best + 1]; ++k)
        if (cut[a_.vertex_edges[k]] && !used_[a_.vertex_edges[k]]) {
          first = a_.vertex_edges[k];
          break;
        }
      walk(best, first);
    }
    for (int v : nodes) valence_[v] = 0;
    for (int e : edges) used_[e] = 0;
    return n_branches_;
  }

  // Tries to replace branch b (distinct ends, no input boundary edge) in the cut; true if accepted.
  bool try_replace(const Branch& b) {
    const int s = b.vertices.front(), t = b.vertices.back();
    if (s == t || b.edges.size() < 2) return false;
    if (Attempt* m = opt_.reuse_unchanged ? unchanged_attempt(b) : nullptr) {
      const bool result = m->path.empty()                   ? false
                          : m->accepted_before == accepted_ ? (++rejected, false)  // the same disk test again
                                                            : apply(b, m->path);
      if (!result) {  // still holds: moved to this round's attempts (no branch of this round needs it)
        Attempt& kept = new_attempt();
        std::swap(kept, *m);
        kept.accepted_before = accepted_;
      }
      return result;
    }
    const std::vector<uint8_t>& cut = state_.in_cut();
    double old_len = 0;
    for (int e : b.edges) old_len += a_.edge_length[e];
    // Band: faces around the branch's vertices, grown ring by ring. The marks are this try's stamp
    // (the branch's own edges: stamp + 1), so that no pass clears them afterwards.
    if (stamp_ > std::numeric_limits<int>::max() - 2) {  // (never in practice) start the stamps over
      std::fill(vmark_.begin(), vmark_.end(), 0), std::fill(fmark_.begin(), fmark_.end(), 0);
      std::fill(emark_.begin(), emark_.end(), 0), stamp_ = 0;
    }
    stamp_ += 2;
    const int band = stamp_, own = stamp_ + 1;
    std::vector<int>& band_vertices = band_vertices_;
    band_vertices.assign(b.vertices.begin(), b.vertices.end());
    for (int v : band_vertices) vmark_[v] = band;
    // Through raw pointers, with the row bounds in locals: the stores into the marks may alias
    // the connectivity's arrays, which would make the compiler reload them after each store.
    const int *vertex_begin = a_.vertex_begin.data(), *vertex_edges = a_.vertex_edges.data();
    const int *edge_vertex = a_.edge_vertex.data(), *edge_face = a_.edge_face.data();
    const int *face_vertex = a_.face_vertex.data(), *face_edge = a_.face_edge.data();
    int *vmark = vmark_.data(), *fmark = fmark_.data(), *emark = emark_.data();
    std::size_t vfrom = 0;
    for (int ring = 0; ring < std::max(1, opt_.band_rings); ++ring) {
      const std::size_t vto = band_vertices.size();
      for (std::size_t i = vfrom; i < vto; ++i) {
        const int v = band_vertices[i], row_end = vertex_begin[v + 1];
        // Each face at v holds exactly one halfedge from v: the faces of v's outgoing halfedges.
        for (int k = vertex_begin[v]; k < row_end; ++k) {
          const int e = vertex_edges[k];
          const int f = edge_face[2 * e + (edge_vertex[2 * e] != v)];
          if (f < 0 || fmark[f] == band) continue;
          fmark[f] = band;
          for (int c = 0; c < 3; ++c) {
            const int w = face_vertex[3 * f + c];
            emark[face_edge[3 * f + c]] = band;
            if (vmark[w] != band) vmark[w] = band, band_vertices.push_back(w);
          }
        }
      }
      vfrom = vto;
    }
    // Vertices of other branches are forbidden, except the ends.
    for (int e : b.edges) emark_[e] = own;  // own edges: allowed even though in the cut
    auto vertex_ok = [&](int v) {
      if (v == s || v == t) return true;
      for (int k = a_.vertex_begin[v]; k < a_.vertex_begin[v + 1]; ++k) {
        const int e = a_.vertex_edges[k];
        if (cut[e] && emark_[e] != own) return false;
      }
      return true;
    };
    auto edge_ok = [&](int e) {
      if (emark_[e] < band) return false;  // not in this try's band
      if (cut[e] && emark_[e] != own) return false;
      return !a_.is_boundary_edge(e);
    };
    // Dijkstra from s to t inside the band (vertices leave the heap in (distance, vertex) order).
    // With the distance bound, a vertex w reached at distance nd is left out when nd plus the lower
    // bound of its way on to t is at least old_len: no path through it can replace the branch. The
    // bound is shrunk a little so that it stays a lower bound of every remaining way (also over
    // rounding), which makes the vertices it leaves out ones the path found never goes through, nor
    // sets any distance or predecessor on it: the result is the same as without it.
    const double dt = vdist_[t];
    const bool bound = distance_bound_;
    auto lower_bound_to_t = [&](int w) { return std::abs(vdist_[w] - dt) * (1 - 1e-6); };
    detail::VertexHeap& heap = heap_;
    std::vector<int>& touched = touched_;
    std::vector<int>& popped = popped_;
    heap.clear();
    popped.clear();
    touched.assign(1, s);
    dist_[s] = 0;
    heap.push_or_lower(s, 0);
    while (!heap.empty()) {
      double d;
      int v;
      heap.pop(d, v);
      if (d > dist_[v]) continue;
      if (v == t) break;
      popped.push_back(v);  // the search read the cut at v's edges
      if (v != s && !vertex_ok(v)) continue;
      for (int k = a_.vertex_begin[v]; k < a_.vertex_begin[v + 1]; ++k) {
        const int e = a_.vertex_edges[k];
        if (!edge_ok(e)) continue;
        const int w = a_.other_vertex(e, v);
        const double nd = d + a_.edge_length[e];
        // Strict improvement only: a tie rule (say, smaller edge index) would let two vertices joined
        // by a zero-length edge become each other's predecessor, and the path trace below loop
        // forever (found by fuzz_pipeline). The heap order alone makes the result deterministic.
        if (nd < dist_[w] && (!bound || nd + lower_bound_to_t(w) < old_len)) {
          if (dist_[w] == std::numeric_limits<double>::infinity()) touched.push_back(w);
          dist_[w] = nd;
          pred_[w] = e;
          heap.push_or_lower(w, nd);
        }
      }
    }
    heap.clear();  // what waits beyond t
    const double new_len = dist_[t];
    std::vector<int>& path = path_;
    path.clear();
    if (new_len < old_len * (1 - 1e-12)) {
      for (int v = t; v != s;) {
        if (path.size() > touched.size()) throw AlgorithmError("loop shortening: the shortest-path tree has a cycle");
        path.push_back(pred_[v]);
        v = a_.other_vertex(pred_[v], v);
      }
    }
    for (int v : touched) dist_[v] = std::numeric_limits<double>::infinity(), pred_[v] = -1;
    const int accepted_before = accepted_;
    if (!path.empty() && apply(b, path)) return true;
    Attempt& m = new_attempt();
    m.accepted_before = accepted_before;
    m.edges = b.edges;
    m.first_vertex = s;
    m.read_at = popped;
    m.path = path;
    return false;
  }

  // What an attempt on a branch found, kept for the next round: the same branch (same edges from
  // the same end) has the same band, and the search reads the cut only at the edges of the
  // vertices it takes from its heap; with no cut edge changed at any of those since, it would take
  // the same vertices again and find the same path (or none), and if nothing at all was accepted
  // since, the disk test would give the same verdict, so the attempt is not repeated.
  struct Attempt {
    std::vector<int> edges;  // the branch, from its first vertex
    int first_vertex = -1;
    int accepted_before = 0;   // replacements accepted in the whole cut before this attempt
    std::vector<int> read_at;  // the vertices at whose edges the search read the cut
    std::vector<int> path;     // the shorter path found; empty: none (so nothing was tried)
  };

  // An attempt of the previous round on the same branch whose result still holds, or nullptr.
  Attempt* unchanged_attempt(const Branch& b) {
    const int i = attempt_by_first_edge_[b.edges.front()];
    if (i < 0) return nullptr;
    Attempt& m = previous_[i];
    if (m.first_vertex != b.vertices.front() || m.edges != b.edges) return nullptr;
    for (int v : m.read_at)
      if (changed_at_[v] > m.accepted_before) return nullptr;
    return &m;
  }

  // A slot for an attempt of this round (slots and their buffers are reused round after round).
  Attempt& new_attempt() {
    if (n_current_ == current_.size()) current_.emplace_back();
    return current_[n_current_++];
  }

  // Starts a new round: this round's attempts become the previous ones. Within a round the
  // branches share no edge, so a branch's first edge names its attempt.
  void next_round() {
    for (int e : indexed_edges_) attempt_by_first_edge_[e] = -1;
    indexed_edges_.clear();
    previous_.swap(current_);
    n_previous_ = n_current_, n_current_ = 0;
    for (std::size_t i = 0; i < n_previous_; ++i) {
      const int e = previous_[i].edges.front();
      attempt_by_first_edge_[e] = static_cast<int>(i);
      indexed_edges_.push_back(e);
    }
  }

  // Tries the found path on the cut; on success stamps its vertices as changed.
  bool apply(const Branch& b, const std::vector<int>& path) {
    if (!state_.replace(b.edges, path)) {
      ++rejected;
      return false;
    }
    ++accepted_;
    for (const std::vector<int>* edges : {&b.edges, &path})
      for (int e : *edges) changed_at_[a_.edge_vertex[2 * e]] = changed_at_[a_.edge_vertex[2 * e + 1]] = accepted_;
    return true;
  }

  const MeshConnectivity& a_;
  const std::vector<double>& vdist_;
  ShortenOptions opt_;
  detail::CutDiskState state_;
  std::vector<double> dist_;
  std::vector<int> pred_;
  // try_replace()'s band: the stamp of the try that last marked each vertex, face and edge
  std::vector<int> vmark_, fmark_, emark_;
  int stamp_ = 0;
  std::vector<int> valence_;  // branches()' buffers, zero between calls
  std::vector<int> nodes_, proper_nodes_;
  std::vector<Branch> branches_;  // the first n_branches_ are the current round's
  std::size_t n_branches_ = 0;
  std::vector<uint8_t> used_;
  // try_replace()'s buffers, kept between calls
  std::vector<int> band_vertices_, touched_, path_, popped_;
  detail::VertexHeap heap_;
  // per vertex: the number of replacements accepted when a cut edge at it last changed (0: never)
  std::vector<int> changed_at_;
  int accepted_ = 0;
  bool distance_bound_ = false;              // the lower bound of distances_bound_paths() holds
  std::vector<Attempt> previous_, current_;  // the first n_previous_ / n_current_ are in use
  std::size_t n_previous_ = 0, n_current_ = 0;
  std::vector<int> attempt_by_first_edge_;  // per edge: index in previous_, or -1
  std::vector<int> indexed_edges_;          // the edges set in attempt_by_first_edge_
  int rejected = 0;
};

}  // namespace

ShortenResult shorten_cut(const Mesh& mesh, const CutGraph& cut, const std::vector<double>& vertex_distance,
                          const ShortenOptions& options) {
  if (cut.in_cut.size() != mesh.n_edges())
    throw std::invalid_argument("shorten_cut: cut size differs from the edge count");
  return shorten_cut(build_mesh_connectivity(mesh), cut, vertex_distance, options);
}

ShortenResult shorten_cut(const MeshConnectivity& mesh, const CutGraph& cut, const std::vector<double>& vertex_distance,
                          const ShortenOptions& options) {
  if (cut.in_cut.size() != static_cast<std::size_t>(mesh.n_edges))
    throw std::invalid_argument("shorten_cut: cut size differs from the edge count");
  if (vertex_distance.size() != static_cast<std::size_t>(mesh.n_vertices))
    throw std::invalid_argument("shorten_cut: vertex_distance size differs from the vertex count");
  Shortener sh(mesh, cut, vertex_distance, options);
  ShortenResult r;
  r.cut = cut;
  r.length_before = r.length_after = sh.length();
  if (!options.enabled) return r;
  if (!sh.opens_to_disk()) {
    const DiskCheck input_check = check_cut_opens_to_disk(mesh, cut.in_cut);
    throw AlgorithmError(
        "shorten_cut: the input cut does not open the mesh into a disk (euler=" + std::to_string(input_check.euler) +
        ", boundary_loops=" + std::to_string(input_check.boundary_loops) + ")");
  }
  double current = r.length_before;
  Branch h1, h2;  // a loop's halves (their buffers reused)
  for (r.rounds = 0; r.rounds < options.max_rounds;) {
    ++r.rounds;
    sh.next_round();
    const std::size_t n_branches = sh.branches();
    for (std::size_t i = 0; i < n_branches; ++i) {
      const Branch& b = sh.branches_[i];
      options.progress.poll();
      bool boundary = false;
      for (int e : b.edges) boundary |= sh.a_.is_boundary_edge(e);
      if (boundary) continue;
      if (b.vertices.front() == b.vertices.back()) {
        // A loop: shorten its two halves, split at the middle vertex.
        const std::size_t mid = b.vertices.size() / 2;
        h1.vertices.assign(b.vertices.begin(), b.vertices.begin() + mid + 1);
        h1.edges.assign(b.edges.begin(), b.edges.begin() + mid);
        h2.vertices.assign(b.vertices.begin() + mid, b.vertices.end());
        h2.edges.assign(b.edges.begin() + mid, b.edges.end());
        r.accepted += sh.try_replace(h1);
        // h2 is still intact only if h1's replacement did not touch it: it cannot (other branches'
        // vertices are forbidden to a replacement, and h2's vertices other than its ends are h1's
        // "other" vertices).
        r.accepted += sh.try_replace(h2);
      } else {
        r.accepted += sh.try_replace(b);
      }
    }
    const double now = sh.length();
    if (!(now < current * (1 - 1e-12))) {
      current = now;
      break;
    }
    current = now;
  }
  r.cut.in_cut = sh.cut();
  r.rejected = sh.rejected;
  r.length_after = current;
  return r;
}

}  // namespace hcut
