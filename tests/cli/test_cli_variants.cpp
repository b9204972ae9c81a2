// The opt-in variants of issue 16 end to end: cut augmentation, the optimized boundary, the
// automatic source, geometry images and the variants study, checked against independent
// re-reads of the files hcut writes.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <map>
#include <set>
#include <vector>
#include <string>

#include "cli/independent_check.h"
#include "support/mini_json.h"
#include "support/printed_cut.h"
#include "support/run_command.h"
#include "support/shared_models.h"

namespace {

const std::string kHcut = std::string(HCUT_BINARY_DIR) + "/hcut";
const std::string kModels = hcut::test_support::shared_models_dir().string();
const std::string kEight = kModels + "/eight.off";

bool have_models() { return std::filesystem::exists(kEight); }

#define REQUIRE_MODELS() \
  if (!have_models()) GTEST_SKIP() << "shared models not found at " << kModels

testjson::Value run_json(const std::string& args) {
  const auto o = testcmd::run(kHcut + " " + args);
  EXPECT_EQ(o.exit_code, 0) << args << "\n" << o.err;
  return testjson::parse(o.out);
}

// Boundary corners of the OBJ's UV faces: the vt on a UV edge used by one face only.
std::set<int> uv_boundary(const indep::ObjUV& o) {
  std::map<std::pair<int, int>, int> count;
  for (const auto& t : o.ft)
    for (int k = 0; k < 3; ++k) ++count[{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}];
  std::set<int> out;
  for (const auto& [e, c] : count)
    if (c == 1) out.insert(e.first), out.insert(e.second);
  return out;
}

TEST(CliVariants, AugmentedCutWithOptimizedBoundaryIsAFlipFreeSquareWhoseL2AnIndependentReReadConfirms) {
  REQUIRE_MODELS();
  const std::string obj = testing::TempDir() + "/hcut-e-augment.obj";
  std::remove(obj.c_str());
  const auto j = run_json("cut " + kEight +
                          " --source 0 --method crossing --param square --augment --boundary "
                          "optimized --out " +
                          obj + " --json");
  EXPECT_EQ(j["disk"]["euler"].integer(), 1);
  EXPECT_EQ(j["disk"]["boundary_loops"].integer(), 1);
  EXPECT_EQ(j["boundary"].str, "optimized");
  EXPECT_EQ(j["stretch"]["flipped"].integer(), 0);
  EXPECT_TRUE(j["stretch"]["boundary_optimized"].b);
  const double l2 = j["stretch"]["l2"].number();
  // augment: steps paths kept, each lowering L2, the last one's L2 is the map's; the tries
  // include the kept ones and the ones that did not lower it
  const auto& a = j["augment"];
  const int steps = a["steps"].integer();
  const auto& per_step = a["l2_per_step"].arr;
  ASSERT_EQ(per_step.size(), static_cast<std::size_t>(steps + 1));
  for (int s = 1; s <= steps; ++s) EXPECT_LT(per_step[s].number(), per_step[s - 1].number());
  EXPECT_GE(a["tries"].integer(), steps);
  // each step is measured on the requested map (the optimized one with its descent cut short, the
  // kept cut then mapped in full: at most the last step's L2; the arc one: the reported map)
  EXPECT_EQ(a["measured_with"].str, "optimized");
  EXPECT_LE(l2, per_step.back().number());
  const auto arc = run_json("cut " + kEight + " --source 0 --method crossing --param square --augment --json");
  EXPECT_EQ(arc["augment"]["measured_with"].str, "arc");
  const auto& arc_steps = arc["augment"]["l2_per_step"].arr;
  EXPECT_EQ(arc_steps.back().number(), arc["stretch"]["l2"].number());
  EXPECT_GT(steps, 0) << "eight's crossing cut from v_s = 0 gains from augmentation";
  EXPECT_LT(l2, arc["stretch"]["l2"].number()) << "the optimized boundary lowers the augmented cut's L2";
  EXPECT_GE(j["cut_length"].number(), a["cut_length_before"].number());

  // the independent re-read gives the same L2, no flips
  indep::ObjUV uv;
  ASSERT_TRUE(indep::read_obj_uv(obj, uv));
  const auto s = indep::stretch_of(uv);
  EXPECT_EQ(s.flipped, 0);
  EXPECT_NEAR(s.l2, l2, 1e-9 * l2);
  // the disk along the printed cut is a disk
  indep::Tri mesh;
  ASSERT_TRUE(indep::read_off(kEight, mesh));
  const auto open = indep::open_along(mesh, hcut::test_support::printed_cut_edges(j));
  EXPECT_EQ(open.euler, 1);
  EXPECT_EQ(open.boundary_loops, 1);
  // a true square: every boundary UV is on a side, or outside the square on a lifted arc
  // (dividing edges, reported as bulged_chords); the four corners are exact
  int on_side = 0, corners = 0;
  for (int t : uv_boundary(uv)) {
    const double x = uv.vt[t][0], y = uv.vt[t][1];
    const bool side = x == 0 || x == 1 || y == 0 || y == 1;
    const bool outside = x < 0 || x > 1 || y < 0 || y > 1;
    EXPECT_TRUE(side || outside) << "boundary vt " << t << " at (" << x << ", " << y << ") inside the square";
    on_side += side;
    corners += (x == 0 || x == 1) && (y == 0 || y == 1);
  }
  EXPECT_EQ(corners, 4);
  EXPECT_GT(on_side, 20);
}

TEST(CliVariants, DefaultsStayThePapersSetting) {
  REQUIRE_MODELS();
  const auto plain = run_json("cut " + kEight + " --source 0 --method crossing --param square --json");
  const auto arc = run_json("cut " + kEight + " --source 0 --method crossing --param square --boundary arc --json");
  const auto opt =
      run_json("cut " + kEight + " --source 0 --method crossing --param square --boundary optimized --json");
  EXPECT_FALSE(plain.has("augment"));
  EXPECT_FALSE(plain.has("source_search"));
  EXPECT_EQ(plain["boundary"].str, "arc");
  EXPECT_EQ(plain["stretch"]["l2"].number(), arc["stretch"]["l2"].number());
  // the optimized boundary's descent starts from the reweighted map on straight sides and only
  // lowers it
  const auto& h = opt["stretch"]["l2_history"].arr;
  double best_step_one = h[0].number();
  for (std::size_t i = 0; i + 1 < h.size(); ++i) best_step_one = std::min(best_step_one, h[i].number());
  EXPECT_LE(opt["stretch"]["l2"].number(), best_step_one);
  EXPECT_LT(opt["stretch"]["l2"].number(), plain["stretch"]["l2"].number());
}

TEST(CliVariants, AutomaticSourceReportsEveryCandidateAndUsesTheBest) {
  REQUIRE_MODELS();
  for (const char* method : {"crossing", "gu2002"}) {
    const auto j = run_json("cut " + kEight + " --source auto:4 --method " + method + " --param square --json");
    const auto& table = j["source_search"].arr;
    ASSERT_EQ(table.size(), 4u);
    EXPECT_EQ(table[0]["source"].integer(), 0);  // farthest-point sampling starts at the first vertex
    std::set<int> sources;
    double best = 1e300;
    int best_source = -1;
    for (const auto& c : table) {
      sources.insert(c["source"].integer());
      const double l2 = c[std::string("l2_") + method].number();
      EXPECT_TRUE(c.has("l2_gu2002") && c.has("l2_crossing"));
      if (l2 < best) best = l2, best_source = c["source"].integer();
    }
    EXPECT_EQ(sources.size(), 4u) << "distinct candidates";
    EXPECT_EQ(j["source"].integer(), best_source) << method;
    EXPECT_EQ(j["stretch"]["l2"].number(), best) << "the chosen case is rerun, bit for bit";
    // the same table whatever the number of jobs
    const auto k =
        run_json("cut " + kEight + " --source auto:4 --jobs 2 --method " + method + " --param square --json");
    for (std::size_t c = 0; c < table.size(); ++c)
      EXPECT_EQ(k["source_search"][c]["l2_crossing"].number(), table[c]["l2_crossing"].number());
  }
}

// Decodes a PNG written by hcut gim (one IDAT, filter 0): width, height, bit depth and samples.
struct Png {
  int width = 0, height = 0, depth = 0, colour = -1;
  std::vector<uint16_t> samples;
};

uint32_t be32(const std::string& s, std::size_t at) {
  return (uint32_t(uint8_t(s[at])) << 24) | (uint32_t(uint8_t(s[at + 1])) << 16) | (uint32_t(uint8_t(s[at + 2])) << 8) |
         uint32_t(uint8_t(s[at + 3]));
}

bool read_png(const std::string& path, Png& png) {
  const std::string s = testcmd::slurp(path);
  if (s.size() < 8 || s.compare(0, 8, std::string("\x89PNG\r\n\x1a\n", 8)) != 0) return false;
  std::string idat;
  for (std::size_t at = 8; at + 12 <= s.size();) {
    const uint32_t len = be32(s, at);
    const std::string type = s.substr(at + 4, 4), data = s.substr(at + 8, len);
    const uint32_t crc = be32(s, at + 8 + len);
    const std::string body = s.substr(at + 4, 4 + len);
    if (crc != crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()))) return false;
    if (type == "IHDR") {
      png.width = static_cast<int>(be32(data, 0)), png.height = static_cast<int>(be32(data, 4));
      png.depth = uint8_t(data[8]), png.colour = uint8_t(data[9]);
    }
    if (type == "IDAT") idat += data;
    at += 12 + len;
  }
  const std::size_t row = 1 + 6 * static_cast<std::size_t>(png.width);
  std::string raw(row * png.height, '\0');
  uLongf raw_size = raw.size();
  if (uncompress(reinterpret_cast<Bytef*>(raw.data()), &raw_size, reinterpret_cast<const Bytef*>(idat.data()),
                 idat.size()) != Z_OK ||
      raw_size != raw.size())
    return false;
  for (int y = 0; y < png.height; ++y) {
    if (raw[y * row] != 0) return false;
    for (int x = 0; x < 3 * png.width; ++x)
      png.samples.push_back(
          static_cast<uint16_t>((uint8_t(raw[y * row + 1 + 2 * x]) << 8) | uint8_t(raw[y * row + 2 + 2 * x])));
  }
  return true;
}

