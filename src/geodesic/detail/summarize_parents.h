// The one definition of an edge summary's fed and faces bits (EdgeSummary, geodesic_field.h), over
// any form of an edge's windows: the whole field's hcut::Window (summarize_edge_windows) and the
// pool windows of a final edge (Propagator::write_pool_summary) both call it, each with an accessor
// giving window i's face_p and edge_p.
#pragma once

#include <cstddef>
#include <cstdint>

#include "geodesic/edge_summary.h"

namespace hcut::geodesic_detail {

struct WindowParent {
  int face_p;  // as hcut::Window::face_p
  int edge_p;  // as hcut::Window::edge_p
};

// The summary of n windows whose parents parent_at(i) gives (i in [0, n)), without the midpoint
// distance (set to 0).
template <class ParentAt>
EdgeSummary summarize_parents(std::size_t n, const EdgeNeighbours& nb, ParentAt parent_at) {
#if defined(__GNUC__) || defined(__clang__)
  // Four lanes at once (GCC / Clang vector extensions, SSE2 or NEON): the loop has no branch but its
  // exit, and is the inner loop of the paper rule's classification of a whole field.
  typedef int Int4 __attribute__((vector_size(16)));
  const Int4 nbv = {nb.edge[0], nb.edge[1], nb.edge[2], nb.edge[3]};
  // Lanes 0, 1: the two faces; lane 2: face -1 ("from the source"); lane 3 unused.
  const Int4 fsv = {nb.face[0], nb.face[1], -1, -1};
  Int4 hit = {0, 0, 0, 0}, cnt = {0, 0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    const WindowParent p = parent_at(i);
    const Int4 epv = {p.edge_p, p.edge_p, p.edge_p, p.edge_p}, fpv = {p.face_p, p.face_p, p.face_p, p.face_p};
    hit |= epv == nbv;  // lanes are 0 or -1
    cnt -= fpv == fsv;
  }
  const Int4 bits = hit & Int4{1, 2, 4, 8};
  const unsigned mask = unsigned(bits[0] | bits[1] | bits[2] | bits[3]);
  const std::size_t c[3] = {std::size_t(cnt[0]), std::size_t(cnt[1]), std::size_t(cnt[2])};
#else
  unsigned mask = 0;
  std::size_t c[3] = {0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    const WindowParent p = parent_at(i);
    for (int k = 0; k < 4; ++k) mask |= unsigned(p.edge_p == nb.edge[k]) << k;
    c[0] += p.face_p == nb.face[0];
    c[1] += p.face_p == nb.face[1];
    c[2] += p.face_p == -1;
  }
#endif
  EdgeSummary s;
  s.midpoint_distance = 0;
  s.windows = static_cast<uint32_t>(n);
  s.fed = static_cast<uint8_t>(mask);
  // A window counted twice (face(h0) == face(h1), or a missing face equal to -1) makes the sum
  // exceed n only where the faces bits mean nothing (boundary edges are never green or blue).
  const bool other = c[0] + c[1] + c[2] != n;
  s.faces = static_cast<uint8_t>((nb.face[0] >= 0 && c[0] > 0 ? 1 : 0) | (nb.face[1] >= 0 && c[1] > 0 ? 2 : 0) |
                                 (other ? 4 : 0));
  return s;
}

}  // namespace hcut::geodesic_detail
