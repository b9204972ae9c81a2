// The disk a geometry image is resampled on (pipeline/geometry_image_disk.h): every chord split,
// the surface and the boundary loop unchanged; and what it is for, the geometry image of
// 3torus.off at v_s = 6 (crossing), whose lifted arcs made neighbouring samples jump.
#include <gtest/gtest.h>

#include <cmath>

#include "mesh/mesh_io.h"
#include "mesh/topology.h"
#include "pipeline/geometry_image_disk.h"
#include "pipeline/geometry_image_search.h"
#include "pipeline/pipeline.h"
#include "support/shared_models.h"

namespace hcut {
namespace {

double face_area(const Mesh& m, Mesh::FaceHandle f) {
  Vec3 p[3];
  int k = 0;
  for (auto v : m.fv_range(f)) p[k++] = m.point(v);
  return 0.5 * OpenMesh::cross(p[1] - p[0], p[2] - p[0]).norm();
}

PipelineResult crossing_square_map(const std::string& model, int source) {
  PipelineOptions po;
  po.source = source;
  po.param_square = true;
  po.run_gu2002 = false;
  po.compute_homology = false;
  return run_pipeline(load_mesh(test_support::shared_model(model)), po);
}

TEST(SplitChords, NoInteriorEdgeJoinsTwoBoundaryVerticesAndTheSurfaceIsTheSame) {
  HCUT_SKIP_WITHOUT_SHARED_MODEL("3torus.off");
  for (const char* model : {"3torus.off", "eight.off"}) {
    const PipelineResult r = crossing_square_map(model, 0);
    const DiskMesh& disk = r.crossing->disk;
    const SplitChordsResult s = split_chords(disk);
    const Mesh& d = disk.mesh;
    const Mesh& m = s.disk.mesh;
    int chords = 0;
    for (auto e : d.edges())
      if (!d.is_boundary(e) && d.is_boundary(d.from_vertex_handle(d.halfedge_handle(e, 0))) &&
          d.is_boundary(d.to_vertex_handle(d.halfedge_handle(e, 0))))
        ++chords;
    EXPECT_EQ(s.chords, chords) << model;
    EXPECT_GT(s.chords, 0) << model;
    EXPECT_EQ(m.n_vertices(), d.n_vertices() + s.chords) << model;
    EXPECT_EQ(s.disk.boundary_loop, disk.boundary_loop) << model;
    ASSERT_EQ(s.disk.input_vertex.size(), m.n_vertices()) << model;
    for (auto e : m.edges()) {
      if (m.is_boundary(e)) continue;
      const auto h = m.halfedge_handle(e, 0);
      EXPECT_FALSE(m.is_boundary(m.from_vertex_handle(h)) && m.is_boundary(m.to_vertex_handle(h))) << model;
    }
    // still one disk, and the same boundary vertices
    const Topology t = compute_topology(m);
    EXPECT_EQ(t.components, 1) << model;
    EXPECT_EQ(t.boundary_loops, 1) << model;
    EXPECT_EQ(static_cast<int>(m.n_vertices()) - static_cast<int>(m.n_edges()) + static_cast<int>(m.n_faces()), 1)
        << model;
    for (auto v : m.vertices())
      EXPECT_EQ(m.is_boundary(v), v.idx() < static_cast<int>(d.n_vertices()) && d.is_boundary(d.vertex_handle(v.idx())))
          << model << " " << v.idx();
    // the same surface: each input face is the union of its parts (areas add up, parts in its plane)
    ASSERT_EQ(s.face_origin.size(), m.n_faces()) << model;
    std::vector<double> area(d.n_faces(), 0.0);
    for (auto f : m.faces()) {
      const int o = s.face_origin[f.idx()];
      ASSERT_GE(o, 0);
      ASSERT_LT(o, static_cast<int>(d.n_faces()));
      area[o] += face_area(m, f);
      const auto of = d.face_handle(o);
      const Vec3 n = d.calc_face_normal(of);
      const Vec3 a = d.point(d.to_vertex_handle(d.halfedge_handle(of)));
      for (auto v : m.fv_range(f)) EXPECT_NEAR(OpenMesh::dot(m.point(v) - a, n), 0.0, 1e-9) << model;
    }
    for (auto f : d.faces()) EXPECT_NEAR(area[f.idx()], face_area(d, f), 1e-12 * (1 + face_area(d, f))) << model;
    // carried values: the new vertices at the mean of their chord's ends
    const std::vector<Vec2> uv = split_chords_values(s, r.crossing->square->uv);
    ASSERT_EQ(uv.size(), m.n_vertices());
    for (int k = 0; k < s.chords; ++k) {
      const auto [a, b] = s.chord_ends[k];
      const Vec2 mid = (r.crossing->square->uv[a] + r.crossing->square->uv[b]) * 0.5;
      EXPECT_EQ(uv[d.n_vertices() + k], mid);
    }
  }
}

// The 23-face-pair 3torus at v_s = 6, crossing: with the lifted arcs the grid is blended onto the
// circular segments outside the square and thousands of samples fall outside the map (a jump
// between neighbours, 3% of the diagonal for the shortened cut); with the chords split the map is
// the straight-sided square, no sample falls outside it, and the remesh is within 1%.
TEST(GeometryImageSearch, SplitChordsPutTheMapOnTheSquareItself) {
  HCUT_SKIP_WITHOUT_SHARED_MODEL("3torus.off");
  const PipelineResult r = crossing_square_map("3torus.off", 6);
  GeometryImageSearchOptions o;
  o.cuts = GeometryImageCuts::Shortened;
  const GeometryImageSearchResult split = search_geometry_image(r, CutMethod::Crossing, o);
  ASSERT_TRUE(split.mated.mated);
  EXPECT_GT(split.sampled.mesh.n_vertices(), split.disk.mesh.n_vertices());
  EXPECT_EQ(split.mated.param.uv.size(), split.sampled.mesh.n_vertices());
  for (const Vec2& p : split.mated.param.uv) {
    EXPECT_GE(p[0], 0.0);
    EXPECT_LE(p[0], 1.0);
    EXPECT_GE(p[1], 0.0);
    EXPECT_LE(p[1], 1.0);
  }
  EXPECT_EQ(split.mated.param.stretch.flipped, 0);
  EXPECT_EQ(split.image.snapped_samples, 0);
  EXPECT_EQ(split.topology.genus, 3);
  EXPECT_EQ(split.topology.boundary_loops, 0);
  EXPECT_LT(split.candidates[0].fraction, 0.01);

  o.split_chords = false;
  const GeometryImageSearchResult lifted = search_geometry_image(r, CutMethod::Crossing, o);
  EXPECT_EQ(lifted.sampled.mesh.n_vertices(), lifted.disk.mesh.n_vertices());
  EXPECT_GT(lifted.image.snapped_samples, 1000);
  EXPECT_GT(lifted.candidates[0].fraction, 2 * split.candidates[0].fraction);
}

}  // namespace
}  // namespace hcut