// Issue 16's target with gim's defaults: the geometry image at N = 257 of every shared model of
// genus >= 1 (v_s = 0, both methods) is one closed surface of the input's genus within 1% of the
// bounding-box diagonal (two-sided Hausdorff distance). Under the sanitizers (several times slower)
// two of the models, which still run every code path.
TEST(CliVariants, GeometryImagesOfTheSharedModelsAreWithinOnePercent) {
  REQUIRE_MODELS();
  const std::string obj = testing::TempDir() + "/hcut-gim-hausdorff.obj";
  std::vector<const char*> models = {"knot", "rotor", "eight", "helmet", "anchor", "double-torus-example", "mpi", "3torus"};
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  models = {"knot", "eight"};
#endif
  for (const char* model : models)
    for (const char* method : {"gu2002", "crossing"}) {
      const std::string what = std::string(model) + " " + method;
      const auto j = run_json("gim " + kModels + "/" + model + ".off --source 0 --method " + method +
                              " --size 257 --out " + obj + " --json");
      EXPECT_LE(j["hausdorff"]["fraction_of_diagonal"].number(), 0.01) << what;
      EXPECT_LE(j["hausdorff"]["remesh_to_input"].number(), j["hausdorff"]["distance"].number()) << what;
      EXPECT_LE(j["hausdorff"]["input_to_remesh"].number(), j["hausdorff"]["distance"].number()) << what;
      EXPECT_EQ(j["remesh"]["genus"].integer(), j["input_genus"].integer()) << what;
      EXPECT_EQ(j["remesh"]["boundary_loops"].integer(), 0) << what;
      EXPECT_EQ(j["remesh"]["components"].integer(), 1) << what;
      EXPECT_TRUE(j["mated_boundary"]["mated"].b) << what;
    }
  std::remove(obj.c_str());
}

