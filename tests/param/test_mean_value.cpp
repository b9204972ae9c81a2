// Mean-value weights and the fixed-boundary solve.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "param/disk_fixtures.h"
#include "param/fixed_boundary_solver.h"
#include "param/mean_value_parameterization.h"
#include "param/mean_value_weights.h"

namespace hcut {
namespace {

TEST(MeanValueWeights, RegularHexagonFan) {
  // Centre 0 and a unit hexagon: every angle at the centre is 60 deg, every spoke length 1, so
  // w_0j = 2 tan(30 deg) = 2 / sqrt(3).
  std::vector<Vec3> p{Vec3(0, 0, 0)};
  std::vector<std::array<int, 3>> f;
  for (int k = 0; k < 6; ++k) {
    const double a = std::numbers::pi * k / 3;
    p.emplace_back(std::cos(a), std::sin(a), 0);
    f.push_back({0, 1 + k, 1 + (k + 1) % 6});
  }
  const test::TestDisk d = test::make_disk(p, f);
  const std::vector<double> w = mean_value_weights(d.mesh);
  for (auto h : d.mesh.voh_range(d.mesh.vertex_handle(0))) EXPECT_NEAR(w[h.idx()], 2 / std::sqrt(3.0), 1e-14);
  // From a rim vertex to the centre: 60-degree angles on both sides (the two equilateral faces).
  const auto h = d.mesh.find_halfedge(d.mesh.vertex_handle(1), d.mesh.vertex_handle(0));
  EXPECT_NEAR(w[h.idx()], 2 / std::sqrt(3.0), 1e-14);
  // Along the rim (one face): 60 degrees at vertex 1 between 1->2 and 1->0; length 1.
  const auto r = d.mesh.find_halfedge(d.mesh.vertex_handle(1), d.mesh.vertex_handle(2));
  EXPECT_NEAR(w[r.idx()], 1 / std::sqrt(3.0), 1e-14);
}

TEST(MeanValueWeights, DegenerateCornersStayFiniteAndPositive) {
  EXPECT_EQ(tan_half_angle(Vec3(0, 0, 0), Vec3(1, 0, 0), 1e-9), 1.0);                            // no angle
  EXPECT_NEAR(tan_half_angle(Vec3(1, 0, 0), Vec3(2, 0, 0), 0), std::tan(kMinAngle / 2), 1e-20);  // 0
  const double opp = tan_half_angle(Vec3(1, 0, 0), Vec3(-2, 0, 0), 0);                           // pi
  EXPECT_TRUE(std::isfinite(opp));
  EXPECT_NEAR(opp, std::tan((std::numbers::pi - kMinAngle) / 2), 1e-3 * opp);
  EXPECT_NEAR(tan_half_angle(Vec3(1, 0, 0), Vec3(0, 3, 0), 0), 1.0, 1e-15);  // 90 deg
  const test::TestDisk d = test::make_degenerate_grid(12);
  for (double w : mean_value_weights(d.mesh)) {
    EXPECT_TRUE(std::isfinite(w));
    EXPECT_GT(w, 0.0);
  }
}

// fuzz_pipeline (stop 21): two interior vertices at one point (a zero-length edge, its two faces
// of zero area) had a weight about 1e9 times their other neighbours'; the direct solve could not
// separate them, both got the same UV and the two faces zero parametric area: flipped by NOTES.md's
// rule (A <= 0). With the floor at 1e-4 of the mean edge they stay apart.
TEST(MeanValueWeights, CoincidentVerticesAreMappedApart) {
  for (int n : {8, 12, 20}) {
    const test::TestDisk d = test::make_degenerate_grid(n);
    for (BoundaryShape shape : {BoundaryShape::Square, BoundaryShape::Circle}) {
      BoundaryMapOptions bo;
      bo.shape = shape;
      const ParamResult r = parameterize_mean_value(d.mesh, d.boundary_loop, d.input_vertex, bo);
      EXPECT_EQ(r.stretch.flipped, 0) << "n " << n;
      const int a = 2 * (n + 1) + 2, b = 2 * (n + 1) + 3;  // vertex (2, 2) moved onto (3, 2)
      EXPECT_GT((r.uv[a] - r.uv[b]).norm(), 1e-9) << "n " << n;
    }
  }
}

TEST(FixedBoundarySolver, MeanValueHasLinearPrecisionOnPlanarMeshes) {
  // Mean-value coordinates reproduce linear functions: a planar disk whose boundary is pinned at
  // its own positions maps onto itself. The interior is jittered so the weights are not uniform.
  test::TestDisk d = test::make_grid(9, 7, 1.0, 1.0, [](double, double) { return 0.0; });
  Mesh& m = d.mesh;
  for (auto v : m.vertices()) {
    if (m.is_boundary(v)) continue;
    const int i = v.idx();
    m.set_point(v, m.point(v) + Vec3(0.03 * std::sin(1.7 * i), 0.025 * std::cos(2.3 * i), 0));
  }
  std::vector<int> fixed;
  std::vector<Vec2> at;
  for (int v : d.boundary_loop) {
    fixed.push_back(v);
    const Vec3 p = m.point(m.vertex_handle(v));
    at.emplace_back(p[0], p[1]);
  }
  FixedBoundarySolver solver(m, fixed, at);
  EXPECT_EQ(solver.unknowns(), static_cast<int>(m.n_vertices() - fixed.size()));
  const std::vector<Vec2> uv = solver.solve(mean_value_weights(m));
  for (auto v : m.vertices()) {
    EXPECT_NEAR(uv[v.idx()][0], m.point(v)[0], 1e-12);
    EXPECT_NEAR(uv[v.idx()][1], m.point(v)[1], 1e-12);
  }
  // Re-solving with the same weights (a second factorization) gives the same bits.
  const std::vector<Vec2> again = solver.solve(mean_value_weights(m));
  for (size_t i = 0; i < uv.size(); ++i) EXPECT_EQ(uv[i], again[i]);
}

TEST(FixedBoundarySolver, InteriorVertexIsTheWeightedMean) {
  // Residual check on a curved disk: each interior vertex equals sum w_ij u_j / sum w_ij.
  const test::TestDisk d = test::make_hemisphere(5, 16);
  const ParamResult r = parameterize_mean_value(d.mesh, d.boundary_loop, d.input_vertex);
  const std::vector<double> w = mean_value_weights(d.mesh);
  for (auto v : d.mesh.vertices()) {
    if (d.mesh.is_boundary(v)) continue;
    Vec2 mean(0, 0);
    double sum = 0;
    for (auto h : d.mesh.voh_range(v)) {
      mean += r.uv[d.mesh.to_vertex_handle(h).idx()] * w[h.idx()];
      sum += w[h.idx()];
    }
    mean /= sum;
    EXPECT_NEAR(mean[0], r.uv[v.idx()][0], 1e-12);
    EXPECT_NEAR(mean[1], r.uv[v.idx()][1], 1e-12);
  }
}

// Halves of the faces and halfedges on two threads give the one-thread weights bit for bit.
TEST(MeanValueWeights, TwoThreadsGiveTheSameBits) {
  const test::TestDisk d = test::make_degenerate_grid(30);
  detail::PassWorker worker(true);  // every pass split between the two threads
  const detail::PassThreads every_pass{&worker, 0};
  const std::vector<double> one = mean_value_weights(d.mesh);
  ASSERT_EQ(one.size(), d.mesh.n_halfedges());
  EXPECT_EQ(mean_value_weights(d.mesh, every_pass), one);
}

}  // namespace
}  // namespace hcut
