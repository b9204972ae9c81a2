// The Yoshizawa et al. 2004 iteration on generated disks and on the shared disk models.
#include <gtest/gtest.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "mesh/errors.h"
#include "param/disk_fixtures.h"
#include "param/mean_value_parameterization.h"
#include "param/stretch.h"
#include "param/stretch_minimizing.h"
#include "support/shared_models.h"

namespace hcut {
namespace {

using test::TestDisk;

const char* name(BoundaryShape s) { return s == BoundaryShape::Square ? "square" : "circle"; }

// Everything the iteration promises, for one disk and shape.
ParamResult check_disk(const TestDisk& d, BoundaryShape shape, const std::string& what) {
  ParamOptions o;
  o.boundary_map.shape = shape;
  const ParamResult r = parameterize_stretch_minimizing(d.mesh, d.boundary_loop, d.input_vertex, o);
  SCOPED_TRACE(what + " " + name(shape));
  EXPECT_EQ(r.shape, shape);
  EXPECT_EQ(r.stretch.flipped, 0);
  EXPECT_TRUE(std::isfinite(r.stretch.l2));
  EXPECT_TRUE(std::isfinite(r.stretch.linf));
  EXPECT_GE(r.stretch.l2, 1.0 - 1e-12) << "L2 is at least 1 (it is >= the area-normalized RMS)";
  EXPECT_FALSE(r.l2_history.empty());
  if (r.l2_history.empty()) return r;
  EXPECT_EQ(static_cast<int>(r.l2_history.size()), r.iterations + 1);
  EXPECT_LE(r.iterations, o.max_iterations);
  // never worse than the start; the kept map is the best one seen; the stop is a rise or the cap
  EXPECT_LE(r.stretch.l2, r.l2_history[0]);
  EXPECT_EQ(r.stretch.l2, r.l2_history[r.best_iteration]);
  EXPECT_EQ(r.stretch.l2, *std::min_element(r.l2_history.begin(), r.l2_history.end()));
  for (int i = 1; i <= r.best_iteration; ++i) EXPECT_LT(r.l2_history[i], r.l2_history[i - 1]);
  if (r.iterations < o.max_iterations) {
    EXPECT_EQ(r.best_iteration, r.iterations - 1);
  }
  // the reported metrics are those of the returned UVs
  const StretchMetrics again = compute_stretch(d.mesh, r.uv);
  EXPECT_EQ(again.l2, r.stretch.l2);
  EXPECT_EQ(again.flipped, 0);
  // the mean-value start is the same map as parameterize_mean_value()
  BoundaryMapOptions b;
  b.shape = shape;
  EXPECT_EQ(parameterize_mean_value(d.mesh, d.boundary_loop, d.input_vertex, b).stretch.l2, r.l2_history[0]);
  std::printf(
      "[ param    ] %-22s %-6s faces %6zu  mean-value L2 %.4f -> L2 %.4f  Linf %.4f  flips %d  iterations %d (best "
      "%d)\n",
      what.c_str(), name(shape), d.mesh.n_faces(), r.l2_history[0], r.stretch.l2, r.stretch.linf, r.stretch.flipped,
      r.iterations, r.best_iteration);
  return r;
}

TEST(StretchMinimizing, BumpyHeightField) {
  const TestDisk d = test::make_bumpy_grid(24);
  for (auto s : {BoundaryShape::Square, BoundaryShape::Circle}) check_disk(d, s, "bumpy grid 24x24");
}

TEST(StretchMinimizing, HemisphereImproves) {
  const TestDisk d = test::make_hemisphere(16, 48);
  for (auto s : {BoundaryShape::Square, BoundaryShape::Circle}) {
    const ParamResult r = check_disk(d, s, "hemisphere 16x48");
    EXPECT_LT(r.stretch.l2, 0.99 * r.l2_history[0]) << "the iteration should lower L2 here";
    EXPECT_GE(r.best_iteration, 1);
  }
}

TEST(StretchMinimizing, DegenerateTriangles) {
  const TestDisk d = test::make_degenerate_grid(16);
  int degenerate = 0;
  for (auto f : d.mesh.faces()) {
    std::vector<Vec3> q;
    for (auto v : d.mesh.fv_range(f)) q.push_back(d.mesh.point(v));
    if (triangle_stretch(q[0], q[1], q[2], Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)).degenerate3d) ++degenerate;
  }
  ASSERT_GE(degenerate, 4) << "the fixture should have zero-area triangles";
  for (auto s : {BoundaryShape::Square, BoundaryShape::Circle}) check_disk(d, s, "degenerate grid 16x16");
}

TEST(StretchMinimizing, EarsOnTheSquareSides) {
  const TestDisk d = test::make_grid(15, 8, 2.0, 1.0, [](double x, double y) { return 0.2 * x * y; });
  for (auto s : {BoundaryShape::Square, BoundaryShape::Circle}) check_disk(d, s, "2:1 grid with ears");
}

TEST(VertexStretch, NormalizedAndNeutralForSimilarities) {
  // A planar grid mapped by a similarity (scale 3, rotation): every face has L2 = 1 after
  // normalization, so sigma = 1 at every vertex; an anisotropic map (2x, y) gives sqrt(1.25).
  const TestDisk d = test::make_grid(6, 5, 1.0, 1.0, [](double, double) { return 0.0; });
  std::vector<Vec2> sim, aniso;
  for (auto v : d.mesh.vertices()) {
    const Vec3 p = d.mesh.point(v);
    sim.emplace_back(3 * (0.6 * p[0] - 0.8 * p[1]), 3 * (0.8 * p[0] + 0.6 * p[1]));
    aniso.emplace_back(2 * p[0], p[1]);
  }
  for (double s : vertex_stretch(d.mesh, sim)) EXPECT_NEAR(s, 1.0, 1e-13);
  for (double s : vertex_stretch(d.mesh, aniso)) EXPECT_NEAR(s, std::sqrt(1.25), 1e-13);
}

TEST(VertexStretch, FiniteWhenAFaceIsSquashedToAlmostNoUvArea) {
  // One vertex moved onto (within 1e-300 of) its neighbours' line in UV: its faces' stretch
  // overflows; sigma must stay finite and capped, or the next reweighting zeroes a row of weights.
  const TestDisk d = test::make_grid(4, 4, 1.0, 1.0, [](double, double) { return 0.0; });
  std::vector<Vec2> uv;
  for (auto v : d.mesh.vertices()) uv.emplace_back(d.mesh.point(v)[0], d.mesh.point(v)[1] * 1e-300);
  const std::vector<double> sigma = vertex_stretch(d.mesh, uv);
  for (double s : sigma) {
    EXPECT_TRUE(std::isfinite(s));
    EXPECT_LE(s, 1e12);
    EXPECT_GE(s, 1e-12);
  }
}

TEST(StretchMinimizing, FlippedStartIsReturnedAsIs) {
  // Without bulging, the strip with an ear on one side starts with a zero-area face.
  TestDisk d = test::make_grid(15, 8, 2.0, 1.0, [](double, double) { return 0.0; });
  ParamOptions o;
  o.boundary_map.bulge_dividing_edges = false;
  const ParamResult r = parameterize_stretch_minimizing(d.mesh, d.boundary_loop, d.input_vertex, o);
  EXPECT_GT(r.stretch.flipped, 0);
  EXPECT_TRUE(std::isinf(r.stretch.l2));
  EXPECT_EQ(r.iterations, 0);
}

TEST(StretchMinimizing, EtaZeroChangesNothingAndStops) {
  const TestDisk d = test::make_bumpy_grid(10);
  ParamOptions o;
  o.eta = 0;
  const ParamResult r = parameterize_stretch_minimizing(d.mesh, d.boundary_loop, d.input_vertex, o);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_EQ(r.best_iteration, 0);
  ASSERT_EQ(r.l2_history.size(), 2u);
  EXPECT_NEAR(r.l2_history[1], r.l2_history[0], 1e-12);
}

TEST(StretchMinimizing, CapAndDeterminism) {
  const TestDisk d = test::make_hemisphere(10, 30);
  ParamOptions o;
  o.max_iterations = 0;
  const ParamResult mv = parameterize_stretch_minimizing(d.mesh, d.boundary_loop, d.input_vertex, o);
  EXPECT_EQ(mv.iterations, 0);
  EXPECT_EQ(mv.l2_history.size(), 1u);
  o.max_iterations = 2;
  const ParamResult a = parameterize_stretch_minimizing(d.mesh, d.boundary_loop, d.input_vertex, o);
  const ParamResult b = parameterize_stretch_minimizing(d.mesh, d.boundary_loop, d.input_vertex, o);
  EXPECT_LE(a.iterations, 2);
  ASSERT_EQ(a.uv.size(), b.uv.size());
  for (size_t i = 0; i < a.uv.size(); ++i) ASSERT_EQ(a.uv[i], b.uv[i]);
  EXPECT_EQ(a.l2_history, b.l2_history);
  o.eta = -1;
  EXPECT_THROW(parameterize_stretch_minimizing(d.mesh, d.boundary_loop, d.input_vertex, o), std::invalid_argument);
}

// The kept map's stretch (scalars and per-face values, filled in once after the iteration from the
// faces evaluated for it) is what compute_stretch gives for its UVs, bit for bit.
TEST(StretchMinimizing, KeptStretchIsTheStretchOfTheKeptMap) {
  const TestDisk d = test::make_hemisphere(12, 40);
  const ParamResult r = parameterize_stretch_minimizing(d.mesh, d.boundary_loop, d.input_vertex);
  ASSERT_GE(r.best_iteration, 1);  // the kept map is a reweighted one, not the mean-value start
  const StretchMetrics m = compute_stretch(d.mesh, r.uv);
  EXPECT_EQ(r.stretch.l2, m.l2);
  EXPECT_EQ(r.stretch.linf, m.linf);
  EXPECT_EQ(r.stretch.flipped, 0);
  EXPECT_EQ(r.stretch.face_l2, m.face_l2);
  EXPECT_EQ(r.stretch.face_linf, m.face_linf);
  EXPECT_EQ(r.l2_history[r.best_iteration], m.l2);
}

// The multigrid backend on two threads (the worker on every level and pass: the system's pattern
// and assembly, the weights, the hierarchy's setup, the cycles, the per-face passes) gives the
// one-thread map bit for bit, whether a pass runs split or, when the worker is late, whole.
TEST(StretchMinimizing, ThreadedMultigridGivesTheSameBits) {
  const TestDisk d = test::make_bumpy_grid(40);
  ParamOptions o;
  o.solver.backend = LinearBackend::Multigrid;
  o.solver.multigrid_coarsest_size = 40;
  o.solver.threads = 1;
  const ParamResult one = parameterize_stretch_minimizing(d.mesh, d.boundary_loop, d.input_vertex, o);
  o.solver.threads = 2;
  o.solver.multigrid_threaded_rows = 1;  // every level, every pass
  // Passes split when the worker takes them; every pass split; every other pass split.
  for (const int mode : {0, 1, 2}) {
    o.solver.split_every_pass = mode >= 1;
    o.solver.split_every_other_pass = mode == 2;
    const ParamResult two = parameterize_stretch_minimizing(d.mesh, d.boundary_loop, d.input_vertex, o);
    ASSERT_GE(one.iterations, 1);
    ASSERT_EQ(one.uv.size(), two.uv.size());
    for (size_t i = 0; i < one.uv.size(); ++i) ASSERT_EQ(one.uv[i], two.uv[i]) << i << " mode " << mode;
    EXPECT_EQ(one.l2_history, two.l2_history);
  }
}

// threads = 2 gives the solver a worker (so the test above compares two threads with one), 1 none.
TEST(StretchMinimizing, TwoThreadsMeanAWorker) {
  const TestDisk d = test::make_bumpy_grid(20);
  const BoundaryMap map = map_boundary(d.mesh, d.boundary_loop, d.input_vertex, {});
  FixedBoundarySolverOptions o;
  o.backend = LinearBackend::Multigrid;
  o.multigrid_threaded_rows = 1;
  o.threads = 1;
  EXPECT_EQ(FixedBoundarySolver(d.mesh, map.loop, map.position, o).pass_threads().worker, nullptr);
  o.threads = 2;
  EXPECT_NE(FixedBoundarySolver(d.mesh, map.loop, map.position, o).pass_threads().worker, nullptr);
}

TEST(StretchMinimizing, CancelTokenStopsIt) {
  const TestDisk d = test::make_hemisphere(8, 24);
  CancelToken token;
  Progress progress;
  progress.cancel = &token;
  int reports = 0;
  progress.callback = [&](std::string_view step, double) {
    EXPECT_EQ(step, "param");
    if (++reports == 2) token.cancel();
  };
  EXPECT_THROW(parameterize_stretch_minimizing(d.mesh, d.boundary_loop, d.input_vertex, {}, progress), Cancelled);
}

// A shared model that is already a disk, read with OpenMesh (vertex order = file order).
bool load_shared_disk(const std::string& file, TestDisk& d) {
  const std::filesystem::path path = test_support::shared_models_dir() / file;
  if (!std::filesystem::exists(path)) return false;
  if (!OpenMesh::IO::read_mesh(d.mesh, path.string())) throw std::runtime_error("cannot read " + path.string());
  d.input_vertex.resize(d.mesh.n_vertices());
  for (size_t i = 0; i < d.input_vertex.size(); ++i) d.input_vertex[i] = static_cast<int>(i);
  d.boundary_loop = test::boundary_loop_of(d.mesh);
  return true;
}

TEST(StretchMinimizing, MushroomModel) {
  TestDisk d;
  if (!load_shared_disk("mushroom.off", d))
    GTEST_SKIP() << "shared models not found at " << test_support::shared_models_dir() << " (mushroom.off)";
  ASSERT_EQ(d.mesh.n_faces(), 4608u);
  for (auto s : {BoundaryShape::Square, BoundaryShape::Circle}) check_disk(d, s, "mushroom.off");
}

TEST(StretchMinimizing, DegenerateSharedModel) {
  TestDisk d;
  if (!load_shared_disk("degtri_sliding.off", d))
    GTEST_SKIP() << "shared models not found at " << test_support::shared_models_dir() << " (degtri_sliding.off)";
  for (auto s : {BoundaryShape::Square, BoundaryShape::Circle}) check_disk(d, s, "degtri_sliding.off");
}

}  // namespace
}  // namespace hcut
