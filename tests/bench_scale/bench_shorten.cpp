// bench_shorten [--resolution R] [--genus G] [--source V] [--runs N] [MESH]
// Loop shortening alone (shorten_cut) on one big mesh, generated (genus surface, default genus 2 at
// resolution 180: about 1M faces) or loaded. The cut to shorten is gu2002's peeling keyed by the
// edge-graph (Dijkstra) distance from v_s at each edge's midpoint: the exact geodesic would cost
// minutes at 1M faces and the shortening's work depends on the cut's shape, not on where its keys
// came from. Prints the cut's size, the rounds, accepted and rejected replacements and the best
// wall and CPU time of N runs, on the mesh's connectivity built beforehand (as the pipeline passes
// it), and once more with the connectivity built inside (shorten_cut on the Mesh).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "cut/peel_cut.h"
#include "cut/shorten_cut.h"
#include "cut/source_tree.h"
#include "mesh/genus_surface.h"
#include "mesh/mesh_io.h"

using namespace hcut;

namespace {
// Wall and process CPU seconds of f().
template <class F>
std::pair<double, double> wall_and_cpu(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  f();
  return {std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
          static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC};
}
}  // namespace

int main(int argc, char** argv) {
  int resolution = 180, genus = 2, source = 0, runs = 3;
  std::string file;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> int {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_shorten: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return std::atoi(argv[++i]);
    };
    if (a == "--resolution")
      resolution = next();
    else if (a == "--genus")
      genus = next();
    else if (a == "--source")
      source = next();
    else if (a == "--runs")
      runs = std::max(1, next());
    else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "bench_shorten: unknown option %s\n", a.c_str());
      return 2;
    } else
      file = a;
  }
  try {
    Mesh mesh;
    if (file.empty()) {
      GenusSurfaceOptions o;
      o.genus = genus;
      o.resolution = resolution;
      mesh = make_genus_surface(o).mesh;
    } else {
      mesh = load_mesh(file);
    }
    const SourceTree tree = build_source_tree(mesh, source, {SourceTreeKind::GraphDistance, nullptr});
    std::vector<double> key(mesh.n_edges());
    for (auto e : mesh.edges()) {
      const auto h = mesh.halfedge_handle(e, 0);
      key[e.idx()] =
          0.5 * (tree.distance[mesh.from_vertex_handle(h).idx()] + tree.distance[mesh.to_vertex_handle(h).idx()]);
    }
    const CutGraph cut = cut_gu2002(mesh, key, source);
    int cut_edges = 0;
    for (uint8_t c : cut.in_cut) cut_edges += c;
    const MeshConnectivity connectivity = build_mesh_connectivity(mesh);
    double best = 1e300, best_cpu = 1e300, best_mesh = 1e300, best_mesh_cpu = 1e300;
    ShortenResult r;
    for (int k = 0; k < runs; ++k) {
      const auto [wall, cpu] = wall_and_cpu([&] { r = shorten_cut(connectivity, cut, tree.distance); });
      best = std::min(best, wall), best_cpu = std::min(best_cpu, cpu);
      const auto [wall_m, cpu_m] = wall_and_cpu([&] { r = shorten_cut(mesh, cut, tree.distance); });
      best_mesh = std::min(best_mesh, wall_m), best_mesh_cpu = std::min(best_mesh_cpu, cpu_m);
    }
    int after = 0;
    for (uint8_t c : r.cut.in_cut) after += c;
    std::printf(
        "%s: %zu faces, cut %d -> %d edges, length %.6f -> %.6f, rounds %d, accepted %d, rejected %d, "
        "shorten best of %d: %.3f s wall, %.3f s cpu (with the connectivity built inside: %.3f s wall, %.3f s "
        "cpu)\n",
        file.empty() ? ("genus " + std::to_string(genus) + " r" + std::to_string(resolution)).c_str() : file.c_str(),
        mesh.n_faces(), cut_edges, after, r.length_before, r.length_after, r.rounds, r.accepted, r.rejected, runs, best,
        best_cpu, best_mesh, best_mesh_cpu);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_shorten: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
