#include "cut/homology_rank.h"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <stdexcept>

#include "mesh/mesh_connectivity.h"
#include "mesh/detail/union_find.h"

namespace hcut {

struct HomologyBasis {
  MeshConnectivity owned;  // when the ranker was made from a Mesh
  const MeshConnectivity* arrays = nullptr;
  int dim = 0;
  int words = 0;              // 64-bit words per class vector
  std::vector<uint64_t> phi;  // words per edge

  uint64_t* row(int e) { return phi.data() + static_cast<std::size_t>(e) * words; }
  const uint64_t* row(int e) const { return phi.data() + static_cast<std::size_t>(e) * words; }
};

namespace {

void build_basis(const MeshConnectivity& a, HomologyBasis& b) {
  b.arrays = &a;
  const int ne = a.n_edges, nf = a.n_faces;

  // 1. Dual spanning forest by breadth-first search in face order. in_dual[e]: e is a T* edge (or a
  //    root's boundary edge); parent_edge[f]: the edge to f's parent (or the root's boundary edge).
  std::vector<uint8_t> in_dual(ne, 0);
  std::vector<int> parent_edge(nf, -1), order;
  order.reserve(nf);
  std::vector<uint8_t> seen(nf, 0);
  // Mark components having boundary first: a root is then chosen next to a boundary edge.
  UnionFind face_uf(nf);
  for (int e = 0; e < ne; ++e)
    if (!a.is_boundary_edge(e)) face_uf.unite(a.edge_face[2 * e], a.edge_face[2 * e + 1]);
  std::vector<int> comp_boundary_edge(nf, -1);  // by component root face
  for (int e = 0; e < ne; ++e)
    if (a.is_boundary_edge(e)) {
      const int f = a.edge_face[2 * e] >= 0 ? a.edge_face[2 * e] : a.edge_face[2 * e + 1];
      if (f < 0) continue;  // an edge with no face at all (not in a valid mesh)
      const int r = face_uf.find(f);
      if (comp_boundary_edge[r] < 0) comp_boundary_edge[r] = e;
    }
  for (int start = 0; start < nf; ++start) {
    const int r = face_uf.find(start);
    if (r != start) continue;  // the root of a component is its smallest face index
    int root = start;
    const int be = comp_boundary_edge[r];
    if (be >= 0) {
      root = a.edge_face[2 * be] >= 0 ? a.edge_face[2 * be] : a.edge_face[2 * be + 1];
      parent_edge[root] = be;
      in_dual[be] = 1;
    }
    seen[root] = 1;
    std::size_t head = order.size();
    order.push_back(root);
    while (head < order.size()) {
      const int f = order[head++];
      for (int k = 0; k < 3; ++k) {
        const int e = a.face_edge[3 * f + k];
        if (a.is_boundary_edge(e)) continue;
        const int g = a.edge_face[2 * e] == f ? a.edge_face[2 * e + 1] : a.edge_face[2 * e];
        if (seen[g]) continue;
        seen[g] = 1;
        parent_edge[g] = e;
        in_dual[e] = 1;
        order.push_back(g);
      }
    }
  }

  // 2. Spanning forest T of the other edges; the edges left over form L, the H1 basis.
  UnionFind vuf(a.n_vertices);
  std::vector<int> loop_index(ne, -1);
  int dim = 0;
  for (int e = 0; e < ne; ++e) {
    if (in_dual[e]) continue;
    if (!vuf.unite(a.edge_vertex[2 * e], a.edge_vertex[2 * e + 1])) loop_index[e] = dim++;
  }
  b.dim = dim;
  b.words = std::max(1, (dim + 63) / 64);
  b.phi.assign(static_cast<std::size_t>(ne) * b.words, 0);
  for (int e = 0; e < ne; ++e)
    if (loop_index[e] >= 0) b.row(e)[loop_index[e] / 64] |= uint64_t{1} << (loop_index[e] % 64);

  // 3. T* edges, leaves first: phi(parent edge of f) = sum of phi over f's other two edges.
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const int f = *it;
    const int pe = parent_edge[f];
    if (pe < 0) continue;  // root of a closed component: its boundary is the sum of all others
    uint64_t* dst = b.row(pe);
    for (int k = 0; k < 3; ++k) {
      const int e = a.face_edge[3 * f + k];
      if (e == pe) continue;
      const uint64_t* src = b.row(e);
      for (int w = 0; w < b.words; ++w) dst[w] ^= src[w];
    }
  }
}

// Incremental GF(2) basis; returns its size after inserting every vector of `vectors`.
int gf2_rank(std::vector<uint64_t>& vectors, int words, int dim) {
  const std::size_t n = vectors.size() / words;
  std::vector<int> pivot_row(dim, -1);  // pivot bit -> index of the stored row
  int rank = 0;
  for (std::size_t i = 0; i < n && rank < dim; ++i) {
    uint64_t* v = vectors.data() + i * words;
    for (;;) {
      int bit = -1;
      for (int w = words - 1; w >= 0 && bit < 0; --w)
        if (v[w]) bit = w * 64 + 63 - __builtin_clzll(v[w]);
      if (bit < 0) break;
      if (pivot_row[bit] < 0) {
        pivot_row[bit] = static_cast<int>(i);
        ++rank;
        break;
      }
      const uint64_t* p = vectors.data() + static_cast<std::size_t>(pivot_row[bit]) * words;
      for (int w = 0; w < words; ++w) v[w] ^= p[w];
    }
  }
  return rank;
}

}  // namespace

