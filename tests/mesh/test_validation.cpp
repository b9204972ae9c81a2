// Bad input gets a clear error naming the file and the problem; fixable input is fixed with a warning.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>

#include "mesh/mesh_io.h"
#include "mesh/polygon_soup.h"
#include "mesh/topology.h"
#include "mesh/triangulate_polygon.h"
#include "test_util.h"

namespace hcut::test {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

std::string off(const std::string& vertices, const std::string& faces, int nv, int nf) {
  return "OFF\n" + std::to_string(nv) + " " + std::to_string(nf) + " 0\n" + vertices + faces;
}

TEST(Validation, EmptyAndMissingFiles) {
  TempDir dir;
  for (const char* name : {"e.off", "e.obj", "e.ply", "e.stl"}) {
    const std::string path = write_file(dir.file(name), "");
    EXPECT_THAT(load_error(path), StartsWith(path + ": ")) << name;
    EXPECT_THAT(load_error(path), HasSubstr("empty")) << name;
  }
  EXPECT_THAT(load_error(write_file(dir.file("blank.off"), "\n  \n")), HasSubstr("empty"));
  const std::string missing = dir.file("missing.off");
  EXPECT_THAT(load_error(missing), StartsWith(missing + ": cannot open"));
  EXPECT_THAT(load_error(dir.path().string()), HasSubstr("directory"));
}

TEST(Validation, UnknownFormat) {
  TempDir dir;
  const std::string path = write_file(dir.file("model.xyz"), "hello world\n1 2 3\n");
  EXPECT_THAT(load_error(path), StartsWith(path + ": unknown mesh format"));
  // Known extension, wrong content.
  EXPECT_THAT(load_error(write_file(dir.file("bad.ply"), "OFF\n3 1 0\n")), HasSubstr("not a PLY file"));
  EXPECT_THAT(load_error(write_file(dir.file("bad.off"), "ply\nformat ascii 1.0\n")), HasSubstr("not an OFF file"));
  EXPECT_THAT(load_error(write_file(dir.file("bad.stl"), "hello\n")), HasSubstr("not an STL file"));
}

TEST(Validation, TruncatedOff) {
  TempDir dir;
  const std::string path = write_file(dir.file("t.off"), off(kPyramidVertices, "3 0 2 1\n3 0 3 2\n", 5, 6));
  EXPECT_THAT(
      load_error(path),
      StartsWith(path +
                 ": truncated file: the header declares 5 vertices and 6 faces, but the file ends after 2 faces"));
  EXPECT_THAT(load_error(write_file(dir.file("t2.off"), "OFF\n5 6 0\n0 0 0\n")), HasSubstr("ends after 1 vertices"));
  EXPECT_THAT(load_error(write_file(dir.file("t3.off"), "OFF\n")), HasSubstr("truncated"));
  EXPECT_THAT(load_error(write_file(dir.file("t4.off"), off(kPyramidVertices, "3 0 2\n", 5, 1))),
              HasSubstr("declares 3 corners but lists 2"));
}

TEST(Validation, TruncatedBinaryPlyAndStl) {
  TempDir dir;
  std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 5\nproperty float x\nproperty float y\n"
      "property float z\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string header = ply;
  const float p[5][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5f, 0.5f, 1}};
  const int32_t f[6][3] = {{0, 2, 1}, {0, 3, 2}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  ply.append(reinterpret_cast<const char*>(p), sizeof p);
  for (const auto& face : f) {
    ply += '\3';
    ply.append(reinterpret_cast<const char*>(face), sizeof face);
  }
  ASSERT_NO_THROW(load_mesh(write_file(dir.file("full.ply"), ply)));
  // Cut inside the faces, inside the vertices, and right after the header.
  for (size_t keep : {ply.size() - 7, header.size() + 30, header.size()}) {
    const std::string path = write_file(dir.file("t" + std::to_string(keep) + ".ply"), ply.substr(0, keep));
    const std::string msg = load_error(path);
    EXPECT_THAT(msg, StartsWith(path + ": truncated")) << keep;
    EXPECT_THAT(msg, HasSubstr("declares 5 vertices and 6 faces")) << keep;
  }
  std::string stl(80, ' ');
  const uint32_t n = 2;
  stl.append(reinterpret_cast<const char*>(&n), 4);
  stl.append(50, '\0');  // one facet of two
  const std::string path = write_file(dir.file("t.stl"), stl);
  EXPECT_THAT(load_error(path), StartsWith(path + ": truncated or malformed binary STL: the header declares 2 facets"));
  EXPECT_THAT(load_error(write_file(dir.file("t2.stl"), "solid x\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\n")),
              HasSubstr("truncated ASCII STL"));
}

TEST(Validation, MalformedPlyHeader) {
  TempDir dir;
  // A corrupted count (OpenMesh's PLY reader, used before ours, looped forever on it).
  const std::string path = write_file(dir.file("h.ply"),
                                      "ply\nformat binary_little_endian 1.0\nelement vertex /\nproperty float x\n"
                                      "property float y\nproperty float z\nelement face 6\n"
                                      "property list uchar int vertex_indices\nend_header\n");
  EXPECT_EQ(load_error(path), path + ": bad element count in PLY header line 3 ('element vertex /')");
  EXPECT_THAT(load_error(write_file(dir.file("p.ply"),
                                    "ply\nformat ascii 1.0\nelement vertex 1\nproperpy float x\nend_header\n")),
              HasSubstr("malformed PLY header line 4"));
  EXPECT_THAT(load_error(write_file(dir.file("n.ply"),
                                    "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float "
                                    "y\nproperty float z\nend_header\n1 2 3\n")),
              HasSubstr("no face element"));
  EXPECT_THAT(load_error(write_file(dir.file("e.ply"), "ply\nformat ascii 1.0\nelement vertex 1\n")),
              HasSubstr("no 'end_header'"));
}

TEST(Validation, NanAndInfCoordinates) {
  TempDir dir;
  const std::string path = write_file(dir.file("nan.off"), off("0 0 0\nnan 0 0\n0 1 0\n", "3 0 1 2\n", 3, 1));
  EXPECT_EQ(load_error(path), path + ": vertex 1 has a NaN coordinate");
  EXPECT_THAT(load_error(write_file(dir.file("inf.off"), off("0 0 0\n1 0 0\n0 inf 0\n", "3 0 1 2\n", 3, 1))),
              HasSubstr("vertex 2 has an infinite coordinate"));
  EXPECT_THAT(load_error(write_file(dir.file("nan.obj"), "v 0 0 0\nv 1 0 0\nv 0 nan 0\nf 1 2 3\n")),
              HasSubstr("vertex 2 has a NaN coordinate"));
  std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const float p[3][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, std::nanf("")}};
  const int32_t f[3] = {0, 1, 2};
  ply.append(reinterpret_cast<const char*>(p), sizeof p);
  ply += '\3';
  ply.append(reinterpret_cast<const char*>(f), sizeof f);
  EXPECT_THAT(load_error(write_file(dir.file("nan.ply"), ply)), HasSubstr("vertex 2 has a NaN coordinate"));
  EXPECT_THAT(load_error(write_file(dir.file("word.off"), off("0 0 0\n1 zero 0\n0 1 0\n", "3 0 1 2\n", 3, 1))),
              HasSubstr("line 4: vertex 1: 'zero' is not a number"));
}

