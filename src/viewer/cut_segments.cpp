#include "viewer/cut_segments.h"

#include <stdexcept>

namespace hcut::view {

std::vector<int> cut_segments(const Mesh& mesh, const std::vector<uint8_t>& in_cut) {
  if (in_cut.size() != mesh.n_edges()) throw std::invalid_argument("cut_segments: one flag per edge expected");
  std::vector<int> valence(mesh.n_vertices(), 0);
  for (auto e : mesh.edges()) {
    if (!in_cut[e.idx()]) continue;
    const auto h = mesh.halfedge_handle(e, 0);
    ++valence[mesh.from_vertex_handle(h).idx()];
    ++valence[mesh.to_vertex_handle(h).idx()];
  }
  std::vector<int> segment(mesh.n_edges(), -1);
  std::vector<int> stack;
  int next = 0;
  for (auto e : mesh.edges()) {
    if (!in_cut[e.idx()] || segment[e.idx()] >= 0) continue;
    // Flood along the cut through vertices where it just passes (valence 2).
    segment[e.idx()] = next;
    stack.assign(1, e.idx());
    while (!stack.empty()) {
      const auto eh = mesh.edge_handle(stack.back());
      stack.pop_back();
      for (int side = 0; side < 2; ++side) {
        const auto v = mesh.to_vertex_handle(mesh.halfedge_handle(eh, side));
        if (valence[v.idx()] != 2) continue;
        for (auto h : mesh.voh_range(v)) {
          const int f = mesh.edge_handle(h).idx();
          if (in_cut[f] && segment[f] < 0) {
            segment[f] = next;
            stack.push_back(f);
          }
        }
      }
    }
    ++next;
  }
  return segment;
}

}  // namespace hcut::view
