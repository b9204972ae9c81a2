// Edge classes of the paths-crossing method from the windows of the exact geodesic field
// (paper Sections 5.1-5.3, with the precise definitions of NOTES.md §1 "Edge classes"):
//  - green (5.1): the edge's windows arrived through both of its faces (windows with face_p == -1,
//    "from the source", count for neither side);
//  - blue (5.2): not green, has at least one window with a face, all with the same face f_p; with f̄
//    the other face and e1, e2 its other edges, each of e1, e2 is green or has no window whose
//    edge_p is e (nothing on e went on across f̄);
//  - red (Ẽ): green ∪ blue pruned of dangling edges; yellow (Ê): edges not red sharing a face with a
//    red edge. Input boundary edges are never green or blue.
// h1_red / h1_rho: the Z2 homology ranks of red and of red ∪ yellow (see homology_rank.h).
#pragma once

#include "cut/edge_classes.h"
#include "geodesic/geodesic_field.h"
#include "mesh/mesh.h"
#include "mesh/mesh_connectivity.h"

namespace hcut {

struct ClassifyOptions {
  bool compute_homology = true;  // fill h1_red and h1_rho (else they stay -1)
};

// Preconditions: triangle mesh; field computed on this mesh (field.n_edges() == mesh.n_edges()),
// with its windows or without them (keep_field = false: the edge summaries are read instead, with
// the same result).
// Throws std::invalid_argument when the field does not belong to the mesh, InputError when a face
// is not a triangle.
EdgeClasses classify_edges(const Mesh& mesh, const GeodesicField& field, const ClassifyOptions& options = {});
// The same on the mesh's connectivity, when the caller has built it already.
EdgeClasses classify_edges(const MeshConnectivity& mesh, const GeodesicField& field,
                           const ClassifyOptions& options = {});

// The part shared with other detectors (classify_edges_locus): from the raw detections in
// classes.green / classes.blue (and `extra`, any further detected edges, may be empty) compute red,
// yellow, the counts and (optionally) the homology ranks.
void finish_edge_classes(const MeshConnectivity& mesh, EdgeClasses& classes, const std::vector<uint8_t>& extra,
                         const ClassifyOptions& options);

// Per-edge queue class for cut_crossing: 0 = É (the rest), 1 = Ê (yellow), 2 = Ẽ (red).
std::vector<uint8_t> crossing_queue_class(const EdgeClasses& classes);

}  // namespace hcut
