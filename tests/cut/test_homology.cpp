// Z2 homology rank of edge sets (homology_rank.h) on known cases.
#include <gtest/gtest.h>

#include "cut/homology_rank.h"
#include "cut_test_util.h"
#include "mesh/shapes.h"
#include "mesh/topology.h"

namespace hcut {
namespace {

using test::edge_of;

struct TorusLoops {
  Mesh mesh;
  int n, m;
  explicit TorusLoops(int n_ = 24, int m_ = 12) : n(n_), m(m_) {
    TorusOptions o;
    o.n = n, o.m = m;
    mesh = make_torus(o);
  }
  int vid(int i, int j) const { return ((i % n + n) % n) * m + (j % m + m) % m; }
  void meridian(std::vector<uint8_t>& s, int i) const {  // around the tube
    for (int j = 0; j < m; ++j) s[edge_of(mesh, vid(i, j), vid(i, j + 1))] = 1;
  }
  void longitude(std::vector<uint8_t>& s, int j) const {  // around the axis
    for (int i = 0; i < n; ++i) s[edge_of(mesh, vid(i, j), vid(i + 1, j))] = 1;
  }
  std::vector<uint8_t> empty() const { return std::vector<uint8_t>(mesh.n_edges(), 0); }
};

TEST(HomologyRank, TorusDimensionIsTwo) {
  TorusLoops t;
  EXPECT_EQ(homology_dimension(t.mesh), 2);
}

TEST(HomologyRank, MeridianAndLongitudeGiveTwo) {
  TorusLoops t;
  auto s = t.empty();
  t.meridian(s, 3);
  EXPECT_EQ(homology_rank(t.mesh, s), 1);
  t.longitude(s, 5);
  EXPECT_EQ(homology_rank(t.mesh, s), 2);
  auto l = t.empty();
  t.longitude(l, 0);
  EXPECT_EQ(homology_rank(t.mesh, l), 1);
}

TEST(HomologyRank, ContractibleLoopGivesZero) {
  TorusLoops t;
  // The link of vertex (4, 4): a loop bounding its star.
  auto s = t.empty();
  const int c = t.vid(4, 4);
  std::vector<int> ring;
  for (auto vh : t.mesh.vv_range(t.mesh.vertex_handle(c))) ring.push_back(vh.idx());
  for (std::size_t k = 0; k < ring.size(); ++k) s[edge_of(t.mesh, ring[k], ring[(k + 1) % ring.size()])] = 1;
  EXPECT_EQ(test::cycle_rank(t.mesh, s), 1);
  EXPECT_EQ(homology_rank(t.mesh, s), 0);
  // A tree carries nothing.
  auto tree = t.empty();
  for (int j = 0; j < t.m - 1; ++j) tree[edge_of(t.mesh, t.vid(0, j), t.vid(0, j + 1))] = 1;
  EXPECT_EQ(homology_rank(t.mesh, tree), 0);
  EXPECT_EQ(homology_rank(t.mesh, t.empty()), 0);
}

TEST(HomologyRank, ParallelMeridiansGiveOne) {
  TorusLoops t;
  auto s = t.empty();
  t.meridian(s, 0);
  t.meridian(s, t.n / 2);
  EXPECT_EQ(test::cycle_rank(t.mesh, s), 2);
  EXPECT_EQ(homology_rank(t.mesh, s), 1);
  t.longitude(s, 2);  // meridians + longitude: still only two classes
  EXPECT_EQ(homology_rank(t.mesh, s), 2);
}

TEST(HomologyRank, WholeEdgeSetHasFullRank) {
  TorusLoops t;
  std::vector<uint8_t> all(t.mesh.n_edges(), 1);
  EXPECT_EQ(homology_rank(t.mesh, all), 2);
}

TEST(HomologyRank, SurfacesWithBoundary) {
  // Cylinder: H1 has dimension 1 (b = 2, g = 0); one end loop generates it, both ends give rank 1.
  CylinderOptions o;
  o.n = 16, o.m = 4;
  const Mesh cyl = make_cylinder(o);
  EXPECT_EQ(homology_dimension(cyl), 1);
  std::vector<uint8_t> end0(cyl.n_edges(), 0), both(cyl.n_edges(), 0);
  for (int i = 0; i < o.n; ++i) {
    end0[edge_of(cyl, i, (i + 1) % o.n)] = 1;
    both[edge_of(cyl, i, (i + 1) % o.n)] = 1;
    both[edge_of(cyl, o.m * o.n + i, o.m * o.n + (i + 1) % o.n)] = 1;
  }
  EXPECT_EQ(homology_rank(cyl, end0), 1);
  EXPECT_EQ(homology_rank(cyl, both), 1);
  // A grid (a disk) has no homology.
  const Mesh grid = make_grid();
  EXPECT_EQ(homology_dimension(grid), 0);
  EXPECT_EQ(homology_rank(grid, std::vector<uint8_t>(grid.n_edges(), 1)), 0);
}

TEST(HomologyRank, DimensionOfSharedModels) {
  HCUT_REQUIRE_MODELS();
  for (const char* name : {"eight.off", "helmet.off", "anchor.off", "elephant-with-holes.off", "holes.off"}) {
    const Mesh m = load_mesh(test::model_path(name));
    const Topology t = compute_topology(m);
    const int expected = t.boundary_loops == 0 ? 2 * t.genus : 2 * t.genus + t.boundary_loops - 1;
    EXPECT_EQ(homology_dimension(m), expected) << name;
    EXPECT_EQ(homology_rank(m, std::vector<uint8_t>(m.n_edges(), 1)), expected) << name;
  }
}

TEST(HomologyRank, RejectsWrongSize) {
  TorusLoops t;
  EXPECT_THROW(homology_rank(t.mesh, std::vector<uint8_t>(3, 0)), std::invalid_argument);
}

}  // namespace
}  // namespace hcut
