// hcut cut / bench with the tree-based methods (tree-cotree, greedy-basis): the loops of the greedy
// system in the JSON, the --distances switch, the usage errors, and bench --methods.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <numeric>
#include <string>
#include <vector>

#include "cli/independent_check.h"
#include "support/mini_json.h"
#include "support/printed_cut.h"
#include "support/run_command.h"
#include "support/shared_models.h"

namespace {

const std::string kHcut = std::string(HCUT_BINARY_DIR) + "/hcut";
const std::string kModels = hcut::test_support::shared_models_dir().string();

bool have_models() { return std::filesystem::exists(kModels + "/eight.off"); }

std::vector<double> loops_of(const testjson::Value& j) {
  std::vector<double> out;
  for (const auto& l : j["loops"].arr) out.push_back(l.number());
  return out;
}

TEST(CliCutTrees, GreedyBasisOnEightGivesADiskAndFourLoops) {
  if (!have_models()) GTEST_SKIP() << "shared models not found at " << kModels;
  const std::string eight = kModels + "/eight.off";
  const auto o = testcmd::run(kHcut + " cut " + eight + " --source 0 --method greedy-basis --param square --json");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto j = testjson::parse(o.out);
  EXPECT_EQ(j["method"].str, "greedy-basis");
  EXPECT_EQ(j["tree"].str, "graph");
  EXPECT_EQ(j["disk"]["euler"].integer(), 1);
  EXPECT_EQ(j["disk"]["boundary_loops"].integer(), 1);
  const auto loops = loops_of(j);
  ASSERT_EQ(loops.size(), 4u);  // 2g
  EXPECT_TRUE(std::is_sorted(loops.begin(), loops.end()));
  EXPECT_GT(loops.front(), 0);
  // The cut before shortening is the union of the loops, which share their tree paths.
  EXPECT_LE(j["cut_length_before_shortening"].number(), std::accumulate(loops.begin(), loops.end(), 0.0) + 1e-9);
  EXPECT_LE(j["cut_length"].number(), j["cut_length_before_shortening"].number() + 1e-12);
  EXPECT_EQ(j["stretch"]["flipped"].integer(), 0);
  EXPECT_GE(j["stretch"]["l2"].number(), 1.0);

  indep::Tri mesh;
  ASSERT_TRUE(indep::read_off(eight, mesh));
  const auto open = indep::open_along(mesh, hcut::test_support::printed_cut_edges(j));
  EXPECT_EQ(open.euler, 1);
  EXPECT_EQ(open.components, 1);
}

TEST(CliCutTrees, ExactDistancesAndTheTreeCotreeTree) {
  if (!have_models()) GTEST_SKIP() << "shared models not found at " << kModels;
  const std::string rotor = kModels + "/rotor.off";
  auto o = testcmd::run(kHcut + " cut " + rotor + " --source 9 --method greedy-basis --distances exact --json");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  auto j = testjson::parse(o.out);
  EXPECT_EQ(j["tree"].str, "exact");
  EXPECT_EQ(loops_of(j).size(), 2u);
  EXPECT_EQ(j["disk"]["euler"].integer(), 1);
  const auto graph = testjson::parse(
      testcmd::run(kHcut + " cut " + rotor + " --source 9 --method greedy-basis --distances graph --json").out);
  EXPECT_EQ(graph["tree"].str, "graph");
  // The switch reaches the method: the loop lengths are the exact field's, not the graph's.
  EXPECT_NE(loops_of(j), loops_of(graph));

  // tree-cotree: graph distances by default, breadth-first with --distances hops.
  std::vector<std::string> cuts;
  for (const char* d : {"", " --distances graph", " --distances exact", " --distances hops"}) {
    o = testcmd::run(kHcut + " cut " + rotor + " --source 9 --method tree-cotree --json" + d);
    ASSERT_EQ(o.exit_code, 0) << o.err;
    j = testjson::parse(o.out);
    const std::string given = std::string(d).empty() ? "graph" : std::string(d).substr(13);
    EXPECT_EQ(j["tree"].str, given == "hops" ? "breadth-first" : given);
    EXPECT_FALSE(j.has("loops"));
    EXPECT_EQ(j["disk"]["euler"].integer(), 1);
    cuts.push_back(
        o.out.substr(o.out.find("\"cut_edges\""), o.out.find("\"cut_length\"") - o.out.find("\"cut_edges\"")));
  }
  EXPECT_EQ(cuts[0], cuts[1]);
  EXPECT_NE(cuts[1], cuts[3]);
  o = testcmd::run(kHcut + " cut " + rotor + " --source 9 --method greedy-basis --distances hops --json");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("hops"), std::string::npos) << o.err;
}

TEST(CliCutTrees, BadMethodAndDistancesAreUsageErrors) {
  if (!have_models()) GTEST_SKIP() << "shared models not found at " << kModels;
  const std::string eight = kModels + "/eight.off";
  auto o = testcmd::run(kHcut + " cut " + eight + " --source 0 --method foo --json");
  EXPECT_EQ(o.exit_code, 2);
  for (const char* m : {"gu2002", "crossing", "tree-cotree", "greedy-basis", "'foo'"})
    EXPECT_NE(o.err.find(m), std::string::npos) << m << ": " << o.err;
  EXPECT_TRUE(o.out.empty());
  o = testcmd::run(kHcut + " cut " + eight + " --source 0 --method greedy-basis --distances geodesic --json");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("--distances"), std::string::npos) << o.err;
  o = testcmd::run(kHcut + " cut " + eight + " --source 0 --method gu2002 --distances exact --json");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("--distances"), std::string::npos) << o.err;
}

TEST(CliBenchMethods, OneRowPerMethodAndTheMedians) {
  if (!have_models()) GTEST_SKIP() << "shared models not found at " << kModels;
  const std::string eight = kModels + "/eight.off";
  auto o = testcmd::run(kHcut + " bench " + eight + " --sources 0,50 --methods greedy-basis,tree-cotree,gu2002");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.out.find("| case | model | v_s | genus | method | cut time (ms) | cut length before shortening"),
            std::string::npos)
      << o.out;
  for (const char* row : {"| 01 | eight.off | 0 | 2 | greedy-basis |", "| 01 | eight.off | 0 | 2 | tree-cotree |",
                          "| 01 | eight.off | 0 | 2 | gu2002 |", "| 02 | eight.off | 50 | 2 | greedy-basis |"})
    EXPECT_NE(o.out.find(row), std::string::npos) << row << "\n" << o.out;
  EXPECT_EQ(o.out.find("| crossing |"), std::string::npos);
  EXPECT_NE(o.out.find("Medians"), std::string::npos);
  o = testcmd::run(kHcut + " bench " + eight + " --sources 0 --methods greedy-basis --csv");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(o.out.rfind("case,model,source,genus,method,", 0), 0u) << o.out;
  EXPECT_NE(o.out.find("01,eight.off,0,2,greedy-basis,"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find(",4,\n"), std::string::npos) << "4 loops: " << o.out;
  o = testcmd::run(kHcut + " bench " + eight + " --methods gu2002,foo");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("'foo'"), std::string::npos) << o.err;
  o = testcmd::run(kHcut + " bench " + eight + " --methods crossing,crossing");
  EXPECT_EQ(o.exit_code, 2);
}

}  // namespace
