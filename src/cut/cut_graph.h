// A cut graph: a set of edges of the mesh, stored as one flag per edge index.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/mesh.h"

namespace hcut {

struct CutGraph {
  std::vector<uint8_t> in_cut;  // in_cut[e] != 0 <=> edge e is in the cut (size n_edges)

  std::size_t edge_count() const;
  std::vector<int> edges() const;         // edge indices in increasing order
  double length(const Mesh& mesh) const;  // sum of 3D edge lengths
};

}  // namespace hcut
