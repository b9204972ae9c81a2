#include "cut/shorten_cut.h"

#include <algorithm>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>

#include "cut/cut_open.h"
#include "cut/mesh_arrays.h"
#include "mesh/errors.h"

namespace hcut {

namespace {

struct Branch {
  std::vector<int> vertices;  // a = vertices.front(), b = vertices.back()
  std::vector<int> edges;     // edges[i] joins vertices[i], vertices[i + 1]
};

class Shortener {
 public:
  Shortener(const Mesh& mesh, const std::vector<double>& vdist, const ShortenOptions& opt)
      : mesh_(mesh), a_(detail::build_mesh_arrays(mesh)), vdist_(vdist), opt_(opt) {
    using HH = OpenMesh::HalfedgeHandle;
    const int nh = 2 * a_.n_edges;
    len_.resize(a_.n_edges);
    for (int e = 0; e < a_.n_edges; ++e) len_[e] = mesh.calc_edge_length(HH(2 * e));
    next_.resize(nh);
    for (int h = 0; h < nh; ++h) next_[h] = mesh.next_halfedge_handle(HH(h)).idx();
    has_face_.assign(a_.n_vertices, 0);
    for (int h = 0; h < nh; ++h)
      if (a_.edge_face[h] >= 0) has_face_[from_vertex(h)] = 1, ++corners_;
    for (uint8_t b : has_face_) isolated_ += !b;
    dist_.assign(a_.n_vertices, std::numeric_limits<double>::infinity());
    pred_.assign(a_.n_vertices, -1);
    vmark_.assign(a_.n_vertices, 0);
    fmark_.assign(a_.n_faces, 0);
    emark_.assign(a_.n_edges, 0);
  }

  // Halfedge h = 2e + s: face a_.edge_face[h]; from-vertex edge_vertex[2e] for s = 0 (A), [2e + 1]
  // for s = 1 (B).
  int from_vertex(int h) const { return a_.edge_vertex[h]; }

  // check_cut_opens_to_disk(mesh, cut).is_disk(), from the same counts of the opened mesh
  // (vertices = wedges + isolated vertices, edges, faces, components, boundary loops, the 2-gon
  // test) on the arrays, with buffers kept between calls, stopping at the first count that rules a
  // disk out. It runs once per tried replacement and was most of the shortening time.
  // Wedges without a union-find over corners: around a vertex the corners and the uncut interior
  // edges form a path per open fan, or the closed fan of an interior vertex, which is one cycle
  // when no cut edge meets the vertex (an OpenMesh mesh has one fan per interior vertex). So
  // wedges = corners - 2 * (uncut interior edges) + (faced vertices that no cut or boundary edge
  // meets).
  bool opens_to_disk(const std::vector<uint8_t>& cut) {
    const int ne = a_.n_edges, nf = a_.n_faces;
    const int* face = a_.edge_face.data();
    const int* ev = a_.edge_vertex.data();
    // Cut or input boundary edges, as the opening sees them; the cut ones in a list.
    cutb_.resize(ne);
    cut_list_.clear();
    valence_.assign(a_.n_vertices, 0);
    int cut_interior = 0, uncut = 0;
    for (int e = 0; e < ne; ++e) {
      const bool boundary = face[2 * e] < 0 || face[2 * e + 1] < 0;
      const bool c = cut[e] || boundary;
      cutb_[e] = c;
      if (!c) {
        ++uncut;
        continue;
      }
      cut_interior += !boundary;
      cut_list_.push_back(e);
      ++valence_[ev[2 * e]], ++valence_[ev[2 * e + 1]];
    }
    int closed_fans = 0;
    for (int v = 0; v < a_.n_vertices; ++v) closed_fans += valence_[v] == 0 && has_face_[v];
    const int wedges = corners_ - 2 * uncut + closed_fans;
    if ((wedges + isolated_) - (ne + cut_interior) + nf != 1) return false;
    // No 2-gon: a cut interior edge whose two ends lie on no other cut edge.
    for (int e : cut_list_)
      if (cut[e] && face[2 * e] >= 0 && face[2 * e + 1] >= 0 && valence_[ev[2 * e]] == 1 &&
          valence_[ev[2 * e + 1]] == 1)
        return false;
    // One component (isolated vertices count as components): the faces reached from face 0
    // across uncut edges are all faces.
    if (nf == 0) return false;  // no face: no disk (isolated vertices only)
    if (isolated_ != 0) return false;
    fseen_.assign(nf, 0);
    stack_.clear();
    stack_.push_back(0);
    fseen_[0] = 1;
    int reached = 1;
    while (!stack_.empty()) {
      const int f = stack_.back();
      stack_.pop_back();
      for (int k = 0; k < 3; ++k) {
        const int e = a_.face_edge[3 * f + k];
        if (cutb_[e]) continue;
        const int g = face[2 * e] == f ? face[2 * e + 1] : face[2 * e];
        if (fseen_[g]) continue;
        fseen_[g] = 1, ++reached;
        stack_.push_back(g);
      }
    }
    if (reached != nf) return false;
    // One boundary loop, traced along the face halfedges of cut edges.
    seen_.assign(2 * ne, 0);
    int loops = 0;
    for (int e : cut_list_)
      for (int h0 = 2 * e; h0 < 2 * e + 2; ++h0) {
        if (face[h0] < 0 || seen_[h0]) continue;
        if (++loops > 1) return false;
        for (int h = h0; !seen_[h];) {
          seen_[h] = 1;
          int n = next_[h];
          while (!cutb_[n >> 1]) n = next_[n ^ 1];
          h = n;
        }
      }
    return loops == 1;
  }

