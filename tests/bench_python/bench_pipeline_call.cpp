// bench_pipeline_call MESH SOURCE REPS: the C++ side of tests/bench_python/bench_python.py.
// Loads MESH once, then times REPS calls of what hcut.cut(V, F, SOURCE) runs in C++ -- building
// the mesh from an indexed triangle list (mesh_from_triangles, as the module does from its arrays)
// and run_pipeline (crossing, square) -- and prints one JSON line with the per-call wall and
// process CPU times (CPU time is steadier on a shared machine).
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <cstdlib>
#include <string>
#include <vector>

#include "mesh/mesh_io.h"
#include "mesh/polygon_soup.h"
#include "pipeline/pipeline.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: bench_pipeline_call MESH SOURCE REPS\n");
    return 2;
  }
  const hcut::Mesh loaded = hcut::load_mesh(argv[1]);
  const int source = std::atoi(argv[2]);
  const int reps = std::max(1, std::atoi(argv[3]));
  std::vector<double> V;
  std::vector<int> F;
  for (auto v : loaded.vertices())
    for (int c = 0; c < 3; ++c) V.push_back(loaded.point(v)[c]);
  for (auto f : loaded.faces())
    for (auto v : loaded.fv_range(f)) F.push_back(v.idx());
  hcut::PipelineOptions options;
  options.source = source;
  options.param_square = true;
  std::string times, cpu_times;
  for (int i = 0; i < reps; ++i) {
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpu_start = std::clock();
    const hcut::Mesh mesh = hcut::mesh_from_triangles(
        static_cast<int>(V.size() / 3), [&](int k) { return hcut::Vec3(V[3 * k], V[3 * k + 1], V[3 * k + 2]); },
        static_cast<int>(F.size() / 3),
        [&](int t) { return std::array<int64_t, 3>{F[3 * t], F[3 * t + 1], F[3 * t + 2]}; }, "(V, F)");
    const hcut::Result r = hcut::run_pipeline(mesh, options);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    if (!r.crossing || !r.crossing->square) return 1;
    if (i) times += ',', cpu_times += ',';
    times += std::to_string(seconds);
    cpu_times += std::to_string(cpu);
  }
  std::printf("{\"seconds\":[%s],\"cpu_seconds\":[%s]}\n", times.c_str(), cpu_times.c_str());
}
