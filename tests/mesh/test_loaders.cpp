// Each format's loader on good files written by the test: counts, vertex order, welding, colours.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "mesh/mesh_io.h"
#include "mesh/topology.h"
#include "support/binary_append.h"
#include "test_util.h"

namespace hcut::test {
namespace {

const std::vector<Vec3> kP = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1}};
const std::vector<std::array<int, 3>> kF = {{0, 2, 1}, {0, 3, 2}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};

void expect_pyramid(const Mesh& m) {
  ASSERT_EQ(m.n_vertices(), 5u);
  ASSERT_EQ(m.n_faces(), 6u);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(m.point(Mesh::VertexHandle(i)), kP[i]) << "vertex " << i;
  const Topology t = compute_topology(m);
  EXPECT_EQ(t.boundary_loops, 0);
  EXPECT_EQ(t.genus, 0);
  EXPECT_EQ(t.euler, 2);
}

using test_support::put;

std::string ply_header(const std::string& format, int nv, int nf, const std::string& coord = "float") {
  return "ply\nformat " + format + " 1.0\ncomment test\nelement vertex " + std::to_string(nv) + "\nproperty " + coord +
         " x\nproperty " + coord + " y\nproperty " + coord + " z\nelement face " + std::to_string(nf) +
         "\nproperty list uchar int vertex_indices\nend_header\n";
}

std::string binary_ply(bool big_endian = false, bool doubles = false) {
  std::string s =
      ply_header(big_endian ? "binary_big_endian" : "binary_little_endian", 5, 6, doubles ? "double" : "float");
  for (const auto& p : kP)
    for (int c = 0; c < 3; ++c)
      doubles ? put<double>(s, p[c], big_endian) : put<float>(s, static_cast<float>(p[c]), big_endian);
  for (const auto& f : kF) {
    put<uint8_t>(s, 3);
    for (int v : f) put<int32_t>(s, v, big_endian);
  }
  return s;
}

std::string binary_stl(const std::vector<std::array<int, 3>>& faces) {
  std::string s(80, ' ');
  put<uint32_t>(s, static_cast<uint32_t>(faces.size()));
  for (const auto& f : faces) {
    for (int c = 0; c < 3; ++c) put<float>(s, 0.f);
    for (int v : f)
      for (int c = 0; c < 3; ++c) put<float>(s, static_cast<float>(kP[v][c]));
    put<uint16_t>(s, 0);
  }
  return s;
}

TEST(Loaders, OffTriangles) {
  TempDir dir;
  LoadReport rep;
  const Mesh m =
      load_mesh(write_file(dir.file("p.off"), std::string("OFF\n5 6 0\n") + kPyramidVertices + kPyramidFaces), &rep);
  expect_pyramid(m);
  EXPECT_EQ(rep.format, "off");
  EXPECT_EQ(rep.declared_vertices, 5);
  EXPECT_EQ(rep.declared_faces, 6);
  EXPECT_TRUE(rep.warnings.empty());
  EXPECT_EQ(rep.faces_flipped, 0);
  // Faces keep the file's order and corner cycle.
  for (int f = 0; f < 6; ++f) {
    std::vector<int> vs;
    for (auto v : m.fv_range(Mesh::FaceHandle(f))) vs.push_back(v.idx());
    ASSERT_EQ(vs.size(), 3u);
    const auto it = std::find(vs.begin(), vs.end(), kF[f][0]);
    ASSERT_NE(it, vs.end());
    std::rotate(vs.begin(), it, vs.end());
    EXPECT_EQ(vs, std::vector<int>(kF[f].begin(), kF[f].end())) << "face " << f;
  }
}

TEST(Loaders, OffCommentsColoursNormalsAndCountsOnHeaderLine) {
  TempDir dir;
  const std::string colours =
      "# made by hand\n#second comment\n\nCOFF\n5 6 0 # counts\n"
      "0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n1 1 0 0 0 255 255\n0 1 0 1 1 1 1\n"
      "0.5 0.5 1 9 9 9 9\n"
      "3 0 2 1 255 0 0\n3 0 3 2\n3 0 1 4 1 2 3\n3 1 2 4\n3 2 3 4\n3 3 0 4\n";
  expect_pyramid(load_mesh(write_file(dir.file("c.off"), colours)));
  const std::string normals = "NOFF 5 6 0\n0 0 0 0 0 -1\n1 0 0 0 0 -1\n1 1 0 0 0 -1\n0 1 0 0 0 -1\n0.5 0.5 1 0 0 1\n" +
                              std::string(kPyramidFaces);
  expect_pyramid(load_mesh(write_file(dir.file("n.off"), normals)));
  expect_pyramid(load_mesh(write_file(dir.file("crlf.off"),
                                      "OFF\r\n5 6 0\r\n0 0 0\r\n1 0 0\r\n1 1 0\r\n0 1 0\r\n0.5 0.5 1\r\n"
                                      "3 0 2 1\r\n3 0 3 2\r\n3 0 1 4\r\n3 1 2 4\r\n3 2 3 4\r\n3 3 0 4\r\n")));
}

