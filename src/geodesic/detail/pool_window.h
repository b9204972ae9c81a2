// A window as the propagation stores it (the public, self-contained form is hcut::Window in
// geodesic_field.h), and the emission table its offsets come from.
#pragma once

#include <cstdint>

#include "geodesic/bulk_memory.h"

namespace hcut::geodesic_detail {

// A window in the pool, 48 bytes (the pool is nearly all of the propagation's memory). Frame: the
// canonical frame of its edge (x from from(2e) to to(2e)), y towards face(2e + side), the face its
// paths come through. Its offset sigma and pseudo-source vertex are those of the emission it
// descends from, shared by all of that emission's windows: `src` indexes the emission table
// (EmissionTable) instead of 12 bytes in every window.
struct Win {
  double b0, b1, sx, sy;
  int src;  // emission entry: sigma = EmissionTable::sigma[src], vertex = EmissionTable::vertex[src]
  int edge;
  int next;  // next window on the edge, or next free slot
  // The slot's stamp for lazy deletion in the queue. 24 bits: should it wrap, a stale queue entry
  // could pass for the slot's current window, which is then propagated early; the propagation is
  // label-correcting, so that costs order, never correctness.
  uint32_t version : 24;
  uint32_t side : 1;
  uint32_t state : 2;    // kFree, kQueued, kDone
  uint32_t emitted : 1;  // put down directly by a vertex emission (source_vertex = pseudo-source)
  uint32_t ep : 2;       // edge_p: kNoParent, or which edge of face(2 * edge + side) after this one
};
static_assert(sizeof(Win) == 48, "the window pool's record");
constexpr uint32_t kFree = 0, kQueued = 1, kDone = 2;
constexpr uint32_t kNoParent = 0, kParentNext = 1, kParentPrev = 2;

// Every window descends from one vertex emission (or, approximate mode only, a merge) and shares
// its offset and pseudo-source vertex.
struct EmissionTable {
  BulkVector<double> sigma;
  BulkVector<int> vertex;

  int add(double s, int v) {
    sigma.push_back(s);
    vertex.push_back(v);
    return int(sigma.size()) - 1;
  }
  std::size_t bytes() const { return sigma.capacity() * 8 + vertex.capacity() * 4; }
};

}  // namespace hcut::geodesic_detail
