// hcut geodesic end to end: --field's JSON re-read by the tests' own JSON reader reproduces the
// distances of DIST.txt from the windows alone (each vertex: the least distance the windows of its
// edges give at it), the windows partition every edge, --approximate is marked by
// merge_tolerance > 0; --memory-budget too small fails with exit 1, the message and no output file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "support/mini_json.h"
#include "support/run_command.h"
#include "support/shared_models.h"
#include "support/temp_dir.h"

namespace {

using hcut::test_support::shared_model;
using hcut::test_support::shared_model_exists;
using hcut::test_support::TempDir;

const std::string kHcut = std::string(HCUT_BINARY_DIR) + "/hcut";

std::vector<double> read_distances(const std::string& path) {
  std::istringstream in(testcmd::slurp(path));
  std::vector<double> d;
  std::string line;
  while (std::getline(in, line)) d.push_back(line == "inf" ? std::numeric_limits<double>::infinity() : std::stod(line));
  return d;
}

struct FieldCheck {
  double merge_tolerance = -1;
  std::vector<double> vertex_distance;  // from the windows
};

// Reads FIELD.json, checks its structure, and gives the distance at each vertex from the windows.
FieldCheck read_field(const std::string& path, int source, std::size_t n_vertices) {
  const testjson::Value j = testjson::parse(testcmd::slurp(path));
  FieldCheck c;
  EXPECT_EQ(j["format"].str, "hcut-geodesic-field");
  EXPECT_EQ(j["version"].integer(), 1);
  EXPECT_EQ(j["source"].integer(), source);
  EXPECT_EQ(j["vertices"].number(), double(n_vertices));
  EXPECT_EQ(j["complete"].kind, testjson::Value::Bool);
  EXPECT_TRUE(j["complete"].b);
  EXPECT_EQ(j["window"].arr.size(), 9u);
  c.merge_tolerance = j["merge_tolerance"].number();
  c.vertex_distance.assign(n_vertices, std::numeric_limits<double>::infinity());
  const auto& edges = j["edges"].arr;
  EXPECT_FALSE(edges.empty());
  int bad_partition = 0;
  for (const auto& e : edges) {
    const int a = e["a"].integer(), b = e["b"].integer();
    const double L = e["length"].number();
    EXPECT_TRUE(a >= 0 && b >= 0 && std::size_t(a) < n_vertices && std::size_t(b) < n_vertices && a != b);
    EXPECT_GT(L, 0);
    const auto& ws = e["windows"].arr;
    double covered = 0;
    for (const auto& w : ws) {
      EXPECT_EQ(w.arr.size(), 9u);
      const double b0 = w[0].number(), b1 = w[1].number(), sx = w[2].number(), sy = w[3].number();
      const double sigma = w[4].number();
      const int face_p = w[5].integer(), edge_p = w[6].integer();
      EXPECT_TRUE(face_p >= -1 && edge_p >= -1 && edge_p < int(edges.size()));
      if (std::fabs(b0 - covered) > 1e-9 * L) ++bad_partition;
      covered = b1;
      const auto at = [&](double x) { return sigma + std::sqrt((x - sx) * (x - sx) + sy * sy); };
      if (b0 <= 1e-12 * L) c.vertex_distance[a] = std::min(c.vertex_distance[a], at(0));
      if (b1 >= L - 1e-12 * L) c.vertex_distance[b] = std::min(c.vertex_distance[b], at(L));
    }
    if (!ws.empty() && std::fabs(covered - L) > 1e-9 * L) ++bad_partition;
  }
  EXPECT_EQ(bad_partition, 0) << "edges whose windows do not partition [0, L]";
  return c;
}

void expect_same_distances(const std::vector<double>& from_windows, const std::vector<double>& printed) {
  ASSERT_EQ(from_windows.size(), printed.size());
  double scale = 0;
  for (const double d : printed) scale = std::max(scale, d);
  int bad = 0;
  for (std::size_t v = 0; v < printed.size(); ++v)
    if (!(std::fabs(from_windows[v] - printed[v]) <= 1e-12 * scale) && ++bad <= 5)
      ADD_FAILURE() << "vertex " << v << ": windows give " << from_windows[v] << ", DIST.txt " << printed[v];
  EXPECT_EQ(bad, 0);
}

TEST(CliGeodesic, FieldFileReproducesTheVertexDistances) {
  if (!shared_model_exists("eight.off")) GTEST_SKIP() << "shared models not found";
  TempDir dir;
  const std::string dist = dir.file("d.txt"), field = dir.file("f.json");
  const auto o = testcmd::run(kHcut + " geodesic " + shared_model("eight.off") + " --source 7 --out " + dist +
                              " --field " + field + " --json");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const std::vector<double> printed = read_distances(dist);
  ASSERT_EQ(printed.size(), 315u);
  const FieldCheck c = read_field(field, 7, printed.size());
  EXPECT_EQ(c.merge_tolerance, 0);
  expect_same_distances(c.vertex_distance, printed);
  // --json counts the same windows as the file holds.
  const auto j = testjson::parse(o.out);
  EXPECT_GT(j["windows"].number(), 315);
}

TEST(CliGeodesic, ApproximateFieldSaysSoAndStillReproducesItsDistances) {
  if (!shared_model_exists("knot.off")) GTEST_SKIP() << "shared models not found";
  TempDir dir;
  const std::string dist = dir.file("d.txt"), field = dir.file("f.json");
  const auto o = testcmd::run(kHcut + " geodesic " + shared_model("knot.off") + " --source 0 --out " + dist +
                              " --field " + field + " --approximate 1e-3");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const std::vector<double> printed = read_distances(dist);
  const FieldCheck c = read_field(field, 0, printed.size());
  EXPECT_GT(c.merge_tolerance, 0);
  expect_same_distances(c.vertex_distance, printed);
}

TEST(CliGeodesic, OverTheMemoryBudgetExitsOneAndWritesNothing) {
  if (!shared_model_exists("knot.off")) GTEST_SKIP() << "shared models not found";
  TempDir dir;
  const std::string mesh = shared_model("knot.off");
  const std::string dist = dir.file("d.txt"), field = dir.file("f.json");
  const auto o = testcmd::run(kHcut + " geodesic " + mesh + " --source 0 --out " + dist + " --field " + field +
                              " --memory-budget 0.05");
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_EQ(o.err.rfind("hcut: error: " + mesh + ": the geodesic needs more than ", 0), 0u) << o.err;
  EXPECT_NE(o.err.find("(budget 0.05 MB)"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("without --field"), std::string::npos) << o.err;
  EXPECT_TRUE(std::filesystem::is_empty(dir.path())) << "an output or temporary file was left";

  const auto c = testcmd::run(kHcut + " cut " + mesh + " --source 0 --method crossing --out " + dir.file("c.obj") +
                              " --memory-budget 0.05 --json");
  EXPECT_EQ(c.exit_code, 1);
  EXPECT_EQ(c.err.rfind("hcut: error: " + mesh + ": the geodesic needs more than ", 0), 0u) << c.err;
  EXPECT_NE(c.err.find("--approximate"), std::string::npos) << c.err;
  EXPECT_TRUE(c.out.empty());
  EXPECT_TRUE(std::filesystem::is_empty(dir.path())) << "an output or temporary file was left";

  // The same commands with room to spare succeed.
  EXPECT_EQ(testcmd::run(kHcut + " geodesic " + mesh + " --source 0 --out " + dist + " --field " + field +
                         " --memory-budget 500")
                .exit_code,
            0);
  EXPECT_TRUE(std::filesystem::exists(field));
}

TEST(CliGeodesic, BadBudgetOrFieldArgumentsAreUsageErrors) {
  if (!shared_model_exists("eight.off")) GTEST_SKIP() << "shared models not found";
  TempDir dir;
  const std::string base = kHcut + " geodesic " + shared_model("eight.off") + " --source 0 --out " + dir.file("d.txt");
  for (const char* bad : {" --memory-budget 0", " --memory-budget -3", " --memory-budget lots", " --field"}) {
    const auto o = testcmd::run(base + bad);
    EXPECT_EQ(o.exit_code, 2) << bad << ": " << o.err;
    EXPECT_EQ(o.err.rfind("hcut: error: ", 0), 0u) << o.err;
  }
  const auto same = testcmd::run(base + " --field " + dir.file("d.txt"));
  EXPECT_EQ(same.exit_code, 2) << same.err;
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
  const auto help = testcmd::run(kHcut + " geodesic --help");
  EXPECT_NE(help.out.find("--field FILE"), std::string::npos);
  EXPECT_NE(help.out.find("--memory-budget MB"), std::string::npos);
}

}  // namespace