// Numbers that std::from_chars does not take whole are read as strtod / strtoll read them: a
// leading '+', hexadecimal, an underflow to zero.
TEST(Loaders, OffNumbersInEveryFormStrtodTakes) {
  TempDir dir;
  const std::string off =
      "OFF\n+5 +6 0\n1e-400 -0 0x0p0\n0x1p0 +0 .0\n+1. 1e0 0\n0 0x1 -0e5\n5e-1 +0.5 0X1P0\n"
      "+3 0 2 1\n3 +0 3 2\n3 0 1 +4\n3 1 2 4\n3 2 3 4\n3 3 0 4\n";
  expect_pyramid(load_mesh(write_file(dir.file("forms.off"), off)));
}

TEST(Loaders, ObjPolygonsAndIndexForms) {
  TempDir dir;
  // The base quad as one polygon, written with v/vt/vn and v//vn forms and a relative index.
  const std::string obj =
      "# pyramid\nmtllib none.mtl\no pyramid\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0.5 1\n"
      "vt 0 0\nvn 0 0 1\n"
      "f 1/1/1 4/1/1 3/1/1 2/1/1\nf 1//1 2//1 5//1\nf 2 3 5\ng side\nf -3 -2 -1\nf 4 1 5\n";
  LoadReport rep;
  const Mesh m = load_mesh(write_file(dir.file("p.obj"), obj), &rep);
  expect_pyramid(m);
  EXPECT_EQ(rep.format, "obj");
  EXPECT_EQ(rep.input_faces, 5);
  EXPECT_EQ(rep.polygons_triangulated, 1);
  EXPECT_EQ(rep.face_origin, (std::vector<int>{0, 0, 1, 2, 3, 4}));
}

// Double coordinates stay doubles (OpenMesh's PLY reader, used before ours, rounded them to float).
TEST(Loaders, PlyKeepsDoublePrecision) {
  TempDir dir;
  const double x = 0.12345678901234567, z = -0.98765432109876543;
  const std::string faces = "3 0 1 2\n";
  const std::string ascii =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
      "property double z\nproperty uchar red\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n"
      "0.12345678901234567 0 0 7\n1 0 0 7\n0 1 -0.98765432109876543 7\n" +
      faces;
  const Mesh a = load_mesh(write_file(dir.file("a.ply"), ascii));
  EXPECT_EQ(a.point(Mesh::VertexHandle(0))[0], x);
  EXPECT_EQ(a.point(Mesh::VertexHandle(2))[2], z);
  for (const bool big : {false, true}) {
    // A fixed-size element before the vertices, and an extra property between y and z.
    std::string b = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                    " 1.0\nelement info 2\nproperty ushort tag\nelement vertex 3\nproperty double x\n"
                    "property float64 y\nproperty int quality\nproperty double z\nelement face 1\n"
                    "property list uchar int vertex_indices\nend_header\n";
    put<uint16_t>(b, 1, big), put<uint16_t>(b, 2, big);
    const double pts[3][3] = {{x, 0, 0}, {1, 0, 0}, {0, 1, z}};
    for (const auto& p : pts) {
      put<double>(b, p[0], big), put<double>(b, p[1], big), put<int32_t>(b, -5, big), put<double>(b, p[2], big);
    }
    put<uint8_t>(b, 3);
    for (int v : {0, 1, 2}) put<int32_t>(b, v, big);
    const Mesh m = load_mesh(write_file(dir.file(big ? "be.ply" : "le.ply"), b));
    EXPECT_EQ(m.point(Mesh::VertexHandle(0))[0], x) << (big ? "big" : "little") << " endian";
    EXPECT_EQ(m.point(Mesh::VertexHandle(2))[2], z) << (big ? "big" : "little") << " endian";
    EXPECT_EQ(m.point(Mesh::VertexHandle(1))[0], 1.0);
  }
  // The pyramid in doubles, both byte orders: same mesh as in floats.
  expect_pyramid(load_mesh(write_file(dir.file("p.ply"), binary_ply(false, true))));
  expect_pyramid(load_mesh(write_file(dir.file("pb.ply"), binary_ply(true, true))));
}

