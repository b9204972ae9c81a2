// libFuzzer target for the two exact geodesic engines on small meshes: the bytes are an OFF file; a
// mesh that loads gets its vertex distances from a source picked by a hash of the input, from the
// MMP engine (exact_geodesic.h) and from the wavefront engine (wavefront_distances.h). Both must
// agree: the same vertices reached, and distances within kAgreement of the largest one. A refusal is
// fine when it is an hcut::InputError from both engines. A disagreement, an AlgorithmError, any other
// exception, a crash or a hang is a finding. Inputs are capped (bytes, faces) like fuzz_pipeline's.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "fuzz_common.h"
#include "geodesic/exact_geodesic.h"
#include "geodesic/wavefront_distances.h"

namespace {
constexpr size_t kMaxBytes = 32 * 1024;
constexpr size_t kMaxFaces = 1500;
// Relative to the largest distance: far above the engines' round-off, far below what a lost
// shortest path gives.
constexpr double kAgreement = 1e-8;

// The distances, or nothing when the engine refused the input with an InputError.
template <class Engine>
std::optional<std::vector<double>> distances_or_refusal(const char* engine, Engine&& run) {
  try {
    return run();
  } catch (const hcut::InputError&) {
    return std::nullopt;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s engine threw: %s\n", engine, e.what());
    std::abort();
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  hcut::Mesh mesh;
  if (!hcut::fuzz::load_small_off(data, size, kMaxBytes, kMaxFaces, mesh)) return 0;
  const uint32_t h = hcut::fuzz::input_hash(data, size);  // picks the source
  const int source = static_cast<int>(h % mesh.n_vertices());

  const auto mmp = distances_or_refusal("MMP", [&] {
    hcut::ExactGeodesicOptions o;
    o.keep_field = false;
    o.edge_summaries = false;
    return hcut::compute_exact_geodesic(mesh, source, o).vertex_distance;
  });
  const auto wavefront =
      distances_or_refusal("wavefront", [&] { return hcut::compute_wavefront_distances(mesh, source); });
  if (mmp.has_value() != wavefront.has_value()) {
    std::fprintf(stderr, "source %d: only the %s engine refused the mesh\n", source, mmp ? "wavefront" : "MMP");
    std::abort();
  }
  if (!mmp) return 0;
  double largest = 0;
  for (const double d : *mmp)
    if (std::isfinite(d)) largest = std::max(largest, d);
  for (size_t v = 0; v < mmp->size(); ++v) {
    const double a = (*mmp)[v], b = (*wavefront)[v];
    const bool same = std::isfinite(a) ? std::isfinite(b) && std::abs(a - b) <= kAgreement * largest : a == b;
    if (!same) {
      std::fprintf(stderr, "source %d, vertex %zu: MMP %.17g, wavefront %.17g (largest distance %.17g)\n", source, v,
                   a, b, largest);
      std::abort();
    }
  }
  return 0;
}
