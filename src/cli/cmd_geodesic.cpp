// hcut geodesic MESH --source V --out DIST.txt [--json]: exact geodesic distances from one vertex
// (contract: ../shared/NOTES.md §2).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "cli/json_writer.h"
#include "geodesic/exact_geodesic.h"
#include "mesh/errors.h"
#include "mesh/mesh_io.h"

namespace hcut::cli {
namespace {

const char* kGeodesicUsage =
    "usage: hcut geodesic MESH --source V --out DIST.txt [--approximate T] [--json]\n"
    "\n"
    "Exact geodesic distance on the surface from input vertex V (0-based, input order) to every\n"
    "vertex, by window propagation (MMP, Surazhsky et al. 2005).\n"
    "  --source V     source vertex (required)\n"
    "  --out FILE     one distance per input vertex, in input order, 17 significant digits;\n"
    "                 'inf' for vertices the source cannot reach (other components). Written to a\n"
    "                 temporary file and renamed: no partial file on failure.\n"
    "  --approximate T  Surazhsky et al.'s approximate algorithm instead: adjacent windows are\n"
    "                 merged where that changes distances by at most T times the bounding-box\n"
    "                 diagonal per merge (T > 0; errors add up over merges: see docs/performance.md)\n"
    "  --json         print {\"source\":V,\"windows\":N,\"max_distance\":D,\"time_s\":T} (N windows on the\n"
    "                 edges after propagation, D the largest finite distance, T the geodesic's time)\n"
    "Exit codes: 0 ok, 1 bad input (unreadable mesh, source out of range), 2 bad usage.\n";

int run_geodesic(int argc, char** argv) {
  if (wants_help(argc, argv)) {
    std::fputs(kGeodesicUsage, stdout);
    return 0;
  }
  const Args args(argc, argv, {"--source", "--out", "--approximate"}, {"--json"});
  if (args.positional().size() != 1)
    throw UsageError(args.positional().empty() ? "geodesic needs a MESH file" : "geodesic takes one MESH file");
  if (!args.has("--source")) throw UsageError("geodesic needs --source V");
  if (!args.has("--out")) throw UsageError("geodesic needs --out DIST.txt");
  const std::string path = args.positional()[0];
  const int source = args.get_int("--source", -1);
  const std::string out = args.get("--out");
  ExactGeodesicOptions options;
  options.keep_field = false;  // only the vertex distances are written
  if (args.has("--approximate")) {
    options.merge_tolerance = args.get_double("--approximate", 0);
    if (!(options.merge_tolerance > 0) || !std::isfinite(options.merge_tolerance))
      throw UsageError("--approximate needs a tolerance T > 0");
  }

  LoadReport report;
  const Mesh mesh = load_mesh(path, &report);
  for (const auto& w : report.warnings) std::fprintf(stderr, "hcut: warning: %s: %s\n", path.c_str(), w.c_str());
  if (source < 0 || source >= static_cast<int>(mesh.n_vertices()))
    throw InputError(path + ": source vertex " + std::to_string(source) + " out of range (the mesh has " +
                     std::to_string(mesh.n_vertices()) + " vertices)");

  const auto t0 = std::chrono::steady_clock::now();
  const GeodesicField field = compute_exact_geodesic(mesh, source, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::string text;
  text.reserve(field.vertex_distance.size() * 24);
  double max_distance = 0;
  char buf[64];
  for (const double d : field.vertex_distance) {
    if (std::isfinite(d)) {
      std::snprintf(buf, sizeof buf, "%.17g\n", d);
      max_distance = std::max(max_distance, d);
    } else {
      std::snprintf(buf, sizeof buf, "inf\n");
    }
    text += buf;
  }
  write_file_atomically(out, text);

  if (args.has("--json")) {
    JsonWriter json;
    json.begin_object()
        .field("source", source)
        .field("windows", static_cast<long long>(field.window_count()))
        .field("max_distance", max_distance)
        .field("time_s", seconds)
        .end_object();
    std::printf("%s\n", json.str().c_str());
  }
  return 0;
}

const CommandRegistrar kGeodesic("geodesic", "MESH --source V --out DIST.txt [--json]: exact geodesic distances",
                                 run_geodesic);

}  // namespace
}  // namespace hcut::cli
