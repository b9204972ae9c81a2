// Yoshizawa et al. 2004's reweighting iteration (stretch_minimizing.h), shared by the arc-boundary
// map and the sliding-boundary one (sliding_boundary.h), which runs it before its own descent.
#pragma once

#include <vector>

#include "mesh/mesh.h"
#include "mesh/progress.h"
#include "param/detail/disk_tables.h"
#include "param/detail/pass_worker.h"
#include "param/fixed_boundary_solver.h"
#include "param/param_result.h"
#include "param/stretch.h"

namespace hcut::detail {

// The screening's rise test (ParamOptions::screening_tolerance). The relative distance between a
// screened map's L2 and its fully solved one is measured at every solve taken on to the full
// tolerance (`screening_error`: the largest so far; < 0 before the first, and then no screened
// solve is decided). A screened L2 above the best one by more than kScreenedClearRise and by more
// than kScreenedErrorFactor times that distance has risen for certain: the factor keeps a wide
// margin between the screening's own error and the rises it decides on (figures in
// docs/performance.md, "screened reweighting solves").
inline constexpr double kScreenedClearRise = 1e-5;
inline constexpr double kScreenedErrorFactor = 100;

inline bool screened_rise_is_clear(double screened_l2, double best_l2, double screening_error) {
  if (!(screening_error >= 0)) return false;
  const double margin = screening_error * kScreenedErrorFactor;
  return screened_l2 > best_l2 * (1 + (margin > kScreenedClearRise ? margin : kScreenedClearRise));
}

// w_ij <- w_ij / sigma(v_j)^eta, each row rescaled to sum 1; a row whose reweighted sum is not
// finite and positive keeps its weights (a zero row would make the system singular). `threads`:
// halves of the vertices on two threads (the same weights).
void reweight_by_stretch(const Mesh& disk, const std::vector<double>& sigma, double eta, std::vector<double>& w,
                         const PassThreads& threads = {});
// The same with the disk's outgoing halfedges (disk_tables(disk)).
void reweight_by_stretch(const DiskTables& tables, const std::vector<double>& sigma, double eta,
                         std::vector<double>& w, const PassThreads& threads = {});

// From `best` (the map of `solver` with weights w, its stretch and l2_history filled in): reweight,
// re-solve, and keep the map while the normalized L2 falls, at most max_iterations solves; sets
// iterations, best_iteration and l2_history. Polls and reports progress ("param") before each solve.
// `faces`: the faces' stretch of best.uv when the caller has it (detail/face_stretch.h), or empty.
// screening_tolerance > 0 (iterative backends only): each solve goes first to that relative
// residual, and a clear rise of the L2 there ends the iteration (ParamOptions::screening_tolerance).
// `tables`: disk_tables(disk) when the caller has them (built here otherwise).
void run_stretch_reweighting(const Mesh& disk, FixedBoundarySolver& solver, std::vector<double>& w, double eta,
                             int max_iterations, const Progress& progress, ParamResult& best,
                             std::vector<TriangleStretch> faces = {}, double screening_tolerance = 0,
                             const DiskTables* tables = nullptr);

}  // namespace hcut::detail