TEST(Validation, IndicesOutOfRangeAndRepeatedCorners) {
  TempDir dir;
  const std::string path = write_file(dir.file("r.off"), off("0 0 0\n1 0 0\n0 1 0\n", "3 0 1 3\n", 3, 1));
  EXPECT_EQ(load_error(path), path + ": line 6: face 0 uses vertex index 3, out of range (the file has 3 vertices)");
  EXPECT_THAT(load_error(write_file(dir.file("neg.off"), off("0 0 0\n1 0 0\n0 1 0\n", "3 0 -1 2\n", 3, 1))),
              HasSubstr("vertex index -1, out of range"));
  EXPECT_THAT(load_error(write_file(dir.file("r.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n")),
              HasSubstr("line 4: a face uses vertex 4, out of range (the file has 3 vertices)"));
  EXPECT_THAT(load_error(write_file(dir.file("z.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n")),
              HasSubstr("OBJ indices start at 1"));
  EXPECT_THAT(load_error(write_file(dir.file("two.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n")),
              HasSubstr("face 0 has only 2 corners"));
  EXPECT_THAT(load_error(write_file(dir.file("rep.off"), off("0 0 0\n1 0 0\n0 1 0\n1 1 0\n", "4 0 1 3 1\n", 4, 1))),
              HasSubstr("face 0 repeats vertex 1"));
  std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n";
  EXPECT_THAT(load_error(write_file(dir.file("r.ply"), ply)), HasSubstr("face 0 uses vertex index 7, out of range"));
}

TEST(Validation, NonManifoldEdge) {
  TempDir dir;
  // Three triangles on the edge 0-1.
  const std::string path =
      write_file(dir.file("nm.off"), off("0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n", "3 0 1 2\n3 1 0 3\n3 0 1 4\n", 5, 3));
  EXPECT_EQ(load_error(path), path + ": non-manifold edge at vertices 0-1 (3 faces: 0, 1, 2)");
}

TEST(Validation, BowtieVertex) {
  TempDir dir;
  // Two triangles sharing only vertex 2.
  const std::string path =
      write_file(dir.file("bow.off"), off("0 0 0\n1 0 0\n0.5 1 0\n0 2 0\n1 2 0\n", "3 0 1 2\n3 2 4 3\n", 5, 2));
  EXPECT_EQ(load_error(path),
            path + ": non-manifold vertex 2 (bowtie: 2 separate fans of faces meet only at this vertex)");
  // Two closed tetrahedra glued at one vertex.
  const std::string tets = off("0 0 0\n1 0 0\n0 1 0\n0 0 1\n-1 0 0\n0 -1 0\n0 0 -1\n",
                               "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n3 0 4 5\n3 0 5 6\n3 0 6 4\n3 4 6 5\n", 7, 8);
  EXPECT_THAT(load_error(write_file(dir.file("tets.off"), tets)), HasSubstr("non-manifold vertex 0"));
}

TEST(Validation, MoebiusStripIsNotOrientable) {
  TempDir dir;
  // A strip of 5 quads (10 triangles) closed with a half twist.
  const int n = 5;
  std::string v, f;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    for (int s : {-1, 1}) {
      const double w = 0.3 * s * std::cos(t / 2), h = 0.3 * s * std::sin(t / 2);
      v += std::to_string((1 + w) * std::cos(t)) + " " + std::to_string((1 + w) * std::sin(t)) + " " +
           std::to_string(h) + "\n";
    }
  }
  for (int i = 0; i < n; ++i) {
    const int a = 2 * i, b = 2 * i + 1;
    int c = 2 * ((i + 1) % n), d = c + 1;
    if (i == n - 1) std::swap(c, d);  // the half twist
    f += "3 " + std::to_string(a) + " " + std::to_string(c) + " " + std::to_string(d) + "\n";
    f += "3 " + std::to_string(a) + " " + std::to_string(d) + " " + std::to_string(b) + "\n";
  }
  const std::string path = write_file(dir.file("moebius.off"), off(v, f, 2 * n, 2 * n));
  EXPECT_THAT(load_error(path), StartsWith(path + ": the surface is not orientable (like a Moebius strip)"));
}

TEST(Validation, DuplicateFaces) {
  TempDir dir;
  const std::string path =
      write_file(dir.file("dup.off"), off(kPyramidVertices, std::string(kPyramidFaces) + "3 4 1 0\n", 5, 7));
  EXPECT_EQ(load_error(path), path + ": faces 2 and 6 are duplicates (both use vertices 0, 1, 4)");
}

TEST(Validation, InconsistentOrientationIsFixedWithAWarning) {
  TempDir dir;
  // Pyramid with faces 3 and 5 reversed: the majority (4 of 6) keeps its orientation.
  const std::string faces = "3 0 2 1\n3 0 3 2\n3 0 1 4\n3 1 4 2\n3 2 3 4\n3 3 4 0\n";
  LoadReport rep;
  const Mesh m = load_mesh(write_file(dir.file("o.off"), off(kPyramidVertices, faces, 5, 6)), &rep);
  EXPECT_EQ(rep.faces_flipped, 2);
  ASSERT_EQ(rep.warnings.size(), 1u);
  EXPECT_THAT(rep.warnings[0], HasSubstr("2 faces re-oriented"));
  // All outward now: positive signed volume, and face 3 now runs 1 -> 2 -> 4.
  double volume = 0;
  for (auto fh : m.faces()) {
    Vec3 q[3];
    int k = 0;
    for (auto v : m.fv_range(fh)) q[k++] = m.point(v);
    volume += OpenMesh::dot(q[0], OpenMesh::cross(q[1], q[2])) / 6;
  }
  EXPECT_NEAR(volume, 1.0 / 3.0, 1e-12);
  const Topology t = compute_topology(m);
  EXPECT_EQ(t.genus, 0);
  EXPECT_EQ(t.boundary_loops, 0);
  // Majority rule: the whole pyramid reversed except one face flips that one face back.
  LoadReport rep2;
  load_mesh(write_file(dir.file("o2.off"),
                       off(kPyramidVertices, "3 0 1 2\n3 0 2 3\n3 0 4 1\n3 1 4 2\n3 2 4 3\n3 3 0 4\n", 5, 6)),
            &rep2);
  EXPECT_EQ(rep2.faces_flipped, 1);
}

TEST(Validation, ZeroAreaAndUnreferencedAreAcceptedWithWarnings) {
  TempDir dir;
  LoadReport rep;
  // Vertex 4 is unused; triangle 2 (0, 2, 1) is flat: its corners are collinear.
  const std::string v = "0 0 0\n1 0 0\n2 0 0\n1 1 0\n9 9 9\n";
  const Mesh m = load_mesh(write_file(dir.file("z.off"), off(v, "3 0 1 3\n3 1 2 3\n3 0 2 1\n", 5, 3)), &rep);
  EXPECT_EQ(m.n_faces(), 3u);
  EXPECT_EQ(rep.zero_area_faces, 1);
  EXPECT_EQ(rep.unreferenced_vertices, 1);
  ASSERT_EQ(rep.warnings.size(), 2u);
  EXPECT_THAT(rep.warnings[0], HasSubstr("1 zero-area triangles (first: triangle 2"));
  EXPECT_THAT(rep.warnings[1], HasSubstr("used by no face (first: vertex 4)"));
}

TEST(Triangulation, ConcavePolygonHasNoFlippedTriangles) {
  // An L-shaped and a star-shaped polygon in a tilted plane.
  const Vec3 u = Vec3(1, 1, 0).normalized(), w = Vec3(-1, 1, 1).normalized();
  const Vec3 normal = OpenMesh::cross(u, w).normalized();
  auto plane = [&](const std::vector<std::pair<double, double>>& xy) {
    std::vector<Vec3> c;
    for (auto [x, y] : xy) c.push_back(Vec3(3, -1, 2) + x * u + y * w);
    return c;
  };
  std::vector<std::pair<double, double>> star;
  for (int i = 0; i < 10; ++i) {
    const double r = i % 2 ? 0.4 : 1.0, t = 2 * M_PI * i / 10;
    star.push_back({r * std::cos(t), r * std::sin(t)});
  }
  const std::vector<std::vector<std::pair<double, double>>> polygons = {
      {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}},
      star,
      {{0, 0}, {4, 0}, {4, 1}, {3, 0.2}, {2, 1}, {1, 0.2}, {0, 1}}};
  for (const auto& poly : polygons) {
    const auto c = plane(poly);
    bool degenerate = true;
    const auto tris = triangulate_polygon(c, &degenerate);
    EXPECT_FALSE(degenerate);
    ASSERT_EQ(tris.size(), c.size() - 2);
    double area = 0;
    for (const auto& t : tris) {
      const Vec3 n = OpenMesh::cross(c[t[1]] - c[t[0]], c[t[2]] - c[t[0]]);
      EXPECT_GT(OpenMesh::dot(n, normal), 1e-9) << "flipped or flat triangle";
      area += 0.5 * n.norm();
    }
    double shoelace = 0;
    for (size_t i = 0; i < poly.size(); ++i) {
      const auto [x0, y0] = poly[i];
      const auto [x1, y1] = poly[(i + 1) % poly.size()];
      shoelace += 0.5 * (x0 * y1 - x1 * y0);
    }
    EXPECT_NEAR(area, shoelace, 1e-9);  // no overlap, nothing missing
  }
}

TEST(Triangulation, CollinearCornersGiveNoZeroAreaTriangle) {
  // A pentagon with corners 0, 1, 2 on one line: a fan from 0 would give a flat triangle.
  const std::vector<Vec3> c = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}};
  const auto tris = triangulate_polygon(c);
  ASSERT_EQ(tris.size(), 3u);
  for (const auto& t : tris) EXPECT_GT(OpenMesh::cross(c[t[1]] - c[t[0]], c[t[2]] - c[t[0]])[2], 1e-9);
}

