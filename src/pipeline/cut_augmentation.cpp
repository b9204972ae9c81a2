#include "pipeline/cut_augmentation.h"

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
  o.disk = cut_open(mesh, cut);  // verifies the disk, throws AlgorithmError otherwise
  o.check = check_disk(o.disk.mesh);
  if (!o.check.is_disk())
    throw AlgorithmError("cut augmentation: the cut does not open the mesh into a disk (euler " +
                         std::to_string(o.check.euler) + ", " + std::to_string(o.check.boundary_loops) +
                         " boundary loops)");
  o.param = parameterize_stretch_minimizing(o.disk.mesh, o.disk.boundary_loop, o.disk.input_vertex, param, progress);
  return o;
}

// The interior disk vertex (one not on the cut) of largest sigma(v); -1 when there is none. Ties:
// the smallest disk index.
int worst_interior_vertex(const DiskMesh& disk, const std::vector<Vec2>& uv) {
  const std::vector<double> sigma = vertex_stretch(disk.mesh, uv);
  int worst = -1;
  for (auto v : disk.mesh.vertices()) {
    if (disk.mesh.is_boundary(v) || disk.mesh.is_isolated(v)) continue;
    if (worst < 0 || sigma[v.idx()] > sigma[worst]) worst = v.idx();
  }
  return worst;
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
    progress.poll();
    const int worst = worst_interior_vertex(best.disk, best.param.uv);
    if (worst < 0 || best.param.stretch.flipped > 0) break;
    AugmentCutOptions ao;
    ao.vertex = best.disk.input_vertex[worst];  // interior disk vertices are mesh vertices off the cut
    CutGraph next = augment_cut(mesh, r.cut, ao).cut;
    Opened tried = open_and_parameterize(mesh, next, options.param, progress);
    r.l2_per_step.push_back(tried.param.stretch.l2);
    if (!(tried.param.stretch.l2 < best.param.stretch.l2)) break;
    r.cut = std::move(next);
    best = std::move(tried);
    r.added_vertices.push_back(ao.vertex);
    ++r.steps;
  }
  r.disk = std::move(best.disk);
  r.disk_check = best.check;
  r.param = std::move(best.param);
  return r;
}

}  // namespace hcut
