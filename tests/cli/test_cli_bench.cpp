// hcut bench: the paper's Table 1 layout, Markdown and CSV.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/run_command.h"
#include "support/shared_models.h"

namespace {

const std::string kHcut = std::string(HCUT_BINARY_DIR) + "/hcut";
const std::string kModels = hcut::test_support::shared_models_dir().string();

TEST(CliBench, PrintsTheTableOneLayoutWithBothMethods) {
  if (!std::filesystem::exists(kModels + "/eight.off")) GTEST_SKIP() << "shared models not found at " << kModels;
  const std::string table = testing::TempDir() + "/hcut-table.md";
  const auto o = testcmd::run(kHcut + " bench " + kModels + "/eight.off " + kModels +
                              "/rotor.off --sources 0,7 --jobs 2 --out " + table);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.out.find("| case | model | v_s | genus | time original (s) | time ours (s)"), std::string::npos);
  for (const char* row : {"| 01 | eight.off | 0 | 2 |", "| 02 | eight.off | 7 | 2 |", "| 03 | rotor.off | 0 | 1 |",
                          "| 04 | rotor.off | 7 | 1 |"})
    EXPECT_NE(o.out.find(row), std::string::npos) << row << "\n" << o.out;
  EXPECT_NE(o.out.find("**"), std::string::npos);     // the lower error is marked
  EXPECT_NE(o.err.find("[4/4]"), std::string::npos);  // progress on stderr
  EXPECT_EQ(testcmd::slurp(table), o.out);

  const auto csv = testcmd::run(kHcut + " bench " + kModels + "/eight.off --sources 0 --csv");
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  EXPECT_EQ(csv.out.rfind("case,model,source,genus,", 0), 0u);
  EXPECT_NE(csv.out.find("01,eight.off,0,2,"), std::string::npos) << csv.out;
}

TEST(CliBench, RejectsAnOutOfRangeSource) {
  if (!std::filesystem::exists(kModels + "/eight.off")) GTEST_SKIP() << "shared models not found at " << kModels;
  const auto o = testcmd::run(kHcut + " bench " + kModels + "/eight.off --sources 100000");
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_NE(o.err.find("out of range"), std::string::npos);
}

}  // namespace
