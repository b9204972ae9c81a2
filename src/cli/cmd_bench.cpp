// hcut bench MESH... [--sources V,V,...] [--out TABLE.md] [--csv] [--jobs N] [--methods LIST]
//                   [--distances graph|exact|hops]
// The paper's Table 1: per (model, source) the genus, the cut-graph time of both methods, and the
// normalized L2 stretch of the square and circular parameterizations of both cuts. With --methods
// other than the paper's two, one row per (model, source, method) with the cut lengths too. With
// --variants, one row per (model, source, method, variant): as the paper, with --augment, with
// --boundary optimized, and with both.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "mesh/errors.h"
#include "mesh/mesh_io.h"
#include "pipeline/pipeline.h"

namespace hcut::cli {
namespace {

const char* kBenchUsage =
    "usage: hcut bench MESH... [--sources V,V,...] [--out TABLE.md] [--csv] [--jobs N]\n"
    "                  [--classes paper|locus] [--methods LIST] [--distances graph|exact|hops]\n"
    "                  [--approximate T]\n"
    "\n"
    "Reproduces the paper's Table 1 for the given models: for every model and source vertex, the\n"
    "genus, the time to build the cut graph with the original method (Gu et al. 2002) and ours\n"
    "(paths crossing; excluding the shared exact geodesic), and the normalized L2 stretch of the\n"
    "square and circular stretch-minimizing parameterizations of both cuts. The lower error of each\n"
    "pair is marked in bold. Sources default to 0, V/3 and 2V/3 of each model.\n"
    "  --csv      print CSV instead of Markdown\n"
    "  --jobs N   run N cases in parallel (default 1; timings are then less reliable)\n"
    "  --methods LIST      comma-separated cut methods among gu2002, crossing, tree-cotree,\n"
    "                      greedy-basis (default gu2002,crossing: the paper's Table 1). Any other\n"
    "                      list prints one row per (model, source, method): cut time, cut length\n"
    "                      before and after shortening, square and circular L2, and the medians\n"
    "  --distances graph|exact|hops   the tree of tree-cotree and greedy-basis (see 'hcut cut\n"
    "                      --help'; default graph; hops: tree-cotree breadth-first, greedy-basis graph)\n"
    "  --variants          one row per (model, source, method, variant): the paper's setting\n"
    "                      (arc), --augment, --boundary optimized, and both (see 'hcut cut --help'),\n"
    "                      on one geodesic field per case; then the medians per method and variant\n"
    "  --approximate T     every case on Surazhsky's approximate geodesic (see 'hcut cut --help'); the\n"
    "                      Markdown table then ends with a line saying so\n";

// The variants of --variants: cut augmentation and the boundary of the maps.
struct Variant {
  const char* name;
  bool augment;
  BoundaryPlacement boundary;
};
const Variant kVariants[] = {{"arc", false, BoundaryPlacement::Arc},
                             {"augment", true, BoundaryPlacement::Arc},
                             {"optimized", false, BoundaryPlacement::Optimized},
                             {"augment+optimized", true, BoundaryPlacement::Optimized}};

struct Case {
  std::string model;  // file name as given
  int model_index = 0;
  int source = 0;
};

// One method's figures on one case.
struct MethodRow {
  double time = 0;  // cut + shorten (+ classification for crossing)
  double length_before = 0, length = 0;
  double square = 0, circular = 0;
  int edges = 0, loops = 0;
  int augment_steps = 0;
  double param_time = 0;  // augmentation + parameterizations
};

struct Row {
  std::vector<MethodRow> methods;                // in --methods order
  std::vector<std::vector<MethodRow>> variants;  // --variants: per variant, per method
  bool ok = false;
  std::string error;
  int genus = 0;
  double geodesic = 0;
  double time_orig = 0, time_ours = 0;
  double sq_orig = 0, sq_ours = 0, ci_orig = 0, ci_ours = 0;
  int edges_orig = 0, edges_ours = 0;
};

std::string fmt(double v) {
  if (!std::isfinite(v)) return "inf";
  char buf[32];
  if (std::fabs(v) >= 1e4)
    std::snprintf(buf, sizeof buf, "%.1fK", v / 1e3);
  else if (std::fabs(v) >= 100)
    std::snprintf(buf, sizeof buf, "%.1f", v);
  else
    std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

// The pair (a = original, b = ours), the lower one in bold.
std::string pair_md(double a, double b) {
  const std::string sa = fmt(a), sb = fmt(b);
  if (a < b) return "**" + sa + "** | " + sb;
  if (b < a) return sa + " | **" + sb + "**";
  return sa + " | " + sb;
}

double cut_time(const MethodResult& m, double classify) { return m.time.cut + m.time.shorten + classify; }

std::vector<CutMethod> parse_methods(const std::string& list) {
  std::vector<CutMethod> out;
  std::size_t at = 0;
  while (at <= list.size()) {
    const std::size_t comma = std::min(list.find(',', at), list.size());
    const std::string name = list.substr(at, comma - at);
    CutMethod m;
    if (!parse_cut_method(name, m))
      throw UsageError("--methods: '" + name + "' is not a method (gu2002, crossing, tree-cotree, greedy-basis)");
    if (std::find(out.begin(), out.end(), m) != out.end()) throw UsageError("--methods: '" + name + "' given twice");
    out.push_back(m);
    at = comma + 1;
  }
  return out;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The row of case c whose run failed: its number, model and v_s, then the error. In CSV the error
// is the last column, after csv_empty empty ones; in Markdown it takes the genus's neighbour column,
// followed by markdown_empty empty cells.
std::string failed_case_row(std::size_t c, const std::string& model, int source, const std::string& error, bool csv,
                            int csv_empty, int markdown_empty) {
  char head[256];
  std::snprintf(head, sizeof head, csv ? "%02zu,%s,%d" : "| %02zu | %s | %d |", c + 1, model.c_str(), source);
  if (csv) return head + std::string(csv_empty + 1, ',') + "\"" + error + "\"\n";
  std::string row = head + std::string(" | error: ") + error + " |";
  for (int k = 0; k < markdown_empty; ++k) row += " |";
  return row + "\n";
}

// One row per (case, method), then the median of each column per method.
std::string method_table(const std::vector<Case>& cases, const std::vector<Row>& rows,
                         const std::vector<CutMethod>& methods, bool csv) {
  std::string out;
  char buf[512];
  if (csv)
    out +=
        "case,model,source,genus,method,cut_time_s,cut_length_before,cut_length,l2_square,l2_circular,cut_edges,"
        "loops,error\n";
  else
    out +=
        "| case | model | v_s | genus | method | cut time (ms) | cut length before shortening | cut length | "
        "square L2 | circular L2 |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const Row& r = rows[c];
    const std::string name = std::filesystem::path(cases[c].model).filename().string();
    if (!r.ok) {
      out += failed_case_row(c, name, cases[c].source, r.error, csv, 9, 5);
      continue;
    }
    for (std::size_t k = 0; k < methods.size(); ++k) {
      const MethodRow& m = r.methods[k];
      if (csv)
        std::snprintf(buf, sizeof buf, "%02zu,%s,%d,%d,%s,%.6g,%.9g,%.9g,%.9g,%.9g,%d,%d,\n", c + 1, name.c_str(),
                      cases[c].source, r.genus, cut_method_name(methods[k]), m.time, m.length_before, m.length,
                      m.square, m.circular, m.edges, m.loops);
      else
        std::snprintf(buf, sizeof buf, "| %02zu | %s | %d | %d | %s | %.2f | %s | %s | %s | %s |\n", c + 1,
                      name.c_str(), cases[c].source, r.genus, cut_method_name(methods[k]), 1e3 * m.time,
                      fmt(m.length_before).c_str(), fmt(m.length).c_str(), fmt(m.square).c_str(),
                      fmt(m.circular).c_str());
      out += buf;
    }
  }
  if (csv) return out;
  out +=
      "\nMedians over the cases that succeeded:\n\n| method | cut time (ms) | cut length before shortening | "
      "cut length | square L2 | circular L2 |\n|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < methods.size(); ++k) {
    std::vector<double> time, before, after, sq, ci;
    for (const Row& r : rows) {
      if (!r.ok) continue;
      const MethodRow& m = r.methods[k];
      time.push_back(m.time), before.push_back(m.length_before), after.push_back(m.length);
      sq.push_back(m.square), ci.push_back(m.circular);
    }
    std::snprintf(buf, sizeof buf, "| %s | %.2f | %s | %s | %s | %s |\n", cut_method_name(methods[k]),
                  1e3 * median(time), fmt(median(before)).c_str(), fmt(median(after)).c_str(), fmt(median(sq)).c_str(),
                  fmt(median(ci)).c_str());
    out += buf;
  }
  out +=
      "\nCut time: cut + loop shortening, one run, excluding the shared exact geodesic (crossing's includes its "
      "edge classes).\n";
  return out;
}

// --variants: one row per (case, method, variant), then the medians per method and variant.
std::string variant_table(const std::vector<Case>& cases, const std::vector<Row>& rows,
                          const std::vector<CutMethod>& methods, bool csv) {
  std::string out;
  char buf[512];
  if (csv)
    out += "case,model,source,genus,method,variant,cut_length,augment_steps,l2_square,l2_circular,param_time_s,error\n";
  else
    out +=
        "| case | model | v_s | genus | method | variant | cut length | augment steps | square L2 | circular L2 | "
        "param time (s) |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const Row& r = rows[c];
    const std::string name = std::filesystem::path(cases[c].model).filename().string();
    if (!r.ok) {
      out += failed_case_row(c, name, cases[c].source, r.error, csv, 8, 6);
      continue;
    }
    for (std::size_t k = 0; k < methods.size(); ++k)
      for (std::size_t v = 0; v < std::size(kVariants); ++v) {
        const MethodRow& m = r.variants[v][k];
        if (csv)
          std::snprintf(buf, sizeof buf, "%02zu,%s,%d,%d,%s,%s,%.9g,%d,%.9g,%.9g,%.6g,\n", c + 1, name.c_str(),
                        cases[c].source, r.genus, cut_method_name(methods[k]), kVariants[v].name, m.length,
                        m.augment_steps, m.square, m.circular, m.param_time);
        else
          std::snprintf(buf, sizeof buf, "| %02zu | %s | %d | %d | %s | %s | %s | %d | %s | %s | %.3f |\n", c + 1,
                        name.c_str(), cases[c].source, r.genus, cut_method_name(methods[k]), kVariants[v].name,
                        fmt(m.length).c_str(), m.augment_steps, fmt(m.square).c_str(), fmt(m.circular).c_str(),
                        m.param_time);
        out += buf;
      }
  }
  if (csv) return out;
  out +=
      "\nMedians over the cases that succeeded:\n\n| method | variant | cut length | square L2 | max square L2 | "
      "circular L2 | param time (s) |\n|---|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < methods.size(); ++k)
    for (std::size_t v = 0; v < std::size(kVariants); ++v) {
      std::vector<double> len, sq, ci, time;
      for (const Row& r : rows) {
        if (!r.ok) continue;
        const MethodRow& m = r.variants[v][k];
        len.push_back(m.length), sq.push_back(m.square), ci.push_back(m.circular), time.push_back(m.param_time);
      }
      const double worst = sq.empty() ? 0 : *std::max_element(sq.begin(), sq.end());
      std::snprintf(buf, sizeof buf, "| %s | %s | %s | %s | %s | %s | %.3f |\n", cut_method_name(methods[k]),
                    kVariants[v].name, fmt(median(len)).c_str(), fmt(median(sq)).c_str(), fmt(worst).c_str(),
                    fmt(median(ci)).c_str(), median(time));
      out += buf;
    }
  out += "\nParam time: cut augmentation (when on) and both parameterizations, one run.\n";
  return out;
}

int run_bench(int argc, char** argv) {
  if (wants_help(argc, argv)) {
    std::fputs(kBenchUsage, stdout);
    return 0;
  }
  const Args args(argc, argv,
                  {"--sources", "--out", "--jobs", "--classes", "--methods", "--distances", "--approximate"},
                  {"--csv", "--variants"});
  if (args.positional().empty()) throw UsageError("expected at least one MESH");
  const int jobs = args.get_int("--jobs", 1);
  if (jobs < 1 || jobs > 64) throw UsageError("--jobs must be between 1 and 64");
  const std::string rule = args.get("--classes", "");
  if (!rule.empty() && rule != "paper" && rule != "locus") throw UsageError("--classes must be paper or locus");
  const std::vector<int> given_sources = args.get_int_list("--sources");
  const std::vector<CutMethod> methods = parse_methods(args.get("--methods", "gu2002,crossing"));
  const bool variants = args.has("--variants");
  const bool table_one = !variants && methods == std::vector<CutMethod>{CutMethod::Gu2002, CutMethod::Crossing};
  const std::string distances = args.get("--distances", "");
  if (!distances.empty() && distances != "graph" && distances != "exact" && distances != "hops")
    throw UsageError("--distances must be graph, exact or hops (got '" + distances + "')");
  const double approximate = args.has("--approximate") ? args.get_double("--approximate", 0) : 0;
  if (args.has("--approximate") && (!(approximate > 0) || !std::isfinite(approximate)))
    throw UsageError("--approximate needs a tolerance T > 0 (got '" + args.get("--approximate") + "')");

  // Load every model first: a bad file fails the whole command before any work is done.
  std::vector<Mesh> meshes;
  std::vector<Case> cases;
  for (std::size_t i = 0; i < args.positional().size(); ++i) {
    const std::string& path = args.positional()[i];
    LoadReport report;
    meshes.push_back(load_mesh(path, &report));
    const int nv = static_cast<int>(meshes.back().n_vertices());
    std::vector<int> sources = given_sources;
    if (sources.empty()) sources = {0, nv / 3, 2 * nv / 3};
    for (int s : sources) {
      if (s < 0 || s >= nv)
        throw InputError(path + ": source vertex " + std::to_string(s) + " out of range (the mesh has " +
                         std::to_string(nv) + " vertices)");
      cases.push_back({path, static_cast<int>(i), s});
    }
  }

  std::vector<Row> rows(cases.size());
  std::atomic<std::size_t> next{0};
  std::atomic<int> done{0};
  std::mutex print_mutex;
  auto worker = [&] {
    for (std::size_t c = next++; c < cases.size(); c = next++) {
      const auto t0 = std::chrono::steady_clock::now();
      PipelineOptions opt;
      opt.source = cases[c].source;
      auto runs = [&](CutMethod m) { return std::find(methods.begin(), methods.end(), m) != methods.end(); };
      opt.run_gu2002 = runs(CutMethod::Gu2002);
      opt.run_crossing = runs(CutMethod::Crossing);
      opt.run_tree_cotree = runs(CutMethod::TreeCotree);
      opt.run_greedy_basis = runs(CutMethod::GreedyBasis);
      opt.distances = distances == "exact" ? CutDistances::Exact : CutDistances::Graph;
      opt.tree_cotree_breadth_first = distances == "hops";
      opt.param_square = opt.param_circle = true;
      opt.approximate = approximate;
      if (!rule.empty()) opt.classes = rule == "locus" ? ClassRule::Locus : ClassRule::Paper;
      Row& row = rows[c];
      auto method_row = [&](const PipelineResult& r, CutMethod method) {
        const MethodResult& m = *r.method(method);
        MethodRow mr;
        mr.time = cut_time(m, method == CutMethod::Crossing ? r.classify_time : 0);
        mr.length_before = m.length_before;
        mr.length = m.length;
        mr.square = m.square->stretch.l2;
        mr.circular = m.circle->stretch.l2;
        mr.edges = static_cast<int>(m.cut.edge_count());
        mr.loops = static_cast<int>(m.loops.size());
        mr.augment_steps = m.augment_steps;
        mr.param_time = m.time.augment + m.time.param;
        return mr;
      };
      try {
        const PipelineResult r = run_pipeline(meshes[cases[c].model_index], opt);
        row.genus = r.genus;
        row.geodesic = r.geodesic_time;
        if (variants) {
          for (const Variant& v : kVariants) {
            PipelineOptions vo = opt;
            vo.augment = v.augment;
            vo.boundary = v.boundary;
            vo.field = &r.field;  // one geodesic field per case
            vo.compute_homology = false;
            std::optional<PipelineResult> rv;  // the paper's variant is the run above
            if (v.augment || v.boundary != BoundaryPlacement::Arc) rv = run_pipeline(meshes[cases[c].model_index], vo);
            row.variants.emplace_back();
            for (CutMethod method : methods) row.variants.back().push_back(method_row(rv ? *rv : r, method));
          }
        }
        for (CutMethod method : methods) {
          const MethodResult& m = *r.method(method);
          MethodRow mr;
          mr.time = cut_time(m, method == CutMethod::Crossing ? r.classify_time : 0);
          mr.length_before = m.length_before;
          mr.length = m.length;
          mr.square = m.square->stretch.l2;
          mr.circular = m.circle->stretch.l2;
          mr.edges = static_cast<int>(m.cut.edge_count());
          mr.loops = static_cast<int>(m.loops.size());
          row.methods.push_back(mr);
        }
        if (table_one) {
          const MethodRow &orig = row.methods[0], &ours = row.methods[1];
          row.time_orig = orig.time, row.time_ours = ours.time;
          row.sq_orig = orig.square, row.sq_ours = ours.square;
          row.ci_orig = orig.circular, row.ci_ours = ours.circular;
          row.edges_orig = orig.edges, row.edges_ours = ours.edges;
        }
        row.ok = true;
      } catch (const std::exception& e) {
        row.error = e.what();
      }
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::lock_guard<std::mutex> lock(print_mutex);
      std::fprintf(stderr, "hcut bench: [%d/%zu] %s source %d: %s (%.2f s)\n", ++done, cases.size(),
                   cases[c].model.c_str(), cases[c].source, row.ok ? "done" : row.error.c_str(), secs);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min<int>(jobs, static_cast<int>(cases.size())); ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();

  std::string out;
  char buf[512];
  int wins_sq = 0, wins_ci = 0, counted = 0;
  if (variants) {
    out = variant_table(cases, rows, methods, args.has("--csv"));
  } else if (!table_one) {
    out = method_table(cases, rows, methods, args.has("--csv"));
  } else if (args.has("--csv")) {
    out +=
        "case,model,source,genus,geodesic_s,time_original_s,time_ours_s,l2_square_original,l2_square_ours,"
        "l2_circular_original,l2_circular_ours,cut_edges_original,cut_edges_ours,error\n";
    for (std::size_t c = 0; c < cases.size(); ++c) {
      const Row& r = rows[c];
      std::snprintf(buf, sizeof buf, "%02zu,%s,%d,%d,%.6g,%.6g,%.6g,%.9g,%.9g,%.9g,%.9g,%d,%d,%s\n", c + 1,
                    std::filesystem::path(cases[c].model).filename().c_str(), cases[c].source, r.genus, r.geodesic,
                    r.time_orig, r.time_ours, r.sq_orig, r.sq_ours, r.ci_orig, r.ci_ours, r.edges_orig, r.edges_ours,
                    r.ok ? "" : ("\"" + r.error + "\"").c_str());
      out += buf;
    }
  } else {
    out +=
        "| case | model | v_s | genus | time original (s) | time ours (s) | square original | square ours | "
        "circular original | circular ours |\n";
    out += "|---|---|---|---|---|---|---|---|---|---|\n";
    for (std::size_t c = 0; c < cases.size(); ++c) {
      const Row& r = rows[c];
      const std::string name = std::filesystem::path(cases[c].model).filename().string();
      if (!r.ok) {
        std::snprintf(buf, sizeof buf, "| %02zu | %s | %d | | error: %s | | | | | |\n", c + 1, name.c_str(),
                      cases[c].source, r.error.c_str());
      } else {
        std::snprintf(buf, sizeof buf, "| %02zu | %s | %d | %d | %.3f | %.3f | %s | %s |\n", c + 1, name.c_str(),
                      cases[c].source, r.genus, r.time_orig, r.time_ours, pair_md(r.sq_orig, r.sq_ours).c_str(),
                      pair_md(r.ci_orig, r.ci_ours).c_str());
      }
      out += buf;
    }
    for (const Row& r : rows) {
      if (!r.ok) continue;
      ++counted;
      wins_sq += r.sq_ours < r.sq_orig;
      wins_ci += r.ci_ours < r.ci_orig;
    }
    std::snprintf(buf, sizeof buf,
                  "\nLower L2 with ours (crossing): square %d of %d, circular %d of %d. Times exclude the shared "
                  "exact geodesic; bold marks the lower error.\n",
                  wins_sq, counted, wins_ci, counted);
    out += buf;
  }
  if (approximate > 0 && !args.has("--csv")) {
    std::snprintf(buf, sizeof buf,
                  "\nGeodesic: approximate (Surazhsky et al., windows merged within %g of the bounding-box "
                  "diagonal), not exact.\n",
                  approximate);
    out += buf;
  }
  std::fputs(out.c_str(), stdout);
  if (args.has("--out")) write_file_atomically(args.get("--out"), out);
  for (const Row& r : rows)
    if (!r.ok) return 1;
  return 0;
}

const CommandRegistrar kRegisterBench("bench", "the paper's Table 1 for the given models and sources", run_bench);

}  // namespace
}  // namespace hcut::cli