TEST(Triangulation, PolygonFacesInAFileAreTriangulatedInOrder) {
  TempDir dir;
  LoadReport rep;
  // A concave hexagon (L shape) and a triangle.
  const Mesh m = load_mesh(write_file(dir.file("l.off"), off("0 0 0\n2 0 0\n2 1 0\n1 1 0\n1 2 0\n0 2 0\n3 0 0\n",
                                                             "6 0 1 2 3 4 5\n3 1 6 2\n", 7, 2)),
                           &rep);
  EXPECT_EQ(m.n_faces(), 5u);
  EXPECT_EQ(rep.polygons_triangulated, 1);
  EXPECT_EQ(rep.face_origin, (std::vector<int>{0, 0, 0, 0, 1}));
  for (auto fh : m.faces()) EXPECT_GT(m.calc_face_normal(fh)[2], 0.5);
}

TEST(Validation, SoupErrorsNameTheSoup) {
  PolygonSoup soup;
  soup.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_THROW(mesh_from_soup(soup, "s"), InputError);
  soup.faces = {{0, 1, 2}};
  EXPECT_EQ(mesh_from_soup(soup, "s").n_faces(), 1u);
  soup.faces = {{0, 1}};
  try {
    mesh_from_soup(soup, "my soup");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "my soup: face 0 has only 2 corners (a face needs 3)");
  }
}

}  // namespace
}  // namespace hcut::test
