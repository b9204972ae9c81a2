// bench_scale [--resolution R] [--genus G] [--source V] [--method crossing|gu2002|both]
//             [--param square|circle|both|none] [--save-disk PREFIX] [MESH]
// The whole pipeline (run_pipeline: exact geodesic, edge classes, cut, shortening, disk check,
// parameterization) on one big mesh, generated (genus surface, default genus 2 at resolution 180:
// about 1M faces) or loaded, with the wall time and the peak resident memory of every step.
//
// Per-step peak memory: at every step change reported through Progress, the process's peak RSS
// (VmHWM in /proc/self/status) is read and then reset (writing "5" to /proc/self/clear_refs), so
// each row's peak is the largest RSS seen during that step alone, including what earlier steps
// still hold (the mesh, the field). Linux only; elsewhere the memory columns read 0.
//
// --save-disk PREFIX: writes each method's disk (PREFIX-METHOD.off, 17 digits, the disk's vertex
// and face order) and PREFIX-METHOD.txt (the disk vertex count, then each disk vertex's input
// vertex, then the boundary loop's length and its vertices), so that `bench_param --disk` can time
// the parameterization on the same disk without the minutes of geodesic before it.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "mesh/genus_surface.h"
#include "mesh/mesh_io.h"
#include "pipeline/pipeline.h"

using namespace hcut;

namespace {

double peak_rss_mb() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::atof(line.c_str() + 6) / 1024.0;
  return 0;
}

void reset_peak_rss() {
  std::ofstream out("/proc/self/clear_refs");
  out << "5";
}

struct StepLog {
  using Clock = std::chrono::steady_clock;
  struct Row {
    std::string step;
    double seconds, peak_mb;
  };
  std::vector<Row> rows;
  std::string current = "setup";
  Clock::time_point start = Clock::now();

  void enter(const std::string& step) {
    if (step == current) return;
    rows.push_back({current, std::chrono::duration<double>(Clock::now() - start).count(), peak_rss_mb()});
    // The parameterization reports its inner iterations as "param": one row with its caller's.
    if (rows.size() >= 2 && rows.back().step == "param") {
      rows[rows.size() - 2].seconds += rows.back().seconds;
      rows[rows.size() - 2].peak_mb = std::max(rows[rows.size() - 2].peak_mb, rows.back().peak_mb);
      rows.pop_back();
    }
    std::fprintf(stderr, "[%8.1f s] %s done (peak %.0f MB); now %s\n", total_seconds(), current.c_str(),
                 rows.back().peak_mb, step.c_str());
    reset_peak_rss();
    current = step;
    start = Clock::now();
  }
  double total_seconds() const {
    double t = 0;
    for (const Row& r : rows) t += r.seconds;
    return t;
  }
};

}  // namespace

int main(int argc, char** argv) {
  int resolution = 180, genus = 2, source = 0;
  std::string method = "crossing", param = "square", file, save_disk;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_scale: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--resolution")
      resolution = std::atoi(next().c_str());
    else if (a == "--genus")
      genus = std::atoi(next().c_str());
    else if (a == "--source")
      source = std::atoi(next().c_str());
    else if (a == "--method")
      method = next();
    else if (a == "--param")
      param = next();
    else if (a == "--save-disk")
      save_disk = next();
    else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "bench_scale: unknown option %s\n", a.c_str());
      return 2;
    } else
      file = a;
  }

  StepLog log;
  reset_peak_rss();
  Mesh mesh;
  if (file.empty()) {
    log.enter("generate");
    GenusSurfaceOptions o;
    o.genus = genus;
    o.resolution = resolution;
    mesh = make_genus_surface(o).mesh;
  } else {
    log.enter("load");
    mesh = load_mesh(file);
  }
  std::fprintf(stderr, "mesh: %zu vertices, %zu faces\n", mesh.n_vertices(), mesh.n_faces());

  PipelineOptions po;
  po.source = source;
  po.run_gu2002 = method == "gu2002" || method == "both";
  po.run_crossing = method == "crossing" || method == "both";
  po.param_square = param == "square" || param == "both";
  po.param_circle = param == "circle" || param == "both";
  Progress progress;
  progress.callback = [&](std::string_view step, double) { log.enter(std::string(step)); };
  PipelineResult r;
  try {
    r = run_pipeline(mesh, po, progress);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_scale: error: %s\n", e.what());
    return 1;
  }
  log.enter("end");

  std::printf("| step | wall s | peak RSS MB |\n|---|---:|---:|\n");
  for (const auto& row : log.rows) std::printf("| %s | %.1f | %.0f |\n", row.step.c_str(), row.seconds, row.peak_mb);
  std::printf("| total | %.1f | |\n\n", log.total_seconds());
  std::printf("faces %zu, genus %d, windows %zu\n", mesh.n_faces(), r.genus, r.field.windows.size());
  for (const auto* m : {&r.gu2002, &r.crossing}) {
    if (!*m) continue;
    const MethodResult& x = **m;
    std::printf("%s: disk euler %d, %d boundary loop(s), cut length %.4f (%.4f before shortening)",
                x.method == CutMethod::Gu2002 ? "gu2002" : "crossing", x.disk_check.euler, x.disk_check.boundary_loops,
                x.length, x.length_before);
    if (x.square)
      std::printf(", square L2 %.4f Linf %.4f flips %d", x.square->stretch.l2, x.square->stretch.linf,
                  x.square->stretch.flipped);
    if (x.circle) std::printf(", circle L2 %.4f", x.circle->stretch.l2);
    std::printf("\n");
    if (!save_disk.empty()) {
      const std::string prefix = save_disk + (x.method == CutMethod::Gu2002 ? "-gu2002" : "-crossing");
      save_off(prefix + ".off", x.disk.mesh);
      std::string text = std::to_string(x.disk.input_vertex.size()) + "\n";
      for (int v : x.disk.input_vertex) text += std::to_string(v) + "\n";
      text += std::to_string(x.disk.boundary_loop.size()) + "\n";
      for (int v : x.disk.boundary_loop) text += std::to_string(v) + "\n";
      write_file_atomically(prefix + ".txt", text);
      std::printf("disk written to %s.off and %s.txt\n", prefix.c_str(), prefix.c_str());
    }
  }
  return 0;
}
