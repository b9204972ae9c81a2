// Where the shared test models are (../shared/models, the build's HCUT_SHARED_MODELS_DIR), for
// every test: the folder, a model's path in it, and a skip when a model is absent.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hcut::test_support {

inline std::filesystem::path shared_models_dir() { return HCUT_SHARED_MODELS_DIR; }

// The path of shared model `name` ("eight.off"), whether or not it exists.
inline std::string shared_model(const std::string& name) { return (shared_models_dir() / name).string(); }

inline bool shared_model_exists(const std::string& name) { return std::filesystem::exists(shared_models_dir() / name); }

// Every shared model that load_mesh reads (polygon ones are triangulated).
inline std::vector<std::string> shared_model_names() {
  return {"sphere.off",
          "cow.off",
          "mushroom.off",
          "holes.off",
          "knot.off",
          "rotor.off",
          "eight.off",
          "helmet.off",
          "anchor.off",
          "elephant-with-holes.off",
          "double-torus-example.off",
          "mpi.off",
          "3torus.off",
          "degtri_sliding.off",
          "cactus.off",
          "mesh_with_colors.off"};
}

}  // namespace hcut::test_support

// Skips the current test when shared model `name` is absent (the models folder is a sibling checkout).
#define HCUT_SKIP_WITHOUT_SHARED_MODEL(name)                                                   \
  do {                                                                                         \
    if (!::hcut::test_support::shared_model_exists(name))                                      \
      GTEST_SKIP() << "shared model " << (name) << " not found in " << HCUT_SHARED_MODELS_DIR; \
  } while (0)
