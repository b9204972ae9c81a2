// Topology of a triangle mesh: counts, connected components, boundary loops, Euler characteristic
// and genus.
#pragma once

#include <vector>

#include "mesh/mesh.h"

namespace hcut {

struct Topology {
  int vertices = 0;  // all vertices, also unreferenced ones
  int edges = 0;
  int faces = 0;
  int components = 0;  // face-connected components (an unreferenced vertex belongs to none)
  int boundary_loops = 0;
  int euler = 0;  // V - E + F, over all vertices
  // Sum over components of g_c = (2 - chi_c - b_c) / 2 (chi_c, b_c of component c). For one component
  // this is chi = 2 - 2g - b. Unreferenced vertices do not count.
  int genus = 0;
  bool closed() const { return boundary_loops == 0; }
};

// Preconditions: a manifold mesh as load_mesh/mesh_from_soup build it (no deleted elements).
Topology compute_topology(const Mesh& mesh);

// Boundary loops: per loop the boundary halfedges (halfedges without a face) in order along the loop
// (h, next(h), ...). Loops are sorted by their smallest halfedge index and each starts at it.
std::vector<std::vector<int>> boundary_loops(const Mesh& mesh);

// Face-connected components, numbered 0.. in order of their smallest face index.
struct ComponentLabels {
  int count = 0;
  std::vector<int> face;    // per face: its component
  std::vector<int> vertex;  // per vertex: its component, -1 for an unreferenced vertex
};
ComponentLabels label_components(const Mesh& mesh);

}  // namespace hcut
