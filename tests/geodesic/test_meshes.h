// Meshes for the geodesic tests: the shared models (through load_mesh) and the generated shapes.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/mesh_io.h"
#include "mesh/shapes.h"
#include "support/shared_models.h"

namespace hcut::test {

using test_support::shared_model_names;
using test_support::shared_models_dir;

// The meshes the field queries are checked on: three shared models (those present) and a sliver torus.
inline std::vector<Mesh> query_meshes() {
  std::vector<Mesh> out;
  for (const char* name : {"knot.off", "holes.off", "anchor.off"}) {
    const auto path = shared_models_dir() / name;
    if (std::filesystem::exists(path)) out.push_back(load_mesh(path.string()));
  }
  SliverTorusOptions so;
  so.m = 6;
  out.push_back(make_sliver_torus(so));
  return out;
}

}  // namespace hcut::test