HomologyRanker::HomologyRanker(const Mesh& mesh) : basis_(new HomologyBasis) {
  try {
    basis_->owned = build_mesh_connectivity(mesh);
    build_basis(basis_->owned, *basis_);
  } catch (...) {
    delete basis_;
    throw;
  }
}

HomologyRanker::HomologyRanker(const MeshConnectivity& mesh) : basis_(new HomologyBasis) {
  try {
    build_basis(mesh, *basis_);
  } catch (...) {
    delete basis_;
    throw;
  }
}

HomologyRanker::~HomologyRanker() { delete basis_; }

int HomologyRanker::dimension() const { return basis_->dim; }

int HomologyRanker::rank(const std::vector<uint8_t>& set) const {
  const HomologyBasis& b = *basis_;
  const MeshConnectivity& a = *b.arrays;
  if (set.size() != static_cast<std::size_t>(a.n_edges))
    throw std::invalid_argument("homology_rank: edge set size differs from the edge count");
  if (b.dim == 0) return 0;
  // Spanning forest of the set by breadth-first search; Phi(v) = phi summed along the tree path
  // from v's root. A non-tree edge (u, w) closes the cycle with class phi(e) + Phi(u) + Phi(w).
  const int W = b.words;
  std::vector<uint64_t> Phi(static_cast<std::size_t>(a.n_vertices) * W, 0);
  std::vector<uint8_t> visited(a.n_vertices, 0), tree_edge(a.n_edges, 0);
  std::vector<int> queue;
  for (int s = 0; s < a.n_vertices; ++s) {
    if (visited[s]) continue;
    bool touches = false;
    for (int k = a.vertex_begin[s]; k < a.vertex_begin[s + 1] && !touches; ++k) touches = set[a.vertex_edges[k]] != 0;
    if (!touches) continue;
    visited[s] = 1;
    queue.assign(1, s);
    for (std::size_t h = 0; h < queue.size(); ++h) {
      const int v = queue[h];
      for (int k = a.vertex_begin[v]; k < a.vertex_begin[v + 1]; ++k) {
        const int e = a.vertex_edges[k];
        if (!set[e]) continue;
        const int w = a.other_vertex(e, v);
        if (visited[w]) continue;
        visited[w] = 1;
        tree_edge[e] = 1;
        const uint64_t* pv = Phi.data() + static_cast<std::size_t>(v) * W;
        uint64_t* pw = Phi.data() + static_cast<std::size_t>(w) * W;
        const uint64_t* pe = b.row(e);
        for (int i = 0; i < W; ++i) pw[i] = pv[i] ^ pe[i];
        queue.push_back(w);
      }
    }
  }
  std::vector<uint64_t> cycles;
  for (int e = 0; e < a.n_edges; ++e) {
    if (!set[e] || tree_edge[e]) continue;
    const uint64_t* pu = Phi.data() + static_cast<std::size_t>(a.edge_vertex[2 * e]) * W;
    const uint64_t* pw = Phi.data() + static_cast<std::size_t>(a.edge_vertex[2 * e + 1]) * W;
    const uint64_t* pe = b.row(e);
    bool nonzero = false;
    const std::size_t at = cycles.size();
    cycles.resize(at + W);
    for (int i = 0; i < W; ++i) nonzero |= (cycles[at + i] = pe[i] ^ pu[i] ^ pw[i]) != 0;
    if (!nonzero) cycles.resize(at);  // a bounding cycle
  }
  return gf2_rank(cycles, W, b.dim);
}

int homology_dimension(const Mesh& mesh) { return HomologyRanker(mesh).dimension(); }

int homology_rank(const Mesh& mesh, const std::vector<uint8_t>& edge_set) {
  return HomologyRanker(mesh).rank(edge_set);
}

}  // namespace hcut
