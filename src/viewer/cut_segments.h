// The segments of a cut graph: its branches between nodes (vertices where the cut does not just pass
// through: valence other than 2), a closed loop without a node being one segment. The viewer colours
// each segment alike in 3D and on the UV boundary, where every cut edge appears twice. GL-free.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/mesh.h"

namespace hcut::view {

// Per edge of `mesh`: the segment index (0, 1, ... in order of each segment's lowest edge index), or
// -1 for an edge not in the cut. in_cut has one flag per edge (CutGraph::in_cut); throws
// std::invalid_argument when its size differs from the mesh's edge count.
std::vector<int> cut_segments(const Mesh& mesh, const std::vector<uint8_t>& in_cut);

}  // namespace hcut::view
