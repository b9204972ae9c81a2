// Fixed boundary of a disk parameterization: the disk's boundary loop placed on the unit square or
// the unit circle by arc length (NOTES.md §1, "Parameterization"; the square of Gu, Gortler, Hoppe
// 2002 "Geometry Images", the circle of Floater 1997/2003).
//
// Traversal direction. The loop is walked in the disk's orientation: the direction of the faces'
// own halfedges along the boundary edges (so the faces lie on the left). The map sends this
// direction to counter-clockwise, so a disk with consistently oriented faces gets positive signed
// parametric areas. `boundary_loop` may be given in either direction (face-halfedge order or
// boundary-halfedge "next" order); it is re-oriented, and the result is the same either way.
//
// Start vertex: the loop vertex with the smallest input index (input_vertex[v]); several disk
// copies of one input vertex (a cut vertex) tie, and the smallest disk index among them wins.
// Arc length: 3D lengths of the boundary edges; an edge longer than 1000 * (median boundary edge)
// counts as that cap (so one far-out vertex does not crowd all others into a stretch too short for
// double precision), and then an edge shorter than 1e-6 * (mean boundary edge) counts as that floor
// so that distinct vertices always get distinct positions.
//
// Square: corner 0 is the start vertex at (0,0); corner k (k = 1, 2, 3) is the loop vertex whose
// arc length from the start is nearest to k/4 of the loop's length (ties: the earlier one),
// moved forward or back the least needed so that the four corners are distinct and in loop order.
// Corners go to (0,0), (1,0), (1,1), (0,1); between two corners, the vertices go along the side by
// arc length within that side. Sides are straight (curved a little when chords are bulged, see
// below), so the map is convex.
//   Dividing edges: an interior edge whose two ends are on the same side would force the faces
// between it and the side to zero area (Floater 2003: a convex boundary gives a one-to-one map only
// without such edges). With bulge_dividing_edges (default), the boundary vertices strictly between
// the ends of each outermost such edge are lifted outward onto a circular arc over that edge (the
// "chord"); the faces behind the chord then map into that strictly convex circular segment and the
// rest into the square, so nothing is flipped. The sagitta makes the segment's area match the
// region's 3D area at the chord's 2D/3D scale, clamped to [1e-3, 0.5] times the chord's length.
// Without it the sides stay straight and such faces come out with zero area (reported flipped).
//   Curved sides: when chords are bulged, the four sides themselves are also lifted outward onto
// circular arcs of sagitta side_sagitta (corner to corner, default 0.01), so that the polygon the
// rest of the disk maps into is strictly convex. With straight sides it is only weakly convex,
// which is exact-arithmetic safe but not numerically: a long thin finger of the disk whose two
// flanks both land on one side (the disk's boundary runs out along the finger and back, and the
// tip is cut off by a bulged chord) has its interior squeezed toward that side by a factor that
// decays geometrically along the finger; past ~1e-16 its faces get exactly zero or negative area
// (found on a genus-5 stress disk, tests/reliability/test_regressions.cpp). On an arc the finger's
// two flanks are no longer collinear and its faces keep areas far above rounding. The lifted
// arcs add to the chords' arcs (both are concave over the chord), so each circular segment stays
// convex; the corners keep their places.
//
// Circle: centre (0,0), radius 1, start vertex at angle 0, angle = 2 pi * arc length / length.
// The circle is strictly convex, so dividing edges need nothing.
//
// Preconditions / errors (hcut::InputError, message says what is wrong):
// - disk is a triangle mesh whose boundary is exactly boundary_loop (one loop, each boundary vertex
//   once), consecutive loop vertices joined by a boundary edge;
// - input_vertex.size() == disk.n_vertices();
// - the square needs at least 4 boundary vertices, the circle at least 3;
// - the disk has positive area (a disk of degenerate triangles only has no map to score).
#pragma once

#include <vector>

#include "mesh/mesh.h"
#include "param/param_result.h"

namespace hcut {

struct BoundaryMapOptions {
  BoundaryShape shape = BoundaryShape::Square;
  bool bulge_dividing_edges = true;  // square only, see above
  double side_sagitta = 0.01;        // square with bulged chords: sides' outward lift; <= 0: straight
};

struct BoundaryMap {
  BoundaryShape shape = BoundaryShape::Square;
  std::vector<int> loop;            // the boundary vertices in traversal order, loop[0] = start vertex
  std::vector<Vec2> position;       // position[i] is the place of loop[i]
  std::vector<int> corners;         // square: the 4 corner vertices (disk indices), at (0,0), (1,0),
                                    // (1,1), (0,1); empty for the circle
  int bulged_chords = 0;            // square: dividing edges whose arc was lifted outward
  int straight_dividing_edges = 0;  // square without bulging: dividing edges left on one side
  double side_sagitta = 0;          // square: the sides' outward lift (0 = straight sides)
};

BoundaryMap map_boundary(const Mesh& disk, const std::vector<int>& boundary_loop, const std::vector<int>& input_vertex,
                         const BoundaryMapOptions& options = {});

}  // namespace hcut
