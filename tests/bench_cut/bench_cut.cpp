// bench_cut: per shared model and source, times of edge classification, peeling and loop shortening
// for gu2002 and crossing on the same exact geodesic field, and the ratio crossing / gu2002 (the
// issue's target: <= 1.3 excluding the shared geodesic). Each method's cost is that of its own
// steps: gu2002 = peel (one queue, prune) + shorten; crossing = classify_edges + peel (three
// queues, prune) + shorten. Prints two tables: the times per model and source with the ratios, then
// a median line (over all rows, and of the per-model medians); and what the cuts look like (lengths
// before/after shortening, edge-class counts, homology ranks against dim H1, the locus detector).
// A third table times the tree-based cuts on the same field against gu2002 (peel, and peel +
// shorten): tree-cotree with each of its trees, greedy-basis with graph distances and with the
// exact field's (the target: at most gu2002's time).
//
// Usage: bench_cut [--sources K] [--min-time SECONDS] [--trees-only] [MODEL.off ...]  (default: every
// shared model). --trees-only: the third table alone, with the shortener's work per method (rounds,
// branches tried, replacements accepted / refused).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <malloc.h>
#include <string>
#include <vector>

#include "cut/classify_edges.h"
#include "cut/classify_edges_locus.h"
#include "cut/cut_open.h"
#include "cut/greedy_basis_cut.h"
#include "cut/tree_cotree_cut.h"
#include "cut/homology_rank.h"
#include "cut/peel_cut.h"
#include "cut/shorten_cut.h"
#include "geodesic/exact_geodesic.h"
#include "geodesic/vertex_arrival.h"
#include "mesh/mesh_io.h"
#include "mesh/topology.h"

