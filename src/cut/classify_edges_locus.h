// A complete crossing detector ("locus" rule, issue 9; NOTES.md "What the paper's rules miss"):
// the cut locus of v_s is where the geodesic direction jumps. An edge e is a jump edge when two
// adjacent windows on e -- sharing the point x where one ends and the next begins -- give arrival
// directions at (x, 0) that differ by more than `angle_threshold`. Directions are compared in one
// frame for the whole edge: the pseudo-source of a window that came through face 1 is mirrored
// (y -> -y), so head-on meetings (the paper's green case) give angles near π and shallow meetings
// (fronts crossing e through the same face, which the paper's rules miss) give the angle between the
// two fronts. A shadow boundary behind a saddle vertex has the saddle on the ray from the old
// pseudo-source, so both directions agree: no jump, not counted.
// Red = (green ∪ jump) pruned of dangling edges, yellow its neighbours, as for the paper's rules.
//
// Threshold: directions are unit vectors, so the test is scale invariant. The true jump across the
// cut locus is the angle between the two fronts, which is large (tens of degrees) across the
// locus's loops and only tends to zero at the tips of its branches, and the tips are dangling and
// pruned anyway; a shadow boundary or vertex noise of relative size ε gives a spurious angle O(ε).
// The default, 1 degree, is far from both (measurements in tests/cut/test_locus.cpp).
#pragma once

#include "cut/classify_edges.h"

namespace hcut {

struct LocusOptions {
  double angle_threshold = 1.0 * 3.14159265358979323846 / 180.0;  // radians
  bool include_green = true;    // add the paper's green edges (5.1)
  bool vertex_rule = true;      // also mark edges joining two locus vertices (see the .cpp)
  ClassifyOptions classify;     // homology on/off
};

// Preconditions as classify_edges (std::invalid_argument when the field is not this mesh's, or a
// threshold outside (0, π)).
EdgeClasses classify_edges_locus(const Mesh& mesh, const GeodesicField& field,
                                 const LocusOptions& options = {});

}  // namespace hcut
