// Stretch-minimizing parameterization with an optimized boundary: the boundary vertices are
// unknowns of the stretch minimization too, constrained to the domain's boundary, so that the
// boundary's parameterization is chosen with the interior's (the idea of X. Gu, S. Gortler,
// H. Hoppe, "Geometry Images", SIGGRAPH 2002, section 4; the reweighting of S. Yoshizawa,
// A. Belyaev, H.-P. Seidel, SMI 2004).
//
// Square: straight sides (a true square) with the corners of NOTES.md's rule (boundary_map.h),
// which stay at the corners. Where an interior edge joins two vertices of one side (a dividing
// edge, which would squash the faces behind it to zero area on any straight side), that run of
// the boundary starts on an outward arc as in boundary_map.h and stays outside the square; their
// number is reported in ParamResult::bulged_chords. Circle: the unit circle, the start vertex
// fixed.
//
// 1. Floater's mean-value map on that boundary by arc length, then Yoshizawa's reweighting with
//    the boundary fixed, stopped when the mesh L2 rises (the best map kept), as
//    stretch_minimizing.h.
// 2. Then a descent of the normalized mesh L2 stretch itself, all free coordinates at once by
//    L-BFGS (detail/stretch_descent.h) under the same constraints as the moves of step 3, and
//    stopped when 10 iterations together lower L2^2 by less than 1e-5 relative, or after
//    descent_iterations.
// 3. Then the same descent vertex by vertex, for what step 2 left (the local moves of P. Sander, J.
//    Snyder, S. Gortler, H. Hoppe, "Texture Mapping Progressive Meshes", SIGGRAPH 2001, with the
//    boundary free as in Gu et al.'s optimization): Gauss-Seidel sweeps over the vertices, each
//    moved by a line search that stops short of its first flipped face: an interior vertex down
//    the gradient of the stretch; a boundary vertex on a side along that side (its other
//    coordinate stays the side's), or round the circle, between its two boundary neighbours; a
//    vertex of an outward arc freely, but outside the square and between its boundary neighbours
//    along the side. A move is kept only when it lowers the normalized mesh L2 (sum L2(T)^2
//    A3D(T) times sum A2D), so no move can flip a triangle or make the boundary cross itself.
//    Sweeps stop when one lowers L2 by less than 1e-4 relative, or after polish_sweeps.
//
// The result has no flipped triangle (checked; AlgorithmError otherwise). l2_history is step 1's,
// followed by the L2 after steps 2 and 3. If the straight-sided start itself has flipped triangles (a
// thin part of the disk squeezed onto one side), the fixed arc boundary of stretch_minimizing.h
// is used instead (ParamResult::boundary_optimized = false).
//
// Preconditions and errors: those of parameterize_stretch_minimizing(); std::invalid_argument for
// descent_iterations < 0 or polish_sweeps < 0.
#pragma once

#include <vector>

#include "mesh/mesh.h"
#include "mesh/progress.h"
#include "param/fixed_boundary_solver.h"
#include "param/param_result.h"

namespace hcut {

struct SlidingBoundaryOptions {
  BoundaryShape shape = BoundaryShape::Square;
  double eta = 1.0;                   // exponent of the reweighting
  int max_iterations = 30;            // reweighting solves after the mean-value one
  int descent_iterations = 400;       // step 2's L-BFGS iterations at most (0: none)
  int polish_sweeps = 60;             // step 3's sweeps at most (0: none)
  FixedBoundarySolverOptions solver;  // the linear backend of every solve
};

// Result: as parameterize_stretch_minimizing(), with boundary_optimized = true (unless the
// fallback above was taken), descent_iterations and polish_sweeps (what steps 2 and 3 ran).
ParamResult parameterize_sliding_boundary(const Mesh& disk, const std::vector<int>& boundary_loop,
                                          const std::vector<int>& input_vertex,
                                          const SlidingBoundaryOptions& options = {}, const Progress& progress = {});

}  // namespace hcut
