// Helpers for the cut tests: shared models, graph-distance keys for tests that do not need the
// exact field, and an independent re-opening of a mesh along a list of edges.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <functional>
#include <map>
#include <filesystem>
#include <limits>
#include <numeric>
#include <queue>
#include <set>
#include <string>
#include <vector>

#include "cut/cut_graph.h"
#include "geodesic/geodesic_field.h"
#include "mesh/errors.h"
#include "mesh/mesh.h"
#include "mesh/mesh_io.h"
#include "support/graph_distance.h"
#include "support/shared_models.h"

namespace hcut::test {

inline std::string model_path(const std::string& name) { return test_support::shared_model(name); }

inline bool models_available() { return std::filesystem::is_directory(test_support::shared_models_dir()); }

#define HCUT_REQUIRE_MODELS()                                                                             \
  do {                                                                                                    \
    if (!hcut::test::models_available())                                                                  \
      GTEST_SKIP() << "shared models folder " << hcut::test_support::shared_models_dir() << " is absent"; \
  } while (0)

// Edge-graph distance keys, for tests of the peeling mechanics only.
using test_support::graph_distance;

// Peeling keys from a geodesic field: each edge's midpoint distance.
inline std::vector<double> midpoint_keys(const GeodesicField& f) {
  std::vector<double> k(f.n_edges());
  for (std::size_t e = 0; e < k.size(); ++e) k[e] = f.edge_midpoint_distance(static_cast<int>(e));
  return k;
}

inline std::vector<double> midpoint_keys(const Mesh& mesh, const std::vector<double>& vd) {
  std::vector<double> k(mesh.n_edges());
  for (auto eh : mesh.edges()) {
    const auto h = mesh.halfedge_handle(eh, 0);
    k[eh.idx()] = 0.5 * (vd[mesh.from_vertex_handle(h).idx()] + vd[mesh.to_vertex_handle(h).idx()]);
  }
  return k;
}

// Independent disk check: open the mesh along `edges` (pairs of input vertex indices) by counting,
// for each vertex, the wedges of its faces (union-find over the faces around the vertex joined
// across non-cut edges), and the components of faces joined across non-cut edges. Returns
// {euler, components}; boundary edges of the input always count as cut.
struct IndependentCheck {
  int euler = 0, components = 0, vertices = 0, edges = 0;
};

inline IndependentCheck open_independently(const Mesh& mesh, const std::vector<std::pair<int, int>>& edges) {
  std::vector<std::vector<int>> cut_nbrs(mesh.n_vertices());
  for (auto [a, b] : edges) cut_nbrs[a].push_back(b), cut_nbrs[b].push_back(a);
  auto is_cut = [&](int a, int b) { return std::find(cut_nbrs[a].begin(), cut_nbrs[a].end(), b) != cut_nbrs[a].end(); };
  // Faces by vertex triple.
  std::vector<std::array<int, 3>> tri;
  for (auto fh : mesh.faces()) {
    std::array<int, 3> t{};
    int k = 0;
    for (auto vh : mesh.fv_range(fh)) t[k++] = vh.idx();
    tri.push_back(t);
  }
  // Edge -> faces via a map from sorted pair.
  std::map<std::pair<int, int>, std::vector<int>> edge_faces;
  for (int f = 0; f < static_cast<int>(tri.size()); ++f)
    for (int k = 0; k < 3; ++k) {
      int a = tri[f][k], b = tri[f][(k + 1) % 3];
      edge_faces[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  std::vector<int> parent(tri.size());
  std::function<int(int)> find = [&](int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
  IndependentCheck r;
  // Wedges per vertex.
  std::vector<std::vector<int>> vfaces(mesh.n_vertices());
  for (int f = 0; f < static_cast<int>(tri.size()); ++f)
    for (int k = 0; k < 3; ++k) vfaces[tri[f][k]].push_back(f);
  for (int v = 0; v < static_cast<int>(mesh.n_vertices()); ++v) {
    for (int f : vfaces[v]) parent[f] = f;
    for (int f : vfaces[v])
      for (int k = 0; k < 3; ++k) {
        const int w = tri[f][k];
        if (w == v) continue;
        const auto& fs = edge_faces[{std::min(v, w), std::max(v, w)}];
        if (fs.size() == 2 && !is_cut(v, w)) parent[find(fs[0])] = find(fs[1]);
      }
    for (int f : vfaces[v]) r.vertices += find(f) == f;
  }
  int cut_interior = 0;
  for (auto& [key, fs] : edge_faces) {
    if (fs.size() == 2 && is_cut(key.first, key.second)) ++cut_interior;
  }
  r.edges = static_cast<int>(edge_faces.size()) + cut_interior;
  r.euler = r.vertices - r.edges + static_cast<int>(tri.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (auto& [key, fs] : edge_faces)
    if (fs.size() == 2 && !is_cut(key.first, key.second)) parent[find(fs[0])] = find(fs[1]);
  for (int f = 0; f < static_cast<int>(tri.size()); ++f) r.components += find(f) == f;
  return r;
}

inline std::vector<std::pair<int, int>> edge_pairs(const Mesh& mesh, const std::vector<int>& edges) {
  std::vector<std::pair<int, int>> out;
  for (int e : edges) {
    const auto h = mesh.halfedge_handle(mesh.edge_handle(e), 0);
    out.push_back({mesh.from_vertex_handle(h).idx(), mesh.to_vertex_handle(h).idx()});
  }
  return out;
}

// Cycle rank (first Betti number) of an edge subgraph: E - V + components, over touched vertices.
inline int cycle_rank(const Mesh& mesh, const std::vector<uint8_t>& set) {
  std::vector<int> parent(mesh.n_vertices());
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
  int cycles = 0;
  for (auto eh : mesh.edges()) {
    if (!set[eh.idx()]) continue;
    const auto h = mesh.halfedge_handle(eh, 0);
    const int a = find(mesh.from_vertex_handle(h).idx()), b = find(mesh.to_vertex_handle(h).idx());
    if (a == b)
      ++cycles;
    else
      parent[a] = b;
  }
  return cycles;
}

// Index of the edge between vertices a and b (a test failure when there is none).
inline int edge_of(const Mesh& m, int a, int b) {
  const auto h = m.find_halfedge(m.vertex_handle(a), m.vertex_handle(b));
  EXPECT_TRUE(h.is_valid()) << a << "-" << b;
  return m.edge_handle(h).idx();
}

// A torus of make_torus (vertex i * m + j: ring i, position j on it): its meridian i = 0 and its
// longitude j = 0, the two grid loops through vertex 0 (valence 4 in the cut).
inline CutGraph torus_grid_loops(const Mesh& t, int n, int m) {
  CutGraph c;
  c.in_cut.assign(t.n_edges(), 0);
  for (int j = 0; j < m; ++j) c.in_cut[edge_of(t, j, (j + 1) % m)] = 1;
  for (int i = 0; i < n; ++i) c.in_cut[edge_of(t, i * m, ((i + 1) % n) * m)] = 1;
  return c;
}

}  // namespace hcut::test
