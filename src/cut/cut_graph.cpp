#include "cut/cut_graph.h"

namespace hcut {

std::size_t CutGraph::edge_count() const {
  std::size_t n = 0;
  for (uint8_t b : in_cut) n += b != 0;
  return n;
}

std::vector<int> CutGraph::edges() const {
  std::vector<int> out;
  for (std::size_t e = 0; e < in_cut.size(); ++e)
    if (in_cut[e]) out.push_back(static_cast<int>(e));
  return out;
}

double CutGraph::length(const Mesh& mesh) const {
  double sum = 0;
  for (std::size_t e = 0; e < in_cut.size(); ++e)
    if (in_cut[e]) sum += mesh.calc_edge_length(mesh.edge_handle(static_cast<int>(e)));
  return sum;
}

}  // namespace hcut
