// save_obj / save_off: exact round trips, UVs, and never a partial output file.
#include <gtest/gtest.h>

#include <sstream>

#include "mesh/genus_surface.h"
#include "mesh/mesh_io.h"
#include "mesh/shapes.h"
#include "test_util.h"

namespace hcut::test {
namespace {

void expect_same(const Mesh& a, const Mesh& b) {
  ASSERT_EQ(a.n_vertices(), b.n_vertices());
  ASSERT_EQ(a.n_faces(), b.n_faces());
  for (auto v : a.vertices()) ASSERT_EQ(a.point(v), b.point(v)) << "vertex " << v.idx();
  for (auto f : a.faces()) ASSERT_EQ(a.fv_range(f).to_vector(), b.fv_range(f).to_vector()) << "face " << f.idx();
}

Mesh test_mesh() {
  GenusSurfaceOptions o;
  o.genus = 2;
  o.resolution = 6;
  return make_genus_surface(o).mesh;  // irrational coordinates: tests the 17 digits
}

TEST(Save, OffAndObjRoundTripExactly) {
  TempDir dir;
  const Mesh m = test_mesh();
  save_off(dir.file("m.off"), m);
  save_obj(dir.file("m.obj"), m);
  LoadReport rep;
  expect_same(m, load_mesh(dir.file("m.off"), &rep));
  EXPECT_TRUE(rep.warnings.empty());
  expect_same(m, load_mesh(dir.file("m.obj"), &rep));
  EXPECT_TRUE(rep.warnings.empty());
  // No temporary files left behind.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) ++files, (void)e;
  EXPECT_EQ(files, 2);
}

TEST(Save, ObjWithUVs) {
  TempDir dir;
  const Mesh m = make_grid({2, 1});
  ObjUV uv;
  for (auto v : m.vertices()) uv.uv.push_back(Vec2(m.point(v)[0], m.point(v)[1]));
  for (auto f : m.faces()) {
    std::array<int, 3> c{};
    int k = 0;
    for (auto v : m.fv_range(f)) c[k++] = v.idx();
    uv.face_uv.push_back(c);
  }
  save_obj(dir.file("uv.obj"), m, &uv);
  const std::string text = read_file(dir.file("uv.obj"));
  int vt = 0, faces = 0;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("vt ", 0) == 0) ++vt;
    if (line.rfind("f ", 0) == 0) {
      ++faces;
      EXPECT_NE(line.find('/'), std::string::npos) << line;
    }
  }
  EXPECT_EQ(vt, 6);
  EXPECT_EQ(faces, 4);
  EXPECT_NE(text.find("vt 0.5 1\n"), std::string::npos);
  EXPECT_NE(text.find("f 1/1 2/2 5/5\n"), std::string::npos);
  expect_same(m, load_mesh(dir.file("uv.obj")));
}

TEST(Save, FailedSaveLeavesNoFile) {
  TempDir dir;
  const Mesh m = make_grid({2, 2});
  // Folder missing.
  const std::string missing = dir.file("no/such/folder/m.off");
  EXPECT_THROW(save_off(missing, m), InputError);
  EXPECT_FALSE(std::filesystem::exists(missing));
  // Target is a folder: the rename fails, the temporary file is removed.
  std::filesystem::create_directory(dir.file("taken.obj"));
  try {
    save_obj(dir.file("taken.obj"), m);
    FAIL() << "saving over a folder should fail";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(dir.file("taken.obj") + ": cannot write"), std::string::npos);
  }
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) ++files, (void)e;
  EXPECT_EQ(files, 1);  // only the folder
  // Bad UVs: refused before anything is written; an existing file is left as it was.
  write_file(dir.file("keep.obj"), "old");
  ObjUV bad;
  bad.uv = {Vec2(0, 0)};
  bad.face_uv.assign(m.n_faces(), {0, 0, 1});
  EXPECT_THROW(save_obj(dir.file("keep.obj"), m, &bad), std::invalid_argument);
  EXPECT_EQ(read_file(dir.file("keep.obj")), "old");
}

}  // namespace
}  // namespace hcut::test
