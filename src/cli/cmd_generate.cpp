// hcut generate SHAPE --out MESH [--genus G] [--resolution N] [--seed S] [--shear X] [--json]
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "cli/json_writer.h"
#include "mesh/genus_surface.h"
#include "mesh/mesh_io.h"
#include "mesh/shapes.h"
#include "mesh/topology.h"

namespace hcut::cli {
namespace {

const char* kGenerateUsage =
    "usage: hcut generate SHAPE --out MESH [--genus G] [--resolution N] [--seed S] [--shear X] [--json]\n"
    "\n"
    "Writes a generated triangle mesh (MESH ends in .off or .obj). Deterministic for given options.\n"
    "\n"
    "Closed surfaces of a chosen genus (iso-surface of a chain of smoothly joined rings, marching\n"
    "tetrahedra, then edge flips and smoothing projected back onto the surface):\n"
    "  genus         genus G (--genus, default 2; 0..16)\n"
    "  sphere        genus 0;  double-torus: genus 2;  triple-torus: genus 3\n"
    "  --resolution N   grid cells across one ring (default 40; 6 gives ~1K faces for genus 2,\n"
    "                   20 ~13K, 60 ~110K, 180 ~1M); --seed S shifts the grid (another triangulation)\n"
    "\n"
    "Parametric shapes (vertex layouts documented in src/mesh/shapes.h):\n"
    "  torus         R = 1, r = 0.4, 2N x N samples (N = --resolution, default 24), closed, genus 1\n"
    "  sliver-torus  N samples around the tube (default 6), 50 N around the axis, random legal edge\n"
    "                flips (--seed, default 1): long thin triangles\n"
    "  grid          unit square, N x N cells (default 10), --shear X for obtuse triangles\n"
    "  cylinder      open, radius 1, height 2, 4N around x N along (default 8)\n"
    "  cone          open, radius 1, height 1, apex vertex 0, 4N around x N rings (default 8)\n"
    "  cube          closed, side 1, N x N cells per face (default 4)\n"
    "\n"
    "Prints a summary (or with --json: {\"shape\":..,\"vertices\":V,\"faces\":F,\"genus\":G,\n"
    "\"boundary_loops\":B,\"min_angle_deg\":A}). Exit codes: 0 ok, 1 cannot write, 2 bad usage.\n";

int run_generate(int argc, char** argv) {
  if (wants_help(argc, argv)) {
    std::fputs(kGenerateUsage, stdout);
    return 0;
  }
  const Args args(argc, argv, {"--out", "--genus", "--resolution", "--seed", "--shear"}, {"--json"});
  if (args.positional().size() != 1)
    throw UsageError(args.positional().empty() ? "generate needs a SHAPE" : "generate takes one SHAPE");
  const std::string shape = args.positional()[0];
  if (!args.has("--out")) throw UsageError("generate needs --out MESH");
  const std::string out = args.get("--out");
  std::string ext = std::filesystem::path(out).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".off" && ext != ".obj") throw UsageError("--out must end in .off or .obj");

  const bool implicit = shape == "genus" || shape == "sphere" || shape == "double-torus" || shape == "triple-torus";
  if (args.has("--genus") && shape != "genus") throw UsageError("--genus is for the shape 'genus' only");
  if (args.has("--shear") && shape != "grid") throw UsageError("--shear is for the shape 'grid' only");
  if (args.has("--seed") && !implicit && shape != "sliver-torus")
    throw UsageError("--seed is for the implicit shapes and sliver-torus only");
  const int seed = args.get_int("--seed", shape == "sliver-torus" ? 1 : 0);
  if (seed < 0) throw UsageError("--seed must be >= 0");

  Mesh mesh;
  double min_angle = 0;
  try {
    if (implicit) {
      GenusSurfaceOptions o;
      o.genus = shape == "sphere"         ? 0
                : shape == "double-torus" ? 2
                : shape == "triple-torus" ? 3
                                          : args.get_int("--genus", 2);
      o.resolution = args.get_int("--resolution", 40);
      o.seed = static_cast<uint64_t>(seed);
      GenusSurfaceResult r = make_genus_surface(o);
      mesh = std::move(r.mesh);
    } else {
      auto res = [&](int fallback, int lo) {
        const int n = args.get_int("--resolution", fallback);
        if (n < lo || n > 4000)
          throw UsageError("--resolution for " + shape + " must be in " + std::to_string(lo) + "..4000");
        return n;
      };
      if (shape == "torus") {
        const int n = res(24, 3);
        mesh = make_torus({2 * n, n, 1.0, 0.4});
      } else if (shape == "sliver-torus") {
        SliverTorusOptions o;
        o.m = res(6, 3);
        o.seed = static_cast<uint64_t>(seed);
        mesh = make_sliver_torus(o);
      } else if (shape == "grid") {
        const int n = res(10, 1);
        GridOptions o;
        o.nx = o.ny = n;
        o.shear = args.get_double("--shear", 0.0);
        mesh = make_grid(o);
      } else if (shape == "cylinder") {
        const int n = res(8, 1);
        mesh = make_cylinder({4 * n, n, 1.0, 2.0});
      } else if (shape == "cone") {
        const int n = res(8, 1);
        mesh = make_cone({4 * n, n, 1.0, 1.0});
      } else if (shape == "cube") {
        mesh = make_cube({res(4, 1), 1.0});
      } else {
        throw UsageError("unknown shape '" + shape + "' (see 'hcut generate --help')");
      }
    }
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  min_angle = min_triangle_angle_deg(mesh);
  if (ext == ".off")
    save_off(out, mesh);
  else
    save_obj(out, mesh);

  const Topology t = compute_topology(mesh);
  if (args.has("--json")) {
    JsonWriter json;
    json.begin_object()
        .field("shape", shape)
        .field("vertices", t.vertices)
        .field("faces", t.faces)
        .field("genus", t.genus)
        .field("boundary_loops", t.boundary_loops)
        .field("min_angle_deg", min_angle)
        .end_object();
    std::printf("%s\n", json.str().c_str());
  } else {
    std::printf("wrote %s: %s, %d vertices, %d faces, genus %d, %d boundary loops, min angle %.2f deg\n", out.c_str(),
                shape.c_str(), t.vertices, t.faces, t.genus, t.boundary_loops, min_angle);
  }
  return 0;
}

const CommandRegistrar kGenerate("generate", "SHAPE --out MESH [--genus G] [--resolution N]: write a generated mesh",
                                 run_generate);

}  // namespace
}  // namespace hcut::cli
