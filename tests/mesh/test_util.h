// Helpers for the mesh tests: the temporary folder and file helpers (support/temp_dir.h), the
// loader's error message, a small closed mesh.
#pragma once

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "mesh/errors.h"
#include "mesh/mesh_io.h"
#include "support/temp_dir.h"

namespace hcut::test {

using test_support::read_file;
using test_support::TempDir;
using test_support::write_file;

// The message of the InputError that loading `path` throws ("" when it loads).
inline std::string load_error(const std::string& path) {
  try {
    load_mesh(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A closed square pyramid (5 vertices, 6 triangles, outward), as OFF/OBJ text pieces.
inline const char* kPyramidVertices = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 1\n";
inline const char* kPyramidFaces = "3 0 2 1\n3 0 3 2\n3 0 1 4\n3 1 2 4\n3 2 3 4\n3 3 0 4\n";

}  // namespace hcut::test
