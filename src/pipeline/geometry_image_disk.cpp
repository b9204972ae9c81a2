#include "pipeline/geometry_image_disk.h"

#include <stdexcept>

namespace hcut {

SplitChordsResult split_chords(const DiskMesh& disk) {
  const Mesh& d = disk.mesh;
  SplitChordsResult r;
  r.disk.input_vertex = disk.input_vertex;
  r.disk.boundary_loop = disk.boundary_loop;
  r.disk.check = disk.check;
  Mesh& m = r.disk.mesh;
  for (auto v : d.vertices()) m.add_vertex(d.point(v));
  // The midpoint vertex of each chord, by edge.
  std::vector<int> midpoint(d.n_edges(), -1);
  for (auto e : d.edges()) {
    if (d.is_boundary(e)) continue;
    const auto h = d.halfedge_handle(e, 0);
    const auto a = d.from_vertex_handle(h), b = d.to_vertex_handle(h);
    if (!d.is_boundary(a) || !d.is_boundary(b)) continue;
    midpoint[e.idx()] = static_cast<int>(m.n_vertices());
    m.add_vertex((d.point(a) + d.point(b)) * 0.5);
    r.disk.input_vertex.push_back(-1);
    r.chord_ends.push_back({a.idx(), b.idx()});
    ++r.chords;
  }
  auto add = [&](int a, int b, int c, int origin) {
    const auto f = m.add_face(m.vertex_handle(a), m.vertex_handle(b), m.vertex_handle(c));
    if (!f.is_valid()) throw std::logic_error("split_chords: a split face is not manifold");
    r.face_origin.push_back(origin);
  };
  for (auto f : d.faces()) {
    int v[3] = {0, 0, 0}, mid[3] = {-1, -1, -1};  // corners, and the midpoint of edge (v[k], v[k + 1]) or -1
    int k = 0, splits = 0;
    for (auto h : d.fh_range(f)) {
      if (k == 3) break;
      v[k] = d.from_vertex_handle(h).idx();
      mid[k] = midpoint[d.edge_handle(h).idx()];
      splits += mid[k] >= 0 ? 1 : 0;
      ++k;
    }
    const int o = f.idx();
    if (splits == 0) {
      add(v[0], v[1], v[2], o);
    } else if (splits == 3) {
      add(v[0], mid[0], mid[2], o), add(v[1], mid[1], mid[0], o), add(v[2], mid[2], mid[1], o);
      add(mid[0], mid[1], mid[2], o);
    } else {
      // Rotate so that edge (v0, v1) is split and, with two splits, (v1, v2) is the other.
      int s = 0;
      while (!(mid[s] >= 0 && (splits == 1 || mid[(s + 1) % 3] >= 0))) ++s;
      const int a = v[s], b = v[(s + 1) % 3], c = v[(s + 2) % 3];
      const int ab = mid[s], bc = mid[(s + 1) % 3];
      if (splits == 1) {
        add(a, ab, c, o), add(ab, b, c, o);
      } else {  // the trapezoid a, ab, bc, c split along a-bc
        add(ab, b, bc, o), add(a, ab, bc, o), add(a, bc, c, o);
      }
    }
  }
  return r;
}

std::vector<Vec2> split_chords_values(const SplitChordsResult& split, const std::vector<Vec2>& values) {
  const std::size_t n = split.disk.mesh.n_vertices() - split.chord_ends.size();
  if (values.size() != n) throw std::invalid_argument("split_chords_values: one value per vertex of the input disk");
  std::vector<Vec2> out = values;
  for (const auto& [a, b] : split.chord_ends) out.push_back((values[a] + values[b]) * 0.5);
  return out;
}

}  // namespace hcut