// The same at the study's other sources, v_s = V/3 and 2V/3 (V from ../shared/models/README.md):
// every remesh is one closed surface of the input's genus and within 1% of the diagonal; the
// five cases that were above it before (docs/performance.md, issue 16, sixth pass) are held to
// just above where they are now, so that they cannot get worse unseen.
TEST(CliVariants, GeometryImagesAtTheOtherSourcesAreClosedAndWithinOnePercent) {
  REQUIRE_MODELS();
  const std::string obj = testing::TempDir() + "/hcut-gim-sources.obj";
  struct Model {
    const char* name;
    int vertices;
  };
  std::vector<Model> models = {{"knot", 2080},  {"rotor", 600},
                               {"eight", 315},  {"helmet", 496},
                               {"anchor", 519}, {"double-torus-example", 231},
                               {"mpi", 90},     {"3torus", 19}};
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  models = {{"eight", 315}, {"3torus", 19}};
#endif
  // (model, source, method) that were above 1% before the chords were split (issue 16, sixth
  // pass), each held to a bound just above its figure since; every other case to 1%.
  const std::map<std::string, double> tight_cases = {{"helmet 165 gu2002", 0.005},
                                                     {"anchor 173 gu2002", 0.006},
                                                     {"anchor 173 crossing", 0.008},
                                                     {"double-torus-example 154 gu2002", 0.003},
                                                     {"3torus 6 crossing", 0.004}};
  for (const Model& model : models)
    for (const int source : {model.vertices / 3, 2 * model.vertices / 3})
      for (const char* method : {"gu2002", "crossing"}) {
        const std::string what = std::string(model.name) + " " + std::to_string(source) + " " + method;
        const auto j = run_json("gim " + kModels + "/" + model.name + ".off --source " + std::to_string(source) +
                                " --method " + method + " --size 257 --out " + obj + " --json");
        const double fraction = j["hausdorff"]["fraction_of_diagonal"].number();
        const auto tight = tight_cases.find(what);
        EXPECT_LE(fraction, tight == tight_cases.end() ? 0.01 : tight->second) << what;
        EXPECT_EQ(j["remesh"]["genus"].integer(), j["input_genus"].integer()) << what;
        EXPECT_EQ(j["remesh"]["boundary_loops"].integer(), 0) << what;
        EXPECT_EQ(j["remesh"]["components"].integer(), 1) << what;
        // the kept candidate is the closest of those listed
        const auto& candidates = j["candidates"];
        const auto& kept = candidates[static_cast<std::size_t>(j["kept"].integer())];
        EXPECT_DOUBLE_EQ(kept["fraction_of_diagonal"].number(), fraction) << what;
      }
  std::remove(obj.c_str());
}

