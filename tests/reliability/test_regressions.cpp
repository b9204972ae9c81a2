// Regression tests for the inputs the fuzzers (tests/fuzz) and the stress run found to crash, hang
// or give a wrong result. Each input is written by the test itself; each test says which target
// found it and which fix made it pass. Through load_mesh directly (so it also runs under the
// sanitizers without the CLI) and, for pipeline findings, through run_pipeline.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "mesh/errors.h"
#include "mesh/mesh_io.h"
#include "pipeline_checks.h"
#include "stress_meshes.h"

namespace fs = std::filesystem;

namespace {

std::string write_temp(const std::string& name, const std::string& bytes) {
  const fs::path dir = fs::temp_directory_path() / ("hcut-regress-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return p.string();
}

// load_mesh must refuse the bytes with an InputError naming the file and containing `what`.
void expect_input_error(const std::string& name, const std::string& bytes, const std::string& what) {
  const std::string path = write_temp(name, bytes);
  try {
    (void)hcut::load_mesh(path);
    ADD_FAILURE() << name << ": loaded, expected an InputError";
  } catch (const hcut::InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path, 0), 0u) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  }
}

// fuzz_load_off: a corner count of LLONG_MAX overflowed `n + 1` in mesh_read_off.cpp (UBSan).
TEST(Regression, OffCornerCountLLongMax) {
  expect_input_error("corners.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n9223372036854775807 0 1 2\n", "corners");
}

// fuzz_load_obj: a relative index of LLONG_MIN was negated in mesh_read_obj.cpp (UBSan).
TEST(Regression, ObjRelativeIndexLLongMin) {
  expect_input_error("llmin.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -9223372036854775808 1 2\n", "relative vertex");
}

// fuzz_load_ply_binary: an element count with embedded NULs ("\0...\018") passed the header check
// as 0 and OpenMesh's header parser then looped forever (mesh_read_openmesh.cpp).
TEST(Regression, PlyElementCountWithNulBytes) {
  const std::string header = std::string("ply\nformat binary_little_endian 1.0\nelement vertex ") +
                             std::string(12, '\0') + "18\nproperty float x\nproperty float y\nproperty float z\n"
                             "element face 24\nproperty list uchar int vertex_indices\nend_header\n";
  expect_input_error("nul_count.ply", header + std::string(64, '\0'), "element count");
}

// Found while fixing the above: a 32-bit list count in a binary body lets OpenMesh read up to 2^32
// items past the end of the file; 8- and 16-bit counts only.
TEST(Regression, PlyBinaryIntListCountIsRefused) {
  std::string t = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                  "property float z\nelement face 1\nproperty list int int vertex_indices\nend_header\n";
  t += std::string(36, '\0');
  t += std::string("\xff\xff\xff\x7f", 4);
  expect_input_error("int_count.ply", t, "list count type");
}

// fuzz_load_ply_binary: a format version of 1333...3.0 hung OpenMesh inside its own error output;
// only version 1.0 exists, anything else is refused before OpenMesh sees the file.
TEST(Regression, PlyHugeFormatVersion) {
  const std::string t = "ply\nformat binary_big_endian 1" + std::string(80, '3') +
                        ".0\nelement vertex 3\nproperty double x\nproperty double y\nproperty double z\n"
                        "element face 1\nproperty list uchar int vertex_indices\nend_header\n" +
                        std::string(3 * 24 + 13, '\0');
  expect_input_error("huge_version.ply", t, "unsupported PLY version");
  expect_input_error("version_2.ply", "ply\nformat ascii 2.0\nelement vertex 0\nend_header\n", "unsupported PLY version");
}

