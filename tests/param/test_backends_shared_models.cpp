// The multigrid backend (float and double hierarchies) gives the direct solver's maps on the disks
// of every shared model the pipeline cuts: sources 0, V/3 and 2V/3, gu2002 and crossing, square and
// circle; the same number of stretch iterations, no flips, UV within 1e-9 of SparseLU's and the
// same L2 to 1e-9 relative. Some of these disks are so ill-conditioned (thin triangles) that two
// direct solvers already disagree by more than that; there the bound is 100 times the distance
// between SparseLU's and UMFPACK's maps: multigrid stops at a relative residual of 1e-14 (a tighter
// one is not always reachable), about 100 times the round-off the direct solvers leave. The
// hierarchy is coarsened down to 40 unknowns, so that these small disks get several levels as the
// large ones do.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "mesh/mesh_io.h"
#include "param/stretch_minimizing.h"
#include "param/solver_test_helpers.h"
#include "pipeline/pipeline.h"
#include "support/shared_models.h"

namespace hcut {
namespace {

struct Worst {
  double uv = 0, l2 = 0;              // largest distance to SparseLU's map, UV and relative L2
  int compared = 0, above_bound = 0;  // maps compared; of them, beyond 1e-9 (within 100x the direct floor)
};

void expect_same_maps(const DiskMesh& disk, const std::string& what, Worst& worst) {
  for (BoundaryShape shape : {BoundaryShape::Square, BoundaryShape::Circle}) {
    ParamOptions direct;
    direct.boundary_map.shape = shape;
    direct.solver.backend = LinearBackend::SparseLU;
    const ParamResult ref = parameterize_stretch_minimizing(disk.mesh, disk.boundary_loop, disk.input_vertex, direct);
    ParamOptions second = direct;
    second.solver.backend = LinearBackend::Umfpack;
    const ParamResult umf = parameterize_stretch_minimizing(disk.mesh, disk.boundary_loop, disk.input_vertex, second);
    const double floor_uv = test::max_uv_difference(umf.uv, ref.uv);
    const double floor_l2 = std::abs(umf.stretch.l2 - ref.stretch.l2) / ref.stretch.l2;
    const double bound_uv = std::max(1e-9, 100 * floor_uv), bound_l2 = std::max(1e-9, 100 * floor_l2);
    EXPECT_EQ(ref.stretch.flipped, 0) << what;
    for (bool single : {true, false}) {
      const std::string where = what + (shape == BoundaryShape::Square ? " square" : " circle") +
                                (single ? " float hierarchy" : " double hierarchy");
      ParamOptions o = direct;
      o.solver.backend = LinearBackend::Multigrid;
      o.solver.multigrid_single_precision = single;
      o.solver.multigrid_coarsest_size = 40;
      const ParamResult r = parameterize_stretch_minimizing(disk.mesh, disk.boundary_loop, disk.input_vertex, o);
      const double duv = test::max_uv_difference(r.uv, ref.uv), dl2 = std::abs(r.stretch.l2 - ref.stretch.l2) / ref.stretch.l2;
      EXPECT_EQ(r.stretch.flipped, 0) << where;
      EXPECT_EQ(r.iterations, ref.iterations) << where;
      EXPECT_EQ(r.best_iteration, ref.best_iteration) << where;
      EXPECT_LE(dl2, bound_l2) << where << " (UMFPACK to SparseLU: " << floor_l2 << ")";
      EXPECT_LE(duv, bound_uv) << where << " (UMFPACK to SparseLU: " << floor_uv << ")";
      worst.uv = std::max(worst.uv, duv);
      worst.l2 = std::max(worst.l2, dl2);
      worst.above_bound += duv > 1e-9 || dl2 > 1e-9;
      ++worst.compared;
    }
  }
}

TEST(BackendsOnSharedModels, MultigridMapsAreTheDirectSolversMaps) {
  if (!umfpack_available()) GTEST_SKIP() << "this build has no UMFPACK (the second direct solver)";
  Worst worst;
  for (const std::string& name : test_support::shared_model_names()) {
    if (!test_support::shared_model_exists(name)) continue;
    const Mesh mesh = load_mesh(test_support::shared_model(name));
    const int nv = static_cast<int>(mesh.n_vertices());
    for (const int source : {0, nv / 3, 2 * nv / 3}) {
      PipelineOptions o;
      o.source = source;
      o.run_gu2002 = o.run_crossing = true;
      o.compute_homology = false;
      PipelineResult r;
      try {
        r = run_pipeline(mesh, o);
      } catch (const std::exception&) {
        continue;  // a model the pipeline refuses (tests/pipeline and tests/cli check those)
      }
      const std::string what = name + " from " + std::to_string(source);
      expect_same_maps(r.gu2002->disk, what + " gu2002", worst);
      expect_same_maps(r.crossing->disk, what + " crossing", worst);
    }
  }
  if (worst.compared == 0) GTEST_SKIP() << "shared models folder not found: " << HCUT_SHARED_MODELS_DIR;
  std::printf(
      "[ backends ] %d multigrid maps: largest |duv| %.2e, relative dL2 %.2e; %d beyond 1e-9 "
      "(within 100 times the direct solvers' own difference)\n",
      worst.compared, worst.uv, worst.l2, worst.above_bound);
}

}  // namespace
}  // namespace hcut