  double length(const std::vector<uint8_t>& cut) const {
    double s = 0;
    for (int e = 0; e < a_.n_edges; ++e)
      if (cut[e]) s += len_[e];
    return s;
  }

  std::vector<Branch> branches(const std::vector<uint8_t>& cut) const {
    std::vector<int> valence(a_.n_vertices, 0);
    for (int e = 0; e < a_.n_edges; ++e)
      if (cut[e]) ++valence[a_.edge_vertex[2 * e]], ++valence[a_.edge_vertex[2 * e + 1]];
    std::vector<uint8_t> used(a_.n_edges, 0);
    std::vector<Branch> out;
    auto walk = [&](int start, int first_edge) {
      Branch b;
      b.vertices.push_back(start);
      int v = start, e = first_edge;
      for (;;) {
        used[e] = 1;
        b.edges.push_back(e);
        v = a_.other_vertex(e, v);
        b.vertices.push_back(v);
        if (valence[v] != 2 || v == start) break;
        int next = -1;
        for (int k = a_.vertex_begin[v]; k < a_.vertex_begin[v + 1]; ++k) {
          const int ek = a_.vertex_edges[k];
          if (cut[ek] && !used[ek]) { next = ek; break; }
        }
        if (next < 0) break;
        e = next;
      }
      out.push_back(std::move(b));
    };
    for (int v = 0; v < a_.n_vertices; ++v) {
      if (valence[v] == 0 || valence[v] == 2) continue;
      for (int k = a_.vertex_begin[v]; k < a_.vertex_begin[v + 1]; ++k) {
        const int e = a_.vertex_edges[k];
        if (cut[e] && !used[e]) walk(v, e);
      }
    }
    // Loops with no node: start at the vertex nearest v_s (ties: smallest index).
    for (;;) {
      int best = -1;
      for (int e = 0; e < a_.n_edges; ++e) {
        if (!cut[e] || used[e]) continue;
        // collect the loop's vertices by walking without marking
        int v0 = a_.edge_vertex[2 * e], v = v0, ee = e;
        best = v0;
        do {
          v = a_.other_vertex(ee, v);
          if (vdist_[v] < vdist_[best] || (vdist_[v] == vdist_[best] && v < best)) best = v;
          int next = -1;
          for (int k = a_.vertex_begin[v]; k < a_.vertex_begin[v + 1]; ++k) {
            const int ek = a_.vertex_edges[k];
            if (cut[ek] && ek != ee) { next = ek; break; }
          }
          ee = next;
        } while (v != v0 && ee >= 0);
        break;
      }
      if (best < 0) break;
      int first = -1;
      for (int k = a_.vertex_begin[best]; k < a_.vertex_begin[best + 1]; ++k)
        if (cut[a_.vertex_edges[k]] && !used[a_.vertex_edges[k]]) { first = a_.vertex_edges[k]; break; }
      walk(best, first);
    }
    return out;
  }

