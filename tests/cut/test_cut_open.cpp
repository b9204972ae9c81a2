// Opening along a cut (cut_open.h): the disk mesh, the maps, the boundary loop, and the errors.
#include <gtest/gtest.h>

#include "cut/cut_open.h"
#include "cut_test_util.h"
#include "mesh/shapes.h"

namespace hcut {
namespace {

using test::edge_of;

using test::torus_grid_loops;

void expect_valid_disk(const Mesh& input, const CutGraph& cut, const DiskMesh& d) {
  const DiskCheck c = check_disk(d.mesh);
  EXPECT_TRUE(c.is_disk());
  ASSERT_EQ(d.mesh.n_faces(), input.n_faces());
  ASSERT_EQ(d.input_vertex.size(), d.mesh.n_vertices());
  // Same faces, through the vertex map, in the same corner order.
  for (auto fh : input.faces()) {
    auto hi = input.halfedge_handle(fh);
    auto hd = d.mesh.halfedge_handle(d.mesh.face_handle(fh.idx()));
    // Align the starting corner.
    int start = input.from_vertex_handle(hi).idx();
    for (int k = 0; k < 3 && d.input_vertex[d.mesh.from_vertex_handle(hd).idx()] != start; ++k)
      hd = d.mesh.next_halfedge_handle(hd);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(d.input_vertex[d.mesh.from_vertex_handle(hd).idx()], input.from_vertex_handle(hi).idx());
      hi = input.next_halfedge_handle(hi);
      hd = d.mesh.next_halfedge_handle(hd);
    }
  }
  for (std::size_t v = 0; v < d.mesh.n_vertices(); ++v)
    EXPECT_EQ(d.mesh.point(d.mesh.vertex_handle(v)), input.point(input.vertex_handle(d.input_vertex[v])));
  // Boundary loop: every vertex on it once; consecutive vertices are a face halfedge; its length is
  // twice the interior cut edges plus the input boundary edges.
  int interior = 0, boundary = 0;
  for (auto eh : input.edges()) {
    if (input.is_boundary(eh))
      ++boundary;
    else
      interior += cut.in_cut[eh.idx()];
  }
  ASSERT_EQ(static_cast<int>(d.boundary_loop.size()), 2 * interior + boundary);
  for (std::size_t i = 0; i < d.boundary_loop.size(); ++i) {
    const auto a = d.mesh.vertex_handle(d.boundary_loop[i]);
    const auto b = d.mesh.vertex_handle(d.boundary_loop[(i + 1) % d.boundary_loop.size()]);
    const auto h = d.mesh.find_halfedge(a, b);
    ASSERT_TRUE(h.is_valid());
    EXPECT_FALSE(d.mesh.is_boundary(h));
    EXPECT_TRUE(d.mesh.is_boundary(d.mesh.opposite_halfedge_handle(h)));
  }
}

TEST(CutOpen, TorusAlongTwoLoopsMeetingAtOneVertex) {
  TorusOptions o;
  o.n = 12, o.m = 8;
  const Mesh t = make_torus(o);
  const CutGraph cut = torus_grid_loops(t, o.n, o.m);
  const DiskMesh d = cut_open(t, cut);
  expect_valid_disk(t, cut, d);
  // Vertex 0 has four wedges (the corners of the square), other loop vertices two.
  int copies0 = 0;
  for (int iv : d.input_vertex) copies0 += iv == 0;
  EXPECT_EQ(copies0, 4);
  EXPECT_EQ(d.mesh.n_vertices(), t.n_vertices() + 3 + (o.n - 1) + (o.m - 1));
  EXPECT_EQ(d.boundary_loop.front(), 0);  // starts at the smallest input index
  const DiskCheck fast = check_cut_opens_to_disk(t, cut.in_cut);
  const DiskCheck full = check_disk(d.mesh);
  EXPECT_EQ(fast.vertices, full.vertices);
  EXPECT_EQ(fast.edges, full.edges);
  EXPECT_EQ(fast.euler, full.euler);
  EXPECT_EQ(fast.boundary_loops, full.boundary_loops);
}

TEST(CutOpen, CylinderWithACutVertexOnTheBoundary) {
  CylinderOptions o;
  o.n = 10, o.m = 3;
  const Mesh cyl = make_cylinder(o);
  CutGraph cut;
  cut.in_cut.assign(cyl.n_edges(), 0);
  for (auto eh : cyl.edges()) cut.in_cut[eh.idx()] = cyl.is_boundary(eh);
  for (int j = 0; j < o.m; ++j) cut.in_cut[edge_of(cyl, j * o.n, (j + 1) * o.n)] = 1;  // seam i = 0
  const DiskMesh d = cut_open(cyl, cut);
  expect_valid_disk(cyl, cut, d);
}

TEST(CutOpen, NotADiskIsAnError) {
  TorusOptions o;
  o.n = 12, o.m = 8;
  const Mesh t = make_torus(o);
  CutGraph none;
  none.in_cut.assign(t.n_edges(), 0);
  EXPECT_THROW(cut_open(t, none), AlgorithmError);
  CutGraph meridian = none;
  for (int j = 0; j < o.m; ++j) meridian.in_cut[edge_of(t, j, (j + 1) % o.m)] = 1;
  try {
    cut_open(t, meridian);
    FAIL() << "an annulus passed the disk check";
  } catch (const AlgorithmError& e) {
    EXPECT_NE(std::string(e.what()).find("boundary_loops=2"), std::string::npos) << e.what();
  }
  const DiskCheck c = check_cut_opens_to_disk(t, meridian.in_cut);
  EXPECT_EQ(c.euler, 0);
  EXPECT_EQ(c.boundary_loops, 2);
  EXPECT_FALSE(c.is_disk());
  // Unverified opening still returns the annulus.
  const DiskMesh annulus = cut_open(t, meridian, {.verify = false});
  EXPECT_EQ(check_disk(annulus.mesh).boundary_loops, 2);
  EXPECT_THROW(cut_open(t, CutGraph{}), std::invalid_argument);
}

TEST(CutOpen, DiskInputNeedsNoSplit) {
  const Mesh grid = make_grid();
  CutGraph cut;
  cut.in_cut.assign(grid.n_edges(), 0);
  for (auto eh : grid.edges()) cut.in_cut[eh.idx()] = grid.is_boundary(eh);
  const DiskMesh d = cut_open(grid, cut);
  EXPECT_EQ(d.mesh.n_vertices(), grid.n_vertices());
  expect_valid_disk(grid, cut, d);
  // The boundary-flag-free cut (input boundary implied) opens the same way.
  CutGraph empty;
  empty.in_cut.assign(grid.n_edges(), 0);
  EXPECT_TRUE(check_cut_opens_to_disk(grid, empty.in_cut).is_disk());
}

// The disk one add_face call per input face gives (cut_open's corners, in the input face's order,
// through the disk's vertex map), compared element for element with d: cut_open builds it from flat
// arrays (halfedge_builder.h) and must give the same handles and links.
void expect_add_face_disk(const Mesh& input, const DiskMesh& d) {
  Mesh ref;
  for (auto v : d.mesh.vertices()) ref.add_vertex(d.mesh.point(v));
  for (auto fh : input.faces()) {
    std::vector<Mesh::VertexHandle> fv;
    for (auto hi : input.fh_range(fh))
      for (auto w : d.mesh.fv_range(d.mesh.face_handle(fh.idx())))
        if (d.input_vertex[w.idx()] == input.from_vertex_handle(hi).idx()) fv.push_back(w);
    ASSERT_EQ(fv.size(), 3u);
    ASSERT_EQ(ref.add_face(fv).idx(), fh.idx());
  }
  ASSERT_EQ(ref.n_vertices(), d.mesh.n_vertices());
  ASSERT_EQ(ref.n_edges(), d.mesh.n_edges());
  ASSERT_EQ(ref.n_faces(), d.mesh.n_faces());
  for (auto v : ref.vertices()) {
    EXPECT_EQ(ref.halfedge_handle(v), d.mesh.halfedge_handle(v)) << "vertex " << v.idx();
    EXPECT_EQ(ref.point(v), d.mesh.point(v));
  }
  for (auto f : ref.faces()) EXPECT_EQ(ref.halfedge_handle(f), d.mesh.halfedge_handle(f)) << "face " << f.idx();
  for (auto h : ref.halfedges()) {
    EXPECT_EQ(ref.to_vertex_handle(h), d.mesh.to_vertex_handle(h)) << "halfedge " << h.idx();
    EXPECT_EQ(ref.next_halfedge_handle(h), d.mesh.next_halfedge_handle(h)) << "halfedge " << h.idx();
    EXPECT_EQ(ref.prev_halfedge_handle(h), d.mesh.prev_halfedge_handle(h)) << "halfedge " << h.idx();
    EXPECT_EQ(ref.face_handle(h), d.mesh.face_handle(h)) << "halfedge " << h.idx();
  }
}

TEST(CutOpen, TheDiskIsTheOneAddFaceBuilds) {
  TorusOptions o;
  o.n = 12, o.m = 8;
  const Mesh t = make_torus(o);
  expect_add_face_disk(t, cut_open(t, torus_grid_loops(t, o.n, o.m)));
  CylinderOptions co;
  co.n = 10, co.m = 3;
  const Mesh cyl = make_cylinder(co);
  CutGraph seam;
  seam.in_cut.assign(cyl.n_edges(), 0);
  for (int j = 0; j < co.m; ++j) seam.in_cut[edge_of(cyl, j * co.n, (j + 1) * co.n)] = 1;
  expect_add_face_disk(cyl, cut_open(cyl, seam));
  // Not disks (unverified): an annulus, and cuts whose edges stay joined at both ends (a lone
  // edge, a path of two edges), which add_face joins back into one edge each.
  CutGraph meridian;
  meridian.in_cut.assign(t.n_edges(), 0);
  for (int j = 0; j < o.m; ++j) meridian.in_cut[edge_of(t, j, (j + 1) % o.m)] = 1;
  expect_add_face_disk(t, cut_open(t, meridian, {.verify = false}));
  CutGraph lone;
  lone.in_cut.assign(t.n_edges(), 0);
  lone.in_cut[edge_of(t, 0, 1)] = 1;
  expect_add_face_disk(t, cut_open(t, lone, {.verify = false}));
  lone.in_cut[edge_of(t, 1, 2)] = 1;
  expect_add_face_disk(t, cut_open(t, lone, {.verify = false}));
}

}  // namespace
}  // namespace hcut
