// hcut gim MESH --source V --method M [--boundary arc|optimized] [--augment | --no-augment]
//          [--mates equal|free] --size N --out GIM.png|GIM.obj [--json]
// Geometry image of the square map of one cut (pipeline/geometry_image.h): a 16-bit PNG of the
// positions (with its bounding box in a JSON sidecar) or the stitched grid remesh as OBJ, and the
// remesh's Hausdorff distance to the input. By default several cuts are resampled, each map's
// boundary mated (param/mated_boundary.h), and the remesh closest to the input kept
// (pipeline/geometry_image_search.h, which the viewer's geometry-image window uses too).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "cli/json_writer.h"
#include "cli/png16.h"
#include "mesh/errors.h"
#include "mesh/mesh_io.h"
#include "mesh/topology.h"
#include "param/mated_boundary.h"
#include "pipeline/geometry_image.h"
#include "pipeline/geometry_image_search.h"
#include "pipeline/hausdorff_distance.h"
#include "pipeline/pipeline.h"

namespace hcut::cli {
namespace {

const char* kGimUsage =
    "usage: hcut gim MESH --source V --method gu2002|crossing|tree-cotree|greedy-basis --size N\n"
    "                --out GIM.png|GIM.obj [--boundary arc|optimized] [--augment | --no-augment]\n"
    "                [--mates equal|free] [--json]\n"
    "\n"
    "Cuts MESH from source vertex V, maps the disk onto the unit square (as 'hcut cut --param\n"
    "square') and resamples the map on an N x N grid (Gu, Gortler, Hoppe 2002, geometry images).\n"
    "  --size N      grid size, 2^k + 1 from 65 to 1025 (65, 129, 257, 513, 1025)\n"
    "  --out F.png   16-bit RGB PNG: pixel (i, N-1-j) holds the surface point at UV (i, j)/(N-1),\n"
    "                each coordinate scaled from the bounding box to 0..65535; the box goes to the\n"
    "                sidecar F.json ({\"size\",\"box_min\",\"box_max\",...})\n"
    "  --out F.obj   the grid as a triangle mesh, its boundary stitched along the cut (both sides of\n"
    "                the cut welded): one closed surface of the input's genus for a closed input\n"
    "  --boundary    as for 'hcut cut' (default arc)\n"
    "  (default)     the geometry images of the shortened cut, of every cut its augmentation keeps\n"
    "                (as 'hcut cut --augment') and of paths added where the remesh is farthest from\n"
    "                the input; the one whose remesh is closest to the input written\n"
    "  --augment     the augmented cut's only;  --no-augment  the shortened cut's only\n"
    "  --mates equal (default) the boundary of that map re-placed so that the two copies of each\n"
    "                cut edge have the same length along the square's straight sides (interior\n"
    "                edges between two boundary vertices split at their midpoints first), and the\n"
    "                interior mapped again on it (Gu et al. 2002, section 4), so that the two\n"
    "                sides' samples mirror each other\n"
    "  --mates free  the map as 'hcut cut' gives it\n"
    "  --json        print the result: the remesh's size, genus and its Hausdorff distance to the\n"
    "                input (also as a fraction of the input's bounding-box diagonal)\n";

std::string obj_text(const Mesh& m) {
  std::string s;
  s.reserve(48 * m.n_vertices() + 24 * m.n_faces());
  s += "# hcut gim: geometry image grid, stitched along the cut\n";
  char buf[128];
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    std::snprintf(buf, sizeof buf, "v %.17g %.17g %.17g\n", p[0], p[1], p[2]);
    s += buf;
  }
  for (auto f : m.faces()) {
    s += 'f';
    for (auto v : m.fv_range(f)) s += ' ' + std::to_string(v.idx() + 1);
    s += '\n';
  }
  return s;
}

std::vector<uint16_t> png_samples(const GeometryImage& g) {
  const int N = g.size;
  std::vector<uint16_t> rgb(static_cast<std::size_t>(N) * N * 3);
  for (int row = 0; row < N; ++row) {
    const int j = N - 1 - row;  // v grows upward, rows downward
    for (int i = 0; i < N; ++i)
      for (int a = 0; a < 3; ++a) {
        const double span = g.box_max[a] - g.box_min[a];
        const double x = span > 0 ? (g.position[static_cast<std::size_t>(j) * N + i][a] - g.box_min[a]) / span : 0.0;
        rgb[(static_cast<std::size_t>(row) * N + i) * 3 + a] =
            static_cast<uint16_t>(std::lround(std::clamp(x, 0.0, 1.0) * 65535));
      }
  }
  return rgb;
}

int run_gim(int argc, char** argv) {
  if (wants_help(argc, argv)) {
    std::fputs(kGimUsage, stdout);
    return 0;
  }
  const Args args(argc, argv, {"--source", "--method", "--size", "--out", "--boundary", "--mates"},
                  {"--json", "--augment", "--no-augment"});
  if (args.positional().size() != 1) throw UsageError("expected exactly one MESH");
  if (!args.has("--source")) throw UsageError("--source V is required");
  if (!args.has("--method")) throw UsageError("--method is required");
  if (!args.has("--size")) throw UsageError("--size N is required (2^k + 1, 65..1025)");
  if (!args.has("--out")) throw UsageError("--out GIM.png or GIM.obj is required");
  const std::string path = args.positional()[0];
  const std::string method = args.get("--method");
  CutMethod cut_method;
  if (!parse_cut_method(method, cut_method))
    throw UsageError("--method must be gu2002, crossing, tree-cotree or greedy-basis (got '" + method + "')");
  const int size = args.get_int("--size", 0);
  if (!valid_geometry_image_size(size))
    throw UsageError("--size must be 2^k + 1 between 65 and 1025 (65, 129, 257, 513, 1025), got " + args.get("--size"));
  const std::string out = args.get("--out");
  const std::string ext = std::filesystem::path(out).extension().string();
  if (ext != ".png" && ext != ".obj") throw UsageError("--out must end in .png or .obj (got '" + out + "')");
  const std::string boundary = args.get("--boundary", "arc");
  if (boundary != "arc" && boundary != "optimized")
    throw UsageError("--boundary must be arc or optimized (got '" + boundary + "')");
  const std::string mates = args.get("--mates", "equal");
  if (mates != "equal" && mates != "free") throw UsageError("--mates must be equal or free (got '" + mates + "')");

  if (args.has("--augment") && args.has("--no-augment"))
    throw UsageError("--augment and --no-augment exclude each other");
  // Which cuts are resampled: the shortened cut, its augmentation, or by default both, the one
  // whose remesh is closer to the input kept.
  const std::string cut_choice = args.has("--augment") ? "augmented" : args.has("--no-augment") ? "shortened" : "best";

  PipelineOptions opt;
  opt.source = args.get_int("--source", 0);
  opt.run_gu2002 = cut_method == CutMethod::Gu2002;
  opt.run_crossing = cut_method == CutMethod::Crossing;
  opt.run_tree_cotree = cut_method == CutMethod::TreeCotree;
  opt.run_greedy_basis = cut_method == CutMethod::GreedyBasis;
  opt.param_square = true;
  opt.boundary = boundary == "optimized" ? BoundaryPlacement::Optimized : BoundaryPlacement::Arc;
  opt.compute_homology = false;

  LoadReport report;
  const Mesh input = load_mesh(path, &report);
  for (const auto& w : report.warnings) std::fprintf(stderr, "hcut: warning: %s: %s\n", path.c_str(), w.c_str());
  PipelineResult r;
  try {
    r = run_pipeline(input, opt);
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
  GeometryImageSearchOptions so;
  so.image.size = size;
  so.boundary = opt.boundary;
  so.mate = mates == "equal";
  so.cuts = cut_choice == "augmented"   ? GeometryImageCuts::Augmented
            : cut_choice == "shortened" ? GeometryImageCuts::Shortened
                                        : GeometryImageCuts::All;
  const GeometryImageSearchResult best = search_geometry_image(r, cut_method, so);
  const MethodResult& m = *r.method(cut_method);
  const GeometryImageCandidate& kept = best.candidates[best.kept];
  const GeometryImage& g = best.image;
  const Topology& topo = best.topology;
  const HausdorffResult& h = best.hausdorff;
  const MatedBoundaryResult& mated = best.mated;
  if (mates == "equal" && !mated.mated)
    std::fprintf(stderr,
                 "hcut: warning: %s: the cut's two sides could not be given equal lengths; the map is used as mapped\n",
                 path.c_str());
  // Handles or holes of the input that fit between two boundary samples close in the remesh.
  if (!kept.closed)
    std::fprintf(stderr,
                 "hcut: warning: %s: the %dx%d remesh has %d component(s), genus %d and %d boundary loop(s), the "
                 "input genus %d and %d boundary loop(s): features smaller than the sample spacing closed (a larger "
                 "--size keeps them)\n",
                 path.c_str(), size, size, topo.components, topo.genus, topo.boundary_loops, r.genus, r.boundary_loops);

  // Outputs only after every step succeeded, each atomically.
  if (ext == ".png") {
    JsonWriter side;
    side.begin_object().field("size", size).field("method", method).field("source", opt.source);
    side.key("box_min").begin_array().value(g.box_min[0]).value(g.box_min[1]).value(g.box_min[2]).end_array();
    side.key("box_max").begin_array().value(g.box_max[0]).value(g.box_max[1]).value(g.box_max[2]).end_array();
    side.field("encoding", std::string("16-bit RGB, (p - box_min) / (box_max - box_min) * 65535, row 0 = v 1"));
    side.end_object();
    const std::string sidecar = std::filesystem::path(out).replace_extension(".json").string();
    const std::string png = encode_png_rgb16(size, size, png_samples(g));
    write_file_atomically(sidecar, side.str() + "\n");
    try {
      write_file_atomically(out, png);
    } catch (...) {
      std::filesystem::remove(sidecar);
      throw;
    }
  } else {
    write_file_atomically(out, obj_text(g.remesh));
  }

  const double fraction = h.diagonal > 0 ? h.distance / h.diagonal : 0.0;
  if (args.has("--json")) {
    JsonWriter j;
    j.begin_object().field("method", method).field("source", opt.source).field("size", size);
    j.field("boundary", boundary).field("mates", mates).field("l2", mated.param.stretch.l2);
    if (mates == "equal") {
      j.key("mated_boundary").begin_object();
      j.field("mated", mated.mated).field("cut_edges", mated.mated_edges).field("unmated_edges", mated.unmated_edges);
      j.field("l2_before", best.map.stretch.l2);
      j.field("length_ratio_before", mated.ratio_before).field("length_ratio_after", mated.ratio_after);
      j.end_object();
    }
    j.key("augment").begin_object().field("choice", cut_choice);
    j.field("kept", std::string(kept.paths == 0 ? "shortened" : "augmented")).field("kept_cut", kept.cut);
    j.field("steps", kept.paths).field("stretch_steps", best.stretch_steps);
    j.end_object();
    // Every cut resampled (geometry_image_search.h), the kept one at index "kept".
    j.key("candidates").begin_array();
    for (const GeometryImageCandidate& c : best.candidates) {
      j.begin_object().field("cut", c.cut).field("paths", c.paths).field("l2", c.l2).field("mated", c.mated);
      j.field("closed", c.closed);
      if (c.failure.empty())
        j.field("fraction_of_diagonal", c.fraction);
      else
        j.field("failure", c.failure);
      j.end_object();
    }
    j.end_array();
    j.field("kept", best.kept);
    j.key("remesh").begin_object();
    j.field("vertices", topo.vertices).field("faces", topo.faces).field("components", topo.components);
    j.field("boundary_loops", topo.boundary_loops)
        .field("genus", topo.genus)
        .field("stitched_points", g.stitched_points)
        .field("snapped_samples", g.snapped_samples);
    j.end_object();
    j.field("input_genus", r.genus);
    j.key("hausdorff").begin_object();
    j.field("distance", h.distance).field("fraction_of_diagonal", fraction);
    j.field("remesh_to_input", h.a_to_b).field("input_to_remesh", h.b_to_a);
    j.key("remesh_to_input_at")
        .begin_array()
        .value(h.a_to_b_at[0])
        .value(h.a_to_b_at[1])
        .value(h.a_to_b_at[2])
        .end_array();
    j.key("input_to_remesh_at")
        .begin_array()
        .value(h.b_to_a_at[0])
        .value(h.b_to_a_at[1])
        .value(h.b_to_a_at[2])
        .end_array();
    j.end_object();
    j.key("time_s")
        .begin_object()
        .field("pipeline", m.time.total)
        .field("augment", best.augment_time)
        .field("mate", best.mate_time)
        .field("resample", best.resample_time)
        .field("hausdorff", best.hausdorff_time)
        .end_object();
    j.end_object();
    std::printf("%s\n", j.str().c_str());
  } else {
    std::printf(
        "%s: %dx%d geometry image (%s, %s boundary), remesh %d vertices %d faces genus %d, Hausdorff %.4g "
        "(%.3f%% of the diagonal)\n",
        path.c_str(), size, size, method.c_str(), boundary.c_str(), topo.vertices, topo.faces, topo.genus, h.distance,
        100 * fraction);
  }
  return 0;
}

const CommandRegistrar kRegisterGim("gim", "geometry image of a cut's square map (16-bit PNG or stitched OBJ remesh)",
                                    run_gim);

}  // namespace
}  // namespace hcut::cli
