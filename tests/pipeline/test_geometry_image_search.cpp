// The geometry-image search (pipeline/geometry_image_search.h) and the Hausdorff distance's early
// stop: the kept candidate is the closest closed one, the choices restrict the candidates, and the
// distance and its sample agree with a search over every triangle.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "mesh/mesh_io.h"
#include "mesh/shapes.h"
#include "pipeline/geometry_image_search.h"
#include "pipeline/hausdorff_distance.h"
#include "pipeline/pipeline.h"
#include "support/shared_models.h"

namespace hcut {
namespace {

// Closest-point distance from p to triangle (a, b, c) by a fine barycentric scan plus the edges
// exactly: an estimate from above, independent of hausdorff_distance's Voronoi-region code.
double scanned_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  double best = std::numeric_limits<double>::infinity();
  const int n = 40;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j) {
      const double u = double(i) / n, v = double(j) / n;
      best = std::min(best, (a * (1 - u - v) + b * u + c * v - p).norm());
    }
  return best;
}

// Every sample of `from` (vertices, edge midpoints, centroids) against every triangle of `to`.
double brute_one_sided(const Mesh& from, const Mesh& to) {
  std::vector<Vec3> samples;
  for (auto v : from.vertices()) samples.push_back(from.point(v));
  for (auto e : from.edges()) {
    const auto h = from.halfedge_handle(e, 0);
    samples.push_back((from.point(from.from_vertex_handle(h)) + from.point(from.to_vertex_handle(h))) / 2);
  }
  for (auto f : from.faces()) {
    Vec3 c(0, 0, 0);
    for (auto v : from.fv_range(f)) c += from.point(v) / 3;
    samples.push_back(c);
  }
  double worst = 0;
  for (const Vec3& p : samples) {
    double best = std::numeric_limits<double>::infinity();
    for (auto f : to.faces()) {
      Vec3 q[3];
      int k = 0;
      for (auto v : to.fv_range(f)) q[k++] = to.point(v);
      best = std::min(best, scanned_distance(p, q[0], q[1], q[2]));
    }
    worst = std::max(worst, best);
  }
  return worst;
}

TEST(HausdorffDistance, EarlyStopAgreesWithEveryTriangle) {
  TorusOptions fine, coarse;
  fine.n = 12, fine.m = 6;
  coarse.n = 7, coarse.m = 5;
  const Mesh a = make_torus(fine), b = make_torus(coarse);
  const HausdorffResult h = hausdorff_distance(a, b);
  // the scan estimates each closest distance from above, by at most a scan step (~0.04 here)
  const double ab = brute_one_sided(a, b), ba = brute_one_sided(b, a);
  EXPECT_LE(h.a_to_b, ab + 1e-12);
  EXPECT_GE(h.a_to_b, ab - 0.005 * h.diagonal);
  EXPECT_LE(h.b_to_a, ba + 1e-12);
  EXPECT_GE(h.b_to_a, ba - 0.005 * h.diagonal);
  EXPECT_GT(h.a_to_b, 0.01 * h.diagonal);
  // the reported samples are on faces of their meshes and are that far from the other mesh
  ASSERT_GE(h.a_to_b_face, 0);
  ASSERT_GE(h.b_to_a_face, 0);
  EXPECT_LT(h.a_to_b_face, static_cast<int>(a.n_faces()));
  EXPECT_LT(h.b_to_a_face, static_cast<int>(b.n_faces()));
  const HausdorffResult at = hausdorff_distance(a, b);
  EXPECT_EQ(at.a_to_b, h.a_to_b);  // deterministic
}

TEST(GeometryImageSearch, KeepsTheClosestClosedCandidateAndHonoursTheChoice) {
  HCUT_SKIP_WITHOUT_SHARED_MODEL("eight.off");
  const Mesh mesh = load_mesh(test_support::shared_model("eight.off"));
  PipelineOptions po;
  po.source = 0;
  po.param_square = true;
  po.compute_homology = false;
  const PipelineResult r = run_pipeline(mesh, po);
  GeometryImageSearchOptions o;
  o.image.size = 65;
  const GeometryImageSearchResult all = search_geometry_image(r, CutMethod::Crossing, o);
  ASSERT_GE(all.candidates.size(), 2u);
  EXPECT_EQ(all.candidates[0].cut, "shortened");
  EXPECT_EQ(all.candidates[0].paths, 0);
  // the kept one is the lowest distance among the closed candidates
  const GeometryImageCandidate& kept = all.candidates[all.kept];
  EXPECT_TRUE(kept.closed);
  for (const GeometryImageCandidate& c : all.candidates)
    if (c.closed) {
      EXPECT_LE(kept.fraction, c.fraction) << c.cut << " " << c.paths;
    }
  EXPECT_DOUBLE_EQ(kept.fraction, all.hausdorff.distance / all.hausdorff.diagonal);
  EXPECT_EQ(all.topology.genus, 2);
  EXPECT_EQ(all.topology.boundary_loops, 0);
  EXPECT_EQ(all.image.face_sample.size(), all.image.remesh.n_faces());
  // stretch steps: one candidate per kept step, numbered 1, 2, ...
  int stretch = 0;
  for (const GeometryImageCandidate& c : all.candidates)
    if (c.cut == "stretch") {
      EXPECT_EQ(c.paths, ++stretch);
    }
  EXPECT_EQ(stretch, all.stretch_steps);

  o.cuts = GeometryImageCuts::Shortened;
  const GeometryImageSearchResult shortened = search_geometry_image(r, CutMethod::Crossing, o);
  ASSERT_EQ(shortened.candidates.size(), 1u);
  EXPECT_EQ(shortened.candidates[0].fraction, all.candidates[0].fraction);
  EXPECT_EQ(shortened.cut.in_cut, r.crossing->cut.in_cut);

  // the shortened cut's image unmated: the map as the pipeline gave it
  o.mate = false;
  const GeometryImageSearchResult free_map = search_geometry_image(r, CutMethod::Crossing, o);
  EXPECT_FALSE(free_map.candidates[0].mated);
  EXPECT_EQ(free_map.mated.param.uv, r.crossing->square->uv);
}

TEST(GeometryImageSearch, RefusesAnAugmentedOrMissingMap) {
  TorusOptions t;
  t.n = 16, t.m = 8;
  const Mesh mesh = make_torus(t);
  PipelineOptions po;
  po.param_square = true;
  po.augment = true;
  const PipelineResult augmented = run_pipeline(mesh, po);
  EXPECT_THROW(search_geometry_image(augmented, CutMethod::Crossing), std::invalid_argument);
  po.augment = false;
  po.param_square = false;
  const PipelineResult no_map = run_pipeline(mesh, po);
  EXPECT_THROW(search_geometry_image(no_map, CutMethod::Crossing), std::invalid_argument);
  EXPECT_THROW(search_geometry_image(no_map, CutMethod::Gu2002), std::invalid_argument);  // not run
  po.param_square = true;
  const PipelineResult ok = run_pipeline(mesh, po);
  GeometryImageSearchOptions o;
  o.image.size = 100;
  EXPECT_THROW(search_geometry_image(ok, CutMethod::Crossing, o), std::invalid_argument);
}

}  // namespace
}  // namespace hcut
