#include "param/detail/disk_tables.h"

#include "param/detail/face_stretch.h"

namespace hcut::detail {

DiskTables disk_tables(const Mesh& disk, bool faces, bool outgoing) {
  DiskTables t;
  if (faces) t.face_vertex.resize(disk.n_faces());
  for (auto f : disk.faces()) {
    if (!faces) break;
    int k = 0;
    for (auto v : disk.fv_range(f)) {
      if (k == 3) {
        k = 4;
        break;
      }
      t.face_vertex[f.idx()][k++] = v.idx();
    }
    if (k != 3) {
      t.non_triangle = f.idx();
      t.face_vertex.clear();
      break;
    }
  }
  t.face_area3d.resize(t.face_vertex.size());
  t.face_degenerate3d.resize(t.face_vertex.size());
  for (std::size_t f = 0; f < t.face_vertex.size(); ++f) {
    const std::array<int, 3>& v = t.face_vertex[f];
    bool degenerate = false;
    triangle_surface(disk.point(disk.vertex_handle(v[0])), disk.point(disk.vertex_handle(v[1])),
                     disk.point(disk.vertex_handle(v[2])), t.face_area3d[f], degenerate);
    t.face_degenerate3d[f] = degenerate;
  }
  if (!outgoing) return t;
  const std::size_t nv = disk.n_vertices();
  t.outgoing_begin.resize(nv + 1);
  t.outgoing_halfedge.reserve(disk.n_halfedges());
  t.outgoing_to.reserve(disk.n_halfedges());
  for (std::size_t v = 0; v < nv; ++v) {
    t.outgoing_begin[v] = static_cast<int>(t.outgoing_halfedge.size());
    for (auto h : disk.voh_range(disk.vertex_handle(static_cast<int>(v)))) {
      t.outgoing_halfedge.push_back(h.idx());
      t.outgoing_to.push_back(disk.to_vertex_handle(h).idx());
    }
  }
  t.outgoing_begin[nv] = static_cast<int>(t.outgoing_halfedge.size());
  return t;
}

}  // namespace hcut::detail
