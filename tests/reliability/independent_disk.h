// Independent checks of a pipeline result, written without any of hcut's cut or param code: the
// mesh is opened along the cut by a union-find over face corners (two corners of a vertex are the
// same disk vertex when they are joined across an uncut interior edge), and the opened mesh's
// counts, the returned DiskMesh and the parameterization are compared against it.
// Used by the reliability tests and the pipeline fuzz target. Each function returns "" when all is
// well, or what is wrong.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "mesh/mesh.h"

namespace hcut::reliability {

struct OpenedCounts {
  int vertices = 0, edges = 0, faces = 0, boundary_loops = 0, components = 0;
  bool boundary_is_cycles = true;  // every boundary vertex has exactly two boundary edges
  int euler() const { return vertices - edges + faces; }
  bool is_disk() const { return euler() == 1 && boundary_loops == 1 && components == 1 && boundary_is_cycles; }
};

class Dsu {
 public:
  explicit Dsu(int n) : p_(n) { std::iota(p_.begin(), p_.end(), 0); }
  int find(int x) {
    while (p_[x] != x) x = p_[x] = p_[p_[x]];
    return x;
  }
  void unite(int a, int b) { p_[find(a)] = find(b); }

 private:
  std::vector<int> p_;
};

inline std::vector<std::array<int, 3>> triangles_of(const Mesh& m) {
  std::vector<std::array<int, 3>> t;
  t.reserve(m.n_faces());
  for (auto f : m.faces()) {
    std::array<int, 3> c{};
    int k = 0;
    for (auto v : m.fv_range(f)) c[k++ % 3] = v.idx();
    t.push_back(c);
  }
  return t;
}

// Cut edges as sorted vertex pairs, from the per-edge flags.
inline std::set<std::pair<int, int>> cut_pairs(const Mesh& m, const std::vector<uint8_t>& in_cut) {
  std::set<std::pair<int, int>> s;
  for (auto e : m.edges()) {
    if (e.idx() >= static_cast<int>(in_cut.size()) || !in_cut[e.idx()]) continue;
    const auto h = m.halfedge_handle(e, 0);
    const int a = m.from_vertex_handle(h).idx(), b = m.to_vertex_handle(h).idx();
    s.insert({std::min(a, b), std::max(a, b)});
  }
  return s;
}

// Opens the triangles along `cut`; corner_class (optional) receives the disk vertex class per corner.
inline OpenedCounts open_along(const std::vector<std::array<int, 3>>& tri, const std::set<std::pair<int, int>>& cut,
                               std::vector<int>* corner_class = nullptr) {
  const int nf = static_cast<int>(tri.size());
  std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> sides;  // edge -> (face, local k)
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = tri[f][k], b = tri[f][(k + 1) % 3];
      sides[{std::min(a, b), std::max(a, b)}].push_back({f, k});
    }
  Dsu corners(3 * nf), faces(std::max(nf, 1));
  auto corner_of = [&](int f, int v) {
    for (int k = 0; k < 3; ++k)
      if (tri[f][k] == v) return 3 * f + k;
    return -1;
  };
  OpenedCounts r;
  r.faces = nf;
  std::vector<std::pair<int, int>> boundary;  // corner pairs of each boundary side
  for (const auto& [e, fs] : sides) {
    const bool open = fs.size() != 2 || cut.count(e);
    r.edges += open ? static_cast<int>(fs.size()) : 1;
    if (!open) {
      const int f0 = fs[0].first, f1 = fs[1].first;
      corners.unite(corner_of(f0, e.first), corner_of(f1, e.first));
      corners.unite(corner_of(f0, e.second), corner_of(f1, e.second));
      faces.unite(f0, f1);
    } else {
      for (auto [f, k] : fs) boundary.push_back({3 * f + k, 3 * f + (k + 1) % 3});
    }
  }
  std::map<int, int> cls;
  for (int c = 0; c < 3 * nf; ++c) cls.emplace(corners.find(c), static_cast<int>(cls.size()));
  r.vertices = static_cast<int>(cls.size());
  if (corner_class) {
    corner_class->assign(3 * nf, -1);
    for (int c = 0; c < 3 * nf; ++c) (*corner_class)[c] = cls[corners.find(c)];
  }
  std::set<int> comps;
  for (int f = 0; f < nf; ++f) comps.insert(faces.find(f));
  r.components = static_cast<int>(comps.size());
  Dsu loops(std::max(r.vertices, 1));
  std::vector<int> degree(r.vertices, 0);
  for (auto [a, b] : boundary) {
    const int ca = cls[corners.find(a)], cb = cls[corners.find(b)];
    ++degree[ca], ++degree[cb];
    loops.unite(ca, cb);
  }
  std::set<int> ids;
  for (int v = 0; v < r.vertices; ++v) {
    if (degree[v] == 0) continue;
    if (degree[v] != 2) r.boundary_is_cycles = false;
    ids.insert(loops.find(v));
  }
  r.boundary_loops = static_cast<int>(ids.size());
  return r;
}

