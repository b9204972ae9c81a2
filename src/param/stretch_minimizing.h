// Stretch-minimizing parameterization (S. Yoshizawa, A. Belyaev, H.-P. Seidel, "A fast and simple
// stretch-minimizing mesh parameterization", Shape Modeling International 2004), as NOTES.md §1
// states it.
//
// Start from Floater's mean-value map (mean_value_parameterization.h) on the fixed boundary
// (boundary_map.h). Then iterate:
//   sigma(v) = sqrt(sum_{T∋v} L2(T)^2 A3D(T) / sum_{T∋v} A3D(T))   (L2(T) from the current UVs)
//   w_ij <- w_ij / sigma(v_j)^eta                                   (cumulative)
//   re-solve with the same boundary;
// and stop as soon as the mesh L2 does not decrease (or the cap is reached), keeping the best map.
// The result is therefore never worse (in normalized L2) than the mean-value start.
//
// Details: sigma is normalized like the mesh L2 (times sqrt(sum A2D / sum A3D)), kept in
// [1e-12, 1e12] (a face squashed to zero UV area would give inf); a vertex whose faces are all
// degenerate in 3D (stretch.h) has sigma = 1, which is neutral. A row whose reweighted sum is not
// finite and positive keeps its previous weights.
// A mean-value start with flipped triangles (possible only with bulge_dividing_edges off) is
// returned as it is, without iterating. Each row of weights is
// rescaled to sum 1 after the update (the solution does not change; the numbers stay in range).
// One linear solver for all solves (fixed_boundary_solver.h: with the direct backends one symbolic
// analysis and one numeric factorization per solve; with multigrid one hierarchy).
//
// Preconditions and errors: as parameterize_mean_value(); std::invalid_argument for eta < 0 or
// max_iterations < 0; hcut::Cancelled when progress.cancel is set (polled before each solve).
#pragma once

#include <vector>

#include "mesh/mesh.h"
#include "mesh/progress.h"
#include "param/boundary_map.h"
#include "param/fixed_boundary_solver.h"
#include "param/param_result.h"

namespace hcut {

struct ParamOptions {
  // The fixed boundary (boundary_map.h): square or circle, bulged dividing edges and the sides'
  // sagitta (square only).
  BoundaryMapOptions boundary_map;
  double eta = 1.0;                   // exponent of the reweighting
  int max_iterations = 30;            // reweighting solves after the mean-value one (0: mean-value only)
  FixedBoundarySolverOptions solver;  // the linear backend of every solve
  // Iterative backends (the Auto default from 20000 unknowns): each reweighting solve is first
  // taken to this relative residual only; if the L2 of that map has clearly risen above the best
  // one (detail/stretch_reweighting.h: by 1e-5 relative and by 100 times the largest distance
  // between a screened L2 and its full one measured on the earlier solves; never on the first),
  // the iteration stops there (the map would be rejected anyway), otherwise the solve goes on to
  // solver.tolerance and that map decides. The kept map is the same; only the rejected rise's
  // entry of l2_history is then the screened map's value. 0: every solve to solver.tolerance.
  double screening_tolerance = 1e-8;
  // Optimized: parameterize_sliding_boundary() with these options (boundary_map's shape only).
  BoundaryPlacement boundary = BoundaryPlacement::Arc;
};

// Result: uv (the best map), its stretch, iterations = reweighting solves run (the last one may be
// the rejected rise), best_iteration = index in l2_history of the kept map (0 = mean-value),
// l2_history = normalized L2 of the mean-value map and of every reweighting solve.
ParamResult parameterize_stretch_minimizing(const Mesh& disk, const std::vector<int>& boundary_loop,
                                            const std::vector<int>& input_vertex, const ParamOptions& options = {},
                                            const Progress& progress = {});

// Per-vertex stretch sigma(v) of the formula above, normalized, from the current UVs; flipped and
// 3D-degenerate faces are left out (exposed for tests).
std::vector<double> vertex_stretch(const Mesh& disk, const std::vector<Vec2>& uv);

}  // namespace hcut
