// One step of cut augmentation (X. Gu, S. J. Gortler, H. Hoppe, "Geometry Images", SIGGRAPH
// 2002, section 3.2): add to the cut the shortest edge path (Dijkstra on the mesh graph, 3D edge
// lengths) from a given vertex to the cut. The path meets the cut only at its first vertex, so it
// is a tree branch hanging off the cut: a cut that opens the mesh into a disk still does (the
// disk gets a slit from its boundary to the vertex). Ties are broken by vertex index, so the path
// is deterministic. The loop around it (parameterize, take the vertex of largest stretch, add its
// path, re-parameterize) is pipeline/cut_augmentation.h.
#pragma once

#include <vector>

#include "cut/cut_graph.h"
#include "mesh/mesh.h"

namespace hcut {

struct AugmentCutOptions {
  int vertex = -1;  // the vertex the new branch reaches; must not be on the cut
};

struct AugmentCutResult {
  CutGraph cut;            // the input cut plus the path's edges
  std::vector<int> path;   // the path's vertices, from the cut to options.vertex
  double path_length = 0;  // sum of the path's 3D edge lengths
};

// Preconditions: triangle mesh; cut.in_cut.size() == n_edges and the cut has an edge;
// 0 <= vertex < n_vertices, vertex not on the cut, in the cut's connected component of the mesh.
// Throws std::invalid_argument otherwise.
AugmentCutResult augment_cut(const Mesh& mesh, const CutGraph& cut, const AugmentCutOptions& options);

}  // namespace hcut