using namespace hcut;

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// Median of repeated runs, repeating until min_time has passed (at least 3 runs).
double time_it(double min_time, const std::function<void()>& f) {
  std::vector<double> t;
  const double start = now();
  while (t.size() < 3 || (now() - start < min_time && t.size() < 1000)) {
    const double a = now();
    f();
    t.push_back(now() - a);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

constexpr int kTreeMethods = 6;
const char* const kTreeNames[kTreeMethods] = {"gu2002",
                                              "tree-cotree (breadth-first)",
                                              "tree-cotree (graph)",
                                              "tree-cotree (exact)",
                                              "greedy-basis (graph)",
                                              "greedy-basis (exact)"};

}  // namespace

int main(int argc, char** argv) {
  // Keep freed memory in the process: otherwise glibc returns the top of the heap to the kernel
  // after a call whose buffers were freed, and the next call's page faults (costly on this virtual
  // machine) are timed instead of the method, by how the calls' allocations happen to lie.
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  int n_sources = 3;
  double min_time = 0.2;
  bool trees_only = false;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--trees-only")
      trees_only = true;
    else if (a == "--sources" && i + 1 < argc)
      n_sources = std::atoi(argv[++i]);
    else if (a == "--min-time" && i + 1 < argc)
      min_time = std::atof(argv[++i]);
    else
      files.push_back(a);
  }
  if (files.empty()) {
    const std::filesystem::path dir = HCUT_SHARED_MODELS_DIR;
    if (!std::filesystem::is_directory(dir)) {
      std::fprintf(stderr, "bench_cut: shared models folder %s is absent\n", dir.c_str());
      return 1;
    }
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().extension() == ".off") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
  }
  struct Row {
    std::string model;
    std::size_t faces;
    int genus, boundary, source;
    double classify, peel_gu, peel_cr, sh_gu, sh_cr;
    double peel_ratio() const { return peel_cr / peel_gu; }
    double cp_ratio() const { return (classify + peel_cr) / peel_gu; }
    double gu_total() const { return peel_gu + sh_gu; }
    double cr_total() const { return classify + peel_cr + sh_cr; }
    double total_ratio() const { return cr_total() / gu_total(); }
  };
  std::vector<Row> rows;
  std::vector<std::string> details;
  struct TreeRow {
    std::string model;
    int source;
    // per method of kTreeNames: median times of the cut alone and of cut + shorten, and the
    // medians of the per-round ratios to gu2002's
    double cut[kTreeMethods], total[kTreeMethods], ratio_cut[kTreeMethods], ratio_total[kTreeMethods];
    // the shortener's work on each method's cut, and the cut's length before / after it
    int rounds[kTreeMethods], accepted[kTreeMethods], rejected[kTreeMethods];
    double length_before[kTreeMethods], length_after[kTreeMethods];
    // what each method reads off the field before it starts, outside the timed cut as in
    // run_pipeline: gu2002's edge keys (the distance at every edge's midpoint) and the exact
    // trees' arrivals (where each vertex's geodesic path leaves it)
    double keys_time, arrivals_time;
  };
  std::vector<TreeRow> tree_rows;
  for (const std::string& file : files) {
    Mesh mesh;
    try {
      mesh = load_mesh(file);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_cut: skipping %s: %s\n", file.c_str(), e.what());
      continue;
    }
    const Topology topo = compute_topology(mesh);
    if (topo.components != 1) continue;
    const int dim = homology_dimension(mesh);
    const int nv = static_cast<int>(mesh.n_vertices());
    for (int source_k = 0; source_k < n_sources; ++source_k) {
      const int s = static_cast<int>((static_cast<long long>(source_k) * nv) / n_sources);
      const GeodesicField field = compute_exact_geodesic(mesh, s);
      std::vector<double> keys(mesh.n_edges());
      for (std::size_t e = 0; e < keys.size(); ++e) keys[e] = field.edge_midpoint_distance(static_cast<int>(e));
      // The first two tables (skipped with --trees-only).
      EdgeClasses classes, locus;
      double t_classify = 0, t_peel_gu = 0, t_peel_cr = 0, t_sh_gu = 0, t_sh_cr = 0, t_locus = 0;
      ShortenResult sgu, scr, slc;
      bool ok = true;
      if (!trees_only) {
        t_classify = time_it(min_time, [&] { classes = classify_edges(mesh, field, {.compute_homology = false}); });
        classes = classify_edges(mesh, field);
        CutGraph gu, cr;
        t_peel_gu = time_it(min_time, [&] { gu = cut_gu2002(mesh, keys, s); });
        t_peel_cr = time_it(min_time, [&] { cr = cut_crossing(mesh, keys, classes, s); });
        t_sh_gu = time_it(min_time, [&] { sgu = shorten_cut(mesh, gu, field.vertex_distance); });
        t_sh_cr = time_it(min_time, [&] { scr = shorten_cut(mesh, cr, field.vertex_distance); });
        t_locus = time_it(
            min_time, [&] { locus = classify_edges_locus(mesh, field, {.classify = {.compute_homology = false}}); });
        locus = classify_edges_locus(mesh, field);
        const CutGraph lc = cut_crossing(mesh, keys, locus, s);
        slc = shorten_cut(mesh, lc, field.vertex_distance);
        for (const CutGraph* c : std::initializer_list<const CutGraph*>{&gu, &cr, &sgu.cut, &scr.cut, &lc, &slc.cut}) {
          try {
            cut_open(mesh, *c);
          } catch (const std::exception& e) {
            ok = false;
            std::fprintf(stderr, "bench_cut: %s source %d: %s\n", file.c_str(), s, e.what());
          }
        }
      }
      // The tree-based cuts, interleaved with gu2002 call by call (the machine is shared: each round
      // times every method once, and the medians over the rounds are compared).
      // The field read once, outside the timed cuts, as run_pipeline does: gu2002's edge keys
      // (above) and the exact trees' arrivals.
      const std::vector<VertexArrival> arrivals = geodesic_vertex_arrivals(mesh, field);
      GreedyBasisOptions exact;
      exact.field = &field;
      exact.arrivals = &arrivals;
      TreeCotreeOptions tc_bfs, tc_graph, tc_exact;
      tc_bfs.tree = SourceTreeKind::BreadthFirst;
      tc_graph.tree = SourceTreeKind::GraphDistance;
      tc_exact.tree = SourceTreeKind::ExactField;
      tc_exact.field = &field;
      tc_exact.arrivals = &arrivals;
      TreeRow tr{};
      tr.keys_time = time_it(min_time, [&] {
        for (std::size_t e = 0; e < keys.size(); ++e) keys[e] = field.edge_midpoint_distance(static_cast<int>(e));
      });
      tr.arrivals_time = time_it(min_time, [&] { (void)geodesic_vertex_arrivals(mesh, field); });
      // On the mesh's connectivity built once, as run_pipeline calls them.
      const MeshConnectivity conn = build_mesh_connectivity(mesh);
      const std::function<CutGraph()> make[kTreeMethods] = {
          [&] { return cut_gu2002(conn, keys, s); },
          [&] { return tree_cotree_cut(mesh, conn, s, tc_bfs).cut; },
          [&] { return tree_cotree_cut(mesh, conn, s, tc_graph).cut; },
          [&] { return tree_cotree_cut(mesh, conn, s, tc_exact).cut; },
          [&] { return greedy_basis_cut(mesh, conn, s).cut; },
          [&] { return greedy_basis_cut(mesh, conn, s, exact).cut; }};
      std::vector<double> t_cut[kTreeMethods], t_total[kTreeMethods];
      const double start = now();
      // Each round starts at the next method, so none always runs right after the same other one.
      for (int round = 0; t_cut[0].size() < 5 || (now() - start < min_time * kTreeMethods && t_cut[0].size() < 2000);
           ++round) {
        for (int i = 0; i < kTreeMethods; ++i) {
          const int k = (round + i) % kTreeMethods;
          const double a = now();
          const CutGraph c = make[k]();
          const double b = now();
          shorten_cut(conn, c, field.vertex_distance);
          t_cut[k].push_back(b - a), t_total[k].push_back(now() - a);
        }
      }
      for (int k = 0; k < kTreeMethods; ++k) {
        std::vector<double> rc(t_cut[k].size()), rt(t_cut[k].size());
        for (std::size_t i = 0; i < rc.size(); ++i)
          rc[i] = t_cut[k][i] / t_cut[0][i], rt[i] = t_total[k][i] / t_total[0][i];
        tr.cut[k] = median_of(t_cut[k]), tr.total[k] = median_of(t_total[k]);
        tr.ratio_cut[k] = median_of(rc), tr.ratio_total[k] = median_of(rt);
      }
      for (int k = 0; k < kTreeMethods; ++k) {
        const ShortenResult sr = shorten_cut(conn, make[k](), field.vertex_distance);
        tr.rounds[k] = sr.rounds, tr.accepted[k] = sr.accepted, tr.rejected[k] = sr.rejected;
        tr.length_before[k] = sr.length_before, tr.length_after[k] = sr.length_after;
      }
      for (int k = 1; k < kTreeMethods; ++k) {
        try {
          cut_open(mesh, make[k]());
        } catch (const std::exception& e) {
          ok = false;
          std::fprintf(stderr, "bench_cut: %s source %d (tree method %d): %s\n", file.c_str(), s, k, e.what());
        }
      }
      const std::string name = std::filesystem::path(file).filename().string() + (ok ? "" : " (NOT A DISK)");
      tr.model = name, tr.source = s;
      tree_rows.push_back(tr);
      if (trees_only) continue;
      rows.push_back({name, mesh.n_faces(), topo.genus, topo.boundary_loops, s, t_classify, t_peel_gu, t_peel_cr,
                      t_sh_gu, t_sh_cr});
      char buf[512];
      std::snprintf(buf, sizeof buf,
                    "| %s | %d | %.4g / %.4g | %.4g / %.4g | %d | %d | %d | %d | %d | %d | %d | %.3f | %d/%d | %d/%d |"
                    " %.4g / %.4g |",
                    name.c_str(), s, sgu.length_before, sgu.length_after, scr.length_before, scr.length_after,
                    classes.n_green, classes.n_blue, classes.n_red, classes.n_yellow, classes.h1_red, classes.h1_rho,
                    dim, 1e3 * t_locus, locus.n_jump, locus.n_red, locus.h1_red, locus.h1_rho, slc.length_before,
                    slc.length_after);
      details.push_back(buf);
      std::fprintf(stderr, "bench_cut: %s source %d: classify+peel+shorten ratio %.2f\n", name.c_str(), s,
                   rows.back().total_ratio());
    }
  }
  auto median = [](std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  };
  if (!trees_only) {
    std::printf(
        "Times in ms (median of repeated runs), on the same exact geodesic field per source (its own"
        " time excluded).\n"
        "gu2002 = peel (one queue) + shorten; crossing = classify + peel (three queues) + shorten.\n\n");
    std::printf(
        "| model | F | g | b | src | classify | peel gu | peel cr | shorten gu | shorten cr | gu2002 total |"
        " crossing total | peel ratio | classify+peel ratio | total ratio |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    std::vector<double> peel_r, cp_r, total_r, model_total_r;
    std::vector<double> this_model;
    int over = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Row& r = rows[i];
      std::printf("| %s | %zu | %d | %d | %d | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.2f | %.2f | %.2f |\n",
                  r.model.c_str(), r.faces, r.genus, r.boundary, r.source, 1e3 * r.classify, 1e3 * r.peel_gu,
                  1e3 * r.peel_cr, 1e3 * r.sh_gu, 1e3 * r.sh_cr, 1e3 * r.gu_total(), 1e3 * r.cr_total(), r.peel_ratio(),
                  r.cp_ratio(), r.total_ratio());
      peel_r.push_back(r.peel_ratio());
      cp_r.push_back(r.cp_ratio());
      total_r.push_back(r.total_ratio());
      over += r.total_ratio() > 1.3;
      this_model.push_back(r.total_ratio());
      if (i + 1 == rows.size() || rows[i + 1].model != r.model) {
        model_total_r.push_back(median(this_model));
        this_model.clear();
      }
    }
    std::printf(
        "\nmedian ratios crossing/gu2002 over %zu rows: peel %.2f, classify+peel %.2f, classify+peel+shorten"
        " %.2f (max %.2f; %d rows above 1.3); median of the %zu per-model medians (total): %.2f, max %.2f\n",
        rows.size(), median(peel_r), median(cp_r), median(total_r),
        total_r.empty() ? 0.0 : *std::max_element(total_r.begin(), total_r.end()), over, model_total_r.size(),
        median(model_total_r),
        model_total_r.empty() ? 0.0 : *std::max_element(model_total_r.begin(), model_total_r.end()));
    std::printf(
        "\n| model | src | len gu before / after | len cr before / after | green | blue | red | yellow |"
        " h1_red | h1_rho | dim H1 | locus ms | locus jump/red | locus h1_red/h1_rho |"
        " len locus-cut before / after |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const std::string& d : details) std::printf("%s\n", d.c_str());
  }

  std::printf(
      "\nTree-based cuts in ms, the cut alone / cut + shorten, each round timing every method once in"
      " turn; in parentheses the medians of the per-round ratios to gu2002's:\n\n| model | src |");
  for (int k = 0; k < kTreeMethods; ++k) std::printf(" %s |", kTreeNames[k]);
  std::printf("\n|---|---|");
  for (int k = 0; k < kTreeMethods; ++k) std::printf("---|");
  std::printf("\n");
  std::vector<double> ratio_cut[kTreeMethods], ratio_total[kTreeMethods];
  for (const TreeRow& r : tree_rows) {
    std::printf("| %s | %d | %.3f / %.3f |", r.model.c_str(), r.source, 1e3 * r.cut[0], 1e3 * r.total[0]);
    for (int k = 1; k < kTreeMethods; ++k) {
      ratio_cut[k].push_back(r.ratio_cut[k]), ratio_total[k].push_back(r.ratio_total[k]);
      std::printf(" %.3f / %.3f (%.2f / %.2f) |", 1e3 * r.cut[k], 1e3 * r.total[k], r.ratio_cut[k], r.ratio_total[k]);
    }
    std::printf("\n");
  }
  std::printf(
      "\nThe shortener on each cut: rounds, replacements accepted / refused by the disk test, length"
      " before -> after (and, in ms, the field's edge keys and arrivals):\n\n| model | src | from the field |");
  for (int k = 0; k < kTreeMethods; ++k) std::printf(" %s |", kTreeNames[k]);
  std::printf("\n|---|---|---|");
  for (int k = 0; k < kTreeMethods; ++k) std::printf("---|");
  std::printf("\n");
  for (const TreeRow& r : tree_rows) {
    std::printf("| %s | %d | keys %.3f, arrivals %.3f |", r.model.c_str(), r.source, 1e3 * r.keys_time,
                1e3 * r.arrivals_time);
    for (int k = 0; k < kTreeMethods; ++k)
      std::printf(" %d, %d / %d, %.4g -> %.4g |", r.rounds[k], r.accepted[k], r.rejected[k], r.length_before[k],
                  r.length_after[k]);
    std::printf("\n");
  }
  auto max_of = [](const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); };
  std::printf("\nmedian (max) ratio to gu2002 over %zu rows, cut alone / cut + shorten:\n", tree_rows.size());
  for (int k = 1; k < kTreeMethods; ++k)
    std::printf("  %s: %.2f (%.2f) / %.2f (%.2f)\n", kTreeNames[k], median(ratio_cut[k]), max_of(ratio_cut[k]),
                median(ratio_total[k]), max_of(ratio_total[k]));
  // The same with each method's reading of the field counted in its cut (gu2002: the edge keys; the
  // exact trees: the arrivals; the graph trees read nothing), from the median times.
  std::printf(
      "\nthe same with the field's reading counted in (gu2002 + keys; exact trees + arrivals), from the"
      " median times:\n");
  for (int k = 1; k < kTreeMethods; ++k) {
    const bool reads = k == 3 || k == 5;
    std::vector<double> rc, rt;
    for (const TreeRow& r : tree_rows) {
      const double extra = reads ? r.arrivals_time : 0.0;
      rc.push_back((r.cut[k] + extra) / (r.cut[0] + r.keys_time));
      rt.push_back((r.total[k] + extra) / (r.total[0] + r.keys_time));
    }
    std::printf("  %s: %.2f (%.2f) / %.2f (%.2f)\n", kTreeNames[k], median(rc), max_of(rc), median(rt), max_of(rt));
  }
  return 0;
}
