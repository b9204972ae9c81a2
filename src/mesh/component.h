// Extracting one connected component (later steps work on the component that holds the source v_s).
#pragma once

#include <vector>

#include "mesh/mesh.h"

namespace hcut {

struct Submesh {
  Mesh mesh;
  std::vector<int> input_vertex;  // per submesh vertex: the vertex of the original mesh
  std::vector<int> input_face;    // per submesh face: the face of the original mesh
};

// The face-connected component holding `vertex`. Vertices and faces keep their relative order (vertex
// i < j in the submesh iff input_vertex[i] < input_vertex[j]); when the mesh is one component the
// submesh is the mesh itself, index for index. Throws hcut::InputError when `vertex` is out of range
// or is used by no face (an unreferenced vertex is part of no component).
Submesh extract_component(const Mesh& mesh, int vertex);

}  // namespace hcut