// fuzz_load_ply_ascii: a vertex line split in two ("-0.5 005.0\n 0 0") shifted OpenMesh's
// token-based reading against our line-based check of the face lists: a hang in its reader. Lines
// of elements without lists must hold exactly one number per property.
TEST(Regression, PlyAsciiSplitVertexLine) {
  const std::string t = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                        "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n"
                        "0 0 0\n1 0\n 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 3 2\n";
  expect_input_error("split_vertex.ply", t, "vertex 1 has 2 numbers");
  // "0-5": OpenMesh's stream reads 0, then -5 as the next number.
  std::string glued = t;
  glued.replace(glued.find("1 0\n 0\n"), 7, "1 0 0-5\n");
  expect_input_error("glued_number.ply", glued, "'0-5', which is not a finite float");
  // An index that overflows int: OpenMesh's stream fails and its reader stalled.
  std::string valid = t;
  valid.replace(valid.find("1 0\n 0\n"), 7, "1 0 0\n");
  std::string overflow = valid;
  overflow.replace(overflow.find("3 1 3 2"), 7, "3 1 3 2" + std::string(40, '4'));
  expect_input_error("int_overflow.ply", overflow, "which is not a int");
  expect_input_error("nan.ply", std::string(valid).replace(valid.find("0 1 0\n"), 6, "0 nan 0\n"), "not a number");
  EXPECT_EQ(hcut::load_mesh(write_temp("valid.ply", valid)).n_faces(), 2u);
}

// fuzz_load_ply_ascii: a face line whose list count is not a small non-negative integer ("-0.5",
// "-1") made OpenMesh's ASCII reader loop for billions of items (a hang).
TEST(Regression, PlyAsciiBadListCount) {
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                           "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                           "0 0 0\n1 0 0\n0 1 0\n";
  expect_input_error("float_count.ply", head + "-0.5 0.5 0.5\n", "list count");
  expect_input_error("negative_count.ply", head + "-1 0 1 2\n", "list count");
  expect_input_error("short_count.ply", head + "4 0 1 2\n", "list count");
  expect_input_error("truncated_body.ply", head.substr(0, head.size() - 6), "truncated");
}

// fuzz_load_ply_ascii: 'end_header' glued to the end of a property line passed our check (found
// anywhere) while OpenMesh kept looking for its own 'end_header' line: a hang.
TEST(Regression, PlyEndHeaderNotOnItsOwnLine) {
  expect_input_error("glued_end.ply",
                     "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                     "element face 1\nproperty list uchar int vertex_indices*float32end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
                     "end_header");
}

// fuzz_load_ply_binary: a format version that is not a number ("=.0") made OpenMesh's header
// parser loop forever.
TEST(Regression, PlyFormatVersionNotANumber) {
  expect_input_error("bad_version.ply",
                     "ply\nformat binary_little_endian =.0\nelement vertex 0\nproperty float x\nproperty float y\n"
                     "property float z\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n",
                     "format");
}

// Stress run: on this generated genus-5 disk the square map flipped 4 triangles (flipped > 0,
// L2 = inf). Cause: a long thin finger of the disk with both flanks on one straight side of the
// square (its tip cut off by a bulged chord); the harmonic map squeezes it toward the side by a
// factor that decays geometrically along the finger, below double precision. Fixed by curving the
// sides when chords are bulged (boundary_map.h, side_sagitta).
TEST(Regression, SquareMapOfGenus5DiskHasNoFlips) {
  hcut::reliability::StressMeshOptions so;
  so.genus = 5;
  so.resolution = 8;
  so.seed = 502;
  so.noise = 0.15;
  so.flip_fraction = 0.2;
  const hcut::Mesh m = hcut::reliability::make_stress_mesh(so);
  hcut::PipelineOptions o;
  o.source = 1713;
  o.run_gu2002 = o.run_crossing = true;
  o.param_square = true;
  const hcut::Result r = hcut::run_pipeline(m, o);
  EXPECT_EQ(r.gu2002->square->stretch.flipped, 0);
  EXPECT_EQ(r.crossing->square->stretch.flipped, 0);
  EXPECT_EQ(hcut::reliability::check_result(r, o), "");
}

}  // namespace
