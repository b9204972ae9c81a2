// The disk tables (detail/disk_tables.h) and the passes that read them: the same bits as the
// same passes written with OpenMesh's circulators (written out here as the reference).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "param/detail/disk_tables.h"
#include "param/detail/face_stretch.h"
#include "param/detail/stretch_reweighting.h"
#include "param/disk_fixtures.h"
#include "param/mean_value_parameterization.h"
#include "param/mean_value_weights.h"
#include "param/stretch.h"
#include "param/stretch_minimizing.h"

namespace hcut {
namespace {

using test::TestDisk;

// A map with flipped and degenerate faces among ordinary ones: the degenerate grid's mean-value
// map, with one vertex pushed across its neighbours.
std::vector<Vec2> uneven_map(const TestDisk& d) {
  std::vector<Vec2> uv = parameterize_mean_value(d.mesh, d.boundary_loop, d.input_vertex).uv;
  uv[uv.size() / 2] += Vec2(0.3, -0.2);
  return uv;
}

TEST(DiskTables, ListTheCirculatorsInTheirOrder) {
  const TestDisk d = test::make_degenerate_grid(9);
  const detail::DiskTables t = detail::disk_tables(d.mesh);
  EXPECT_EQ(t.non_triangle, -1);
  ASSERT_EQ(t.face_vertex.size(), d.mesh.n_faces());
  for (auto f : d.mesh.faces()) {
    int k = 0;
    for (auto v : d.mesh.fv_range(f)) EXPECT_EQ(t.face_vertex[f.idx()][k++], v.idx());
    const auto& fv = t.face_vertex[f.idx()];
    EXPECT_EQ(t.face_degenerate3d[f.idx()] != 0,
              degenerate_in_3d(d.mesh.point(d.mesh.vertex_handle(fv[0])), d.mesh.point(d.mesh.vertex_handle(fv[1])),
                               d.mesh.point(d.mesh.vertex_handle(fv[2]))));
  }
  ASSERT_EQ(t.outgoing_begin.size(), d.mesh.n_vertices() + 1);
  for (auto v : d.mesh.vertices()) {
    int k = t.outgoing_begin[v.idx()];
    for (auto h : d.mesh.voh_range(v)) {
      EXPECT_EQ(t.outgoing_halfedge[k], h.idx());
      EXPECT_EQ(t.outgoing_to[k], d.mesh.to_vertex_handle(h).idx());
      ++k;
    }
    EXPECT_EQ(k, t.outgoing_begin[v.idx() + 1]);
  }
  int degenerate = 0;
  for (auto x : t.face_degenerate3d) degenerate += x;
  EXPECT_GT(degenerate, 0);  // the fixture has some, so both branches are compared
}

TEST(DiskTables, FaceAndVertexStretchGiveTheCirculatorsBits) {
  const TestDisk d = test::make_degenerate_grid(9);
  const std::vector<Vec2> uv = uneven_map(d);
  const detail::DiskTables t = detail::disk_tables(d.mesh);
  std::vector<TriangleStretch> faces;
  detail::face_stretches(d.mesh, t, uv, "test", faces);
  ASSERT_EQ(faces.size(), d.mesh.n_faces());
  int flipped = 0;
  std::vector<double> num(d.mesh.n_vertices(), 0.0), den(d.mesh.n_vertices(), 0.0);
  double sum_a2 = 0, sum_a3 = 0;
  for (auto f : d.mesh.faces()) {
    Vec3 q[3];
    Vec2 p[3];
    int k = 0;
    for (auto v : d.mesh.fv_range(f)) q[k] = d.mesh.point(v), p[k++] = uv[v.idx()];
    const TriangleStretch ref = triangle_stretch(q[0], q[1], q[2], p[0], p[1], p[2]);
    const TriangleStretch& got = faces[f.idx()];
    EXPECT_EQ(got.area2d, ref.area2d);
    EXPECT_EQ(got.area3d, ref.area3d);
    EXPECT_EQ(got.flipped, ref.flipped);
    EXPECT_EQ(got.degenerate3d, ref.degenerate3d);
    if (!ref.flipped) {
      EXPECT_EQ(got.l2, ref.l2);
      EXPECT_EQ(got.linf, ref.linf);
    }
    flipped += ref.flipped;
    sum_a2 += std::abs(ref.area2d);
    if (ref.degenerate3d || ref.flipped) continue;
    sum_a3 += ref.area3d;
    for (auto v : d.mesh.fv_range(f)) num[v.idx()] += ref.l2 * ref.l2 * ref.area3d, den[v.idx()] += ref.area3d;
  }
  EXPECT_GT(flipped, 0);
  const std::vector<double> sigma = detail::vertex_stretch_of(d.mesh, t, faces);
  const double scale = std::sqrt(sum_a2 / sum_a3);
  for (std::size_t v = 0; v < sigma.size(); ++v)
    if (den[v] > 0) {
      EXPECT_EQ(sigma[v], std::sqrt(num[v] / den[v]) * scale) << v;
    }
  EXPECT_EQ(detail::vertex_stretch_of(d.mesh, faces), sigma);
}

TEST(DiskTables, ReweightingGivesTheCirculatorsBits) {
  const TestDisk d = test::make_bumpy_grid(12);
  const std::vector<Vec2> uv = parameterize_mean_value(d.mesh, d.boundary_loop, d.input_vertex).uv;
  const std::vector<double> sigma = vertex_stretch(d.mesh, uv);
  const double eta = 0.7;
  std::vector<double> ref = mean_value_weights(d.mesh), got = ref;
  for (auto v : d.mesh.vertices()) {
    double sum = 0;
    for (auto h : d.mesh.voh_range(v)) sum += ref[h.idx()] / std::pow(sigma[d.mesh.to_vertex_handle(h).idx()], eta);
    if (!(sum > 0) || !std::isfinite(sum)) continue;
    for (auto h : d.mesh.voh_range(v))
      ref[h.idx()] = ref[h.idx()] / std::pow(sigma[d.mesh.to_vertex_handle(h).idx()], eta) / sum;
  }
  detail::reweight_by_stretch(detail::disk_tables(d.mesh), sigma, eta, got);
  EXPECT_EQ(got, ref);
}

TEST(DiskTables, FaceStretchesCheckTheirInput) {
  const TestDisk d = test::make_bumpy_grid(4);
  const TestDisk other = test::make_bumpy_grid(5);
  const std::vector<Vec2> uv(d.mesh.n_vertices(), Vec2(0, 0));
  std::vector<TriangleStretch> faces;
  EXPECT_THROW(detail::face_stretches(d.mesh, detail::disk_tables(other.mesh), uv, "test", faces),
               std::invalid_argument);
  EXPECT_THROW(detail::face_stretches(d.mesh, detail::disk_tables(d.mesh), std::vector<Vec2>(3), "test", faces),
               std::invalid_argument);
}

}  // namespace
}  // namespace hcut
