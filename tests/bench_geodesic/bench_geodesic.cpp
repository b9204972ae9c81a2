// bench_geodesic [--quick] [--no-cgal] [--big] [--outliers] [--peers VTP KIRSANOV] [--counts] [MESH...]: our exact geodesic against CGAL's
// Surface_mesh_shortest_path on the same models and sources, in the same process. Prints per model
// both times (median of the sources), the ratio CGAL / ours, our windows, our peak memory per face
// (B/face: the propagation; all_B/f: the whole computation, with the returned field and the keys
// that build it), and the max disagreement; then the median ratio over the models. Times are CPU
// seconds. After the bar: Surazhsky's approximate algorithm (merge tolerance 1e-4 of the diagonal):
// time, windows, and its max error against our exact field relative to the largest distance.
// Models: the shared ones over 1K faces, generated genus surfaces of ~20K, ~100K, ~400K faces.
// Each source is run several times by both codes (see run()); for MESH arguments and the outlier
// section the environment variable REPS sets how many (default 5; 3 for the outliers).
// Outlier section (after the main table, or alone with --outliers): each shared model with one vertex
// moved away from the centroid by a factor of 1e3 and 1e5, and ../shared/regressions' far-vertex
// file: both times, the ratio CGAL / ours, our time with the outlier over our time without it
// (vs_clean), our windows, windows created per window of the field (created/w) and the queue's steps
// beyond its pushes and pops per pop (steps/pop: QueueWorkStats::steps()).
// Peers section (--peers VTP KIRSANOV, the executables of ../shared/peers/build.sh; "-" skips one):
// instead of the tables above, fresh processes from source 0 on the same models (or the MESH
// arguments): `hcut geodesic --json` (the hcut next to this executable) and each peer, alternating,
// REPS rounds (default 3), the fastest of each: the propagation's own time, the peak RSS, the
// largest difference of the peer's distances from hcut's relative to the largest distance, and the
// ratio peer time / hcut time (above 1: hcut is faster), with the median and the smallest ratio to
// VTP. Kirsanov's code is skipped above 200K faces unless --big (it needs minutes there).
// Counts section (--counts MESH...): the window counts of one propagation from source 0 with edge
// summaries (the pipeline's mode): windows offered to their edges after the filter, those of which
// nothing stayed, created, propagated, pruned, and left in the field at the end.
#include <algorithm>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <unistd.h>
#include <string>
#include <vector>

#include "bench_geodesic/fresh_process.h"
#include "geodesic/cgal_reference.h"
#include "geodesic/outlier_mesh.h"
#include "geodesic/exact_geodesic.h"
#include "mesh/genus_surface.h"
#include "mesh/mesh_io.h"

using namespace hcut;

