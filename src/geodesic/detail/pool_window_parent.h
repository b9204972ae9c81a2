// What a pool window's side and ep code name on its edge: the face_p and edge_p it has as
// hcut::Window (field assembly writes them; a final edge's summary reads them straight from the
// pool).
#pragma once

#include "geodesic/detail/mesh_geometry.h"
#include "geodesic/detail/pool_window.h"
#include "geodesic/detail/summarize_parents.h"

namespace hcut::geodesic_detail {

class PoolWindowParents {
 public:
  // Per side of edge e: the face its windows come through, and the edge of their parents by ep
  // code (-1 for an emission; a side without a face has no windows).
  PoolWindowParents(const Geometry& g, int e) {
    for (int s = 0; s < 2; ++s) {
      const int h = 2 * e + s;
      face_[s] = g.he[h].face;
      edge_[s][0] = edge_[s][1] = edge_[s][2] = -1;
      if (face_[s] < 0) continue;
      const int h1 = g.he[h].next;
      edge_[s][kParentNext] = h1 >> 1;
      edge_[s][kParentPrev] = g.he[h1].next >> 1;
    }
  }

  WindowParent of(const Win& w) const { return WindowParent{face_[w.side], edge_[w.side][w.ep]}; }

 private:
  int face_[2];
  int edge_[2][3];
};

}  // namespace hcut::geodesic_detail
