// hcut bench MESH... [--sources V,V,...] [--out TABLE.md] [--csv] [--jobs N]
// The paper's Table 1: per (model, source) the genus, the cut-graph time of both methods, and the
// normalized L2 stretch of the square and circular parameterizations of both cuts.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "cli/cut_obj.h"
#include "mesh/errors.h"
#include "mesh/mesh_io.h"
#include "pipeline/pipeline.h"

namespace hcut::cli {
namespace {

const char* kBenchUsage =
    "usage: hcut bench MESH... [--sources V,V,...] [--out TABLE.md] [--csv] [--jobs N]\n"
    "                  [--classes paper|locus]\n"
    "\n"
    "Reproduces the paper's Table 1 for the given models: for every model and source vertex, the\n"
    "genus, the time to build the cut graph with the original method (Gu et al. 2002) and ours\n"
    "(paths crossing; excluding the shared exact geodesic), and the normalized L2 stretch of the\n"
    "square and circular stretch-minimizing parameterizations of both cuts. The lower error of each\n"
    "pair is marked in bold. Sources default to 0, V/3 and 2V/3 of each model.\n"
    "  --csv      print CSV instead of Markdown\n"
    "  --jobs N   run N cases in parallel (default 1; timings are then less reliable)\n";

struct Case {
  std::string model;   // file name as given
  int model_index = 0;
  int source = 0;
};

struct Row {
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


int run_bench(int argc, char** argv) {
  if (wants_help(argc, argv)) {
    std::fputs(kBenchUsage, stdout);
    return 0;
  }
  const Args args(argc, argv, {"--sources", "--out", "--jobs", "--classes"}, {"--csv"});
  if (args.positional().empty()) throw UsageError("expected at least one MESH");
  const int jobs = args.get_int("--jobs", 1);
  if (jobs < 1 || jobs > 64) throw UsageError("--jobs must be between 1 and 64");
  const std::string rule = args.get("--classes", "");
  if (!rule.empty() && rule != "paper" && rule != "locus") throw UsageError("--classes must be paper or locus");
  const std::vector<int> given_sources = args.get_int_list("--sources");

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
      opt.run_gu2002 = opt.run_crossing = true;
      opt.param_square = opt.param_circle = true;
      if (!rule.empty()) opt.classes = rule == "locus" ? ClassRule::Locus : ClassRule::Paper;
      Row& row = rows[c];
      try {
        const Result r = run_pipeline(meshes[cases[c].model_index], opt);
        row.genus = r.genus;
        row.geodesic = r.geodesic_time;
        row.time_orig = cut_time(*r.gu2002, 0);
        row.time_ours = cut_time(*r.crossing, r.classify_time);
        row.sq_orig = r.gu2002->square->stretch.l2;
        row.sq_ours = r.crossing->square->stretch.l2;
        row.ci_orig = r.gu2002->circle->stretch.l2;
        row.ci_ours = r.crossing->circle->stretch.l2;
        row.edges_orig = static_cast<int>(r.gu2002->cut.edge_count());
        row.edges_ours = static_cast<int>(r.crossing->cut.edge_count());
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
  if (args.has("--csv")) {
    out += "case,model,source,genus,geodesic_s,time_original_s,time_ours_s,l2_square_original,l2_square_ours,"
           "l2_circular_original,l2_circular_ours,cut_edges_original,cut_edges_ours,error\n";
    for (std::size_t c = 0; c < cases.size(); ++c) {
      const Row& r = rows[c];
      std::snprintf(buf, sizeof buf, "%02zu,%s,%d,%d,%.6g,%.6g,%.6g,%.9g,%.9g,%.9g,%.9g,%d,%d,%s\n", c + 1,
                    std::filesystem::path(cases[c].model).filename().c_str(), cases[c].source, r.genus, r.geodesic,
                    r.time_orig, r.time_ours, r.sq_orig, r.sq_ours, r.ci_orig, r.ci_ours, r.edges_orig,
                    r.edges_ours, r.ok ? "" : ("\"" + r.error + "\"").c_str());
      out += buf;
    }
  } else {
    out += "| case | model | v_s | genus | time original (s) | time ours (s) | square original | square ours | "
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
  std::fputs(out.c_str(), stdout);
  if (args.has("--out")) write_file_atomically(args.get("--out"), out);
  for (const Row& r : rows)
    if (!r.ok) return 1;
  return 0;
}


const CommandRegistrar kRegisterBench("bench", "the paper's Table 1 for the given models and sources", run_bench);

}  // namespace
}  // namespace hcut::cli
