// libbench_pipeline_call.so: the C++ side of bench_python.py, loaded into the same Python process
// (ctypes) so that the two calls alternate under the same conditions. hcut_bench_cut runs what
// hcut.cut(V, F, source) runs in C++: the mesh built from the caller's indexed triangle list
// (mesh_from_triangles, as the module does from its arrays) as run_pipeline's own mesh, crossing,
// square. Returns 0, or 1 when the call failed (the message on stderr).
#include <array>
#include <cstdint>
#include <cstdio>
#include <exception>

#include "mesh/polygon_soup.h"
#include "pipeline/pipeline.h"

extern "C" __attribute__((visibility("default"))) int hcut_bench_cut(const double* V, int n_vertices, const int32_t* F,
                                                                     int n_faces, int source) {
  try {
    hcut::PipelineOptions options;
    options.source = source;
    options.param_square = true;
    const hcut::PipelineResult r = hcut::run_pipeline(
        [&] {
          return hcut::mesh_from_triangles(
              n_vertices, [V](int k) { return hcut::Vec3(V[3 * k], V[3 * k + 1], V[3 * k + 2]); }, n_faces,
              [F](int t) {
                return std::array<int64_t, 3>{F[3 * t], F[3 * t + 1], F[3 * t + 2]};
              },
              "(V, F)");
        },
        options);
    return r.crossing && r.crossing->square ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hcut_bench_cut: %s\n", e.what());
    return 1;
  }
}
