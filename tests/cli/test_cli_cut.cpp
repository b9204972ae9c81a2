// hcut cut end to end: the JSON contract, the disk property checked independently along the
// printed cut_edges, the OBJ's UVs re-read and their stretch recomputed independently.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "cli/independent_check.h"
#include "support/mini_json.h"
#include "support/printed_cut.h"
#include "support/run_command.h"
#include "support/shared_models.h"

namespace {

const std::string kHcut = std::string(HCUT_BINARY_DIR) + "/hcut";
const std::string kModels = hcut::test_support::shared_models_dir().string();

bool have_models() { return std::filesystem::exists(kModels + "/eight.off"); }

using hcut::test_support::printed_cut_edges;

struct CutCase {
  const char* model;
  int genus;
  int source;
  const char* method;
};

class CliCut : public ::testing::TestWithParam<CutCase> {};

TEST_P(CliCut, ReportsADiskThatAnIndependentOpeningConfirms) {
  if (!have_models()) GTEST_SKIP() << "shared models not found at " << kModels;
  const CutCase c = GetParam();
  const std::string path = kModels + "/" + c.model;
  const auto o = testcmd::run(kHcut + " cut " + path + " --source " + std::to_string(c.source) + " --method " +
                              c.method + " --json");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto j = testjson::parse(o.out);
  EXPECT_EQ(j["method"].str, c.method);
  EXPECT_EQ(j["source"].integer(), c.source);
  EXPECT_EQ(j["genus"].integer(), c.genus);
  EXPECT_EQ(j["disk"]["euler"].integer(), 1);
  EXPECT_EQ(j["disk"]["boundary_loops"].integer(), 1);
  EXPECT_GT(j["cut_length"].number(), 0);
  for (const char* k : {"green", "blue", "red", "yellow", "h1_red", "h1_rho"}) EXPECT_TRUE(j["classes"].has(k)) << k;
  for (const char* k : {"geodesic", "classify", "cut", "shorten", "param", "total"})
    EXPECT_TRUE(j["time_s"].has(k)) << k;
  EXPECT_FALSE(j.has("stretch"));

  indep::Tri mesh;
  ASSERT_TRUE(indep::read_off(path, mesh));
  const auto edges = printed_cut_edges(j);
  // A closed genus-g cut graph has cycle rank 2g: E - V + 1 over its vertices.
  std::set<int> verts;
  for (auto e : edges) verts.insert(e[0]), verts.insert(e[1]);
  if (c.genus > 0) {
    EXPECT_EQ(static_cast<int>(edges.size()) - static_cast<int>(verts.size()) + 1, 2 * c.genus);
  }
  const auto open = indep::open_along(mesh, edges);
  EXPECT_EQ(open.euler, 1);
  EXPECT_EQ(open.boundary_loops, 1);
  EXPECT_EQ(open.components, 1);
  EXPECT_EQ(open.vertices, j["disk"]["vertices"].integer());
  EXPECT_EQ(open.faces, j["disk"]["faces"].integer());
}

INSTANTIATE_TEST_SUITE_P(
    SharedModels, CliCut,
    ::testing::Values(CutCase{"eight.off", 2, 0, "crossing"}, CutCase{"eight.off", 2, 0, "gu2002"},
                      CutCase{"eight.off", 2, 200, "crossing"}, CutCase{"rotor.off", 1, 17, "crossing"},
                      CutCase{"rotor.off", 1, 17, "gu2002"}, CutCase{"helmet.off", 3, 100, "crossing"},
                      CutCase{"anchor.off", 4, 5, "gu2002"}, CutCase{"sphere.off", 0, 3, "crossing"},
                      CutCase{"eight.off", 2, 0, "tree-cotree"}, CutCase{"eight.off", 2, 0, "greedy-basis"},
                      CutCase{"rotor.off", 1, 17, "tree-cotree"}, CutCase{"rotor.off", 1, 17, "greedy-basis"},
                      CutCase{"helmet.off", 3, 100, "greedy-basis"}, CutCase{"anchor.off", 4, 5, "tree-cotree"},
                      CutCase{"sphere.off", 0, 3, "greedy-basis"}),
    [](const auto& param_info) {
      std::string n = std::string(param_info.param.model) + "_" + std::to_string(param_info.param.source) + "_" +
                      param_info.param.method;
      for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

TEST(CliCut, SquareParameterizationStretchMatchesAnIndependentReadingOfTheObj) {
  if (!have_models()) GTEST_SKIP() << "shared models not found at " << kModels;
  for (const char* shape : {"square", "circle"}) {
    const std::string obj = testing::TempDir() + "/hcut-e-" + shape + ".obj";
    std::remove(obj.c_str());
    const auto o = testcmd::run(kHcut + " cut " + kModels + "/eight.off --source 0 --method crossing --param " + shape +
                                " --out " + obj + " --json");
    ASSERT_EQ(o.exit_code, 0) << o.err;
    const auto j = testjson::parse(o.out);
    EXPECT_EQ(j["stretch"]["flipped"].integer(), 0);
    indep::ObjUV uv;
    ASSERT_TRUE(indep::read_obj_uv(obj, uv));
    EXPECT_EQ(uv.v.size(), 315u);  // one v per input vertex
    EXPECT_EQ(static_cast<int>(uv.vt.size()), j["disk"]["vertices"].integer());
    EXPECT_EQ(uv.fv.size(), 634u);
    const auto s = indep::stretch_of(uv);
    EXPECT_EQ(s.flipped, 0);
    const double l2 = j["stretch"]["l2"].number();
    EXPECT_NEAR(s.l2, l2, 1e-9 * l2) << shape;
    EXPECT_NEAR(s.linf, j["stretch"]["linf"].number(), 1e-9 * s.linf) << shape;
    EXPECT_GE(l2, 1.0);
    EXPECT_TRUE(std::isfinite(l2));
    for (const auto& t : uv.vt) {  // in the domain: the unit square (boundary bulges allowed) or unit disk
      if (std::string(shape) == "square") {
        EXPECT_GE(std::min(t[0], t[1]), -0.25);
        EXPECT_LE(std::max(t[0], t[1]), 1.25);
      } else {
        EXPECT_LE(std::hypot(t[0], t[1]), 1 + 1e-9);
      }
    }
  }
}

TEST(CliCut, ClassesOutListsTheEdgeClassesInInputIndices) {
  if (!have_models()) GTEST_SKIP() << "shared models not found at " << kModels;
  const std::string out = testing::TempDir() + "/hcut-classes.json";
  const auto o = testcmd::run(kHcut + " cut " + kModels + "/rotor.off --source 0 --method crossing --classes-out " +
                              out + " --json");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto j = testjson::parse(o.out);
  const auto c = testjson::parse(testcmd::slurp(out));
  for (const char* k : {"green", "blue", "red", "yellow"})
    EXPECT_EQ(static_cast<int>(c[k].arr.size()), j["classes"][k].integer()) << k;
}

// --approximate T: the whole cut on Surazhsky's approximate windows, said in the JSON; still a
// disk (checked independently), and its classes are read from other windows than the exact ones.
TEST(CliCut, ApproximateGeodesicIsSaidAndStillCutsADisk) {
  if (!have_models()) GTEST_SKIP() << "shared models not found at " << kModels;
  const std::string knot = kModels + "/knot.off";
  const std::string base = kHcut + " cut " + knot + " --source 0 --method crossing --param square --json";
  const auto exact = testcmd::run(base);
  const auto approx = testcmd::run(base + " --approximate 1e-4");
  ASSERT_EQ(exact.exit_code, 0) << exact.err;
  ASSERT_EQ(approx.exit_code, 0) << approx.err;
  const auto e = testjson::parse(exact.out), a = testjson::parse(approx.out);
  EXPECT_EQ(e["geodesic"].str, "exact");
  EXPECT_FALSE(e.has("approximate"));
  EXPECT_EQ(a["geodesic"].str, "approximate");
  EXPECT_DOUBLE_EQ(a["approximate"].number(), 1e-4);
  EXPECT_NE(e["classes"]["blue"].integer(), a["classes"]["blue"].integer());
  indep::Tri mesh;
  ASSERT_TRUE(indep::read_off(knot, mesh));
  const auto open = indep::open_along(mesh, printed_cut_edges(a));
  EXPECT_EQ(open.euler, 1);
  EXPECT_EQ(open.boundary_loops, 1);
  EXPECT_EQ(a["stretch"]["flipped"].integer(), 0);
  const std::string obj = testing::TempDir() + "/hcut-never-approx.obj";
  for (const char* bad : {"0", "-1", "nan", "abc"}) {
    std::remove(obj.c_str());
    const auto o = testcmd::run(base + " --out " + obj + " --approximate " + bad);
    EXPECT_EQ(o.exit_code, 2) << bad;
    EXPECT_NE(o.err.find("--approximate"), std::string::npos) << o.err;
    EXPECT_FALSE(std::filesystem::exists(obj)) << bad;
  }
}

TEST(CliCut, BadUsageExitsTwoAndBadInputExitsOneWithoutOutput) {
  if (!have_models()) GTEST_SKIP() << "shared models not found at " << kModels;
  const std::string eight = kModels + "/eight.off";
  auto o = testcmd::run(kHcut + " cut " + eight + " --source 0 --method nonsense --json");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("hcut: error:"), std::string::npos);
  o = testcmd::run(kHcut + " cut " + eight + " --method crossing --json");
  EXPECT_EQ(o.exit_code, 2);
  const std::string obj = testing::TempDir() + "/hcut-never.obj";
  std::remove(obj.c_str());
  o = testcmd::run(kHcut + " cut " + eight + " --source 99999 --method crossing --param square --out " + obj +
                   " --json");
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_NE(o.err.find("hcut: error:"), std::string::npos);
  EXPECT_NE(o.err.find("eight.off"), std::string::npos) << o.err;
  EXPECT_FALSE(std::filesystem::exists(obj));
  o = testcmd::run(kHcut + " cut /nonexistent/file.off --source 0 --method crossing --json");
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_NE(o.err.find("/nonexistent/file.off"), std::string::npos) << o.err;
  o = testcmd::run(kHcut + " cut --help");
  EXPECT_EQ(o.exit_code, 0);
  EXPECT_NE(o.out.find("usage: hcut cut"), std::string::npos);
}

}  // namespace
