// Meshes for the geodesic tests: the shared models (through load_mesh) and the generated shapes.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/mesh_io.h"
#include "mesh/shapes.h"

namespace hcut::test {

// The shared models that load (all of them: polygon ones are triangulated by load_mesh).
inline std::vector<std::string> shared_model_names() {
  return {"sphere.off", "cow.off", "mushroom.off", "holes.off", "knot.off", "rotor.off", "eight.off",
          "helmet.off", "anchor.off", "elephant-with-holes.off", "double-torus-example.off", "mpi.off",
          "3torus.off", "degtri_sliding.off", "cactus.off", "mesh_with_colors.off"};
}

inline std::filesystem::path shared_models_dir() { return HCUT_SHARED_MODELS_DIR; }

}  // namespace hcut::test
