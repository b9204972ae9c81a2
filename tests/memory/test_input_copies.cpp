// The Python module's path holds one copy of its input, the mesh: mesh_from_triangles validates the
// caller's triangles in place, and run_pipeline keeps the mesh it is handed when that mesh is one
// connected component (an OpenMesh mesh cannot be moved, so any hand-over would be a full copy).
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <numeric>
#include <string_view>
#include <vector>

#include "heap_counter.h"
#include "mesh/mesh_connectivity.h"
#include "mesh/polygon_soup.h"
#include "mesh/shapes.h"
#include "pipeline/pipeline.h"

namespace hcut {
namespace {

using testing::HeapPeak;

// The budget of mesh_from_triangles's checks beyond the mesh, per triangle, at their peak: edge
// uses, interior edge pairs, corner fans and face adjacency. A copy of the triangles, kept to the
// end, is 12 bytes per triangle more: the test allows half of that.
constexpr double kValidationBytesPerTriangle = 131;

// An indexed triangle list held outside the engine, as the module's numpy arrays are.
struct TriangleList {
  std::vector<double> V;
  std::vector<int32_t> F;
  int n_vertices() const { return static_cast<int>(V.size() / 3); }
  int n_triangles() const { return static_cast<int>(F.size() / 3); }
  Mesh build(LoadReport* report = nullptr, int keep_component_of = -1) const {
    return mesh_from_triangles(
        n_vertices(), [this](int i) { return Vec3(V[3 * i], V[3 * i + 1], V[3 * i + 2]); }, n_triangles(),
        [this](int t) {
          return std::array<int64_t, 3>{F[3 * t], F[3 * t + 1], F[3 * t + 2]};
        },
        "(V, F)", report, keep_component_of);
  }
};

// `copies` disjoint copies of the mesh, side by side; the last one where the mesh is.
TriangleList triangles_of(const Mesh& mesh, int copies = 1) {
  TriangleList list;
  const int nv = static_cast<int>(mesh.n_vertices());
  for (int c = 0; c < copies; ++c) {
    for (auto v : mesh.vertices())
      for (int k = 0; k < 3; ++k) list.V.push_back(mesh.point(v)[k] + (k == 0 ? 10.0 * (copies - 1 - c) : 0.0));
    for (auto f : mesh.faces())
      for (auto v : mesh.fv_range(f)) list.F.push_back(v.idx() + c * nv);
  }
  return list;
}

Mesh torus(int n, int m) {
  TorusOptions o;
  o.n = n, o.m = m;
  return make_torus(o);
}

PipelineOptions crossing_square(int source) {
  PipelineOptions o;
  o.source = source;
  o.param_square = true;
  return o;
}

TEST(InputCopies, RunPipelineKeepsTheOneComponentMeshItBuilds) {
  const TriangleList list = triangles_of(torus(30, 12));
  HeapPeak heap;
  const Mesh* built = nullptr;
  const Vec3* built_points = nullptr;
  std::ptrdiff_t mesh_bytes = 0, allocated_when_built = 0, allocated_at_geodesic = -1;
  Progress progress;
  progress.callback = [&](std::string_view step, double) {
    if (step == "geodesic" && allocated_at_geodesic < 0) allocated_at_geodesic = heap.allocated();
  };
  const PipelineResult r = run_pipeline(
      [&] {
        const std::ptrdiff_t before = heap.live();
        Mesh mesh = list.build();
        mesh_bytes = heap.live() - before;
        allocated_when_built = heap.allocated();
        built = &mesh;
        built_points = mesh.points();
        return mesh;
      },
      crossing_square(5), progress);
  // The PipelineResult's mesh is the very mesh object that was built, with its storage...
  EXPECT_EQ(&r.mesh, built);
  EXPECT_EQ(r.mesh.points(), built_points);
  // ...and nothing the size of a mesh was allocated between its building and the geodesic besides
  // the connectivity layer (the component labels and the identity maps are a few ints per element).
  std::ptrdiff_t connectivity_bytes = 0;
  {
    HeapPeak layer;
    const MeshConnectivity connectivity = build_mesh_connectivity(r.mesh);
    connectivity_bytes = layer.allocated();
  }
  ASSERT_GE(allocated_at_geodesic, 0);
  const std::ptrdiff_t before_geodesic = allocated_at_geodesic - allocated_when_built - connectivity_bytes;
  EXPECT_LT(before_geodesic, mesh_bytes / 2)
      << "run_pipeline allocated " << before_geodesic
      << " bytes before the geodesic besides the connectivity layer; the mesh is " << mesh_bytes << " bytes";
  ASSERT_EQ(r.input_vertex.size(), r.mesh.n_vertices());
  for (int v = 0; v < static_cast<int>(r.input_vertex.size()); ++v) ASSERT_EQ(r.input_vertex[v], v);
  for (int f = 0; f < static_cast<int>(r.input_face.size()); ++f) ASSERT_EQ(r.input_face[f], f);
  EXPECT_EQ(r.source, 5);

  // Bit for bit what run_pipeline gives on the same mesh handed over by reference.
  const PipelineResult by_reference = run_pipeline(list.build(), crossing_square(5));
  ASSERT_TRUE(r.crossing && by_reference.crossing);
  EXPECT_EQ(r.crossing->cut.in_cut, by_reference.crossing->cut.in_cut);
  EXPECT_EQ(r.crossing->square->stretch.l2, by_reference.crossing->square->stretch.l2);
  EXPECT_EQ(r.crossing->square->uv, by_reference.crossing->square->uv);
}

TEST(InputCopies, RunPipelineOnSeveralComponentsWorksOnTheSourcesComponent) {
  const Mesh one = torus(30, 12);
  const int nv = static_cast<int>(one.n_vertices());
  const TriangleList two = triangles_of(one, 2);
  const PipelineResult r = run_pipeline([&] { return two.build(); }, crossing_square(nv + 5));
  ASSERT_EQ(r.mesh.n_vertices(), one.n_vertices());
  ASSERT_EQ(r.mesh.n_faces(), one.n_faces());
  EXPECT_EQ(r.input_vertex[5], nv + 5);
  EXPECT_EQ(r.input_face[0], static_cast<int>(one.n_faces()));
  EXPECT_EQ(r.source, 5);
  const PipelineResult alone = run_pipeline(one, crossing_square(5));
  EXPECT_EQ(r.crossing->cut.in_cut, alone.crossing->cut.in_cut);
  EXPECT_EQ(r.crossing->square->stretch.l2, alone.crossing->square->stretch.l2);
}

// The Python module's path on several components: only v_s's component is ever built, as the
// PipelineResult's own mesh, and the result is the one of that component alone.
TEST(InputCopies, RunPipelineBuildsOnlyTheSourcesComponent) {
  const Mesh one = torus(30, 12);
  const int nv = static_cast<int>(one.n_vertices()), nf = static_cast<int>(one.n_faces());
  const TriangleList three = triangles_of(one, 3);
  std::ptrdiff_t component_bytes = 0;
  {
    HeapPeak heap;
    const Mesh alone_mesh = triangles_of(one).build();
    component_bytes = heap.live();
  }
  HeapPeak heap;
  const Mesh* built = nullptr;
  std::ptrdiff_t live_after_build = -1;
  const PipelineResult r = run_pipeline(
      [&](InputNumbering& numbering) {
        LoadReport report;
        Mesh mesh = three.build(&report, 2 * nv + 5);
        numbering.vertex = std::move(report.vertex_origin);
        numbering.face = std::move(report.face_origin);
        built = &mesh;
        live_after_build = heap.live();
        return mesh;
      },
      crossing_square(2 * nv + 5));
  EXPECT_EQ(&r.mesh, built);
  ASSERT_EQ(r.mesh.n_vertices(), one.n_vertices());
  ASSERT_EQ(r.mesh.n_faces(), one.n_faces());
  // What is live once the builder returns is the component's mesh and its two maps, not the input's
  // three components.
  EXPECT_LT(live_after_build, component_bytes + static_cast<std::ptrdiff_t>(sizeof(int)) * (nv + nf) + 4096)
      << "the component's mesh is " << component_bytes << " bytes";
  for (int v = 0; v < nv; ++v) ASSERT_EQ(r.input_vertex[v], 2 * nv + v);
  for (int f = 0; f < nf; ++f) ASSERT_EQ(r.input_face[f], 2 * nf + f);
  EXPECT_EQ(r.source, 5);
  const PipelineResult alone = run_pipeline(one, crossing_square(5));
  EXPECT_EQ(r.crossing->cut.in_cut, alone.crossing->cut.in_cut);
  EXPECT_EQ(r.crossing->square->stretch.l2, alone.crossing->square->stretch.l2);
}

TEST(InputCopies, MeshFromTrianglesValidatesTheTrianglesInPlace) {
  const TriangleList list = triangles_of(torus(200, 100));
  const double nt = list.n_triangles();
  HeapPeak heap;
  {
    const Mesh mesh = list.build();
    const double transient = static_cast<double>(heap.peak() - heap.live()) / nt;
    RecordProperty("transient_bytes_per_triangle", std::to_string(transient));
    EXPECT_LT(transient, kValidationBytesPerTriangle + 6.0)
        << "mesh_from_triangles holds " << transient << " bytes per triangle beyond the mesh at its peak";
  }
}

TEST(InputCopies, TrianglesThatChangeWhileReadAreAnErrorNotACrash) {
  // Read in place, the caller's arrays may be written meanwhile (another Python thread): from its
  // second read on, one triangle points out of range, or at a vertex its neighbours do not share.
  const TriangleList list = triangles_of(torus(20, 10));
  for (const int64_t changed_to : {int64_t{1} << 40, int64_t{-7}, int64_t{0}}) {
    int reads_of_face_3 = 0;
    const TriangleAt changing = [&](int t) {
      std::array<int64_t, 3> c{list.F[3 * t], list.F[3 * t + 1], list.F[3 * t + 2]};
      if (t == 3 && ++reads_of_face_3 > 1) c[1] = changed_to == 0 ? (c[0] + 97) % list.n_vertices() : changed_to;
      return c;
    };
    EXPECT_THROW(
        mesh_from_triangles(
            list.n_vertices(), [&](int i) { return Vec3(list.V[3 * i], list.V[3 * i + 1], list.V[3 * i + 2]); },
            list.n_triangles(), changing, "(V, F)"),
        std::exception)
        << "face 3's corner changed to " << changed_to;
  }
}

}  // namespace
}  // namespace hcut
