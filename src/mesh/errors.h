// Exceptions shared by the whole engine.
#pragma once

#include <stdexcept>
#include <string>

namespace hcut {

// Bad input: the message names the file (when there is one) and what is wrong, e.g.
// "eight.off: non-manifold edge at vertices 12-40 (3 faces)". The CLI maps it to exit code 1.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A step was asked to stop by its cancel token. A cancelled result is never returned as complete.
struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("cancelled") {}
};

// An internal check failed (for example a cut that does not open into a disk). Never silent.
struct AlgorithmError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace hcut
