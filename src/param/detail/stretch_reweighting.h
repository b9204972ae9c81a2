// Yoshizawa et al. 2004's reweighting iteration (stretch_minimizing.h), shared by the arc-boundary
// map and the sliding-boundary one (sliding_boundary.h), which runs it before its own descent.
#pragma once

#include <vector>

#include "mesh/mesh.h"
#include "mesh/progress.h"
#include "param/fixed_boundary_solver.h"
#include "param/param_result.h"
#include "param/stretch.h"

namespace hcut::detail {

// A screened solve whose L2 exceeds the best one by more than this (relative) has risen for
// certain: its distance to the fully solved map's L2 is orders of magnitude smaller at the default
// screening tolerance (docs/performance.md, "screening").
inline constexpr double kScreenedClearRise = 1e-5;

// w_ij <- w_ij / sigma(v_j)^eta, each row rescaled to sum 1; a row whose reweighted sum is not
// finite and positive keeps its weights (a zero row would make the system singular).
void reweight_by_stretch(const Mesh& disk, const std::vector<double>& sigma, double eta, std::vector<double>& w);

// From `best` (the map of `solver` with weights w, its stretch and l2_history filled in): reweight,
// re-solve, and keep the map while the normalized L2 falls, at most max_iterations solves; sets
// iterations, best_iteration and l2_history. Polls and reports progress ("param") before each solve.
// `faces`: the faces' stretch of best.uv when the caller has it (detail/face_stretch.h), or empty.
// screening_tolerance > 0 (iterative backends only): each solve goes first to that relative
// residual, and a clear rise of the L2 there ends the iteration (ParamOptions::screening_tolerance).
void run_stretch_reweighting(const Mesh& disk, FixedBoundarySolver& solver, std::vector<double>& w, double eta,
                             int max_iterations, const Progress& progress, ParamResult& best,
                             std::vector<TriangleStretch> faces = {}, double screening_tolerance = 0);

}  // namespace hcut::detail
