// hcut cut MESH --source V|auto[:K] --method gu2002|crossing|tree-cotree|greedy-basis
//          [--distances graph|exact|hops] [--param none|square|circle] [--boundary arc|optimized] [--augment]
//          [--jobs N] [--out CUT.obj] [--classes-out CLASSES.json] [--classes paper|locus] [--approximate T]
//          [--no-shorten] --json
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "cli/json_writer.h"
#include "cli/memory_budget_arg.h"
#include "mesh/errors.h"
#include "mesh/mesh_io.h"
#include "pipeline/cut_obj.h"
#include "pipeline/pipeline.h"
#include "pipeline/source_search.h"

namespace hcut::cli {
namespace {

const char* kCutUsage =
    "usage: hcut cut MESH --source V|auto[:K] --method gu2002|crossing|tree-cotree|greedy-basis\n"
    "                [--distances graph|exact|hops] [--param none|square|circle] [--boundary arc|optimized]\n"
    "                [--augment] [--jobs N] [--out CUT.obj] [--classes-out CLASSES.json]\n"
    "                [--classes paper|locus] [--approximate T] [--memory-budget MB]\n"
    "                [--no-shorten] [--json]\n"
    "\n"
    "Cuts MESH into a topological disk from source vertex V (0-based, input order) and, with\n"
    "--param, parameterizes the disk onto the unit square or circle (Yoshizawa et al. 2004).\n"
    "  --method gu2002     Gu et al. 2002: peel faces by geodesic distance, prune, shorten loops\n"
    "  --method crossing   the paths-crossing method: three-queue peeling guided by edge classes\n"
    "  --method tree-cotree   Eppstein 2003: spanning tree from V, breadth-first dual tree of the\n"
    "                      other edges; the 2g edges in neither close the loops of the cut\n"
    "  --method greedy-basis  Erickson & Whittlesey 2005: the shortest system of loops at V\n"
    "                      (shortest-path tree, maximum dual spanning tree by loop length);\n"
    "                      --json adds \"loops\": the loop lengths\n"
    "  --distances graph   tree of the two methods above by edge-graph (Dijkstra) distances\n"
    "                      (the default)\n"
    "  --distances exact   the exact geodesic field's paths from V, each vertex hung from the\n"
    "                      first vertex or edge its path reaches (snapped to edges)\n"
    "  --distances hops    tree-cotree only: breadth-first tree in hop count (as BFF builds it)\n"
    "  (with boundary: the boundary is one node of the tree; 2g + b - 1 loops for b boundary loops)\n"
    "  --classes paper     edge classes by the paper's green/blue rules\n"
    "  --classes locus     edge classes by the geodesic-direction jump detector (complete cut locus)\n"
    "  --approximate T     the geodesic by Surazhsky et al.'s approximate algorithm (adjacent\n"
    "                      windows merged where that moves distances by at most T times the\n"
    "                      bounding-box diagonal): faster, no longer exact; classes and cuts come\n"
    "                      from its windows; --json says \"geodesic\": \"approximate\"\n"
    "  --memory-budget MB  stop with an error (exit 1) instead of taking more than MB megabytes\n"
    "                      (2^20 bytes) for the geodesic (MB > 0; default: three quarters of the\n"
    "                      machine's physical memory)\n"
    "  --no-shorten        skip loop shortening\n"
    "  --boundary arc      the disk's boundary fixed by arc length (default, the paper's setting)\n"
    "  --boundary optimized  boundary vertices slide along the square's sides (or the circle)\n"
    "                      inside the stretch minimization; corners stay corners\n"
    "  --augment           Gu et al. 2002's cut augmentation: add the shortest path from the vertex\n"
    "                      of largest stretch to the cut while the L2 stretch falls (needs --param;\n"
    "                      each step scored on the arc boundary's map, then --boundary maps the\n"
    "                      kept cut); --json adds \"augment\": steps, tries, l2_per_step\n"
    "  --source auto[:K]   K candidate sources (default 8) by farthest-point sampling on the exact\n"
    "                      geodesic, each cut with gu2002 and crossing (and --method) and mapped to\n"
    "                      the square; the one of lowest square L2 for --method is used, and --json\n"
    "                      adds \"source_search\": every candidate's L2\n"
    "  --jobs N            --source auto: candidates run in parallel (default 1)\n"
    "  --out CUT.obj       v = input vertices, vt = UVs per disk vertex, f v/vt in face order\n"
    "  --classes-out F     green/blue/red/yellow edge lists (input vertex indices) as JSON\n"
    "  --json              print the result as one JSON object (contract: ../shared/NOTES.md §2)\n";

void write_edge_list(JsonWriter& j, const std::vector<std::array<int, 2>>& edges) {
  j.begin_array();
  for (const auto& e : edges) j.begin_array().value(e[0]).value(e[1]).end_array();
  j.end_array();
}

// --source V or auto[:K].
struct SourceArg {
  bool automatic = false;
  int vertex = 0;
  int candidates = 8;
};

SourceArg parse_source_arg(const std::string& text) {
  SourceArg s;
  if (text.rfind("auto", 0) != 0) {
    s.vertex = parse_int(text, "--source");
    return s;
  }
  s.automatic = true;
  if (text == "auto") return s;
  if (text[4] != ':') throw UsageError("--source must be a vertex index, auto or auto:K (got '" + text + "')");
  s.candidates = parse_int(text.substr(5), "--source auto:K");
  if (s.candidates < 1 || s.candidates > 256)
    throw UsageError("--source auto:K needs 1 <= K <= 256 candidates (got " + text.substr(5) + ")");
  return s;
}

int run_cut(int argc, char** argv) {
  if (wants_help(argc, argv)) {
    std::fputs(kCutUsage, stdout);
    return 0;
  }
  const Args args(argc, argv,
                  {"--source", "--method", "--param", "--out", "--classes-out", "--classes", "--distances",
                   "--boundary", "--jobs", "--approximate", "--memory-budget"},
                  {"--json", "--no-shorten", "--augment"});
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
  if (!distances.empty() && distances != "graph" && distances != "exact" && distances != "hops")
    throw UsageError("--distances must be graph, exact or hops (got '" + distances + "')");
  if (!distances.empty() && !tree_method)
    throw UsageError("--distances applies to --method tree-cotree and greedy-basis only");
  if (distances == "hops" && cut_method != CutMethod::TreeCotree)
    throw UsageError("--distances hops applies to --method tree-cotree only");
  if (param != "none" && param != "square" && param != "circle")
    throw UsageError("--param must be none, square or circle");
  if (!rule.empty() && rule != "paper" && rule != "locus") throw UsageError("--classes must be paper or locus");
  const std::string boundary = args.get("--boundary", "arc");
  if (boundary != "arc" && boundary != "optimized")
    throw UsageError("--boundary must be arc or optimized (got '" + boundary + "')");
  if (args.has("--boundary") && param == "none") throw UsageError("--boundary needs --param square or circle");
  if (args.has("--augment") && param == "none")
    throw UsageError("--augment needs --param square or circle (it measures each step by the map's stretch)");
  const SourceArg source = parse_source_arg(args.get("--source"));
  const int jobs = args.get_int("--jobs", 1);
  if (jobs < 1 || jobs > 64) throw UsageError("--jobs must be between 1 and 64");
  if (args.has("--jobs") && !source.automatic) throw UsageError("--jobs applies to --source auto only");

  PipelineOptions opt;
  opt.source = source.vertex;
  if (args.has("--approximate")) {
    opt.approximate = args.get_double("--approximate", 0);
    if (!(opt.approximate > 0) || !std::isfinite(opt.approximate))
      throw UsageError("--approximate needs a tolerance T > 0 (got '" + args.get("--approximate") + "')");
  }
  opt.memory_budget = memory_budget_arg(args);
  opt.boundary = boundary == "optimized" ? BoundaryPlacement::Optimized : BoundaryPlacement::Arc;
  opt.augment = args.has("--augment");
  opt.run_gu2002 = cut_method == CutMethod::Gu2002;
  opt.run_crossing = cut_method == CutMethod::Crossing;
  opt.run_tree_cotree = cut_method == CutMethod::TreeCotree;
  opt.run_greedy_basis = cut_method == CutMethod::GreedyBasis;
  opt.distances = distances == "exact" ? CutDistances::Exact : CutDistances::Graph;
  opt.tree_cotree_breadth_first = distances == "hops";
  if (!rule.empty()) opt.classes = rule == "locus" ? ClassRule::Locus : ClassRule::Paper;
  opt.shorten = !args.has("--no-shorten");
  opt.param_square = param == "square";
  opt.param_circle = param == "circle";

  LoadReport report;
  const Mesh input = load_mesh(path, &report);
  for (const auto& w : report.warnings) std::fprintf(stderr, "hcut: warning: %s: %s\n", path.c_str(), w.c_str());
  PipelineResult r;
  SourceSearchResult search;
  try {
    if (source.automatic) {
      SourceSearchOptions so;
      so.candidates = source.candidates;
      so.jobs = jobs;
      so.pipeline = opt;
      so.pipeline.run_gu2002 = so.pipeline.run_crossing = true;
      search = search_source(input, so);
      const std::size_t k =
          std::find(search.methods.begin(), search.methods.end(), cut_method) - search.methods.begin();
      opt.source = search.candidates[search.best[k]].source;
    }
    r = run_pipeline(input, opt);
  } catch (const MemoryBudgetError& e) {
    throw memory_budget_message(path, e,
                                opt.approximate > 0 ? "give a larger --memory-budget"
                                                    : "--approximate T needs less, or give a larger --memory-budget");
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
    j.key("green");
    write_edge_list(j, input_edges(r, r.classes.green));
    j.key("blue");
    write_edge_list(j, input_edges(r, r.classes.blue));
    j.key("red");
    write_edge_list(j, input_edges(r, r.classes.red));
    j.key("yellow");
    write_edge_list(j, input_edges(r, r.classes.yellow));
    j.end_object();
    write_file_atomically(args.get("--classes-out"), j.str() + "\n");
  }

  JsonWriter j;
  j.begin_object();
  j.field("method", method).field("source", opt.source).field("genus", r.genus);
  j.field("geodesic", std::string(opt.approximate > 0 ? "approximate" : "exact"));
  if (opt.approximate > 0) j.field("approximate", opt.approximate);
  j.key("cut_edges");
  write_edge_list(j, input_edges(r, m.cut.in_cut));
  j.field("cut_length", m.length);
  j.field("cut_length_before_shortening", m.length_before);
  if (source.automatic) {
    j.key("source_search").begin_array();
    for (const SourceCandidate& c : search.candidates) {
      j.begin_object().field("source", c.source);
      for (std::size_t k = 0; k < search.methods.size(); ++k)
        j.field(std::string("l2_") + cut_method_name(search.methods[k]), c.l2[k]);
      if (!c.error.empty()) j.field("error", c.error);
      j.end_object();
    }
    j.end_array();
  }
  if (p) j.field("boundary", boundary);
  if (m.augmented) {
    j.key("augment").begin_object().field("steps", m.augment_steps).field("tries", m.augment_tries);
    j.field("measured_with", boundary);  // each step's L2 is the requested boundary's map
    j.field("cut_length_before", m.length_before_augment);
    j.key("l2_per_step").begin_array();
    for (double l : m.augment_l2) j.value(l);
    j.end_array().end_object();
  }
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
    j.field("bulged_chords", p->bulged_chords);
    j.key("l2_history").begin_array();
    for (double l : p->l2_history) j.value(l);
    j.end_array();
    if (opt.boundary == BoundaryPlacement::Optimized)
      j.field("boundary_optimized", p->boundary_optimized)
          .field("descent_iterations", p->descent_iterations)
          .field("polish_sweeps", p->polish_sweeps);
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
  j.field("cut", m.time.cut).field("shorten", m.time.shorten);
  if (m.augmented) j.field("augment", m.time.augment);
  j.field("param", m.time.param);
  j.field("total", m.time.total);
  j.end_object();
  j.end_object();

  if (args.has("--json")) {
    std::printf("%s\n", j.str().c_str());
  } else {
    std::printf("%s: genus %d, %s cut of %zu edges, length %.6g (%.6g before shortening)\n", path.c_str(), r.genus,
                method.c_str(), m.cut.edge_count(), m.length, m.length_before);
    std::printf("disk: %d vertices, %d faces, euler %d, %d boundary loop(s)\n", m.disk_check.vertices,
                m.disk_check.faces, m.disk_check.euler, m.disk_check.boundary_loops);
    if (cut_method == CutMethod::GreedyBasis) {
      std::printf("%zu loops at v_s, lengths:", m.loops.size());
      for (double l : m.loops) std::printf(" %.6g", l);
      std::printf("\n");
    }
    if (source.automatic) std::printf("source: %d (best of %zu candidates)\n", opt.source, search.candidates.size());
    if (m.augmented) std::printf("augmentation: %d path(s) added\n", m.augment_steps);
    if (p)
      std::printf("stretch (%s): L2 %.6g, Linf %.6g, %d flipped, %d iterations\n", param.c_str(), p->stretch.l2,
                  p->stretch.linf, p->stretch.flipped, p->iterations);
  }
  return 0;
}

const CommandRegistrar kRegisterCut(
    "cut", "cut MESH into a disk from --source V (gu2002 | crossing | tree-cotree | greedy-basis), parameterize",
    run_cut);

}  // namespace
}  // namespace hcut::cli
