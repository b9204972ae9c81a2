// hcut info MESH [--json]: topology of a mesh (contract: ../shared/NOTES.md §2).
#include <cstdio>
#include <string>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "cli/json_writer.h"
#include "mesh/mesh_io.h"
#include "mesh/topology.h"

namespace hcut::cli {
namespace {

const char* kInfoUsage =
    "usage: hcut info MESH [--json]\n"
    "\n"
    "Loads MESH (.off .obj .ply .stl; polygon faces are triangulated) and prints its topology.\n"
    "  --json   one line: {\"vertices\":V,\"edges\":E,\"faces\":F,\"components\":C,\"boundary_loops\":B,\n"
    "           \"euler\":X,\"genus\":G}\n"
    "Counts are of the triangulated mesh. euler = V - E + F. genus: for one component from\n"
    "euler = 2 - 2g - b; for several components the sum of the components' genera.\n"
    "Warnings (re-oriented faces, zero-area triangles, unreferenced vertices) go to stderr.\n"
    "Exit codes: 0 ok, 1 bad input (the message names the file and the problem), 2 bad usage.\n";

int run_info(int argc, char** argv) {
  if (wants_help(argc, argv)) {
    std::fputs(kInfoUsage, stdout);
    return 0;
  }
  const Args args(argc, argv, {}, {"--json"});
  if (args.positional().size() != 1)
    throw UsageError(args.positional().empty() ? "info needs a MESH file" : "info takes one MESH file");
  const std::string path = args.positional()[0];
  LoadReport report;
  const Mesh mesh = load_mesh(path, &report);
  for (const auto& w : report.warnings) std::fprintf(stderr, "hcut: warning: %s: %s\n", path.c_str(), w.c_str());
  const Topology t = compute_topology(mesh);
  if (args.has("--json")) {
    JsonWriter json;
    json.begin_object()
        .field("vertices", t.vertices)
        .field("edges", t.edges)
        .field("faces", t.faces)
        .field("components", t.components)
        .field("boundary_loops", t.boundary_loops)
        .field("euler", t.euler)
        .field("genus", t.genus)
        .end_object();
    std::printf("%s\n", json.str().c_str());
    return 0;
  }
  std::printf("%s (%s)\n", path.c_str(), report.format.c_str());
  std::printf("  vertices        %d", t.vertices);
  if (report.unreferenced_vertices) std::printf("  (%d used by no face)", report.unreferenced_vertices);
  std::printf("\n  edges           %d\n", t.edges);
  std::printf("  faces           %d triangles", t.faces);
  if (report.polygons_triangulated)
    std::printf("  (from %d input faces, %d of them polygons)", report.input_faces, report.polygons_triangulated);
  std::printf("\n  components      %d\n", t.components);
  std::printf("  boundary loops  %d%s\n", t.boundary_loops, t.closed() ? "  (closed)" : "");
  std::printf("  euler           %d\n", t.euler);
  std::printf("  genus           %d%s\n", t.genus, t.components > 1 ? "  (sum over the components)" : "");
  return 0;
}

const CommandRegistrar kInfo("info", "MESH [--json]: vertices, edges, faces, components, boundary loops, genus",
                             run_info);

}  // namespace
}  // namespace hcut::cli
