// The topology of every model in ../shared/models matches the table in its README.
#include <gtest/gtest.h>

#include <filesystem>

#include "mesh/mesh_io.h"
#include "mesh/topology.h"
#include "support/shared_models.h"

namespace hcut::test {
namespace {

struct Expected {
  const char* file;
  int vertices;
  int input_faces;     // as the table counts them (polygons for the polygon models)
  int closed;          // 1 yes, 0 no, -1 not given
  int boundary_loops;  // -1 not given
  int genus;           // -1 not given
};

// ../shared/models/README.md
const Expected kTable[] = {
    {"sphere.off", 162, 320, 1, 0, 0},
    {"cow.off", 2904, 5804, 1, 0, 0},
    {"mushroom.off", 2337, 4608, 0, 1, 0},
    {"holes.off", 4291, 8288, 0, 7, 0},
    {"knot.off", 2080, 4160, 1, 0, 1},
    {"rotor.off", 600, 1200, 1, 0, 1},
    {"eight.off", 315, 634, 1, 0, 2},
    {"helmet.off", 496, 1000, 1, 0, 3},
    {"anchor.off", 519, 1050, 1, 0, 4},
    {"elephant-with-holes.off", 2798, 4463, 0, 106, 3},
    {"double-torus-example.off", 231, 220, 1, 0, 2},
    {"mpi.off", 90, 52, 1, 0, 1},
    {"3torus.off", 19, 23, 1, 0, 3},
    {"degtri_sliding.off", 8, 8, 0, 1, 0},
    {"cactus.off", 620, 1236, -1, -1, -1},
    {"mesh_with_colors.off", 8, 4, -1, -1, -1},
};

class SharedModel : public ::testing::TestWithParam<Expected> {};

TEST_P(SharedModel, MatchesTheReadmeTable) {
  const std::string dir = test_support::shared_models_dir().string();
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "shared models folder not found: " << dir;
  const Expected& e = GetParam();
  LoadReport rep;
  const Mesh m = load_mesh(dir + "/" + e.file, &rep);
  const Topology t = compute_topology(m);
  EXPECT_EQ(t.vertices, e.vertices);
  EXPECT_EQ(rep.input_faces, e.input_faces);
  EXPECT_EQ(t.components, 1);
  if (rep.polygons_triangulated == 0) {
    EXPECT_EQ(t.faces, e.input_faces);
  } else {
    EXPECT_GT(t.faces, e.input_faces);
  }
  if (e.closed >= 0) {
    EXPECT_EQ(t.closed(), e.closed == 1);
  }
  if (e.boundary_loops >= 0) {
    EXPECT_EQ(t.boundary_loops, e.boundary_loops);
  }
  if (e.genus >= 0) {
    EXPECT_EQ(t.genus, e.genus);
  }
  EXPECT_EQ(rep.faces_flipped, 0);
  EXPECT_EQ(t.euler, 2 * t.components - 2 * t.genus - t.boundary_loops);
}

INSTANTIATE_TEST_SUITE_P(Models, SharedModel, ::testing::ValuesIn(kTable), [](const auto& param_info) {
  std::string name = param_info.param.file;
  name = name.substr(0, name.find('.'));
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
});

TEST(SharedModels, DegenerateTrianglesAreAcceptedWithAWarning) {
  const std::string path = test_support::shared_model("degtri_sliding.off");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared model not found: " << path;
  LoadReport rep;
  load_mesh(path, &rep);
  EXPECT_GT(rep.zero_area_faces, 0);
  EXPECT_FALSE(rep.warnings.empty());
}

}  // namespace
}  // namespace hcut::test