namespace {

// CPU time of this process: the machine may be shared, and both codes are single-threaded.
double now() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

struct Row {
  std::string name;
  int faces = 0;
  double ours = 0, cgal = 0;
  long long windows = 0;
  // The work per window, the largest over the sources: windows created per window of the field, and
  // the queue's steps beyond its pushes and pops (QueueWorkStats::steps()) per pop.
  double created_per_window = 0, queue_steps_per_pop = 0;
  double bytes_per_face = 0, total_bytes_per_face = 0, max_rel = 0;
  // Surazhsky's approximate algorithm (merge tolerance 1e-4 of the diagonal) on the same sources.
  double approx = 0, approx_err = 0;  // time; max |approx - exact| / max distance
  long long approx_windows = 0;
};

// Each source is run `repeats` times by both codes, alternating, and each code's fastest run counts:
// on a shared machine a run is only ever slowed down by others, so the minimum is the least noisy
// estimate (one run of each on the biggest meshes, where a run takes seconds).
Row run(const std::string& name, const Mesh& mesh, int n_sources, bool with_cgal, int repeats,
        bool with_approx = true) {
  Row r;
  r.name = name;
  r.faces = int(mesh.n_faces());
  std::vector<double> t_ours, t_cgal, t_approx;
  test::CgalMesh cm;
  if (with_cgal) cm = test::to_cgal(mesh);
  for (int k = 0; k < n_sources; ++k) {
    const int s = int((long long)k * mesh.n_vertices() / n_sources);
    ExactGeodesicStats st;
    GeodesicField f;
    double best_ours = 1e300, best_cgal = 1e300, t = 0;
    for (int rep = 0; rep < repeats; ++rep) {
      t = now();
      f = compute_exact_geodesic(mesh, s, {}, &st);
      best_ours = std::min(best_ours, now() - t);
      if (!with_cgal || rep + 1 == repeats) continue;  // the last CGAL run is the one checked below
      t = now();
      (void)test::cgal_vertex_distances(cm, s);
      best_cgal = std::min(best_cgal, now() - t);
    }
    t_ours.push_back(best_ours);
    r.windows = std::max<long long>(r.windows, (long long)f.windows.size());
    r.created_per_window =
        std::max(r.created_per_window, double(st.windows_created) / std::max<double>(1, f.windows.size()));
    r.queue_steps_per_pop = std::max(r.queue_steps_per_pop, double(st.queue.steps()) / std::max(1LL, st.queue.pops));
    r.bytes_per_face = std::max(r.bytes_per_face, double(st.peak_bytes) / mesh.n_faces());
    r.total_bytes_per_face = std::max(r.total_bytes_per_face, double(st.total_peak_bytes) / mesh.n_faces());
    if (with_approx) {
      ExactGeodesicOptions ao;
      ao.merge_tolerance = 1e-4;
      t = now();
      const GeodesicField a = compute_exact_geodesic(mesh, s, ao);
      t_approx.push_back(now() - t);
      r.approx_windows = std::max<long long>(r.approx_windows, (long long)a.windows.size());
      double err = 0, mx = 0;
      for (std::size_t v = 0; v < a.vertex_distance.size(); ++v)
        if (std::isfinite(f.vertex_distance[v])) {
          err = std::max(err, std::fabs(a.vertex_distance[v] - f.vertex_distance[v]));
          mx = std::max(mx, f.vertex_distance[v]);
        }
      r.approx_err = std::max(r.approx_err, err / std::max(mx, 1e-300));
    }
    if (!with_cgal) continue;
    t = now();
    const std::vector<double> ref = test::cgal_vertex_distances(cm, s);
    t_cgal.push_back(std::min(best_cgal, now() - t));
    double err = 0, mx = 0;
    for (std::size_t v = 0; v < ref.size(); ++v)
      if (std::isfinite(ref[v]) && std::isfinite(f.vertex_distance[v])) {
        err = std::max(err, std::fabs(ref[v] - f.vertex_distance[v]));
        mx = std::max(mx, ref[v]);
      }
    r.max_rel = std::max(r.max_rel, err / std::max(mx, 1e-300));
  }
  r.ours = median(t_ours);
  r.approx = median(t_approx);
  r.cgal = with_cgal ? median(t_cgal) : 0;
  return r;
}

// The outlier section: one vertex moved far away makes the distances span 1e3-1e5 edge lengths while
// the windows stay about as many; the time should follow the windows.
void outlier_section(bool with_cgal, bool quick) {
  const char* reps = std::getenv("REPS");
  const int repeats = reps ? std::max(1, std::atoi(reps)) : 3;
  std::printf("\noutliers: one vertex moved from the centroid by a factor (vs_clean = ours / ours without it)\n");
  std::printf("%-34s %8s %10s %10s %8s %9s %10s %10s %10s\n", "model", "faces", "ours_s", "cgal_s", "ratio", "vs_clean",
              "windows", "created/w", "steps/pop");
  std::vector<double> ratios, vs_clean;
  auto line = [&](const Row& r, double clean) {
    std::printf("%-34s %8d %10.4f %10.4f %8.2f %9.2f %10lld %10.2f %10.2f\n", r.name.c_str(), r.faces, r.ours, r.cgal,
                r.ours > 0 ? r.cgal / r.ours : 0, clean > 0 ? r.ours / clean : 0, r.windows, r.created_per_window,
                r.queue_steps_per_pop);
    std::fflush(stdout);
    if (r.ours > 0 && r.cgal > 0) ratios.push_back(r.cgal / r.ours);
    if (clean > 0) vs_clean.push_back(r.ours / clean);
  };
  const std::filesystem::path dir = HCUT_SHARED_MODELS_DIR;
  const std::vector<const char*> names =
      quick ? std::vector<const char*>{"knot.off", "holes.off"}
            : std::vector<const char*>{"cow.off",    "mushroom.off",           "holes.off", "knot.off", "rotor.off",
                                       "anchor.off", "elephant-with-holes.off"};
  for (const char* name : names) {
    if (!std::filesystem::exists(dir / name)) continue;
    const Mesh m = load_mesh((dir / name).string());
    const Row clean = run(name, m, 3, false, repeats, false);
    for (const double factor : {1e3, 1e5}) {
      const Mesh o = test::with_outlier_vertex(m, int(m.n_vertices() / 2), factor);
      char label[96];
      std::snprintf(label, sizeof label, "%s x%.0e", name, factor);
      line(run(label, o, 3, with_cgal, repeats, false), clean.ours);
    }
  }
  const std::filesystem::path far = std::filesystem::path(HCUT_SHARED_REGRESSIONS_DIR) / "far-vertex-genus2.off";
  if (std::filesystem::exists(far))
    line(run("regressions/far-vertex-genus2.off", load_mesh(far.string()), 3, with_cgal, repeats, false), 0);
  if (!ratios.empty())
    std::printf("outliers: median ratio CGAL/ours %.2f (min %.2f) over %zu cases; largest vs_clean %.2f\n",
                median(ratios), *std::min_element(ratios.begin(), ratios.end()), ratios.size(),
                vs_clean.empty() ? 0.0 : *std::max_element(vs_clean.begin(), vs_clean.end()));
}

// The peers section (see the top of this file).
void peers_section(const std::vector<std::pair<std::string, Mesh>>& models, const std::string& vtp,
                   const std::string& kirsanov, bool big) {
  const char* reps_env = std::getenv("REPS");
  const int reps = reps_env ? std::max(1, std::atoi(reps_env)) : 3;
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  const std::string hcut =
      n > 0 ? (std::filesystem::path(std::string(self, std::size_t(n))).parent_path() / "hcut").string() : "hcut";
  const std::string tmp =
      (std::filesystem::temp_directory_path() / ("bench_geodesic_" + std::to_string(getpid()))).string();
  std::printf("fresh processes, source 0, fastest of %d alternating rounds; ratio = peer time / hcut time\n", reps);
  std::printf("%-26s %8s | %9s %9s %9s | %8s %8s %8s | %9s %9s | %8s %8s\n", "model", "faces", "hcut_s", "vtp_s",
              "kirs_s", "hcut_MB", "vtp_MB", "kirs_MB", "vtp_err", "kirs_err", "vtp/hcut", "kirs/hcut");
  std::vector<double> vtp_ratios, kir_ratios;
  for (const auto& [name, mesh] : models) {
    const std::string off = tmp + ".off";
    bench::write_off(mesh, off);
    const bool run_kir = kirsanov != "-" && (big || mesh.n_faces() <= 200000);
    bench::FreshRun best_h, best_v, best_k;
    const auto keep = [](bench::FreshRun& best, bench::FreshRun r) {
      if (!r.ok) return;
      if (!best.ok || r.seconds < best.seconds) {
        r.rss_kb = std::max(r.rss_kb, best.rss_kb);
        best = std::move(r);
      }
    };
    for (int rep = 0; rep < reps; ++rep) {
      keep(best_h, bench::run_hcut(hcut, off, 0, tmp));
      if (vtp != "-") keep(best_v, bench::run_peer(vtp, off, 0, tmp));
      if (run_kir) keep(best_k, bench::run_peer(kirsanov, off, 0, tmp));
    }
    const auto cell = [](const bench::FreshRun& r, double v) { return r.ok ? v : NAN; };
    const double rv = best_h.ok && best_v.ok ? best_v.seconds / best_h.seconds : NAN;
    const double rk = best_h.ok && best_k.ok ? best_k.seconds / best_h.seconds : NAN;
    std::printf("%-26s %8zu | %9.4f %9.4f %9.4f | %8.1f %8.1f %8.1f | %9.2g %9.2g | %8.2f %8.2f\n", name.c_str(),
                mesh.n_faces(), cell(best_h, best_h.seconds), cell(best_v, best_v.seconds),
                cell(best_k, best_k.seconds), cell(best_h, best_h.rss_kb / 1024.0),
                cell(best_v, best_v.rss_kb / 1024.0), cell(best_k, best_k.rss_kb / 1024.0),
                best_v.ok ? bench::max_relative_difference(best_v.distance, best_h.distance) : NAN,
                best_k.ok ? bench::max_relative_difference(best_k.distance, best_h.distance) : NAN, rv, rk);
    std::fflush(stdout);
    if (std::isfinite(rv)) vtp_ratios.push_back(rv);
    if (std::isfinite(rk)) kir_ratios.push_back(rk);
  }
  for (const char* ext : {".off", ".out", ".dist"}) std::filesystem::remove(tmp + ext);
  if (!vtp_ratios.empty())
    std::printf("median VTP/hcut time ratio %.2f (min %.2f) over %zu models\n", median(vtp_ratios),
                *std::min_element(vtp_ratios.begin(), vtp_ratios.end()), vtp_ratios.size());
  if (!kir_ratios.empty())
    std::printf("median Kirsanov/hcut time ratio %.2f (min %.2f) over %zu models\n", median(kir_ratios),
                *std::min_element(kir_ratios.begin(), kir_ratios.end()), kir_ratios.size());
}

// The counts section (see the top of this file).
void counts_section(const std::vector<std::string>& files) {
  std::printf("%-26s %8s | %9s %9s %9s %9s %9s %9s\n", "model", "faces", "inserted", "kept_0",
              "created", "propagated", "pruned", "surviving");
  for (const std::string& f : files) {
    const Mesh mesh = load_mesh(f);
    ExactGeodesicOptions o;
    o.keep_field = false;
    ExactGeodesicStats st;
    const GeodesicField field = compute_exact_geodesic(mesh, 0, o, &st);
    std::printf("%-26s %8zu | %9lld %9lld %9lld %9lld %9lld %9zu\n",
                std::filesystem::path(f).filename().string().c_str(), mesh.n_faces(), st.windows_inserted,
                st.insertions_kept_nothing, st.windows_created, st.windows_propagated,
                st.windows_pruned, field.window_count());
  }
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false, with_cgal = true, with_big = false, only_outliers = false, counts = false;
  std::vector<std::string> files;
  std::string vtp, kirsanov;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--peers")) {
      if (i + 2 >= argc) {
        std::fprintf(stderr, "bench_geodesic: --peers needs VTP and KIRSANOV (\"-\" skips one)\n");
        return 2;
      }
      vtp = argv[++i];
      kirsanov = argv[++i];
      continue;
    }
    if (!std::strcmp(argv[i], "--quick"))
      quick = true;
    else if (!std::strcmp(argv[i], "--no-cgal"))
      with_cgal = false;
    else if (!std::strcmp(argv[i], "--big"))
      with_big = true;
    else if (!std::strcmp(argv[i], "--outliers"))
      only_outliers = true;
    else if (!std::strcmp(argv[i], "--counts"))
      counts = true;
    else
      files.push_back(argv[i]);
  }
  if (counts) {
    counts_section(files);
    return 0;
  }
  if (!vtp.empty()) {
    bench::start_launcher();  // before any mesh is loaded (fresh_process.h)
    std::vector<std::pair<std::string, Mesh>> models;
    if (files.empty()) {
      const std::filesystem::path dir = HCUT_SHARED_MODELS_DIR;
      for (const char* name : {"cow.off", "mushroom.off", "holes.off", "knot.off", "rotor.off", "helmet.off",
                               "anchor.off", "elephant-with-holes.off", "cactus.off"})
        if (std::filesystem::exists(dir / name)) models.emplace_back(name, load_mesh((dir / name).string()));
      for (const int res : quick ? std::vector<int>{25} : std::vector<int>{25, 56, 112}) {
        GenusSurfaceOptions o;
        o.genus = 2;
        o.resolution = res;
        models.emplace_back("genus2 res " + std::to_string(res), make_genus_surface(o).mesh);
      }
    } else {
      for (const std::string& f : files) models.emplace_back(f, load_mesh(f));
    }
    peers_section(models, vtp, kirsanov, with_big);
    return 0;
  }
  std::vector<Row> rows;
  std::printf("%-28s %8s %10s %10s %8s %10s %8s %8s %9s | %9s %9s %9s\n", "model", "faces", "ours_s", "cgal_s", "ratio",
              "windows", "B/face", "all_B/f", "max_rel", "approx_s", "a_windows", "a_err");
  auto report = [&](const Row& r) {
    std::printf("%-28s %8d %10.4f %10.4f %8.2f %10lld %8.0f %8.0f %9.2g | %9.4f %9lld %9.2g\n", r.name.c_str(), r.faces,
                r.ours, r.cgal, r.ours > 0 ? r.cgal / r.ours : 0, r.windows, r.bytes_per_face, r.total_bytes_per_face,
                r.max_rel, r.approx, r.approx_windows, r.approx_err);
    std::fflush(stdout);
    rows.push_back(r);
  };
  if (only_outliers) {
    // skip the main table
  } else if (files.empty()) {
    const std::filesystem::path dir = HCUT_SHARED_MODELS_DIR;
    for (const char* name : {"cow.off", "mushroom.off", "holes.off", "knot.off", "rotor.off", "helmet.off",
                             "anchor.off", "elephant-with-holes.off", "cactus.off"}) {
      if (!std::filesystem::exists(dir / name)) continue;
      const Mesh m = load_mesh((dir / name).string());
      if (m.n_faces() <= 1000) continue;
      report(run(name, m, 3, with_cgal, 5));
    }
    // Generated genus-2 surfaces at about 20K, 100K and 400K faces.
    // CGAL on the ~400K-face one needs minutes and gigabytes: only with --big.
    for (const int res : quick ? std::vector<int>{25} : std::vector<int>{25, 56, 112}) {
      GenusSurfaceOptions o;
      o.genus = 2;
      o.resolution = res;
      const Mesh m = make_genus_surface(o).mesh;
      const bool big = m.n_faces() > 200000;
      report(run("genus2 res " + std::to_string(res), m, big ? 1 : 2, with_cgal && (!big || with_big),
                 m.n_faces() < 50000 ? 3 : 1));
    }
  } else {
    const char* reps = std::getenv("REPS");
    const int repeats = reps ? std::max(1, std::atoi(reps)) : 5;
    for (const std::string& f : files) report(run(f, load_mesh(f), 3, with_cgal, repeats));
  }
  std::vector<double> ratios;
  for (const Row& r : rows)
    if (r.ours > 0 && r.cgal > 0) ratios.push_back(r.cgal / r.ours);
  if (!ratios.empty()) std::printf("median ratio CGAL/ours over %zu models: %.2f\n", ratios.size(), median(ratios));
  if (files.empty()) outlier_section(with_cgal, quick);
  return 0;
}