TEST(CliVariants, GeometryImageIsA16BitPngAndAClosedRemeshOfTheInputsGenus) {
  REQUIRE_MODELS();
  const std::string dir = testing::TempDir();
  const std::string png = dir + "/hcut-e.png", side = dir + "/hcut-e.json", obj = dir + "/hcut-e.obj";
  for (const auto& f : {png, side, obj}) std::remove(f.c_str());
  const auto a = run_json("gim " + kEight + " --source 0 --method crossing --size 257 --out " + png + " --json");
  Png image;
  ASSERT_TRUE(read_png(png, image));
  EXPECT_EQ(image.width, 257);
  EXPECT_EQ(image.height, 257);
  EXPECT_EQ(image.depth, 16);
  EXPECT_EQ(image.colour, 2);
  // positions normalized to the box: each channel spans 0..65535
  for (int c = 0; c < 3; ++c) {
    uint16_t lo = 65535, hi = 0;
    for (std::size_t i = c; i < image.samples.size(); i += 3)
      lo = std::min(lo, image.samples[i]), hi = std::max(hi, image.samples[i]);
    EXPECT_EQ(lo, 0);
    EXPECT_EQ(hi, 65535);
  }
  const auto box = testjson::parse(testcmd::slurp(side));
  EXPECT_EQ(box["size"].integer(), 257);
  EXPECT_LT(box["box_min"][0].number(), box["box_max"][0].number());
  indep::Tri mesh;
  ASSERT_TRUE(indep::read_off(kEight, mesh));

  const auto b = run_json("gim " + kEight + " --source 0 --method crossing --size 257 --out " + obj + " --json");
  EXPECT_EQ(b["remesh"]["genus"].integer(), 2);
  EXPECT_LT(b["hausdorff"]["fraction_of_diagonal"].number(), 0.01);
  // independent re-read: a closed, connected, consistently oriented surface of genus 2
  std::vector<std::array<double, 3>> v;
  std::vector<std::array<int, 3>> f;
  {
    std::ifstream in(obj);
    std::string tag;
    while (in >> tag) {
      if (tag == "v") {
        std::array<double, 3> p{};
        in >> p[0] >> p[1] >> p[2];
        v.push_back(p);
      } else if (tag == "f") {
        std::array<int, 3> t{};
        in >> t[0] >> t[1] >> t[2];
        for (int& x : t) --x;
        f.push_back(t);
      } else {
        std::getline(in, tag);
      }
    }
  }
  EXPECT_EQ(static_cast<int>(v.size()), b["remesh"]["vertices"].integer());
  std::map<std::pair<int, int>, int> directed;
  indep::UnionFind comp(static_cast<int>(v.size()));
  for (const auto& t : f)
    for (int k = 0; k < 3; ++k) {
      ++directed[{t[k], t[(k + 1) % 3]}];
      comp.unite(t[k], t[(k + 1) % 3]);
    }
  int edges = 0;
  for (const auto& [e, c] : directed) {
    EXPECT_EQ(c, 1) << "edge used twice in one direction";
    EXPECT_EQ(directed.count({e.second, e.first}), 1u) << "open edge " << e.first << "-" << e.second;
    if (e.first < e.second) ++edges;
  }
  std::set<int> roots;
  for (int i = 0; i < static_cast<int>(v.size()); ++i) roots.insert(comp.find(i));
  EXPECT_EQ(roots.size(), 1u);
  EXPECT_EQ(static_cast<int>(v.size()) - edges + static_cast<int>(f.size()), 2 - 2 * 2);
  // the PNG holds the same samples as the remesh: its interior samples come first, row by row
  const int N = 257;
  for (int j = 1; j < N - 1; j += 17)
    for (int i = 1; i < N - 1; i += 13) {
      const auto& p = v[static_cast<std::size_t>(j - 1) * (N - 2) + (i - 1)];
      for (int c = 0; c < 3; ++c) {
        const double lo = box["box_min"][c].number(), hi = box["box_max"][c].number();
        const double decoded =
            lo + (hi - lo) * image.samples[(static_cast<std::size_t>(N - 1 - j) * N + i) * 3 + c] / 65535.0;
        EXPECT_NEAR(decoded, p[c], (hi - lo) / 65535.0) << i << " " << j;
      }
    }
  // the samples lie on the input: inside its bounding box
  std::array<double, 3> lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const auto& p : mesh.v)
    for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], p[c]), hi[c] = std::max(hi[c], p[c]);
  for (const auto& p : v)
    for (int c = 0; c < 3; ++c) {
      EXPECT_GE(p[c], lo[c] - 1e-12);
      EXPECT_LE(p[c], hi[c] + 1e-12);
    }
}

