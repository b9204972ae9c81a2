// libFuzzer target for the whole pipeline on small meshes: the bytes are an OFF file; a mesh that
// loads goes through run_pipeline with both methods and both parameterizations, from a source
// picked by a hash of the input. The only acceptable outcomes are a result that passes every
// independent check (tests/reliability/pipeline_checks.h) or an hcut::InputError that names the
// problem. An AlgorithmError (a failed internal check), any other exception, a crash or a hang is
// a finding. Inputs are capped (bytes, faces) so that each run takes milliseconds.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_common.h"
#include "pipeline_checks.h"

namespace {
constexpr size_t kMaxBytes = 32 * 1024;
constexpr size_t kMaxFaces = 1500;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  hcut::Mesh mesh;
  if (!hcut::fuzz::load_small_off(data, size, kMaxBytes, kMaxFaces, mesh)) return 0;
  const uint32_t h = hcut::fuzz::input_hash(data, size);  // picks the source
  hcut::PipelineOptions o;
  o.source = static_cast<int>(h % mesh.n_vertices());
  o.run_gu2002 = o.run_crossing = true;
  // The reference cuts too, on the exact field's tree for every other input.
  o.run_tree_cotree = o.run_greedy_basis = true;
  o.distances = (h >> 16) & 1 ? hcut::CutDistances::Exact : hcut::CutDistances::Graph;
  o.param_square = o.param_circle = true;
  try {
    const hcut::PipelineResult r = hcut::run_pipeline(mesh, o);
    const std::string bad = hcut::reliability::check_result(r, o);
    if (!bad.empty()) {
      std::fprintf(stderr, "pipeline result wrong (source %d): %s\n", o.source, bad.c_str());
      std::abort();
    }
  } catch (const hcut::InputError& e) {
    // A clear refusal (for example a source without faces, or a disk too small for the square).
  } catch (const hcut::AlgorithmError& e) {
    std::fprintf(stderr, "AlgorithmError (source %d): %s\n", o.source, e.what());
    std::abort();
  }
  return 0;
}
