#include "pipeline/cut_augmentation.h"

#include <algorithm>
#include <string>

#include "cut/augment_cut.h"
#include "cut/cut_open.h"
#include "mesh/errors.h"

namespace hcut {
namespace {

struct Opened {
  DiskMesh disk;
  DiskCheck check;
  ParamResult param;
};

Opened open_and_parameterize(const Mesh& mesh, const CutGraph& cut, const ParamOptions& param,
                             const Progress& progress) {
  Opened o;
  o.disk = cut_open(mesh, cut);  // runs the disk check, throws AlgorithmError if not a disk
  o.check = o.disk.check;
  o.param = parameterize_stretch_minimizing(o.disk.mesh, o.disk.boundary_loop, o.disk.input_vertex, param, progress);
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
  CutAugmentationResult r;
  r.cut = cut;
  Opened best = open_and_parameterize(mesh, cut, options.param, progress);
  r.l2_per_step.push_back(best.param.stretch.l2);
  for (int step = 0; step < options.max_steps; ++step) {
    if (best.param.stretch.flipped > 0) break;
    bool lowered = false;
    for (int worst : worst_interior_vertices(best.disk, best.param.uv, options.tries_per_step)) {
      progress.poll();
      AugmentCutOptions ao;
      ao.vertex = best.disk.input_vertex[worst];  // interior disk vertices are mesh vertices off the cut
      CutGraph next = augment_cut(mesh, r.cut, ao).cut;
      Opened tried = open_and_parameterize(mesh, next, options.param, progress);
      r.l2_tried.push_back(tried.param.stretch.l2);
      if (!(tried.param.stretch.l2 < best.param.stretch.l2)) continue;
      r.l2_per_step.push_back(tried.param.stretch.l2);
      r.cut = std::move(next);
      best = std::move(tried);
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
  return r;
}

}  // namespace hcut