TEST(CliVariants, BadUsageExitsTwoWithAClearMessageAndNoFile) {
  REQUIRE_MODELS();
  const std::string dir = testing::TempDir();
  struct Case {
    std::string args, out, says;
  };
  const Case cases[] = {
      {"gim " + kEight + " --source 0 --method crossing --size 100 --out ", dir + "/hcut-bad.png", "2^k + 1"},
      {"gim " + kEight + " --source 0 --method crossing --size 100 --out ", dir + "/hcut-bad.obj", "2^k + 1"},
      {"gim " + kEight + " --source 0 --method crossing --size 2049 --out ", dir + "/hcut-bad2.png", "2^k + 1"},
      {"gim " + kEight + " --source 0 --method crossing --size 257 --out ", dir + "/hcut-bad.txt", ".png or .obj"},
      {"gim " + kEight + " --source 0 --method crossing --size 257 --augment --no-augment --out ",
       dir + "/hcut-bad7.obj", "exclude each other"},
      {"gim " + kEight + " --source 0 --method crossing --size 257 --mates maybe --out ", dir + "/hcut-bad8.obj",
       "--mates must be equal or free"},
      {"cut " + kEight + " --source auto:0 --method crossing --param square --out ", dir + "/hcut-bad3.obj", "auto:K"},
      {"cut " + kEight + " --source 0 --method crossing --augment --out ", dir + "/hcut-bad4.obj", "--augment needs"},
      {"cut " + kEight + " --source 0 --method crossing --param none --augment --out ", dir + "/hcut-bad5.obj",
       "--augment needs"},
      {"cut " + kEight + " --source 0 --method crossing --param square --boundary curved --out ",
       dir + "/hcut-bad6.obj", "--boundary"},
  };
  for (const Case& c : cases) {
    std::remove(c.out.c_str());
    const auto o = testcmd::run(kHcut + " " + c.args + c.out + " --json");
    EXPECT_EQ(o.exit_code, 2) << c.args;
    EXPECT_NE(o.err.find("hcut: error:"), std::string::npos) << o.err;
    EXPECT_NE(o.err.find(c.says), std::string::npos) << o.err;
    EXPECT_FALSE(std::filesystem::exists(c.out)) << c.out;
    EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(c.out).replace_extension(".json"))) << c.out;
  }
}

