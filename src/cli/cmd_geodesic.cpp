// hcut geodesic MESH --source V --out DIST.txt [--field FIELD.json] [--json]: exact geodesic
// distances from one vertex, and the whole window field on request (contract: ../shared/NOTES.md
// §2 and §2.1).
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "cli/json_writer.h"
#include "cli/memory_budget_arg.h"
#include "geodesic/exact_geodesic.h"
#include "geodesic/field_json.h"
#include "geodesic/wavefront_distances.h"
#include "mesh/errors.h"
#include "mesh/mesh_io.h"

namespace hcut::cli {
namespace {

const char* kGeodesicUsage =
    "usage: hcut geodesic MESH --source V --out DIST.txt [--field FIELD.json] [--approximate T]\n"
    "                     [--memory-budget MB] [--json]\n"
    "\n"
    "Exact geodesic distance on the surface from input vertex V (0-based, input order) to every\n"
    "vertex, by window propagation: without --field and --approximate a distances-only\n"
    "triangle-oriented wavefront (after Qin et al. 2016, VTP), with --field the MMP engine\n"
    "(Surazhsky et al. 2005), which keeps the whole window field.\n"
    "  --source V     source vertex (required)\n"
    "  --out FILE     one distance per input vertex, in input order, 17 significant digits;\n"
    "                 'inf' for vertices the source cannot reach (other components). Written to a\n"
    "                 temporary file and renamed: no partial file on failure.\n"
    "  --field FILE   also the whole window field, as JSON (temporary file and rename too):\n"
    "                 {\"format\":\"hcut-geodesic-field\",\"version\":1,\"source\":V,\"vertices\":N,\n"
    "                  \"complete\":true,\"stop_radius\":0,\"merge_tolerance\":T,\"window\":[...names...],\n"
    "                  \"edges\":[{\"a\":A,\"b\":B,\"length\":L,\"windows\":[[b0,b1,sx,sy,sigma,face_p,\n"
    "                  edge_p,source_vertex,pseudo_source],...]},...]}\n"
    "                 one entry per mesh edge in edge order; A, B its endpoints (input indices): A at\n"
    "                 x = 0, B at x = L; a window gives sigma + sqrt((x - sx)^2 + sy^2) on [b0, b1].\n"
    "                 face_p: the face the window came through (-1: along the edge from a vertex);\n"
    "                 edge_p: the edge of its parent window (-1: emitted by a vertex); source_vertex:\n"
    "                 the vertex that emitted it (-1: unfolded from one further back);\n"
    "                 pseudo_source: the vertex (sx, sy) is an image of. merge_tolerance: 0 exact,\n"
    "                 else the approximate algorithm's per-merge tolerance in mesh units.\n"
    "                 README.md (\"The window field\") has the details.\n"
    "  --approximate T  Surazhsky et al.'s approximate algorithm instead: adjacent windows are\n"
    "                 merged where that changes distances by at most T times the bounding-box\n"
    "                 diagonal per merge (T > 0; errors add up over merges: see docs/performance.md)\n"
    "  --json         print {\"source\":V,\"windows\":N,\"max_distance\":D,\"time_s\":T} (N: with --field or\n"
    "                 --approximate the windows on the edges after propagation, else the windows\n"
    "                 the wavefront carried across a face; D the largest finite distance, T the\n"
    "                 geodesic's time)\n";
const char* kGeodesicExitCodes =
    "Exit codes: 0 ok, 1 bad input (unreadable mesh, source out of range, over the memory budget),\n"
    "2 bad usage.\n";

int run_geodesic(int argc, char** argv) {
  if (wants_help(argc, argv)) {
    std::fputs(kGeodesicUsage, stdout);
    std::fputs(kMemoryBudgetHelp, stdout);
    std::fputs(kGeodesicExitCodes, stdout);
    return 0;
  }
  const Args args(argc, argv, {"--source", "--out", "--field", "--approximate", "--memory-budget"}, {"--json"});
  if (args.positional().size() != 1)
    throw UsageError(args.positional().empty() ? "geodesic needs a MESH file" : "geodesic takes one MESH file");
  if (!args.has("--source")) throw UsageError("geodesic needs --source V");
  if (!args.has("--out")) throw UsageError("geodesic needs --out DIST.txt");
  const std::string path = args.positional()[0];
  const int source = args.get_int("--source", -1);
  const std::string out = args.get("--out");
  const std::string field_out = args.get("--field");
  if (args.has("--field") && field_out == out) throw UsageError("--field and --out must be different files");
  ExactGeodesicOptions options;
  options.keep_field = args.has("--field");  // otherwise only the vertex distances are written
  options.edge_summaries = false;            // and --json's window count: no summary reads them
  options.memory_budget = memory_budget_arg(args);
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
  // Without --field and --approximate only the vertex distances are asked for: the distances-only
  // wavefront engine (wavefront_distances.h); else the MMP engine with its window field.
  const bool distances_only = !options.keep_field && options.merge_tolerance == 0;
  GeodesicField field;
  long long windows = 0;
  try {
    if (distances_only) {
      WavefrontDistanceOptions wave;
      wave.memory_budget = options.memory_budget;
      WavefrontDistanceStats stats;
      field.vertex_distance = compute_wavefront_distances(mesh, source, wave, &stats);
      windows = stats.windows_propagated;
    } else {
      field = compute_exact_geodesic(mesh, source, options);
      windows = static_cast<long long>(field.window_count());
    }
  } catch (const MemoryBudgetError& e) {
    throw memory_budget_message(path, e,
                                options.keep_field ? "without --field, or with --approximate T, it needs far less"
                                                   : "--approximate T needs less, or give a larger --memory-budget");
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::string text;
  text.reserve(field.vertex_distance.size() * 24);
  double max_distance = 0;
  char buf[64];
  for (const double d : field.vertex_distance) {
    if (std::isfinite(d)) {
      // The text of printf's "%.17g" (to_chars with a precision is specified as printf), at a
      // fraction of snprintf's cost.
      char* end = std::to_chars(buf, buf + sizeof buf - 1, d, std::chars_format::general, 17).ptr;
      *end++ = '\n';
      text.append(buf, end);
      max_distance = std::max(max_distance, d);
    } else {
      text += "inf\n";
    }
  }
  if (args.has("--field")) write_field_json(field_out, field);
  try {
    write_file_atomically(out, text);
  } catch (...) {
    if (args.has("--field")) std::remove(field_out.c_str());  // both files or neither
    throw;
  }

  if (args.has("--json")) {
    JsonWriter json;
    json.begin_object()
        .field("source", source)
        .field("windows", windows)
        .field("max_distance", max_distance)
        .field("time_s", seconds)
        .end_object();
    std::printf("%s\n", json.str().c_str());
  }
  return 0;
}

const CommandRegistrar kGeodesic(
    "geodesic", "MESH --source V --out DIST.txt [--field FIELD.json] [--json]: exact geodesic distances", run_geodesic);

}  // namespace
}  // namespace hcut::cli