  // Tries to replace branch b (distinct ends, no input boundary edge) in `cut`; true if accepted.
  bool try_replace(std::vector<uint8_t>& cut, const Branch& b) {
    const int s = b.vertices.front(), t = b.vertices.back();
    if (s == t || b.edges.size() < 2) return false;
    double old_len = 0;
    for (int e : b.edges) old_len += len_[e];
    // Band: faces around the branch's vertices, grown ring by ring.
    std::vector<int> band_faces, band_vertices(b.vertices.begin(), b.vertices.end());
    for (int v : band_vertices) vmark_[v] = 1;
    std::size_t vfrom = 0;
    for (int ring = 0; ring < std::max(1, opt_.band_rings); ++ring) {
      const std::size_t vto = band_vertices.size();
      for (std::size_t i = vfrom; i < vto; ++i) {
        const int v = band_vertices[i];
        for (int k = a_.vertex_begin[v]; k < a_.vertex_begin[v + 1]; ++k) {
          const int e = a_.vertex_edges[k];
          for (int side = 0; side < 2; ++side) {
            const int f = a_.edge_face[2 * e + side];
            if (f < 0 || fmark_[f]) continue;
            fmark_[f] = 1;
            band_faces.push_back(f);
            for (int c = 0; c < 3; ++c) {
              const int w = a_.face_vertex[3 * f + c];
              if (!vmark_[w]) vmark_[w] = 1, band_vertices.push_back(w);
            }
          }
        }
      }
      vfrom = vto;
    }
    for (int f : band_faces)
      for (int c = 0; c < 3; ++c) emark_[a_.face_edge[3 * f + c]] = 1;
    // Vertices of other branches are forbidden, except the ends.
    for (int e : b.edges) emark_[e] = 2;  // own edges: allowed even though in the cut
    auto vertex_ok = [&](int v) {
      if (v == s || v == t) return true;
      for (int k = a_.vertex_begin[v]; k < a_.vertex_begin[v + 1]; ++k) {
        const int e = a_.vertex_edges[k];
        if (cut[e] && emark_[e] != 2) return false;
      }
      return true;
    };
    auto edge_ok = [&](int e) {
      if (!emark_[e]) return false;
      if (cut[e] && emark_[e] != 2) return false;
      return !a_.is_boundary_edge(e);
    };
    // Dijkstra from s to t inside the band.
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
    std::vector<int> touched{s};
    dist_[s] = 0;
    heap.push({0, s});
    while (!heap.empty()) {
      const auto [d, v] = heap.top();
      heap.pop();
      if (d > dist_[v]) continue;
      if (v == t) break;
      if (v != s && !vertex_ok(v)) continue;
      for (int k = a_.vertex_begin[v]; k < a_.vertex_begin[v + 1]; ++k) {
        const int e = a_.vertex_edges[k];
        if (!edge_ok(e)) continue;
        const int w = a_.other_vertex(e, v);
        const double nd = d + len_[e];
        // Strict improvement only: a tie rule (say, smaller edge index) would let two vertices joined
        // by a zero-length edge become each other's predecessor, and the path trace below loop
        // forever (found by fuzz_pipeline). The heap order alone makes the result deterministic.
        if (nd < dist_[w]) {
          if (dist_[w] == std::numeric_limits<double>::infinity()) touched.push_back(w);
          dist_[w] = nd;
          pred_[w] = e;
          heap.push({nd, w});
        }
      }
    }
    bool accepted = false;
    const double new_len = dist_[t];
    std::vector<int> path;
    if (new_len < old_len * (1 - 1e-12)) {
      for (int v = t; v != s;) {
        if (path.size() > touched.size())
          throw AlgorithmError("loop shortening: the shortest-path tree has a cycle");
        path.push_back(pred_[v]);
        v = a_.other_vertex(pred_[v], v);
      }
    }
    for (int v : touched) dist_[v] = std::numeric_limits<double>::infinity(), pred_[v] = -1;
    for (int f : band_faces) {
      fmark_[f] = 0;
      for (int c = 0; c < 3; ++c) emark_[a_.face_edge[3 * f + c]] = 0;
    }
    for (int e : b.edges) emark_[e] = 0;
    for (int v : band_vertices) vmark_[v] = 0;
    if (path.empty()) return false;
    std::vector<uint8_t> trial = cut;
    for (int e : b.edges) trial[e] = 0;
    for (int e : path) trial[e] = 1;
    if (opens_to_disk(trial)) {
      cut.swap(trial);
      accepted = true;
    } else {
      ++rejected;
    }
    return accepted;
  }

