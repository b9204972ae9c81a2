// consumer MESH SOURCE: loads MESH, cuts it from SOURCE (crossing, square) with the installed
// library and prints one JSON line: {"version", "max_distance", "disk_euler", "boundary_loops", "l2"}.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "geodesic/exact_geodesic.h"
#include "hcut_version.h"
#include "mesh/mesh_io.h"
#include "pipeline/pipeline.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: consumer MESH SOURCE\n");
    return 2;
  }
  try {
    const hcut::Mesh mesh = hcut::load_mesh(argv[1]);
    const int source = std::atoi(argv[2]);
    const hcut::GeodesicField field = hcut::compute_exact_geodesic(mesh, source);
    hcut::PipelineOptions options;
    options.source = source;
    options.param_square = true;
    const hcut::PipelineResult r = hcut::run_pipeline(mesh, options);
    const hcut::MethodResult& m = *r.crossing;
    std::printf(
        "{\"version\": \"%s\", \"max_distance\": %.17g, \"disk_euler\": %d, \"boundary_loops\": %d, \"l2\": %.17g}\n",
        hcut::library_version(), *std::max_element(field.vertex_distance.begin(), field.vertex_distance.end()),
        m.disk_check.euler, m.disk_check.boundary_loops, m.square->stretch.l2);
  } catch (const hcut::InputError& e) {
    std::fprintf(stderr, "consumer: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: error: %s\n", e.what());
    return 1;
  }
}
