// The bad-input corpus (issue 8 part 3): files the test writes itself, each run through the CLI as a
// user would (`hcut cut FILE --source 0 --method crossing --param square --out OUT.obj --json`).
// Bad files must give exit 1, a message on stderr starting "hcut: error:" that names the file and
// the problem, no output file (and no temporary left behind), within a time limit. Valid but
// unusual files (tiny or huge coordinates, 100 components, zero-area triangles) must succeed with a
// disk that an independent opening along the printed cut confirms and a flip-free square map.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli/independent_check.h"
#include "independent_disk.h"
#include "mesh/mesh_io.h"
#include "mesh/shapes.h"
#include "support/binary_append.h"
#include "support/mini_json.h"
#include "support/printed_cut.h"
#include "support/run_command.h"

namespace fs = std::filesystem;

namespace {

const std::string kHcut = std::string(HCUT_BINARY_DIR) + "/hcut";
const std::string kViewer = std::string(HCUT_BINARY_DIR) + "/hcut-view";

// This process's own folder, emptied when first used and removed at exit. Process ids are reused
// (a CI run starts thousands of processes): a folder left by an earlier process with the same id
// held its out-0.obj, and "no output file on failure" failed for a case that wrote none.
struct WorkDir {
  fs::path path;
  WorkDir() : path(fs::temp_directory_path() / ("hcut-reliability-" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~WorkDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

const fs::path& work_dir() {
  static const WorkDir dir;
  return dir.path;
}

std::string write_file(const std::string& name, const std::string& bytes) {
  const fs::path p = work_dir() / name;
  std::ofstream out(p, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return p.string();
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

using hcut::test_support::put;

// ---- Writers for the formats (our own, so the corpus does not depend on the code under test) ----

struct Soup {
  std::vector<std::array<double, 3>> v;
  std::vector<std::vector<int>> f;
};

Soup soup_of(const hcut::Mesh& m, double scale = 1.0) {
  Soup s;
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    s.v.push_back({p[0] * scale, p[1] * scale, p[2] * scale});
  }
  for (auto f : m.faces()) {
    std::vector<int> c;
    for (auto v : m.fv_range(f)) c.push_back(v.idx());
    s.f.push_back(c);
  }
  return s;
}

std::string num(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string off_text(const Soup& s) {
  std::string t = "OFF\n" + std::to_string(s.v.size()) + " " + std::to_string(s.f.size()) + " 0\n";
  for (const auto& p : s.v) t += num(p[0]) + " " + num(p[1]) + " " + num(p[2]) + "\n";
  for (const auto& f : s.f) {
    t += std::to_string(f.size());
    for (int i : f) {
      t += ' ';  // not " " + to_string(i): GCC 12 warns (-Wrestrict, a false positive) on that
      t += std::to_string(i);
    }
    t += "\n";
  }
  return t;
}

std::string ply_binary(const Soup& s, bool big = false) {
  std::string t = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\nelement vertex " + std::to_string(s.v.size()) +
                  "\nproperty float x\nproperty float y\nproperty float z\nelement face " + std::to_string(s.f.size()) +
                  "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& p : s.v)
    for (double x : p) put<float>(t, static_cast<float>(x), big);
  for (const auto& f : s.f) {
    put<uint8_t>(t, static_cast<uint8_t>(f.size()));
    for (int i : f) put<int32_t>(t, i, big);
  }
  return t;
}

std::string ply_ascii(const Soup& s, bool dbl = false) {
  const std::string type = dbl ? "double" : "float";
  std::string t = "ply\nformat ascii 1.0\nelement vertex " + std::to_string(s.v.size()) + "\nproperty " + type +
                  " x\nproperty " + type + " y\nproperty " + type + " z\nelement face " + std::to_string(s.f.size()) +
                  "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& p : s.v) t += num(p[0]) + " " + num(p[1]) + " " + num(p[2]) + "\n";
  for (const auto& f : s.f) {
    t += std::to_string(f.size());
    for (int i : f) {
      t += ' ';  // not " " + to_string(i): GCC 12 warns (-Wrestrict, a false positive) on that
      t += std::to_string(i);
    }
    t += "\n";
  }
  return t;
}

std::string stl_ascii(const Soup& s) {
  std::string t = "solid corpus\n";
  for (const auto& f : s.f) {
    t += "facet normal 0 0 0\nouter loop\n";
    for (int i : f) t += "vertex " + num(s.v[i][0]) + " " + num(s.v[i][1]) + " " + num(s.v[i][2]) + "\n";
    t += "endloop\nendfacet\n";
  }
  return t + "endsolid corpus\n";
}

std::string stl_binary(const Soup& s, uint32_t declared) {
  std::string t(80, ' ');
  put<uint32_t>(t, declared);
  for (const auto& f : s.f) {
    for (int k = 0; k < 3; ++k) put<float>(t, 0.f);
    for (int i : f)
      for (double x : s.v[i]) put<float>(t, static_cast<float>(x));
    put<uint16_t>(t, 0);
  }
  return t;
}

std::string obj_text(const Soup& s) {
  std::string t;
  for (const auto& p : s.v) t += "v " + num(p[0]) + " " + num(p[1]) + " " + num(p[2]) + "\n";
  for (const auto& f : s.f) {
    t += "f";
    for (int i : f) {
      t += ' ';
      t += std::to_string(i + 1);
    }
    t += "\n";
  }
  return t;
}

Soup torus_soup(double scale = 1.0) { return soup_of(hcut::make_torus({12, 8, 1.0, 0.4}), scale); }

std::string garbage(size_t n, uint32_t seed) {
  std::string s(n, '\0');
  for (char& c : s) {
    seed = seed * 1664525u + 1013904223u;
    c = static_cast<char>(seed >> 24);
  }
  return s;
}

// ---- Running the CLI ----

struct CutRun {
  testcmd::Output out;
  std::string out_path;
  double seconds = 0;
};

CutRun run_cut(const std::string& file, const std::string& extra = "") {
  static int counter = 0;
  CutRun r;
  r.out_path = (work_dir() / ("out-" + std::to_string(counter++) + ".obj")).string();
  const auto t0 = std::chrono::steady_clock::now();
  // `timeout` turns a hang into exit 124, which no case accepts.
  r.out = testcmd::run("timeout 120 " + kHcut + " cut '" + file +
                       "' --source 0 --method crossing --param square --out '" + r.out_path + "' --json" + extra);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

// The line of stderr that starts with "hcut: error:" ("" when there is none).
std::string error_line(const std::string& err) {
  std::stringstream ss(err);
  std::string line;
  while (std::getline(ss, line))
    if (line.rfind("hcut: error:", 0) == 0) return line;
  return "";
}

bool leftover_temporaries() {
  for (const auto& e : fs::directory_iterator(work_dir()))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) return true;
  return false;
}

struct BadCase {
  std::string name;  // file name (its extension picks the reader)
  std::string bytes;
  std::vector<std::string> expect;  // each must appear in the message (case-insensitive), any of '|'-separated
};

void expect_refused(const BadCase& c) {
  const std::string path = write_file(c.name, c.bytes);
  const CutRun r = run_cut(path);
  SCOPED_TRACE(c.name + ": " + r.out.err);
  EXPECT_EQ(r.out.exit_code, 1) << "stdout: " << r.out.out.substr(0, 300);
  // Warnings ("hcut: warning: ...") may come first; the error is one line starting "hcut: error:".
  const std::string msg = lower(error_line(r.out.err));
  EXPECT_FALSE(msg.empty()) << "a line must start with 'hcut: error:'";
  EXPECT_NE(msg.find(lower(path)), std::string::npos) << "the error must name the file";
  for (const auto& alternatives : c.expect) {
    bool found = false;
    std::stringstream ss(alternatives);
    std::string word;
    while (std::getline(ss, word, '|')) found = found || msg.find(lower(word)) != std::string::npos;
    EXPECT_TRUE(found) << "message should say '" << alternatives << "'";
  }
  EXPECT_TRUE(r.out.out.empty()) << "no JSON on failure";
  EXPECT_FALSE(fs::exists(r.out_path)) << "no output file on failure";
  EXPECT_FALSE(leftover_temporaries());
  EXPECT_LT(r.seconds, 30.0) << "a bad file must be refused quickly";
}

// ---- The corpus ----

std::vector<BadCase> corpus() {
  std::vector<BadCase> c;
  const Soup torus = torus_soup();
  const std::string off = off_text(torus), ply_b = ply_binary(torus), ply_a = ply_ascii(torus);
  const std::string stl_a = stl_ascii(torus), stl_b = stl_binary(torus, static_cast<uint32_t>(torus.f.size()));
  const std::string obj = obj_text(torus);

  // Empty and blank files, each format.
  for (const char* ext : {"off", "obj", "ply", "stl"}) {
    c.push_back({std::string("empty.") + ext, "", {"empty"}});
    c.push_back({std::string("blank.") + ext, " \n\t\r\n", {"empty"}});
  }
  // Binary garbage under each extension, and under an unknown one.
  for (const char* ext : {"off", "obj", "ply", "stl", "xyz"})
    c.push_back({std::string("garbage.") + ext, garbage(4096, 7), {}});
  c.push_back({"text.xyz", "hello world\n", {"unknown"}});
  // An OBJ with no geometry at all.
  c.push_back({"no_geometry.obj", "# nothing here\no object\n", {"no face|no vert|empty"}});
  // Truncated, each format.
  c.push_back({"truncated.off", off.substr(0, off.size() / 2), {"truncated"}});
  c.push_back({"truncated_header.off", "OFF\n", {"truncated"}});
  c.push_back({"truncated.ply", ply_b.substr(0, ply_b.size() - 7), {"truncated|malformed"}});
  c.push_back({"truncated_header.ply", ply_b.substr(0, 40), {"truncated|header"}});
  c.push_back({"truncated_ascii.ply", ply_a.substr(0, ply_a.size() / 2), {"truncated|malformed"}});
  c.push_back({"truncated_ascii.stl", stl_a.substr(0, stl_a.size() / 2), {"truncated"}});
  c.push_back({"truncated_binary.stl", stl_b.substr(0, stl_b.size() - 20), {"truncated|malformed"}});
  c.push_back({"truncated_binary_header.stl", stl_b.substr(0, 50), {"stl"}});
  {
    std::string t = obj.substr(0, obj.rfind("f "));  // ends inside the face list: "f 12 3"
    t += "f 1 2";
    c.push_back({"truncated.obj", t, {"face"}});
  }
  // Huge counts in the header, with almost nothing after: refused quickly, without allocating them.
  c.push_back({"huge_count.off", "OFF\n2000000000 1 0\n", {"truncated"}});
  c.push_back({"huge_count2.off", "OFF\n1999999999 1999999999 0\n0 0 0\n", {"truncated"}});
  c.push_back({"too_large_count.off", "OFF\n9999999999999 1 0\n", {"too large|truncated"}});
  c.push_back({"overflow_count.off", "OFF\n99999999999999999999999 1 0\n", {"integer|too large"}});
  c.push_back({"huge_corner_count.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n9223372036854775807 0 1 2\n", {"corner"}});
  c.push_back({"huge_count.ply",
               "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\nproperty float y\n"
               "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n" +
                   std::string(64, '\0'),
               {"truncated|malformed"}});
  c.push_back({"huge_count_ascii.ply",
               "ply\nformat ascii 1.0\nelement vertex 2000000000\nproperty float x\nproperty float y\n"
               "property float z\nelement face 2000000000\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n",
               {"truncated|malformed"}});
  {
    std::string t = stl_binary(torus, 0xFFFFFFFFu);
    c.push_back({"huge_count.stl", t, {"truncated|malformed"}});
  }
  // Negative and out-of-range indices.
  c.push_back({"negative_index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 -1 0 1\n", {"index", "range"}});
  c.push_back({"out_of_range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", {"index", "range"}});
  c.push_back({"zero_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", {"index"}});
  c.push_back({"out_of_range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", {"range"}});
  c.push_back({"negative_out_of_range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n", {"vertex -4"}});
  {
    Soup s = torus;
    s.f[5][1] = static_cast<int>(s.v.size()) + 10;
    c.push_back({"out_of_range.ply", ply_binary(s), {"index|range"}});
    s.f[5][1] = -7;
    c.push_back({"negative_index.ply", ply_ascii(s), {"index|range"}});
  }
  // NaN and Inf coordinates.
  {
    Soup s = torus;
    s.v[3][1] = std::numeric_limits<double>::quiet_NaN();
    c.push_back({"nan.ply", ply_binary(s), {"nan"}});
    c.push_back({"nan.stl", stl_binary(s, static_cast<uint32_t>(s.f.size())), {"nan"}});
    s.v[3][1] = std::numeric_limits<double>::infinity();
    c.push_back({"inf.ply", ply_binary(s, true), {"inf"}});
  }
  c.push_back({"nan.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", {"nan"}});
  c.push_back({"inf.obj", "v 0 0 0\nv 1 0 inf\nv 0 1 0\nf 1 2 3\n", {"inf"}});
  c.push_back({"overflow.off", "OFF\n3 1 0\n0 0 0\n1 1e999 0\n0 1 0\n3 0 1 2\n", {"inf|range|finite"}});
  // Finite but so large that lengths overflow (found by fuzz_pipeline: every mean-value weight of a
  // vertex read 0, and the parameterization failed its internal check).
  c.push_back({"huge_coordinate.off", "OFF\n3 1 0\n0 0 0\n1 0 -0.31e308\n0 1 0\n3 0 1 2\n", {"too large"}});
  c.push_back({"huge_coordinate.obj", "v 0 0 0\nv 1 0 0\nv 0 -2e61 0\nf 1 2 3\n", {"too large"}});
  // One face (a disk already, but too small for the square: 3 boundary vertices).
  c.push_back({"one_face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", {"boundary"}});
  // Only isolated vertices.
  c.push_back({"isolated.off", "OFF\n4 0 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n", {"face"}});
  c.push_back({"isolated.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", {"face"}});
  // The source is an unreferenced vertex of an otherwise fine mesh.
  {
    Soup s = torus;
    s.v.insert(s.v.begin(), {5.0, 5.0, 5.0});
    for (auto& f : s.f)
      for (int& i : f) ++i;
    c.push_back({"source_unreferenced.off", off_text(s), {"vertex 0|source"}});
  }
  // Non-manifold edge: three triangles on edge 0-1.
  const std::string fin = "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n";
  c.push_back({"nonmanifold_edge.off", fin, {"non-manifold edge"}});
  c.push_back({"nonmanifold_edge.obj",
               "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n",
               {"non-manifold edge"}});
  // Non-manifold (bowtie) vertex: two triangles sharing only vertex 0.
  c.push_back({"bowtie.off",
               "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n-1 0 0\n-1 -1 0\n3 0 1 2\n3 0 3 4\n",
               {"non-manifold vertex|bowtie"}});
  {
    // Two tetrahedra sharing one vertex (closed components meeting at a point).
    c.push_back({"double_tetra_vertex.off",
                 "OFF\n7 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n-1 0 0\n0 -1 0\n0 0 -1\n"
                 "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n3 0 4 5\n3 0 5 6\n3 0 6 4\n3 4 6 5\n",
                 {"non-manifold vertex|bowtie"}});
  }
  // Möbius strip: a band of 8 quads (triangulated) with a half twist.
  {
    const int n = 8;
    Soup s;
    for (int i = 0; i < n; ++i) {
      const double t = 2 * M_PI * i / n, w = 0.3;
      for (int side : {-1, 1}) {
        const double u = side * w * std::cos(t / 2);
        s.v.push_back({(1 + u) * std::cos(t), (1 + u) * std::sin(t), side * w * std::sin(t / 2)});
      }
    }
    for (int i = 0; i < n; ++i) {
      const int a = 2 * i, b = 2 * i + 1;
      int c2 = 2 * ((i + 1) % n), d = c2 + 1;
      if (i == n - 1) std::swap(c2, d);  // the half twist
      s.f.push_back({a, c2, b});
      s.f.push_back({b, c2, d});
    }
    c.push_back({"moebius.off", off_text(s), {"orientable"}});
    c.push_back({"moebius.ply", ply_ascii(s), {"orientable"}});
  }
  // Faces that repeat a vertex; duplicate faces (same and opposite orientation).
  c.push_back({"repeated_vertex.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1\n", {"repeat"}});
  {
    Soup s = torus;
    s.f.push_back(s.f[10]);
    c.push_back({"duplicate_face.off", off_text(s), {"duplicate"}});
    Soup t = torus;
    t.f.push_back({t.f[10][2], t.f[10][1], t.f[10][0]});
    c.push_back({"duplicate_face_reversed.obj", obj_text(t), {"duplicate|non-manifold"}});
  }
  // STL whose facet repeats a corner (welded into a degenerate face).
  {
    Soup s = torus;
    s.f[0][2] = s.f[0][1];
    c.push_back({"repeated_corner.stl", stl_binary(s, static_cast<uint32_t>(s.f.size())), {"facet|repeat"}});
  }
  // A directory and a missing file.
  fs::create_directories(work_dir() / "a_directory.off");
  c.push_back({"a_directory.off", "", {"directory"}});
  return c;
}

class BadInput : public ::testing::TestWithParam<int> {};

TEST_P(BadInput, IsRefusedWithAClearMessageAndNoOutput) {
  static const std::vector<BadCase> cases = corpus();
  const BadCase& c = cases.at(GetParam());
  if (c.name == "a_directory.off") {
    const std::string path = (work_dir() / c.name).string();
    const CutRun r = run_cut(path);
    EXPECT_EQ(r.out.exit_code, 1) << r.out.err;
    EXPECT_EQ(r.out.err.rfind("hcut: error:", 0), 0u) << r.out.err;
    EXPECT_NE(lower(r.out.err).find("directory"), std::string::npos) << r.out.err;
    EXPECT_FALSE(fs::exists(r.out_path));
    return;
  }
  expect_refused(c);
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::Range(0, static_cast<int>(corpus().size())),
                         [](const ::testing::TestParamInfo<int>& param_info) {
                           std::string n = corpus().at(param_info.param).name;
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

TEST(BadInput, MissingFileIsRefused) {
  const std::string path = (work_dir() / "does_not_exist.off").string();
  const CutRun r = run_cut(path);
  EXPECT_EQ(r.out.exit_code, 1) << r.out.err;
  EXPECT_EQ(r.out.err.rfind("hcut: error:", 0), 0u) << r.out.err;
  EXPECT_NE(r.out.err.find(path), std::string::npos) << r.out.err;
  EXPECT_FALSE(fs::exists(r.out_path));
}

TEST(BadInput, SourceOutOfRangeIsRefused) {
  const std::string path = write_file("torus_for_source.off", off_text(torus_soup()));
  for (const char* src : {"-1", "96", "100000000000"}) {
    const auto o = testcmd::run(kHcut + " cut '" + path + "' --source " + src + " --method crossing --json");
    EXPECT_NE(o.exit_code, 0) << src;
    EXPECT_NE(o.exit_code, 3) << src;
    EXPECT_EQ(o.err.rfind("hcut: error:", 0), 0u) << o.err;
  }
}

// An unwritable output path: exit 1, a message naming it, nothing written.
TEST(BadInput, UnwritableOutputIsRefused) {
  const std::string path = write_file("torus_out.off", off_text(torus_soup()));
  const std::string out = (work_dir() / "no_such_dir" / "cut.obj").string();
  const auto o = testcmd::run(kHcut + " cut '" + path + "' --source 0 --method crossing --out '" + out + "' --json");
  EXPECT_EQ(o.exit_code, 1) << o.err;
  EXPECT_NE(o.err.find(out), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(out));
}

// ---- Valid but unusual inputs: they must work, with a verified disk ----

struct Verified {
  int exit_code = -1;
  std::string err;
  testjson::Value json;
  std::vector<std::array<int, 2>> cut;
};

// Runs the CLI, then re-reads OUT.obj and checks independently: the faces opened along the printed
// cut form a disk, the UVs have no flipped triangle.
Verified run_and_verify(const std::string& path, const std::string& extra = "") {
  const CutRun r = run_cut(path, extra);
  Verified v;
  v.exit_code = r.out.exit_code;
  v.err = r.out.err;
  if (r.out.exit_code != 0) return v;
  v.json = testjson::parse(r.out.out);
  v.cut = hcut::test_support::printed_cut_edges(v.json);
  EXPECT_EQ(v.json["disk"]["euler"].integer(), 1);
  EXPECT_EQ(v.json["disk"]["boundary_loops"].integer(), 1);
  EXPECT_EQ(v.json["stretch"]["flipped"].integer(), 0);
  EXPECT_TRUE(std::isfinite(v.json["stretch"]["l2"].number()));
  indep::ObjUV obj;
  EXPECT_TRUE(indep::read_obj_uv(r.out_path, obj)) << r.out_path;
  std::vector<std::array<int, 3>> tri(obj.fv.begin(), obj.fv.end());
  std::set<std::pair<int, int>> cut;
  for (auto e : v.cut) cut.insert({std::min(e[0], e[1]), std::max(e[0], e[1])});
  const auto o = hcut::reliability::open_along(tri, cut);
  EXPECT_TRUE(o.is_disk()) << "independent opening: V=" << o.vertices << " E=" << o.edges << " F=" << o.faces
                           << " loops=" << o.boundary_loops << " components=" << o.components;
  const auto s = indep::stretch_of(obj);
  EXPECT_EQ(s.flipped, 0);
  EXPECT_NEAR(s.l2, v.json["stretch"]["l2"].number(), 1e-6 * s.l2);
  return v;
}

TEST(UnusualInput, ScaleInvariance) {
  const Verified unit = run_and_verify(write_file("torus_unit.off", off_text(torus_soup(1.0))));
  ASSERT_EQ(unit.exit_code, 0) << unit.err;
  for (double scale : {1e12, 1e-12, 0x1p40, 0x1p-40}) {
    SCOPED_TRACE("scale " + num(scale));
    const Verified v = run_and_verify(write_file("torus_" + num(scale) + ".off", off_text(torus_soup(scale))));
    ASSERT_EQ(v.exit_code, 0) << v.err;
    // The same shape at another scale: the same stretch, the cut length scaled.
    EXPECT_NEAR(v.json["stretch"]["l2"].number(), unit.json["stretch"]["l2"].number(),
                1e-6 * unit.json["stretch"]["l2"].number());
    EXPECT_NEAR(v.json["cut_length"].number() / scale, unit.json["cut_length"].number(),
                1e-9 * unit.json["cut_length"].number());
    // Powers of two scale every computation exactly, so the cut must be the very same.
    if (scale == 0x1p40 || scale == 0x1p-40) {
      EXPECT_EQ(v.cut, unit.cut);
    }
  }
}

TEST(UnusualInput, HundredComponentSoup) {
  // 100 small closed tori and cubes side by side; the source's component (a torus) is cut.
  Soup s;
  for (int i = 0; i < 100; ++i) {
    const hcut::Mesh m = i % 2 == 0 ? hcut::make_torus({8, 6, 1.0, 0.4}) : hcut::make_cube({2, 1.0});
    const int base = static_cast<int>(s.v.size());
    for (auto v : m.vertices()) {
      const auto& p = m.point(v);
      s.v.push_back({p[0] + 3.0 * (i % 10), p[1] + 3.0 * (i / 10), p[2]});
    }
    for (auto f : m.faces()) {
      std::vector<int> c;
      for (auto v : m.fv_range(f)) c.push_back(base + v.idx());
      s.f.push_back(c);
    }
  }
  const Verified v = run_and_verify(write_file("soup100.ply", ply_binary(s)));
  ASSERT_EQ(v.exit_code, 0) << v.err;
  EXPECT_EQ(v.json["genus"].integer(), 1);
  EXPECT_NE(v.err.find("component"), std::string::npos) << "a warning should mention the components: " << v.err;
}

TEST(UnusualInput, ZeroAreaTrianglesSurviveOrAreRefusedClearly) {
  // A torus where one vertex is moved onto the midpoint of the opposite edge of one of its faces:
  // that face gets zero area, exactly in OFF and in PLY doubles. STL stores floats, so there it is
  // a sliver of near-zero area.
  Soup s = torus_soup();
  const auto f = s.f[20];
  for (int k = 0; k < 3; ++k) s.v[f[0]][k] = 0.5 * (s.v[f[1]][k] + s.v[f[2]][k]);
  for (const auto& [name, bytes] : std::vector<std::pair<std::string, std::string>>{
           {"zero_area.off", off_text(s)}, {"zero_area.stl", stl_ascii(s)}, {"zero_area.ply", ply_ascii(s, true)}}) {
    SCOPED_TRACE(name);
    const std::string path = write_file(name, bytes);
    const Verified v = run_and_verify(path);
    if (v.exit_code != 0) {
      EXPECT_EQ(v.exit_code, 1) << "a failure must be a clear input error, not an internal one: " << v.err;
      EXPECT_FALSE(error_line(v.err).empty()) << v.err;
      EXPECT_NE(v.err.find(path), std::string::npos) << v.err;
    } else if (name == "zero_area.off") {
      EXPECT_NE(lower(v.err).find("zero"), std::string::npos) << "expected a zero-area warning: " << v.err;
    }
  }
}

TEST(UnusualInput, FormatsAgree) {
  // The same torus in every format gives the same cut (STL: vertices renumbered by first use, so
  // compare the count of cut edges and the length only).
  const Soup t = torus_soup();
  const Verified off = run_and_verify(write_file("fmt.off", off_text(t)));
  ASSERT_EQ(off.exit_code, 0) << off.err;
  for (const auto& [name, bytes] :
       std::vector<std::pair<std::string, std::string>>{{"fmt.obj", obj_text(t)}, {"fmt_ascii.ply", ply_ascii(t)}}) {
    const Verified v = run_and_verify(write_file(name, bytes));
    ASSERT_EQ(v.exit_code, 0) << name << ": " << v.err;
    EXPECT_EQ(v.cut, off.cut) << name;
  }
  for (const auto& [name, bytes] : std::vector<std::pair<std::string, std::string>>{
           {"fmt.ply", ply_binary(t)}, {"fmt_a.stl", stl_ascii(t)}, {"fmt_b.stl", stl_binary(t, t.f.size())}}) {
    const Verified v = run_and_verify(write_file(name, bytes));
    ASSERT_EQ(v.exit_code, 0) << name << ": " << v.err;
    EXPECT_EQ(v.cut.size(), off.cut.size()) << name;
  }
}

// ---- The viewer's headless mode on bad files: exit 1, a message, no PNG ----

TEST(ViewerBadInput, ScreenshotOfABadFileFailsWithoutAPng) {
  if (!fs::exists(kViewer)) GTEST_SKIP() << "hcut-view not built";
  if (testcmd::run("command -v xvfb-run").exit_code != 0) GTEST_SKIP() << "xvfb-run not installed";
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"view_empty.off", ""},
      {"view_nan.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n"},
      {"view_truncated.ply", ply_binary(torus_soup()).substr(0, 300)},
      {"view_nonmanifold.off", "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n"}};
  for (const auto& [name, bytes] : bad) {
    const std::string path = write_file(name, bytes);
    const std::string png = (work_dir() / (name + ".png")).string();
    const auto o = testcmd::run("timeout 120 xvfb-run -a " + kViewer + " '" + path + "' --screenshot '" + png + "'");
    EXPECT_EQ(o.exit_code, 1) << name << ": " << o.err;
    EXPECT_NE(o.err.find(path), std::string::npos) << name << ": the message should name the file: " << o.err;
    EXPECT_FALSE(fs::exists(png)) << name;
  }
}

}  // namespace