  const Mesh& mesh_;
  detail::MeshArrays a_;
  const std::vector<double>& vdist_;
  ShortenOptions opt_;
  std::vector<double> len_, dist_;
  std::vector<int> pred_;
  std::vector<uint8_t> vmark_, fmark_, emark_;
  std::vector<int> next_;                 // next halfedge of each halfedge
  std::vector<uint8_t> has_face_;         // per vertex
  int isolated_ = 0, corners_ = 0;        // vertices with no face; face halfedges
  std::vector<int> valence_, cut_list_, stack_;  // opens_to_disk's buffers
  std::vector<uint8_t> cutb_, seen_, fseen_;
  int rejected = 0;
};

}  // namespace

ShortenResult shorten_cut(const Mesh& mesh, const CutGraph& cut, const std::vector<double>& vertex_distance,
                          const ShortenOptions& options) {
  if (cut.in_cut.size() != mesh.n_edges())
    throw std::invalid_argument("shorten_cut: cut size differs from the edge count");
  if (vertex_distance.size() != mesh.n_vertices())
    throw std::invalid_argument("shorten_cut: vertex_distance size differs from the vertex count");
  Shortener sh(mesh, vertex_distance, options);
  ShortenResult r;
  r.cut = cut;
  r.length_before = r.length_after = sh.length(cut.in_cut);
  if (!options.enabled) return r;
  if (!sh.opens_to_disk(cut.in_cut)) {
    const DiskCheck input_check = check_cut_opens_to_disk(mesh, cut.in_cut);
    throw AlgorithmError("shorten_cut: the input cut does not open the mesh into a disk (euler=" +
                         std::to_string(input_check.euler) + ", boundary_loops=" +
                         std::to_string(input_check.boundary_loops) + ")");
  }
  auto& c = r.cut.in_cut;
  double current = r.length_before;
  for (r.rounds = 0; r.rounds < options.max_rounds;) {
    ++r.rounds;
    for (const Branch& b : sh.branches(c)) {
      options.progress.poll();
      bool boundary = false;
      for (int e : b.edges) boundary |= sh.a_.is_boundary_edge(e);
      if (boundary) continue;
      if (b.vertices.front() == b.vertices.back()) {
        // A loop: shorten its two halves, split at the middle vertex.
        const std::size_t mid = b.vertices.size() / 2;
        Branch h1, h2;
        h1.vertices.assign(b.vertices.begin(), b.vertices.begin() + mid + 1);
        h1.edges.assign(b.edges.begin(), b.edges.begin() + mid);
        h2.vertices.assign(b.vertices.begin() + mid, b.vertices.end());
        h2.edges.assign(b.edges.begin() + mid, b.edges.end());
        r.accepted += sh.try_replace(c, h1);
        // h2 is still intact only if h1's replacement did not touch it: it cannot (other branches'
        // vertices are forbidden to a replacement, and h2's vertices other than its ends are h1's
        // "other" vertices).
        r.accepted += sh.try_replace(c, h2);
      } else {
        r.accepted += sh.try_replace(c, b);
      }
    }
    const double now = sh.length(c);
    if (!(now < current * (1 - 1e-12))) {
      current = now;
      break;
    }
    current = now;
  }
  r.rejected = sh.rejected;
  r.length_after = current;
  return r;
}

}  // namespace hcut
