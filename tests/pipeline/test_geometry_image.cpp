// Geometry images on a generated torus: the stitched remesh is closed with the input's genus and
// close to the input; the Hausdorff distance against known cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "mesh/mesh_io.h"
#include "mesh/shapes.h"
#include "mesh/topology.h"
#include "param/mated_boundary.h"
#include "pipeline/geometry_image.h"
#include "pipeline/hausdorff_distance.h"
#include "pipeline/pipeline.h"
#include "support/shared_models.h"

namespace hcut {
namespace {

TEST(HausdorffDistance, ZeroToItselfAndTheOffsetOfAShiftedCopy) {
  TorusOptions o;
  o.n = 24, o.m = 12;
  const Mesh t = make_torus(o);
  EXPECT_LT(hausdorff_distance(t, t).distance, 1e-12);
  Mesh shifted = t;
  for (auto v : shifted.vertices()) shifted.set_point(v, shifted.point(v) + Vec3(0, 0, 0.05));
  const HausdorffResult h = hausdorff_distance(shifted, t);
  // the shift is along the torus's axis: the flat top of the tube moves straight off the surface
  EXPECT_GT(h.distance, 0.04);
  EXPECT_LE(h.distance, 0.05 + 1e-12);
  EXPECT_NEAR(h.diagonal, std::sqrt(2 * 2.8 * 2.8 + 0.8 * 0.8), 0.05);
}

TEST(GeometryImage, TorusRemeshIsClosedGenusOneAndClose) {
  TorusOptions o;
  o.n = 40, o.m = 16;
  const Mesh t = make_torus(o);
  for (BoundaryPlacement b : {BoundaryPlacement::Arc, BoundaryPlacement::Optimized}) {
    PipelineOptions po;
    po.source = 0;
    po.param_square = true;
    po.boundary = b;
    const PipelineResult r = run_pipeline(t, po);
    const MethodResult& m = *r.crossing;
    for (int size : {65, 129}) {
      GeometryImageOptions go;
      go.size = size;
      const GeometryImage g = make_geometry_image(r.mesh, m.disk, *m.square, go);
      EXPECT_EQ(g.size, size);
      EXPECT_EQ(g.position.size(), static_cast<std::size_t>(size) * size);
      const Topology topo = compute_topology(g.remesh);
      EXPECT_EQ(topo.components, 1);
      EXPECT_EQ(topo.boundary_loops, 0);
      EXPECT_EQ(topo.genus, 1);
      // every cut vertex is one remesh vertex: the stitched points are at least the cut's vertices
      EXPECT_GE(g.stitched_points, static_cast<int>(m.cut.edge_count()));
      const HausdorffResult h = hausdorff_distance(g.remesh, r.mesh);
      EXPECT_LT(h.distance / h.diagonal, size == 65 ? 0.02 : 0.01) << size;
      for (const Vec3& p : g.position)
        for (int a = 0; a < 3; ++a) {
          EXPECT_GE(p[a], g.box_min[a]);
          EXPECT_LE(p[a], g.box_max[a]);
        }
    }
  }
}

// Shared-model cases whose remesh once failed: 3torus with an augmented cut (a fold of the cut
// round a branch tip spans two cells with one centre: "not a manifold surface"), mpi's crossing
// cut at N = 257 (the two sides of the cut sampled at points of one cut edge that differ by
// round-off: two boundary loops where the remesh is closed), and elephant-with-holes at N = 65
// (holes that fit between two boundary samples: "not a manifold surface"; they close now).
TEST(GeometryImage, SharedModelsThatOnceBrokeTheStitching) {
  struct Case {
    const char* model;
    bool augment;
    int size;
    bool small_features_close;  // handles or holes may fit between two samples at this size
  };
  for (const Case& c : {Case{"3torus.off", true, 65, false}, Case{"3torus.off", true, 257, false},
                        Case{"mpi.off", false, 257, false}, Case{"elephant-with-holes.off", false, 65, true}}) {
    HCUT_SKIP_WITHOUT_SHARED_MODEL(c.model);
    const Mesh mesh = load_mesh(test_support::shared_model(c.model));
    PipelineOptions po;
    po.source = 0;
    po.param_square = true;
    po.run_gu2002 = true;
    po.augment = c.augment;
    const PipelineResult r = run_pipeline(mesh, po);
    for (const MethodResult* m : {&*r.crossing, &*r.gu2002}) {
      GeometryImageOptions go;
      go.size = c.size;
      const GeometryImage g = make_geometry_image(r.mesh, m->disk, *m->square, go);
      const Topology topo = compute_topology(g.remesh);
      EXPECT_EQ(topo.components, 1) << c.model << " " << c.size;
      if (c.small_features_close) {
        EXPECT_LE(topo.genus, r.genus) << c.model << " " << c.size;
        EXPECT_LE(topo.boundary_loops, r.boundary_loops) << c.model << " " << c.size;
        EXPECT_GT(topo.boundary_loops, r.boundary_loops / 2) << c.model << " " << c.size;
      } else {
        EXPECT_EQ(topo.boundary_loops, r.boundary_loops) << c.model << " " << c.size;
        EXPECT_EQ(topo.genus, r.genus) << c.model << " " << c.size;
      }
    }
  }
}

// The mated boundary (param/mated_boundary.h) on eight.off's optimized map, where the sliding
// boundary gives the copies of a cut edge very different lengths: afterwards each cut edge's two
// copies have one length in the square (read back from the UVs), the map is flip-free and a
// square, and its geometry image is closer to the input than the unmated map's.
TEST(MatedBoundary, BothCopiesOfEachCutEdgeGetOneLength) {
  HCUT_SKIP_WITHOUT_SHARED_MODEL("eight.off");
  const Mesh mesh = load_mesh(test_support::shared_model("eight.off"));
  PipelineOptions po;
  po.source = 0;
  po.param_square = true;
  po.run_gu2002 = true;
  po.run_crossing = false;
  po.boundary = BoundaryPlacement::Optimized;
  const PipelineResult r = run_pipeline(mesh, po);
  const MethodResult& m = *r.gu2002;
  const MatedBoundaryResult mated =
      mate_cut_edge_lengths(m.disk.mesh, m.disk.boundary_loop, m.disk.input_vertex, *m.square);
  ASSERT_TRUE(mated.mated);
  EXPECT_EQ(mated.unmated_edges, 0);
  EXPECT_GT(mated.ratio_before, 1.5);
  EXPECT_NEAR(mated.ratio_after, 1.0, 1e-9);
  EXPECT_EQ(mated.param.stretch.flipped, 0);
  EXPECT_EQ(mated.param.corners, m.square->corners);
  // The loop counter-clockwise from corner 0; each edge's length along its side (from corner k
  // to corner k + 1, the vertices of lifted arcs projected on the side's line).
  std::vector<int> loop = m.disk.boundary_loop;
  const std::vector<Vec2>& uv = mated.param.uv;
  double area = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec2 p = uv[loop[i]], q = uv[loop[(i + 1) % loop.size()]];
    area += p[0] * q[1] - p[1] * q[0];
  }
  if (area < 0) std::reverse(loop.begin(), loop.end());
  std::rotate(loop.begin(), std::find(loop.begin(), loop.end(), mated.param.corners[0]), loop.end());
  const Vec2 corner[5] = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1), Vec2(0, 0)};
  std::map<std::pair<int, int>, std::vector<double>> copies;
  int side = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const int a = loop[i], b = loop[(i + 1) % loop.size()];
    if (side < 3 && a == mated.param.corners[side + 1]) ++side;
    const Vec2 dir = corner[side + 1] - corner[side];
    const double xa = a == mated.param.corners[side] ? 0.0 : OpenMesh::dot(uv[a] - corner[side], dir);
    const double xb = side == 3 && i + 1 == loop.size()          ? 1.0
                      : b == mated.param.corners[(side + 1) % 4] ? 1.0
                                                                 : OpenMesh::dot(uv[b] - corner[side], dir);
    EXPECT_GT(xb, xa);  // forward along the side
    const int ia = m.disk.input_vertex[a], ib = m.disk.input_vertex[b];
    copies[{std::min(ia, ib), std::max(ia, ib)}].push_back(xb - xa);
  }
  int pairs = 0;
  for (const auto& [edge, lengths] : copies)
    if (lengths.size() == 2) {
      ++pairs;
      EXPECT_NEAR(lengths[0], lengths[1], 1e-9 * std::max(lengths[0], lengths[1]));
    }
  EXPECT_EQ(pairs, mated.mated_edges);
  EXPECT_GT(pairs, 0);
  GeometryImageOptions go;
  go.size = 129;
  const GeometryImage free_image = make_geometry_image(r.mesh, m.disk, *m.square, go);
  const GeometryImage mated_image = make_geometry_image(r.mesh, m.disk, mated.param, go);
  EXPECT_LT(hausdorff_distance(mated_image.remesh, r.mesh).distance,
            hausdorff_distance(free_image.remesh, r.mesh).distance);
  EXPECT_EQ(compute_topology(mated_image.remesh).genus, 2);
}

TEST(GeometryImage, RefusesABadSizeOrACircle) {
  EXPECT_TRUE(valid_geometry_image_size(65));
  EXPECT_TRUE(valid_geometry_image_size(1025));
  for (int bad : {0, 33, 64, 100, 256, 258, 2049}) EXPECT_FALSE(valid_geometry_image_size(bad)) << bad;
  TorusOptions o;
  o.n = 12, o.m = 8;
  const Mesh t = make_torus(o);
  PipelineOptions po;
  po.param_square = po.param_circle = true;
  const PipelineResult r = run_pipeline(t, po);
  GeometryImageOptions go;
  go.size = 100;
  EXPECT_THROW(make_geometry_image(r.mesh, r.crossing->disk, *r.crossing->square, go), std::invalid_argument);
  go.size = 65;
  EXPECT_THROW(make_geometry_image(r.mesh, r.crossing->disk, *r.crossing->circle, go), std::invalid_argument);
}

}  // namespace
}  // namespace hcut
