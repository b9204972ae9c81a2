// A square map whose boundary gives the two copies of each cut edge the same length along the
// square's sides (X. Gu, S. J. Gortler, H. Hoppe, "Geometry Images", SIGGRAPH 2002, section 4:
// "both sides of each cut-path get the same parametric length", so that the samples of a
// geometry image on the two sides of the cut mirror each other).
//
// Cutting a closed mesh open puts every cut edge twice on the disk's boundary loop. From a given
// square map (the arc boundary's or the optimized one's), every boundary edge's length along its
// side is read; the new lengths l_c, one per cut edge c (shared by its copies; an input boundary
// edge is on the loop once), are the closest to those, in the sense of the relative entropy
// sum l_c log(l_c / t_c) - l_c + t_c with t_c the mean of the copies' lengths, under the
// constraint that each side's edges sum to 1 (so the corners stay at the corners). Its solution is
// l_c = t_c exp(-sum_k lambda_k n_kc), n_kc the copies of c on side k, with the 4 multipliers
// lambda found by Newton's method: every length stays positive, so the order along each side is
// kept. The boundary vertices are then placed by those lengths (a vertex of a lifted arc,
// boundary_map.h, keeps its outward offset; with straight_sides every vertex goes on its side's
// line, which only a disk with no interior edge between two boundary vertices maps onto without
// flips), and the interior is mapped again on that fixed boundary: the mean-value map,
// Yoshizawa's reweighting (stretch_minimizing.h), then the L-BFGS descent of the L2 stretch with
// the boundary fixed (detail/stretch_descent.h).
//
// When no positive lengths satisfy the four side sums (a side whose edges all have their copy on
// another side that is longer, say), the first edge of each side, then also its last edge, is left
// out of the mating (its own length; unmated_edges counts them): the mirroring then fails only
// next to the corners. A map that cannot be mated is returned unchanged with mated = false: when
// the re-mapped interior has a flipped face from both starts below.
//
// Preconditions: square is a flip-free square map of disk (4 corners, uv per disk vertex) whose
// boundary is boundary_loop; input_vertex[v] is disk vertex v's mesh vertex (copies of one mesh
// vertex on the loop share it). Throws std::invalid_argument otherwise (a circle map, sizes that
// do not match, corners not on the loop), and hcut::Cancelled through `progress`.
#pragma once

#include <vector>

#include "mesh/mesh.h"
#include "mesh/progress.h"
#include "param/fixed_boundary_solver.h"
#include "param/param_result.h"

namespace hcut {

struct MatedBoundaryOptions {
  double eta = 1.0;                   // exponent of the reweighting
  int max_iterations = 30;            // reweighting solves after the mean-value one
  int descent_iterations = 400;       // L-BFGS iterations of the final descent at most (0: none)
  bool straight_sides = false;        // every boundary vertex on its side's line (see above)
  FixedBoundarySolverOptions solver;  // the linear backend of every solve
};

struct MatedBoundaryResult {
  ParamResult param;        // the mated map (or the input map when mated is false)
  bool mated = false;       // the boundary was mated and the interior re-mapped without flips
  int mated_edges = 0;      // cut edges with two copies on the loop
  int unmated_edges = 0;    // loop edges left out of the mating so that the side sums have a solution
  double ratio_before = 1;  // largest ratio of the two copies' lengths along the sides, input map
  double ratio_after = 1;   // the same on the result (1 up to round-off when mated with no unmated edge)
};

MatedBoundaryResult mate_cut_edge_lengths(const Mesh& disk, const std::vector<int>& boundary_loop,
                                          const std::vector<int>& input_vertex, const ParamResult& square,
                                          const MatedBoundaryOptions& options = {}, const Progress& progress = {});

}  // namespace hcut
