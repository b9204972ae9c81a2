#include "pipeline/cut_augmentation.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "cut/augment_cut.h"
#include "cut/cut_open.h"
#include "mesh/errors.h"
#include "param/sliding_boundary.h"

namespace hcut {
namespace {

struct Opened {
  DiskMesh disk;
  DiskCheck check;
  ParamResult param;
};

// The scoring map's options: the optimized boundary's descent cut short (see the header).
SlidingBoundaryOptions scoring_options(const CutAugmentationOptions& options) {
  SlidingBoundaryOptions so;
  so.shape = options.param.boundary_map.shape;
  so.eta = options.param.eta;
  so.max_iterations = options.param.max_iterations;
  so.solver = options.param.solver;
  so.descent_iterations = std::min(options.scoring_descent_iterations, so.descent_iterations);
  so.polish_sweeps = std::min(options.scoring_polish_sweeps, so.polish_sweeps);
  return so;
}

// Whether the scoring map is the full map of options.param (the arc boundary, or a descent not
// cut short).
bool scores_in_full(const CutAugmentationOptions& options) {
  const SlidingBoundaryOptions full, scoring = scoring_options(options);
  return options.param.boundary != BoundaryPlacement::Optimized ||
         (scoring.descent_iterations == full.descent_iterations && scoring.polish_sweeps == full.polish_sweeps);
}

ParamResult parameterize_in_full(const DiskMesh& disk, const CutAugmentationOptions& options,
                                 const Progress& progress) {
  return parameterize_stretch_minimizing(disk.mesh, disk.boundary_loop, disk.input_vertex, options.param, progress);
}

Opened open_and_score(const Mesh& mesh, const CutGraph& cut, const CutAugmentationOptions& options,
                      const Progress& progress) {
  Opened o;
  o.disk = cut_open(mesh, cut);  // runs the disk check, throws AlgorithmError if not a disk
  o.check = o.disk.check;
  if (scores_in_full(options))
    o.param = parameterize_in_full(o.disk, options, progress);
  else
    o.param = parameterize_sliding_boundary(o.disk.mesh, o.disk.boundary_loop, o.disk.input_vertex,
                                            scoring_options(options), progress);
  return o;
}

// Up to `count` interior disk vertices (not on the cut) in decreasing sigma(v), no two of them
// neighbours (ties: the smaller disk index first).
std::vector<int> worst_interior_vertices(const DiskMesh& disk, const std::vector<Vec2>& uv, int count) {
  const std::vector<double> sigma = vertex_stretch(disk.mesh, uv);
  std::vector<int> order;
  for (auto v : disk.mesh.vertices())
    if (!disk.mesh.is_boundary(v) && !disk.mesh.is_isolated(v)) order.push_back(v.idx());
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return sigma[a] > sigma[b]; });
  std::vector<int> out;
  std::vector<char> taken(disk.mesh.n_vertices(), 0);
  for (int v : order) {
    if (static_cast<int>(out.size()) == count) break;
    if (taken[v]) continue;
    out.push_back(v);
    taken[v] = 1;
    for (auto w : disk.mesh.vv_range(disk.mesh.vertex_handle(v))) taken[w.idx()] = 1;
  }
  return out;
}

}  // namespace

CutAugmentationResult augment_cut_until_stretch_stops_falling(const Mesh& mesh, const CutGraph& cut,
                                                              const CutAugmentationOptions& options,
                                                              const Progress& progress) {
  if (options.scoring_descent_iterations < 0 || options.scoring_polish_sweeps < 0)
    throw std::invalid_argument("cut augmentation: the scoring iterations must be >= 0");
  CutAugmentationResult r;
  r.cut = cut;
  Opened best = open_and_score(mesh, cut, options, progress);
  r.l2_per_step.push_back(best.param.stretch.l2);
  if (options.on_kept_cut) options.on_kept_cut(r.cut, best.disk, best.param);
  for (int step = 0; step < options.max_steps; ++step) {
    if (best.param.stretch.flipped > 0) break;
    bool lowered = false;
    for (int worst : worst_interior_vertices(best.disk, best.param.uv, options.tries_per_step)) {
      progress.poll();
      AugmentCutOptions ao;
      ao.vertex = best.disk.input_vertex[worst];  // interior disk vertices are mesh vertices off the cut
      CutGraph next = augment_cut(mesh, r.cut, ao).cut;
      Opened tried = open_and_score(mesh, next, options, progress);
      r.l2_tried.push_back(tried.param.stretch.l2);
      if (!(tried.param.stretch.l2 < best.param.stretch.l2)) continue;
      r.l2_per_step.push_back(tried.param.stretch.l2);
      r.cut = std::move(next);
      best = std::move(tried);
      if (options.on_kept_cut) options.on_kept_cut(r.cut, best.disk, best.param);
      r.added_vertices.push_back(ao.vertex);
      ++r.steps;
      lowered = true;
      break;
    }
    if (!lowered) break;
  }
  r.disk = std::move(best.disk);
  r.disk_check = best.check;
  r.param = std::move(best.param);
  if (!scores_in_full(options)) {
    ParamResult full = parameterize_in_full(r.disk, options, progress);
    if (full.stretch.l2 <= r.param.stretch.l2) r.param = std::move(full);
  }
  return r;
}

}  // namespace hcut