// The DiskMesh a pipeline returned, against the independent opening of `mesh` along `in_cut`:
// same face order and corners (through input_vertex), the same counts, a boundary loop that is a
// closed walk along the disk's boundary edges visiting each boundary vertex once.
template <class DiskMeshT>
std::string check_disk_result(const Mesh& mesh, const std::vector<uint8_t>& in_cut, const DiskMeshT& disk) {
  const auto tri = triangles_of(mesh);
  std::vector<int> cc;
  const OpenedCounts o = open_along(tri, cut_pairs(mesh, in_cut), &cc);
  if (!o.is_disk())
    return "the cut does not open into a disk (independent: V=" + std::to_string(o.vertices) +
           " E=" + std::to_string(o.edges) + " F=" + std::to_string(o.faces) +
           " loops=" + std::to_string(o.boundary_loops) + " components=" + std::to_string(o.components) + ")";
  if (disk.mesh.n_faces() != mesh.n_faces()) return "disk face count differs";
  if (static_cast<int>(disk.mesh.n_vertices()) != o.vertices)
    return "disk has " + std::to_string(disk.mesh.n_vertices()) + " vertices, independent opening " +
           std::to_string(o.vertices);
  if (disk.input_vertex.size() != disk.mesh.n_vertices()) return "input_vertex size differs";
  const auto dtri = triangles_of(disk.mesh);
  std::map<int, int> class_to_disk;
  for (std::size_t f = 0; f < tri.size(); ++f) {
    // Same corners in the same cyclic order (OpenMesh may start a face's corner walk elsewhere).
    int rot = -1;
    for (int r = 0; r < 3 && rot < 0; ++r) {
      bool same = true;
      for (int k = 0; k < 3; ++k) {
        const int dv = dtri[f][(k + r) % 3];
        same = same && dv >= 0 && disk.input_vertex[dv] == tri[f][k];
      }
      if (same) rot = r;
    }
    if (rot < 0) return "disk face " + std::to_string(f) + " has other corners (or another orientation)";
    for (int k = 0; k < 3; ++k) {
      const int dv = dtri[f][(k + rot) % 3];
      auto [it, fresh] = class_to_disk.emplace(cc[3 * f + k], dv);
      if (!fresh && it->second != dv) return "disk splits a wedge (face " + std::to_string(f) + ")";
    }
  }
  if (class_to_disk.size() != disk.mesh.n_vertices()) return "disk merges wedges";
  // Boundary loop: consecutive entries are boundary edges of the disk, each vertex once.
  std::set<std::pair<int, int>> bnd;
  for (auto h : disk.mesh.halfedges())
    if (disk.mesh.is_boundary(h))
      bnd.insert({disk.mesh.from_vertex_handle(h).idx(), disk.mesh.to_vertex_handle(h).idx()});
  const auto& L = disk.boundary_loop;
  if (L.size() != bnd.size())
    return "boundary_loop has " + std::to_string(L.size()) + " vertices, the disk " + std::to_string(bnd.size()) +
           " boundary edges";
  if (std::set<int>(L.begin(), L.end()).size() != L.size()) return "boundary_loop repeats a vertex";
  for (std::size_t i = 0; i < L.size(); ++i) {
    const int a = L[i], b = L[(i + 1) % L.size()];
    if (!bnd.count({a, b}) && !bnd.count({b, a})) return "boundary_loop step is not a boundary edge";
  }
  return "";
}

// A parameterization: finite UVs, inside the unit square / disk (with a tolerance), boundary
// vertices on the boundary shape, no triangle with non-positive signed area. A square map with
// bulged dividing-edge chords (boundary_map.h) may lift boundary vertices outward, by at most half
// a chord plus the sides' sagitta (0.01, added when chords are bulged): those are only required to
// be on or outside the square, within [-0.51, 1.51]^2.
inline std::string check_uv(const Mesh& disk, const std::vector<int>& boundary_loop, const std::vector<Vec2>& uv,
                            bool square, bool bulged = false) {
  if (uv.size() != disk.n_vertices()) return "one UV per disk vertex expected";
  const double eps = 1e-9, lo = bulged ? -0.51 - eps : -eps, hi = bulged ? 1.51 + eps : 1 + eps;
  for (const auto& t : uv) {
    if (!std::isfinite(t[0]) || !std::isfinite(t[1])) return "non-finite UV";
    if (square ? (t[0] < lo || t[0] > hi || t[1] < lo || t[1] > hi) : (std::hypot(t[0], t[1]) > 1 + eps))
      return "UV outside the domain";
  }
  for (int v : boundary_loop) {
    const auto& t = uv[v];
    const double off = square ? std::min({std::fabs(t[0]), std::fabs(t[0] - 1), std::fabs(t[1]), std::fabs(t[1] - 1)})
                              : std::fabs(std::hypot(t[0], t[1]) - 1);
    const bool inside = t[0] > eps && t[0] < 1 - eps && t[1] > eps && t[1] < 1 - eps;
    if (square && bulged ? inside : off > 1e-9) return "boundary vertex off the domain boundary";
  }
  int flipped = 0;
  for (const auto& f : triangles_of(disk)) {
    const Vec2 &a = uv[f[0]], &b = uv[f[1]], &c = uv[f[2]];
    const double area = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
    if (!(area > 0)) ++flipped;
  }
  if (flipped) return std::to_string(flipped) + " flipped or degenerate UV triangles";
  return "";
}

}  // namespace hcut::reliability
