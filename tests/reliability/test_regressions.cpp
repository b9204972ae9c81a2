// Regression tests for the inputs the fuzzers (tests/fuzz) and the stress run found to crash, hang
// or give a wrong result. Each input is written by the test itself; each test says which target
// found it and which fix made it pass. Through load_mesh directly (so it also runs under the
// sanitizers without the CLI) and, for pipeline findings, through run_pipeline.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "mesh/errors.h"
#include "mesh/mesh_io.h"
#include "pipeline_checks.h"
#include "stress_meshes.h"
#include "support/temp_dir.h"

namespace fs = std::filesystem;

namespace {

std::string write_temp(const std::string& name, const std::string& bytes) {
  const fs::path p = hcut::test_support::process_temp_dir("hcut-regress-") / name;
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
// as 0 and OpenMesh's header parser then looped forever. A header is ASCII text: NULs are refused.
TEST(Regression, PlyElementCountWithNulBytes) {
  const std::string header = std::string("ply\nformat binary_little_endian 1.0\nelement vertex ") +
                             std::string(12, '\0') +
                             "18\nproperty float x\nproperty float y\nproperty float z\n"
                             "element face 24\nproperty list uchar int vertex_indices\nend_header\n";
  expect_input_error("nul_count.ply", header + std::string(64, '\0'), "byte 0x00 on line 3");
}

// Found while fixing the above: a 32-bit list count in a binary body let OpenMesh read up to 2^32
// items past the end of the file. Our reader checks every list against the bytes left.
TEST(Regression, PlyBinaryIntListCountIsRefused) {
  std::string t =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list int int vertex_indices\nend_header\n";
  t += std::string(36, '\0');
  t += std::string("\xff\xff\xff\x7f", 4);
  expect_input_error("int_count.ply", t, "list of 2147483647 items runs past the end of the file");
}

// fuzz_load_ply_binary: a format version of 1333...3.0 hung OpenMesh inside its own error output;
// only version 1.0 exists, anything else is refused before OpenMesh sees the file.
TEST(Regression, PlyHugeFormatVersion) {
  const std::string t = "ply\nformat binary_big_endian 1" + std::string(80, '3') +
                        ".0\nelement vertex 3\nproperty double x\nproperty double y\nproperty double z\n"
                        "element face 1\nproperty list uchar int vertex_indices\nend_header\n" +
                        std::string(3 * 24 + 13, '\0');
  expect_input_error("huge_version.ply", t, "unsupported PLY version");
  expect_input_error("version_2.ply", "ply\nformat ascii 2.0\nelement vertex 0\nend_header\n",
                     "unsupported PLY version");
}

// fuzz_load_ply_ascii: a vertex line split in two ("-0.5 005.0\n 0 0") shifted OpenMesh's
// token-based reading against our line-based check of the face lists: a hang in its reader. Lines
// of elements without lists must hold exactly one number per property.
TEST(Regression, PlyAsciiSplitVertexLine) {
  const std::string t =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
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
  const std::string head =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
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
  expect_input_error(
      "glued_end.ply",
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

// fuzz_load_ply_binary (CI, stop 19): header lines with NUL, vertical-tab and non-ASCII bytes and
// a second format line hung OpenMesh's header parser (its token stream reads \v as whitespace).
// PLY is now read by our own code (detail/ply_format.h), which refuses a header that is not ASCII.
TEST(Regression, PlyHeaderWithControlBytes) {
  const std::string bytes(
      "\x70\x6c\x79\x0a\x66\x6f\x72\x6d\x61\x74\x20\x62\x69\x6e\x61\x72\x79\x5f\x62\x69\x67\x5f\x65\x6e"
      "\x64\x69\x61\x6e\x20\x31\x2e\x30\x0a\x65\x6c\x65\x6d\x65\x6e\x74\x20\x76\x65\x72\x74\x65\x78\x20"
      "\x36\x0a\x70\x72\x6f\x70\x65\x72\x74\x79\x20\x64\x6f\x75\x62\x6c\x65\x20\x78\x0a\x70\x72\x6f\x70"
      "\x65\x72\x74\x79\x20\x64\x6f\x75\x62\x6c\x65\x20\x79\x0a\x70\x72\x6f\x70\x65\x72\x74\x79\x20\x64"
      "\x6f\x75\x62\x6c\x65\x20\x7a\x0a\x65\x6c\x65\x6d\x65\x6e\x74\x20\x66\x61\x63\x65\x20\x35\x0a\x70"
      "\x72\x6f\x70\x65\x72\x74\x79\x20\x6c\x69\x73\x74\x20\x75\x63\x68\x61\x72\x20\x69\x6e\x74\x20\x76"
      "\x65\x72\x70\x6c\x79\x0a\x66\x6f\x72\x6d\x61\x74\x20\x62\x69\x6e\x61\x72\x79\x5f\x62\x69\x67\x5f"
      "\x65\x6e\x64\x69\x61\x6e\x20\x31\x2e\x30\x0a\x65\x6c\x65\x6d\x65\x6e\x74\x20\x76\xe6\x65\x72\x74"
      "\x65\x78\x20\x32\x34\x0a\x70\x72\x6f\x70\x65\x72\x74\x79\x20\x64\x6f\x75\x62\x6c\x65\x20\x00\x00"
      "\xff\xff\x00\x69\x73\x74\x20\x75\x63\x68\x61\x72\x20\x76\x65\x72\x74\x65\x78\x5f\x69\x6e\x64\x65"
      "\x78\x6f\x72\x6d\x61\x74\x20\x62\x69\x31\x2e\x30\x0a\x65\x6c\x65\x6d\x65\x6e\x74\x20\x76\xe6\x65"
      "\x72\x74\x65\x78\x20\x32\x34\x0a\x70\x72\x6f\x70\x65\x72\x74\x79\x20\x64\x6f\x75\x62\x6c\x65\x20"
      "\x00\xb6\x7a\xe8\x58\x4c\xab\x00\x00\x00\x00\x00\x00\x00\x00\xbf\xf0\x00\x00\x00\x00\x00\x00\x3c"
      "\xa1\xa6\x26\x33\x14\x63\x07\x00\x00\x00\x00\x00\x00\x31\x2e\x30\x0a\x65\x6c\x65\x6d\x65\x6e\x74"
      "\x20\x76\xe6\x65\x72\x74\x65\x78\x20\x32\x34\x0a\x70\x72\x6f\x70\x65\x72\x74\x79\x20\x64\x6f\x75"
      "\x62\x6c\x65\x20\x00\xb6\x7a\xe8\x58\x4c\xab\x33\x14\x63\x07\x00\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b"
      "\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b"
      "\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b"
      "\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x0b\x65\x6c\x65\x6d\x65\x6e\x74\x0b\x58\x4c\xaa\x40\x00\x00"
      "\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x40\x00\x00\x00\x00\x00\x00\x00\x3f\xe0\x00\x00\x00\x00"
      "\x00\x01\x3f\xeb\xb6\x64\x6f\x75\x62\x6c\x65\x20\x7a\x0a\x65\x6c\x65\x6d\x65\x6e\x74\x20\x66\x61"
      "\x63\x65\x20\x34\x38\x0a\x70\x72\x6f\x70\x65\x72\x74\x79\x20\x6c\x69\x73\x74\x20\x75\x63\x68\x61"
      "\x72\x20\x69\x6e\x74\x20\x76\x65\x72\x74\x65\x78\x5f\x69\x6e\x64\x69\x63\x65\x73\x0a\x65\x6e\x64"
      "\x5f\x68\x65\x61\x64\x65\x72\x0a\x3f\xf6\x66\x66\x66\x32\x2e\x30\x00\x3c\x8c\x3d\x09\xeb\x53\x0a",
      576);
  expect_input_error("control_bytes.ply", bytes, "a second format line in PLY header line 9");
  // Without the second format line, the first non-ASCII byte is refused by value.
  std::string one_format = bytes;
  for (std::size_t at = one_format.find("\nformat", 10); at != std::string::npos; at = one_format.find("\nformat", at))
    one_format.replace(at, 7, "\ncomment");
  expect_input_error("control_bytes.ply", one_format, "malformed PLY header: byte 0xe6 on line 10");
}

// fuzz_pipeline (stop 21, while fixing the CI finding of stop 20): a torus of 40 vertices with
// zero-area triangles, two vertices (4 and 10) at distance 0 from v_s = 7 and one at 2e17. Both
// had no preceding neighbour; while the deferred vertex 4 looked for a neighbour whose parents do
// not lead back to it, its parent was already set to the best one so far, so the test followed
// that parent and accepted a neighbour hanging below 4 itself: a 2-cycle, and the next walk along
// the parents never ended (a hang). source_tree.cpp now sets the parent once it is chosen.
TEST(Regression, ExactFieldTreeWithTwoVerticesAtTheSourcesDistance) {
  const std::string path = write_temp("zero_distance_torus.off", R"OFF(OFF
40 80 120
1.3999999999999999 0 0
1.12360679774997919999999999999999999999999999999999999999999999999999999999999999 0 0.38042260651806142
0.67639320225002098 0 0.23511410091698931
0.67639320225002098 0 -0.23511410091698923
1.1236067977499788 0 -0.38042260651806148
0198994949366116658 0.98994949366116636 0
0.79450998607631185 0.79450998607631174 0.38042260651806142
0.47828222005947379 0.47828222005947374 0.23511410091698931
0.47828222005947379 0.47828222005947374 -0.23511410091698923
0.79450998607631174 0.79450998607631163 -0.38042260651806148
8.572527594031472e-17 1.3999999999999999 0
6.8801073418235963e-17 1.1236067977499791 0.38042260651806142
4.1417138505025822e-17 0.67639320225002098 0.23511410091698931
4.1417138505025822e-17 0.67639320225002098 -0.23511410091698923
6.880107341823595e-17 1.1236067977499788 -0.38042260651806148
-0.98994949366116636 0.98994949366116658 0
-0.79450998607631174 0.79450998607631185 0.38042260651806142
-0.47828222005947374 0.47828222005947379 0.23511410091698931
-0.47828222005947374 0.47828222005947379 -0.235200000000011410091698923
-0.79450998607631163 0.79450998607631174 -0.38042260651806148
-1.3999999999999999 1.7145055188062944e-16 0
-1.1236067977499791 1.3760214683647193e-16 0.38042260651806142
-0.67639320225002098 8.2834277010051644e-17 0.23511410091698931#
-0.67639320225002098 8.2834277010051644e-17 -0.23511410091698923
-1.1236067977499788 1.376021468364719e-16 -0.38042260651806148
-0.98994949366116669 -0.98994949366116636 0
-0.79450998607631196 -0.79450998607631174 0.38042260651806142
-0.47828222005947385 -0.47828222005947374 0.23511410091698931
-0.47828222005947385 -0.47828222005947374 -0.23511410091698923
-0.79450998607631185 -0.79450998607631163 -0.38042260651806148
-2.5717582782094415e-16 -1.3999999999999999 0
-2.0640322025470788e-16 -1.1236067977499791 0.38042260651806142
-1.2425141551507747e-16 -0.67639320225002098 0.23511410091698931
-1.2425141551507747e-16 -0.67639320225002098 -0.23511410091698923
-2.0640322025470785e-16 -1.1236067977499788 -0.38042260651806148
0.98994949366116625 -0.98994949366116669 0
0.79450998607631163 -0.79450998607631196 0.38042260651806142
0.47828222005947363 -0.47828222005947385 0.23511410091698931
0.47828222005947363 -0.47828222005947385 -0.23505705045849461
0.7945099860763114 -0.79450998607631185 -0.38042260651806148
3 0 5 6
3 0 6 1
3 1 6 7
3 1 7 2
3 2 7 8
3 2 8 3
3 3 8 9
3 3 9 4
3 4 9 5
3 4 5 0
3 5 10 11
3 5 11 6
3 6 11 12
3 6 12 7
3 7 12 13
3 7 13 8
3 8 13 14
3 8 14 9
3 9 14 10
3 9 10 5
3 10 15 16
3 10 16 11
3 11 16 17
3 11 17 12
3 12 17 18
3 12 18 13
3 13 18 19
3 13 19 14
3 14 19 15
3 14 15 10
3 15 20 21
3 15 21 16
3 16 21 22
3 16 22 17
3 17 22 23
3 17 23 18
3 18 23 24
3 18 24 19
3 19 24 20
3 19 20 15
3 20 25 26
3 20 26 21
3 21 26 27
3 21 27 22
3 22 27 28
3 22 28 23
3 23 28 29
3 23 29 24
3 24 29 25
3 24 25 20
3 25 30 31
3 25 31 26
3 26 31 32
3 26 32 27
3 27 32 33
3 27 33 28
3 28 33 34
3 28 34 29
3 29 34 30
3 29 30 25
3 30 35 36
3 30 36 31
3 31 36 37
3 31 37 32
3 32 37 38
3 32 38 33
3 33 38 39
3 33 39 34
3 34 39 35
3 34 35 30
3 35 0 1
3 35 1 36
3 36 1 2
3 36 2 37
3 37 2 3
3 37 3 38
3 38 3 4
3 38 4 39
3 39 4 0
3 39 0 35
)OFF");
  const hcut::Mesh mesh = hcut::load_mesh(path);
  hcut::PipelineOptions o;
  o.source = 7;  // what fuzz_pipeline's hash picked
  o.run_gu2002 = o.run_crossing = o.run_tree_cotree = o.run_greedy_basis = true;
  o.distances = hcut::CutDistances::Exact;
  o.param_square = o.param_circle = true;
  try {
    const hcut::PipelineResult r = hcut::run_pipeline(mesh, o);
    EXPECT_EQ(hcut::reliability::check_result(r, o), "");
  } catch (const hcut::InputError& e) {
    ADD_FAILURE() << "refused a connected closed mesh: " << e.what();
  }
}

// fuzz_pipeline (stop 21): a torus with 10 zero-area triangles, two of whose interior vertices
// share one point. Their zero-length edge weighed 1e9 times their other edges in the mean-value
// weights, the solve put both on one UV point, and the square map of the tree-cotree cut (exact
// tree, v_s = 8) had 2 triangles of zero parametric area: flipped. The weights' length floor is
// now 1e-4 of the mean edge (mean_value_weights.h). The input as load_mesh read it.
TEST(Regression, SquareMapOfADiskWithCoincidentVerticesHasNoFlips) {
  const std::string path = write_temp("coincident_torus.off", R"OFF(OFF
40 80 0
1.3999999999999999 0 0
1.1236067977499791 0 0.38042260651806142
0.67639320225002098 0 0.23511410091698931
0.67639320225002098 0 -0.23511410091698923
1.1236067977499788 0 -0.38042260651806148
0.98994949366116658 0.98994949366116636 0
0.79450998607631185 0.79450998607631174 0.38042260651806142
0.47828222004999998 0.47828222005947374 0.23511410091698931
0.47828222005947379 0.47828222005947374 -0.23511410091698923
0.79450998607631174 0.79450998607631163 -0.38042260651806148
8.572527594031472e-17 1 0
6.8801073418235963e-17 1.1236067977499791 0.38042260651806142
4.1417138505025822e-17 0.67639320225002098 0.23511410091698931
4.1417138505025822e-17 0.67639320225002098 -0.23511410091698923
6.880107341823595e-17 1.1236067977499788 -0.38042260651806148
-0.98994949366116636 0.98994949366116658 0
-0.79450998607631174 0.79450998607631185 0.38042260651806142
-0.47828222005947374 0.47828222005947379 0.23511410091698931
-0.47828222005947374 0.47828222005947379 -0.23511410091698923
-0.79450998607631163 0.79450998607631174 -0.38035114100916989
-1.1236067977499788 1.376021468364719e-16 -2.3804226065180614e+17
-0.98994949366116669 -0.98994949366116636 0
-0.79450998607631196 -0.79450998607631174 0.38042260651806142
-0.47828222005900001 8.2834277010051644e-17 -0.23511410091698923
-1.1236067977499788 1.376021468364719e-16 -2.3804226065180614e+17
-0.98994949366116669 -0.98994949366116636 0
-0.79450998607631196 -0.79450998607631174 0.38042260651806142
-0.47828222005947385 -0.47828222005947374 0.23511410091698931
-0.47828222005947385 -0.47828222005947374 -0.23511410091698923
-0.79450998607631185 -0.79450998607631163 -0.38042260651806148
-2.5717582782094415e-16 -1.3999999999999999 0
-2.0640322025470788e-16 -1.1236067977499791 0.38042260651806142
-1.2425141551507747e-16 -0.67639320225002098 0.23511410091698931
-1.2425141551507747e-16 -0.67639320225002098 -0.23511410091698923
-2.0640322025470785e-16 -1.1236067977499788 -0.38042260651806148
0.98994949366116625 -0.98994949366116669 0
0.79450998607631163 -0.79450998607631196 0.38042260651806142
0.47828222005947363 -0.47828222005947385 0.23511410091698931
0.47828222005947363 -0.47828222005947385 -0.23511410091698923
0.7945099860763114 -0.79450998607631185 -0.38042260651806148
3 6 0 5
3 1 0 6
3 7 1 6
3 2 1 7
3 8 2 7
3 3 2 8
3 9 3 8
3 4 3 9
3 5 4 9
3 0 4 5
3 11 5 10
3 6 5 11
3 12 6 11
3 7 6 12
3 13 7 12
3 8 7 13
3 14 8 13
3 9 8 14
3 10 9 14
3 5 9 10
3 16 10 15
3 11 10 16
3 17 11 16
3 12 11 17
3 18 12 17
3 13 12 18
3 19 13 18
3 14 13 19
3 15 14 19
3 10 14 15
3 21 15 20
3 16 15 21
3 22 16 21
3 17 16 22
3 23 17 22
3 18 17 23
3 24 18 23
3 19 18 24
3 20 19 24
3 15 19 20
3 26 20 25
3 21 20 26
3 27 21 26
3 22 21 27
3 28 22 27
3 23 22 28
3 29 23 28
3 24 23 29
3 25 24 29
3 20 24 25
3 31 25 30
3 26 25 31
3 32 26 31
3 27 26 32
3 33 27 32
3 28 27 33
3 34 28 33
3 29 28 34
3 30 29 34
3 25 29 30
3 36 30 35
3 31 30 36
3 37 31 36
3 32 31 37
3 38 32 37
3 33 32 38
3 39 33 38
3 34 33 39
3 35 34 39
3 30 34 35
3 1 35 0
3 36 35 1
3 2 36 1
3 37 36 2
3 3 37 2
3 38 37 3
3 4 38 3
3 39 38 4
3 0 39 4
3 35 39 0
)OFF");
  const hcut::Mesh mesh = hcut::load_mesh(path);
  hcut::PipelineOptions o;
  o.source = 8;
  o.run_tree_cotree = true;
  o.distances = hcut::CutDistances::Exact;
  o.param_square = o.param_circle = true;
  const hcut::PipelineResult r = hcut::run_pipeline(mesh, o);
  EXPECT_EQ(r.tree_cotree->square->stretch.flipped, 0);
  EXPECT_EQ(hcut::reliability::check_result(r, o), "");
}

// fuzz_pipeline (stop 21): a disk of 4 triangles that are all degenerate by the stretch's rule
// (stretch.h) but not of exactly zero area passed the boundary map's area test, and its square
// map reported L2 = 0. Such a disk has no stretch to report: the boundary map refuses it with the
// stretch's own test (an InputError, as for a disk of area exactly 0).
TEST(Regression, ADiskOfDegenerateTrianglesIsRefused) {
  const std::string path = write_temp("degenerate_disk.off", R"OFF(OFF
26 4
3 4 8 5
3 17 18 21
3 17 21 20
3 18 19 22
3 18 22 21
3 20 21 2#4
3 20 24 23
3 21 22 25
3 21 25 24
3 0 1 10
3 0 10 9
3 1 2 11
3 1 11 10
3 9 10 18
3 9 18 17
3 10 922337203685477580711 19
3 10 19 181
3 1 1110 
3 9 10 18
3 9 18 17
3 10 11 19
3 10 19 18
3 6 14 15
3 6 15 7
3 14 23 24
3 14 24 15
3 6 14 15
3 6 15 7
3 14 23 24
3 14 24 15
3 7 15 16
3 7 16 8
3 15 24 25
3 15 25 16
3 0 9 12
3 0 12 3
3 9 17 20
3 9 20 12
3 3 12 14
3 3 14 6
3 12 20 23
3 12 23 14
3 2 5 13
3 2 13 11
3 5 8 16
3 5 16 13
3 11 13 22
3 11 22 19
3 13 16 25
3 13 25 22
)OFF");
  const hcut::Mesh mesh = hcut::load_mesh(path);
  hcut::PipelineOptions o;
  o.source = 24;
  o.run_gu2002 = true;
  o.param_square = true;
  try {
    (void)hcut::run_pipeline(mesh, o);
    ADD_FAILURE() << "parameterized a disk of degenerate triangles";
  } catch (const hcut::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the disk has zero area"), std::string::npos) << e.what();
  }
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
  const hcut::PipelineResult r = hcut::run_pipeline(m, o);
  EXPECT_EQ(r.gu2002->square->stretch.flipped, 0);
  EXPECT_EQ(r.crossing->square->stretch.flipped, 0);
  EXPECT_EQ(hcut::reliability::check_result(r, o), "");
}

// The face lines of the 36-vertex torus that fuzz_pipeline mutated into the two inputs below: the
// fuzzer changed only their header and vertex lines, so they share these 72 faces.
constexpr char kFuzzedTorusFaces[] =
    "3 0 3 4\n"
    "3 0 4 8\n"
    "3 5 2 1\n"
    "3 8 1 33\n"
    "3 5 3 0\n"
    "3 0 2 5\n"
    "3 3 6 10\n"
    "3 3 7 4\n"
    "3 4 7 8\n"
    "3 8 5 1\n"
    "3 8 6 3\n"
    "3 3 5 8\n"
    "3 6 9 10\n"
    "3 10 7 3\n"
    "3 7 10 11\n"
    "3 7 11 9\n"
    "3 9 8 7\n"
    "3 8 9 6\n"
    "3 11 13 14\n"
    "3 14 9 11\n"
    "3 14 10 9\n"
    "3 10 14 12\n"
    "3 12 11 10\n"
    "3 11 12 13\n"
    "3 12 15 16\n"
    "3 12 16 13\n"
    "3 13 16 17\n"
    "3 13 17 14\n"
    "3 14 17 15\n"
    "3 14 15 12\n"
    "3 15 18 19\n"
    "3 15 19 20\n"
    "3 20 16 15\n"
    "3 16 20 17\n"
    "3 17 20 18\n"
    "3 17 18 15\n"
    "3 18 20 25\n"
    "3 18 22 23\n"
    "3 23 19 18\n"
    "3 19 23 21\n"
    "3 21 20 19\n"
    "3 20 21 23\n"
    "3 23 25 20\n"
    "3 25 22 18\n"
    "3 22 25 26\n"
    "3 22 26 23\n"
    "3 23 26 24\n"
    "3 23 24 28\n"
    "3 24 27 28\n"
    "3 28 25 23\n"
    "3 28 29 26\n"
    "3 26 25 28\n"
    "3 26 29 27\n"
    "3 26 27 24\n"
    "3 27 30 31\n"
    "3 27 31 28\n"
    "3 28 31 32\n"
    "3 28 32 29\n"
    "3 29 32 30\n"
    "3 29 30 27\n"
    "3 30 33 34\n"
    "3 30 34 31\n"
    "3 34 1 2\n"
    "3 31 35 33\n"
    "3 33 32 31\n"
    "3 32 33 30\n"
    "3 33 0 8\n"
    "3 33 1 34\n"
    "3 2 31 34\n"
    "3 2 35 31\n"
    "3 35 2 0\n"
    "3 35 0 33\n";

// The fuzzer's input, byte for byte: its header and vertex lines (NULs included) followed by
// kFuzzedTorusFaces. Loaded and run through run_pipeline with gu2002 and crossing and both maps from
// `source`, as fuzz_pipeline does; the result must pass check_result.
template <std::size_t N>
hcut::PipelineResult run_fuzzed_torus(const std::string& name, const char (&header_and_vertices)[N], int source) {
  const std::string bytes = std::string(header_and_vertices, N - 1) + kFuzzedTorusFaces;
  const hcut::Mesh m = hcut::load_mesh(write_temp(name, bytes));
  hcut::PipelineOptions o;
  o.source = source;
  o.run_gu2002 = o.run_crossing = true;
  o.param_square = o.param_circle = true;
  hcut::PipelineResult r = hcut::run_pipeline(m, o);
  EXPECT_EQ(hcut::reliability::check_result(r, o), "") << name;
  return r;
}

// fuzz_pipeline: loop shortening's Dijkstra let a tie (equal distance, smaller edge index) replace a
// vertex's predecessor, so two vertices at the same distance (here joined by a zero-length edge
// of a mesh with zero-area triangles) became each other's predecessor and tracing the path back
// grew a vector until the fuzzer's 2 GB malloc limit. Fixed in shorten_cut.cpp (strict
// improvements only). The input is the fuzzer's, byte for byte (the NULs included); the fuzzer
// picked source 29 (FNV-1a of the bytes).
TEST(Regression, ShorteningPathTraceWithZeroLengthEdge) {
  static const char header_and_vertices[] =
      "OFF\n"
      "36 72 108\n"
      "1.3999999999999999 0 0\n"
      "0.80000000000000004 0 0.34641016151377552\n"
      "0.79999999999999982 0 -0.34641016151377535\n"
      "1.2124355652982142 0.69999999999999984 0\n"
      "0.69282032302755103 0.39999999999999997 0.34641016151377552\n"
      "0.69282032302755081 0.39999999999999986 -0.346410161514641016151377535\n"
      "1.2124355652982142 0.69999999999999984 0\n"
      "0.69282032302755103 0.39999999999999997 0.34641016151377552\n"
      "0.69282032302755081 0.39999999999999986 -0.34641016151377535\n"
      "0.70000000000000007 1.2124355652982139 0\n"
      "0.40000000000000013 0.69282032302755092 0.34641016151377552\n"
      "0.40000000000000002 0.6928203230275507 -0.34641016151377535\n"
      "8.572527594031472e-17 1.3999999999999999 0\n"
      "4.8985871965894131e-17 0.80000000000000004 0.34641016151377552\n"
      "4.8985871965894118e-17 0.79999999999999982 -0.34641016151377535\n"
      "-0.69999999999999962 1.2124355652982142 0\n"
      "-0.39999999999999986 0.69282032302755103 0.34641016151377552\n"
      "-0.39999999999999974 0.69282032302755081 -0.34641016151377535\n"
      "-1.2124355652982142 0.69999999999999984 0\n"
      "-0.69282032302755103 0.39999999999999997 0.34641016151377552\n"
      "-0.69282032302755081 0.39999999999999986 -0.34641016151377535\n"
      "-1.3999999999999999 1.7145055188062944e-16 0\n"
      "-0.80000000000000004 9.7971743931788262e-17 0.34641016151377552\n"
      "-0.79999999999999982 9.7971743931788237e-17 -0.34641816151377535\n"
      "-1.2124355652982142 -0.69999999999999962 0\n"
      "-0.69282032302755114 -0.3999999999999998 0.34641016151377552\n"
      "-0.69282032302755092 -0.39999999999999969 -0.34641016151377535\n"
      "-0.70000000000000062 -1.2124355652982137 0\n"
      "-0.95761589768238e-16 -0.80000000000000004 0.34641016151377552\n"
      "-1.4695761589768233e-16 -0.79999999999999982 -0.34641016151377535\n"
      "0.70000000000000007 -1.2124355652982139 0\n"
      "0.40000000000000013 -0.69282032302755092 0.34641016151377552\n"
      "0.40000000000000002 -0.69282032"
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      "30275507 -0.34641016151377535\n"
      "1.2124355652982137 00.70000000000000062 0\n"
      "0.6928203230275507 -0.40000000000000036 0.34641016151377552\n"
      "0.69282032302755059 -0.40000000000000024 -0.34641016151377535\n";
  run_fuzzed_torus("zero_length_edge.off", header_and_vertices, 29);
}

// fuzz_pipeline: a coordinate of -3.1e307 is finite, but every length through it overflows, so the
// mean-value weights of its neighbours were all 0 and the parameterization failed its internal
// check (an AlgorithmError). Such coordinates are now refused when loading (kMaxCoordinate).
TEST(Regression, CoordinateWhoseLengthsOverflow) {
  expect_input_error("huge.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0.67 -0.66 -0.31e308\n3 0 1 2\n3 0 3 1\n",
                     "too large");
}

// fuzz_pipeline: one vertex pushed out to ~1e10 on a unit torus. The square's boundary map went by
// arc length, so the two 1e10-long boundary edges took almost all of the boundary and every other
// boundary vertex was crowded into ~1e-7 of it; a face with three boundary vertices then had
// negative UV area by rounding (1 flip, L2 inf). Fixed in boundary_map.cpp: a boundary edge counts
// at most 1000 times the median boundary edge. The input is the fuzzer's, byte for byte.
TEST(Regression, SquareMapOfMeshWithFarOutVertexHasNoFlips) {
  static const char header_and_vertices[] =
      "OFF\n"
      "36 72 108\n"
      "1.3999999999999999 0 0\n"
      "0.80000000000000004 0 0.34641016151377552\n"
      "0.79999999999999982 0 -0.34641016151377535\n"
      "1.2124355652982142 0.69999999999999984 0\n"
      "0.69282032302755103 0.39999999999999997 0.34641016151377552\n"
      "0.69282032302755081 0.39999999999999986 -0.34641016151377535\n"
      "0.70000000000000007 1.2124355652982139 0\n"
      "0.40000000000000013 0.69282032302755092 0.34641016151377552\n"
      "0.40000000000000002 0.6928203230275507 -0.34641016151377535\n"
      "8.572527594031472e-17 1.399999"
      "\f"
      "9999999999 0\n"
      "4.8985871965894131e-17 0.80000000000000004 0.17320508075688776\n"
      "4.8985871965894118e-17 0.79999999999999982 -0.34641016151377535\n"
      "-0.69999999999999962 1.2124355652982142 0\n"
      "-0.39999999999999986 0.69282032302755103 0.34641016151377552\n"
      "-0.39999999999999974 0.69282032302755081 -0.34641016151377535\n"
      "-1.2124355652982142 0.69999999999999984 0\n"
      "-0.69282032302755103 0.39999999999999997 0.34641016151377552\n"
      "-0.69282032302755081 0.39999999999999986 -0.34641016151377535\n"
      "-1.3999999999999999 1.7145055188062944e-16 0\n"
      "-0.80000000000000004 9.7971743931788262e-17 0.34641016151377552\n"
      "-0.79999999999999982 9.7971743931788237e-17 -0.34641016151377535\n"
      "-1.2124355652982142 -0.69999999999999962 0\n"
      "-0.69282032302755114 -0.3999999999999998 0.34641016151377552\n"
      "-0.69282032302755092 -0.39999999999999969 -0.3464101#6151377535\n"
      "-0.70000000000000062 -1.2124355652982137 0\n"
      "-0.40000000000000036 -0"
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ""
      "\0"
      ".6928203230275508 0.34641016151377552\n"
      "-0.40000000000000024 -0.69282032302755059 -0.34641016151377535\n"
      "-2.5717582782094415e-16 -1.3999999999999999 0\n"
      "-1.4695761589768238e-16 -0.80000000000000004 0.34641016151377552\n"
      "-1.4695761589768233e-16 -0.79999999999999982 -0.34641016151377535\n"
      "0.70000000000000007 -1.2124355652982139 0\n"
      "0.40000000000000013 -0.69282032302755092 0.34641016151377552\n"
      "0.40000000000000002 -0.6928203230275507 -0.34641016151377535\n"
      "1.2124355652982137 -0.70000000000000062 0\n"
      "0.6928203230275507 -0.40000000000000036 0.34641016151377552\n"
      "0.69282032302755059 -0.40000000000000024 -0.34641016151377535\n";
  const hcut::PipelineResult r = run_fuzzed_torus("far_vertex.off", header_and_vertices, 21);
  ASSERT_TRUE(r.crossing && r.crossing->square);
  EXPECT_EQ(r.crossing->square->stretch.flipped, 0);
}

}  // namespace
