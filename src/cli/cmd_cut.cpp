// hcut cut MESH --source V --method gu2002|crossing|tree-cotree|greedy-basis [--distances graph|exact]
//          [--param none|square|circle] [--out CUT.obj] [--classes-out CLASSES.json]
//          [--classes paper|locus] [--no-shorten] --json
#include <algorithm>
#include <array>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "cli/json_writer.h"
#include "cli/cut_obj.h"
#include "mesh/errors.h"
#include "mesh/mesh_io.h"
#include "pipeline/pipeline.h"

namespace hcut::cli {
namespace {

const char* kCutUsage =
    "usage: hcut cut MESH --source V --method gu2002|crossing|tree-cotree|greedy-basis\n"
    "                [--distances graph|exact] [--param none|square|circle] [--out CUT.obj]\n"
    "                [--classes-out CLASSES.json] [--classes paper|locus] [--no-shorten] [--json]\n"
    "\n"
    "Cuts MESH into a topological disk from source vertex V (0-based, input order) and, with\n"
    "--param, parameterizes the disk onto the unit square or circle (Yoshizawa et al. 2004).\n"
    "  --method gu2002     Gu et al. 2002: peel faces by geodesic distance, prune, shorten loops\n"
    "  --method crossing   the paths-crossing method: three-queue peeling guided by edge classes\n"
    "  --method tree-cotree   Eppstein 2003: breadth-first tree from V, breadth-first dual tree of\n"
    "                      the other edges; the 2g edges in neither close the loops of the cut\n"
    "  --method greedy-basis  Erickson & Whittlesey 2005: the shortest system of loops at V\n"
    "                      (shortest-path tree, maximum dual spanning tree by loop length);\n"
    "                      --json adds \"loops\": the loop lengths\n"
    "  --distances graph   tree of the two methods above by edge-graph (Dijkstra) distances (the\n"
    "                      default of greedy-basis; tree-cotree is breadth-first unless given)\n"
    "  --distances exact   by the exact geodesic's vertex distances, the tree snapped to edges\n"
    "  --classes paper     edge classes by the paper's green/blue rules\n"
    "  --classes locus     edge classes by the geodesic-direction jump detector (complete cut locus)\n"
    "  --no-shorten        skip loop shortening\n"
    "  --out CUT.obj       v = input vertices, vt = UVs per disk vertex, f v/vt in face order\n"
    "  --classes-out F     green/blue/red/yellow edge lists (input vertex indices) as JSON\n"
    "  --json              print the result as one JSON object (contract: ../shared/NOTES.md §2)\n";


void write_edge_list(JsonWriter& j, const std::vector<std::array<int, 2>>& edges) {
  j.begin_array();
  for (const auto& e : edges) j.begin_array().value(e[0]).value(e[1]).end_array();
  j.end_array();
}


int run_cut(int argc, char** argv) {
  if (wants_help(argc, argv)) {
    std::fputs(kCutUsage, stdout);
    return 0;
  }
  const Args args(argc, argv,
                  {"--source", "--method", "--param", "--out", "--classes-out", "--classes", "--distances"},
                  {"--json", "--no-shorten"});
  if (args.positional().size() != 1) throw UsageError("expected exactly one MESH");
  if (!args.has("--source")) throw UsageError("--source V is required");
  if (!args.has("--method")) throw UsageError("--method gu2002|crossing|tree-cotree|greedy-basis is required");
  const std::string path = args.positional()[0];
  const std::string method = args.get("--method");
  const std::string param = args.get("--param", "none");
  const std::string rule = args.get("--classes", "");
  CutMethod cut_method;
  if (!parse_cut_method(method, cut_method))
    throw UsageError("--method must be gu2002, crossing, tree-cotree or greedy-basis (got '" + method + "')");
  const bool tree_method = cut_method == CutMethod::TreeCotree || cut_method == CutMethod::GreedyBasis;
  const std::string distances = args.get("--distances", "");
  if (!distances.empty() && distances != "graph" && distances != "exact")
    throw UsageError("--distances must be graph or exact (got '" + distances + "')");
  if (!distances.empty() && !tree_method)
    throw UsageError("--distances applies to --method tree-cotree and greedy-basis only");
  if (param != "none" && param != "square" && param != "circle")
    throw UsageError("--param must be none, square or circle");
  if (!rule.empty() && rule != "paper" && rule != "locus") throw UsageError("--classes must be paper or locus");

  PipelineOptions opt;
  opt.source = args.get_int("--source", 0);
  opt.run_gu2002 = cut_method == CutMethod::Gu2002;
  opt.run_crossing = cut_method == CutMethod::Crossing;
  opt.run_tree_cotree = cut_method == CutMethod::TreeCotree;
  opt.run_greedy_basis = cut_method == CutMethod::GreedyBasis;
  opt.distances = distances == "exact" ? CutDistances::Exact : CutDistances::Graph;
  opt.tree_cotree_breadth_first = distances.empty();
  if (!rule.empty()) opt.classes = rule == "locus" ? ClassRule::Locus : ClassRule::Paper;
  opt.shorten = !args.has("--no-shorten");
  opt.param_square = param == "square";
  opt.param_circle = param == "circle";

  LoadReport report;
  const Mesh input = load_mesh(path, &report);
  for (const auto& w : report.warnings) std::fprintf(stderr, "hcut: warning: %s: %s\n", path.c_str(), w.c_str());
  Result r;
  try {
    r = run_pipeline(input, opt);
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
  const MethodResult& m = *r.method(cut_method);
  const ParamResult* p = opt.param_square ? &*m.square : opt.param_circle ? &*m.circle : nullptr;

  // Outputs are written only after every step succeeded, each atomically.
  if (args.has("--out")) write_cut_obj(args.get("--out"), input, r, m, p);
  if (args.has("--classes-out")) {
    JsonWriter j;
    j.begin_object();
    j.key("green"); write_edge_list(j, input_edges(r, r.classes.green));
    j.key("blue"); write_edge_list(j, input_edges(r, r.classes.blue));
    j.key("red"); write_edge_list(j, input_edges(r, r.classes.red));
    j.key("yellow"); write_edge_list(j, input_edges(r, r.classes.yellow));
    j.end_object();
    write_file_atomically(args.get("--classes-out"), j.str() + "\n");
  }

  JsonWriter j;
  j.begin_object();
  j.field("method", method).field("source", opt.source).field("genus", r.genus);
  j.key("cut_edges");
  write_edge_list(j, input_edges(r, m.cut.in_cut));
  j.field("cut_length", m.length);
  j.field("cut_length_before_shortening", m.length_before);
  if (tree_method) {
    // The distances the method's spanning tree from v_s follows.
    const bool bfs = cut_method == CutMethod::TreeCotree && opt.tree_cotree_breadth_first;
    j.field("tree", std::string(bfs ? "breadth-first" : opt.distances == CutDistances::Exact ? "exact" : "graph"));
  }
  if (cut_method == CutMethod::GreedyBasis) {
    j.key("loops").begin_array();
    for (double l : m.loops) j.value(l);
    j.end_array();
  }
  j.key("disk").begin_object();
  j.field("vertices", m.disk_check.vertices).field("faces", m.disk_check.faces);
  j.field("euler", m.disk_check.euler).field("boundary_loops", m.disk_check.boundary_loops);
  j.end_object();
  if (p) {
    j.key("stretch").begin_object();
    j.field("shape", param).field("l2", p->stretch.l2).field("linf", p->stretch.linf);
    j.field("flipped", p->stretch.flipped).field("iterations", p->iterations);
    j.end_object();
  }
  j.key("classes").begin_object();
  j.field("rule", std::string(opt.classes == ClassRule::Locus ? "locus" : "paper"));
  j.field("green", r.classes.n_green).field("blue", r.classes.n_blue);
  j.field("red", r.classes.n_red).field("yellow", r.classes.n_yellow);
  j.field("h1_red", r.classes.h1_red).field("h1_rho", r.classes.h1_rho);
  j.end_object();
  j.key("time_s").begin_object();
  j.field("geodesic", r.geodesic_time).field("classify", r.classify_time);
  j.field("cut", m.time.cut).field("shorten", m.time.shorten).field("param", m.time.param);
  j.field("total", m.time.total);
  j.end_object();
  j.end_object();

  if (args.has("--json")) {
    std::printf("%s\n", j.str().c_str());
  } else {
    std::printf("%s: genus %d, %s cut of %zu edges, length %.6g (%.6g before shortening)\n", path.c_str(),
                r.genus, method.c_str(), m.cut.edge_count(), m.length, m.length_before);
    std::printf("disk: %d vertices, %d faces, euler %d, %d boundary loop(s)\n", m.disk_check.vertices,
                m.disk_check.faces, m.disk_check.euler, m.disk_check.boundary_loops);
    if (cut_method == CutMethod::GreedyBasis) {
      std::printf("%zu loops at v_s, lengths:", m.loops.size());
      for (double l : m.loops) std::printf(" %.6g", l);
      std::printf("\n");
    }
    if (p)
      std::printf("stretch (%s): L2 %.6g, Linf %.6g, %d flipped, %d iterations\n", param.c_str(), p->stretch.l2,
                  p->stretch.linf, p->stretch.flipped, p->iterations);
  }
  return 0;
}


const CommandRegistrar kRegisterCut("cut", "cut MESH into a disk from --source V (gu2002 | crossing | tree-cotree | greedy-basis), parameterize", run_cut);

}  // namespace
}  // namespace hcut::cli
