// The hcut binary (moved from tests/mesh): info --json on the contract's example, exit codes 1 and 2, generate.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/run_command.h"
#include "support/shared_models.h"
#include "support/temp_dir.h"

namespace hcut::test {
namespace {

using test_support::TempDir;
using test_support::write_file;

const std::string kHcut = std::string(HCUT_BINARY_DIR) + "/hcut";
const std::string kModels = test_support::shared_models_dir().string();

testcmd::Output hcut(const std::string& args) { return testcmd::run(kHcut + " " + args); }

TEST(Cli, InfoJsonOnEight) {
  if (!std::filesystem::exists(kModels + "/eight.off")) GTEST_SKIP() << "shared models not found at " << kModels;
  const testcmd::Output r = hcut("info '" + kModels + "/eight.off' --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            "{\"vertices\":315,\"edges\":951,\"faces\":634,\"components\":1,\"boundary_loops\":0,\"euler\":-2,"
            "\"genus\":2}\n");
  EXPECT_EQ(r.err, "");
  const testcmd::Output human = hcut("info '" + kModels + "/eight.off'");
  EXPECT_EQ(human.exit_code, 0);
  EXPECT_NE(human.out.find("genus           2"), std::string::npos) << human.out;
}

TEST(Cli, BadInputExitsOneAndNamesTheFile) {
  TempDir dir;
  const std::string nan = write_file(dir.file("nan.off"), "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n");
  testcmd::Output r = hcut("info '" + nan + "' --json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "hcut: error: " + nan + ": vertex 1 has a NaN coordinate\n");
  const std::string nm =
      write_file(dir.file("nm.off"), "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n");
  r = hcut("info '" + nm + "' --json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("hcut: error: " + nm + ": non-manifold edge at vertices 0-1 (3 faces"), std::string::npos)
      << r.err;
  std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  ply.append(20, '\0');
  const std::string trunc = write_file(dir.file("t.ply"), ply);
  r = hcut("info '" + trunc + "' --json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("hcut: error: " + trunc + ": truncated"), std::string::npos) << r.err;
  r = hcut("info '" + dir.file("missing.off") + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(dir.file("missing.off")), std::string::npos);
}

TEST(Cli, WarningsGoToStderr) {
  TempDir dir;
  const std::string path = write_file(dir.file("u.off"), "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n5 5 5\n3 0 1 2\n");
  const testcmd::Output r = hcut("info '" + path + "' --json");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out,
            "{\"vertices\":4,\"edges\":3,\"faces\":1,\"components\":1,\"boundary_loops\":1,\"euler\":2,\"genus\":0}\n");
  EXPECT_EQ(r.err, "hcut: warning: " + path + ": 1 vertices are used by no face (first: vertex 3)\n");
}

TEST(Cli, BadUsageExitsTwo) {
  for (const std::string args :
       {"info", "info a.off b.off", "info x.off --bogus", "generate torus", "generate nothing --out x.off",
        "generate genus --genus x --out x.off", "generate genus --out x.txt", "generate genus --genus 99 --out x.off",
        "generate torus --genus 2 --out x.off"}) {
    const testcmd::Output r = hcut(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(r.err.rfind("hcut: error: ", 0), 0u) << args << ": " << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists("x.off"));
}

TEST(Cli, HelpExitsZero) {
  for (const std::string args : {"info --help", "generate --help"}) {
    const testcmd::Output r = hcut(args);
    EXPECT_EQ(r.exit_code, 0) << args;
    EXPECT_NE(r.out.find("usage: hcut"), std::string::npos) << args;
  }
}

TEST(Cli, GenerateWritesTheGenusAsked) {
  TempDir dir;
  for (int g : {0, 1, 3}) {
    const std::string out = dir.file(std::string("g").append(std::to_string(g)).append(".obj"));
    testcmd::Output r =
        hcut("generate genus --genus " + std::to_string(g) + " --resolution 7 --out '" + out + "' --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("\"genus\":" + std::to_string(g)), std::string::npos) << r.out;
    r = hcut("info '" + out + "' --json");
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.out.find("\"boundary_loops\":0,\"euler\":" + std::to_string(2 - 2 * g) +
                         ",\"genus\":" + std::to_string(g) + "}"),
              std::string::npos)
        << r.out;
  }
  for (const std::string shape : {"torus", "sliver-torus", "grid", "cylinder", "cone", "cube", "double-torus"}) {
    const std::string out = dir.file(shape + ".off");
    const testcmd::Output r = hcut("generate " + shape + " --resolution 6 --out '" + out + "'");
    EXPECT_EQ(r.exit_code, 0) << shape << ": " << r.err;
    EXPECT_EQ(hcut("info '" + out + "' --json").exit_code, 0) << shape;
  }
  const testcmd::Output r = hcut("generate torus --out '" + dir.file("no/dir/t.off") + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(dir.file("no/dir/t.off")), std::string::npos);
}

}  // namespace
}  // namespace hcut::test
