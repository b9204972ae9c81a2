// Where the geodesic path from each vertex back to v_s starts, read from the windows of an exact
// field: the window on an edge at v that gives d(v) says through which face the path arrives (or
// that it runs along the edge, for a radial window), and the segment from v towards that window's
// pseudo-source image leaves the face through a vertex or across the edge opposite v. This is the
// first step of trace_geodesic_path_from_vertex (geodesic_path.h), for every vertex at once; the
// tree-based cuts snap it to a mesh edge (cut/source_tree.h).
#pragma once

#include <vector>

#include "geodesic/geodesic_field.h"
#include "mesh/mesh.h"

namespace hcut {

struct VertexArrival {
  int vertex = -1;  // the vertex the path reaches first (along an edge or through a corner), or -1
  int edge = -1;    // else the edge it crosses (opposite v in `face`), or -1
  int face = -1;    // the face the path enters from v; -1 when it runs along an edge or is unknown
  double t = 0;     // where it crosses `edge`: fraction from the field's edge_vertex[2 edge] (0..1)
  bool found() const { return vertex >= 0 || edge >= 0; }
};

// One entry per vertex; at v_s and at unreached vertices nothing is found. Preconditions: `field`
// was computed on `mesh` with its windows (std::invalid_argument if the sizes differ or the field
// has no windows).
std::vector<VertexArrival> geodesic_vertex_arrivals(const Mesh& mesh, const GeodesicField& field);

}  // namespace hcut