TEST(CliVariants, BenchVariantsHasEachMethodWithEachVariantAndThePapersRowsUnchanged) {
  REQUIRE_MODELS();
  const auto o = testcmd::run(kHcut + " bench " + kEight + " --sources 0 --variants --csv");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  std::map<std::string, double> l2;  // "method variant" -> square L2
  std::istringstream in(o.out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("case,model,source,genus,method,variant", 0), 0u) << line;
  while (std::getline(in, line)) {
    std::vector<std::string> cell;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cell.push_back(c);
    ASSERT_GE(cell.size(), 9u) << line;
    l2[cell[4] + " " + cell[5]] = std::stod(cell[8]);
  }
  EXPECT_EQ(l2.size(), 8u);
  for (const char* m : {"gu2002", "crossing"}) {
    const auto j = run_json(std::string("cut ") + kEight + " --source 0 --method " + m + " --param square --json");
    EXPECT_NEAR(l2[std::string(m) + " arc"], j["stretch"]["l2"].number(), 1e-8) << m;
    const auto k = run_json(std::string("cut ") + kEight + " --source 0 --method " + m +
                            " --param square --augment --boundary optimized --json");
    EXPECT_NEAR(l2[std::string(m) + " augment+optimized"], k["stretch"]["l2"].number(), 1e-8) << m;
    EXPECT_LT(l2[std::string(m) + " optimized"], l2[std::string(m) + " arc"]) << m;
  }
}

}  // namespace