// What real writers put around the geometry: an element with a list before the vertices, per-vertex
// normals and colours, a face element with more properties than its index list (before and after
// it), a 32-bit list count, the "vertex_index" spelling, and an element after the faces.
TEST(Loaders, PlyWithExtraElementsAndProperties) {
  TempDir dir;
  for (const bool big : {false, true}) {
    std::string b = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                    " 1.0\ncomment made by a test\nelement material 1\nproperty list uchar uchar name\n"
                    "element vertex 5\nproperty double x\nproperty double y\nproperty double z\n"
                    "property float nx\nproperty float ny\nproperty float nz\nproperty uchar red\n"
                    "element face 6\nproperty uchar flags\nproperty list int uint vertex_index\n"
                    "property list uchar float texcoord\nelement edge 1\nproperty int vertex1\n"
                    "property int vertex2\nend_header\n";
    put<uint8_t>(b, 2), put<uint8_t>(b, 'a', big), put<uint8_t>(b, 'b', big);
    for (const auto& p : kP) {
      for (int c = 0; c < 3; ++c) put<double>(b, p[c], big);
      for (int c = 0; c < 3; ++c) put<float>(b, 0.5f, big);
      put<uint8_t>(b, 200);
    }
    for (const auto& f : kF) {
      put<uint8_t>(b, 1);
      put<int32_t>(b, 3, big);
      for (int v : f) put<uint32_t>(b, static_cast<uint32_t>(v), big);
      put<uint8_t>(b, 2), put<float>(b, 0.25f, big), put<float>(b, 0.75f, big);
    }
    put<int32_t>(b, 0, big), put<int32_t>(b, 1, big);
    expect_pyramid(load_mesh(write_file(dir.file(big ? "extra_be.ply" : "extra_le.ply"), b)));
  }
  std::string a =
      "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
      "property uchar red\nelement face 6\nproperty list uchar int vertex_indices\nproperty int tag\n"
      "end_header\n";
  for (const auto& p : kP) a += std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) + " 9\n";
  for (const auto& f : kF)
    a += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + " -4\n";
  expect_pyramid(load_mesh(write_file(dir.file("extra_ascii.ply"), a)));
}

TEST(Loaders, ObjKeepsDoublePrecision) {
  TempDir dir;
  const Mesh m = load_mesh(write_file(dir.file("d.obj"), "v 0.12345678901234567 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
  EXPECT_EQ(m.point(Mesh::VertexHandle(0))[0], 0.12345678901234567);
}

TEST(Loaders, PlyAsciiAndBinary) {
  TempDir dir;
  std::string ascii = ply_header("ascii", 5, 6) + kPyramidVertices;
  for (const auto& f : kF)
    ascii += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + "\n";
  LoadReport rep;
  expect_pyramid(load_mesh(write_file(dir.file("a.ply"), ascii), &rep));
  EXPECT_EQ(rep.format, "ply");
  EXPECT_EQ(rep.declared_faces, 6);
  expect_pyramid(load_mesh(write_file(dir.file("le.ply"), binary_ply())));
  expect_pyramid(load_mesh(write_file(dir.file("be.ply"), binary_ply(true))));
  expect_pyramid(load_mesh(write_file(dir.file("d.ply"), binary_ply(false, true))));
}

TEST(Loaders, StlAsciiAndBinaryWeldCoincidentCorners) {
  TempDir dir;
  std::string ascii = "solid pyramid\n";
  for (const auto& f : kF) {
    ascii += "  facet normal 0 0 0\n    outer loop\n";
    for (int v : f)
      ascii += "      vertex " + std::to_string(kP[v][0]) + " " + std::to_string(kP[v][1]) + " " +
               std::to_string(kP[v][2]) + "\n";
    ascii += "    endloop\n  endfacet\n";
  }
  ascii += "endsolid pyramid\n";
  LoadReport rep;
  // STL numbers vertices by first appearance; for these faces that is the order 0, 2, 1, 3, 4.
  for (const std::string name : {"a.stl", "b.stl"}) {
    const Mesh m = load_mesh(write_file(dir.file(name), name == "a.stl" ? ascii : binary_stl(kF)), &rep);
    ASSERT_EQ(m.n_vertices(), 5u) << name;
    ASSERT_EQ(m.n_faces(), 6u) << name;
    EXPECT_EQ(m.point(Mesh::VertexHandle(1)), kP[2]) << name;
    const Topology t = compute_topology(m);
    EXPECT_EQ(t.boundary_loops, 0) << name;
    EXPECT_EQ(t.genus, 0) << name;
    EXPECT_EQ(rep.format, "stl");
  }
}

TEST(Loaders, UnknownExtensionIsReadByContentWithAWarning) {
  TempDir dir;
  LoadReport rep;
  expect_pyramid(
      load_mesh(write_file(dir.file("p.mesh"), std::string("OFF\n5 6 0\n") + kPyramidVertices + kPyramidFaces), &rep));
  ASSERT_EQ(rep.warnings.size(), 1u);
  EXPECT_NE(rep.warnings[0].find("unknown extension"), std::string::npos);
}

TEST(Loaders, ExtensionIsCaseInsensitive) {
  TempDir dir;
  expect_pyramid(
      load_mesh(write_file(dir.file("P.OFF"), std::string("OFF\n5 6 0\n") + kPyramidVertices + kPyramidFaces)));
}

}  // namespace
}  // namespace hcut::test
