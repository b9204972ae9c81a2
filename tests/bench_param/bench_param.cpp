// bench_param [REPEATS] | --solvers [REPEATS [GRID_N]] | --square-map REPEATS [float|unscreened] |
//             --disk PREFIX [REPEATS [THREADED_ROWS]] | --screening TOL [REPEATS [PREFIX]]
// Parameterization time per face and iterations on mushroom.off (shared models) and generated
// ~100K-face disks, for both boundaries; the ratio of the whole stretch-minimizing solve to one
// mean-value solve (its floor); and where the time goes. --disk: the default square map on a disk
// that `bench_scale --save-disk PREFIX` wrote, with its steps timed one by one (THREADED_ROWS:
// FixedBoundarySolverOptions::multigrid_threaded_rows; HCUT_THREADS=1 in the environment: one thread).
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "param/boundary_map.h"
#include "param/disk_fixtures.h"
#include "param/fixed_boundary_solver.h"
#include "param/mean_value_parameterization.h"
#include "param/mean_value_weights.h"
#include "param/stretch.h"
#include "param/detail/face_stretch.h"
#include "param/detail/stretch_reweighting.h"
#include "param/stretch_minimizing.h"

using namespace hcut;
using Clock = std::chrono::steady_clock;

namespace {

// Wall time and process CPU time (all threads: CPU time is the busy time; on a loaded machine the
// wall time also counts waiting for a core).
struct Time {
  double wall = 1e300, cpu = 1e300;
};

Time seconds(const std::function<void()>& f) {
  const auto t0 = Clock::now();
  const std::clock_t c0 = std::clock();
  f();
  return {std::chrono::duration<double>(Clock::now() - t0).count(),
          static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC};
}

Time best_of(int repeats, const std::function<void()>& f) {
  Time best;
  for (int i = 0; i < repeats; ++i) {
    const Time t = seconds(f);
    best.wall = std::min(best.wall, t.wall);
    best.cpu = std::min(best.cpu, t.cpu);
  }
  return best;
}

void run(const std::string& name, const test::TestDisk& d, int repeats) {
  const double nf = static_cast<double>(d.mesh.n_faces());
  for (BoundaryShape shape : {BoundaryShape::Square, BoundaryShape::Circle}) {
    const char* sname = shape == BoundaryShape::Square ? "square" : "circle";
    ParamResult mv, sm;
    BoundaryMapOptions b;
    b.shape = shape;
    const Time t_mv =
        best_of(repeats, [&] { mv = parameterize_mean_value(d.mesh, d.boundary_loop, d.input_vertex, b); });
    ParamOptions o;
    o.boundary_map.shape = shape;
    const Time t_sm =
        best_of(repeats, [&] { sm = parameterize_stretch_minimizing(d.mesh, d.boundary_loop, d.input_vertex, o); });
    std::printf(
        "%-20s %-6s %6.0f faces | mean-value cpu %6.3f s (%5.2f us/face) wall %6.3f s, L2 %.4f | "
        "stretch-min cpu %6.3f s (%5.2f us/face) wall %6.3f s, iterations %d (solves %d, kept %d), L2 %.4f Linf %.3f "
        "flips %d | ratio %.2f (cpu) x one mean-value solve\n",
        name.c_str(), sname, nf, t_mv.cpu, 1e6 * t_mv.cpu / nf, t_mv.wall, mv.stretch.l2, t_sm.cpu, 1e6 * t_sm.cpu / nf,
        t_sm.wall, sm.iterations, sm.iterations + 1, sm.best_iteration, sm.stretch.l2, sm.stretch.linf,
        sm.stretch.flipped, t_sm.cpu / t_mv.cpu);
    std::fflush(stdout);
  }
  // Where one solve's time goes (square boundary).
  BoundaryMap map;
  const Time t_map = best_of(repeats, [&] { map = map_boundary(d.mesh, d.boundary_loop, d.input_vertex); });
  std::vector<double> w;
  const Time t_w = best_of(repeats, [&] { w = mean_value_weights(d.mesh); });
  std::unique_ptr<FixedBoundarySolver> solver;
  const Time t_setup =
      best_of(repeats, [&] { solver = std::make_unique<FixedBoundarySolver>(d.mesh, map.loop, map.position); });
  const char* backend = backend_name(solver->backend());
  std::vector<Vec2> uv;
  Time t_solve;
  for (int r = 0; r < repeats; ++r) {  // a fresh solver each time: the cold first solve
    FixedBoundarySolver fresh(d.mesh, map.loop, map.position);
    t_solve.cpu = std::min(t_solve.cpu, seconds([&] { uv = fresh.solve(w); }).cpu);
  }
  StretchMetrics m;
  const Time t_stretch = best_of(repeats, [&] { m = compute_stretch(d.mesh, uv); });
  std::vector<double> sigma;
  const Time t_sigma = best_of(repeats, [&] { sigma = vertex_stretch(d.mesh, uv); });
  std::printf(
      "%-20s profile (cpu, square, %s): boundary %.4f s, weights %.4f s, solver setup %.4f s, "
      "first solve %.4f s, stretch %.4f s, vertex sigma %.4f s\n",
      name.c_str(), backend, t_map.cpu, t_w.cpu, t_setup.cpu, t_solve.cpu, t_stretch.cpu, t_sigma.cpu);
}

// The solver layer side by side on the same systems (square boundary): the mean-value system, then
// the first stretch reweighting of it (the kind of change each Yoshizawa iteration makes), each
// backend on both; and the whole stretch-minimizing map with each backend. max_duv: the largest
// |uv - uv of SparseLU| over the vertices.
void solver_table(const std::string& name, const test::TestDisk& d, int repeats, bool skip_ilu) {
  const BoundaryMap map = map_boundary(d.mesh, d.boundary_loop, d.input_vertex);
  const std::vector<double> w0 = mean_value_weights(d.mesh);
  std::vector<double> w1 = w0;
  {
    FixedBoundarySolver lu(d.mesh, map.loop, map.position);
    const std::vector<double> sigma = vertex_stretch(d.mesh, lu.solve(w0));
    for (auto v : d.mesh.vertices()) {
      double sum = 0;
      for (auto h : d.mesh.voh_range(v)) sum += w1[h.idx()] /= sigma[d.mesh.to_vertex_handle(h).idx()];
      for (auto h : d.mesh.voh_range(v)) w1[h.idx()] /= sum;
    }
  }
  std::vector<Vec2> ref0, ref1, ref_sm;
  ParamOptions po;
  struct Row {
    LinearBackend backend;
    bool single;  // multigrid: the float hierarchy
    const char* name;
  };
  for (const Row row : {Row{LinearBackend::SparseLU, false, "sparselu"}, Row{LinearBackend::Umfpack, false, "umfpack"},
                        Row{LinearBackend::BiCGSTAB, false, "bicgstab"}, Row{LinearBackend::Multigrid, false, "mg-dbl"},
                        Row{LinearBackend::Multigrid, true, "mg-flt"}, Row{LinearBackend::Auto, false, "auto"}}) {
    const LinearBackend b = row.backend;
    if (b == LinearBackend::Umfpack && !umfpack_available()) continue;
    if (b == LinearBackend::BiCGSTAB && skip_ilu) continue;
    FixedBoundarySolverOptions so;
    so.backend = b;
    so.multigrid_single_precision = row.single;
    std::unique_ptr<FixedBoundarySolver> s;
    std::vector<Vec2> uv0, uv1;
    int it0 = 0, it1 = 0;
    const Time t_setup =
        best_of(repeats, [&] { s = std::make_unique<FixedBoundarySolver>(d.mesh, map.loop, map.position, so); });
    Time t0, t1;
    for (int r = 0; r < repeats; ++r) {  // each repeat: a fresh solver, cold solve then warm solve
      FixedBoundarySolver fresh(d.mesh, map.loop, map.position, so);
      const Time a = seconds([&] { uv0 = fresh.solve(w0); });
      it0 = fresh.last_iterations();
      const Time c = seconds([&] { uv1 = fresh.solve(w1); });
      it1 = fresh.last_iterations();
      t0.cpu = std::min(t0.cpu, a.cpu);
      t1.cpu = std::min(t1.cpu, c.cpu);
    }
    po.solver = so;
    ParamResult sm;
    const Time t_sm =
        best_of(repeats, [&] { sm = parameterize_stretch_minimizing(d.mesh, d.boundary_loop, d.input_vertex, po); });
    if (b == LinearBackend::SparseLU) {
      ref0 = uv0;
      ref1 = uv1;
      ref_sm = sm.uv;
    }
    auto max_diff = [](const std::vector<Vec2>& a, const std::vector<Vec2>& r) {
      double m = 0;
      for (std::size_t i = 0; i < a.size() && i < r.size(); ++i) m = std::max(m, (a[i] - r[i]).norm());
      return m;
    };
    std::printf(
        "%-20s solver %-8s setup %7.4f s | mean-value solve %7.4f s (%4d it) max_duv %8.1e | reweighted "
        "solve %7.4f s (%4d it) max_duv %8.1e | stretch-min %7.4f s, %d solves, L2 %.10f, flips %d, max_duv %8.1e\n",
        name.c_str(), row.name, t_setup.cpu, t0.cpu, it0, max_diff(uv0, ref0), t1.cpu, it1, max_diff(uv1, ref1),
        t_sm.cpu, sm.iterations + 1, sm.stretch.l2, sm.stretch.flipped, max_diff(sm.uv, ref_sm));
    std::fflush(stdout);
  }
}

// The default stretch-minimizing square map on the two ~100K-face disks, REPEATS times each (the
// loop to run under perf or callgrind), with its CPU time per run; `options` as given.
void square_map(int repeats, const ParamOptions& options) {
  for (const bool grid : {true, false}) {
    const test::TestDisk d = grid ? test::make_bumpy_grid(224) : test::make_hemisphere(157, 320);
    double total = 0, best = 1e300;
    ParamResult r;
    for (int i = 0; i < repeats; ++i) {
      const Time t =
          seconds([&] { r = parameterize_stretch_minimizing(d.mesh, d.boundary_loop, d.input_vertex, options); });
      total += t.cpu;
      best = std::min(best, t.cpu);
    }
    std::printf("%-20s square map: cpu best %.4f s, mean %.4f s over %d runs, %d solves, L2 %.10f, flips %d\n",
                grid ? "bumpy grid 224x224" : "hemisphere 157x320", best, total / repeats, repeats, r.iterations + 1,
                r.stretch.l2, r.stretch.flipped);
    std::fflush(stdout);
  }
}

// A disk written by `bench_scale --save-disk PREFIX` (PREFIX.off and PREFIX.txt).
bool load_saved_disk(const std::string& prefix, test::TestDisk& d) {
  if (!OpenMesh::IO::read_mesh(d.mesh, prefix + ".off")) return false;
  std::ifstream in(prefix + ".txt");
  std::size_t n = 0;
  if (!(in >> n) || n != d.mesh.n_vertices()) return false;
  d.input_vertex.resize(n);
  for (int& v : d.input_vertex) in >> v;
  if (!(in >> n)) return false;
  d.boundary_loop.resize(n);
  for (int& v : d.boundary_loop) in >> v;
  return static_cast<bool>(in);
}

// The default square map on a saved disk: the whole call, then its steps one by one (the same
// steps parameterize_stretch_minimizing runs), CPU and wall seconds.
void saved_disk(const std::string& prefix, int repeats, long threaded_rows) {
  test::TestDisk d;
  if (!load_saved_disk(prefix, d)) {
    std::fprintf(stderr, "bench_param: cannot read the disk %s.off / %s.txt\n", prefix.c_str(), prefix.c_str());
    std::exit(1);
  }
  std::printf("%s: %zu vertices, %zu faces, boundary %zu\n", prefix.c_str(), d.mesh.n_vertices(), d.mesh.n_faces(),
              d.boundary_loop.size());
  ParamOptions o;
  if (threaded_rows > 0) o.solver.multigrid_threaded_rows = threaded_rows;
  for (int r = 0; r < repeats; ++r) {
    ParamResult sm;
    const Time t = seconds([&] { sm = parameterize_stretch_minimizing(d.mesh, d.boundary_loop, d.input_vertex, o); });
    std::printf("square map: cpu %.3f s wall %.3f s, %d solves (kept %d), L2 %.10f Linf %.4f flips %d\n", t.cpu, t.wall,
                sm.iterations + 1, sm.best_iteration, sm.stretch.l2, sm.stretch.linf, sm.stretch.flipped);
    std::fflush(stdout);
  }
  auto step = [](const char* what, const Time& t, int iterations = -1) {
    std::printf("  %-28s cpu %7.3f s wall %7.3f s", what, t.cpu, t.wall);
    if (iterations >= 0) std::printf(" (%d it)", iterations);
    std::printf("\n");
    std::fflush(stdout);
  };
  BoundaryMap map;
  step("boundary map", seconds([&] { map = map_boundary(d.mesh, d.boundary_loop, d.input_vertex, o.boundary_map); }));
  std::unique_ptr<FixedBoundarySolver> solver;
  step("solver construction",
       seconds([&] { solver = std::make_unique<FixedBoundarySolver>(d.mesh, map.loop, map.position, o.solver); }));
  std::printf("  backend %s, %d unknowns\n", backend_name(solver->backend()), solver->unknowns());
  std::vector<double> w;
  const detail::PassThreads threads = solver->pass_threads();
  step("mean-value weights", seconds([&] { w = mean_value_weights(d.mesh, threads); }));
  std::vector<Vec2> uv;
  Time t_solve = seconds([&] { uv = solver->solve(w); });
  step("mean-value solve", t_solve, solver->last_iterations());
  // As the library computes them: the faces' stretch once per map, read by the metrics and by
  // the next vertex stretch.
  std::vector<TriangleStretch> faces;
  StretchMetrics m;
  const detail::DiskTables tables = detail::disk_tables(d.mesh);
  const auto stretch = [&] {
    step("stretch", seconds([&] {
           detail::face_stretches(d.mesh, tables, uv, "bench", faces, threads);
           m = detail::stretch_metrics(faces, false);
         }));
  };
  stretch();
  double best = m.l2, screening_error = -1;
  for (int it = 1; it <= o.max_iterations; ++it) {
    std::vector<double> sigma;
    step("vertex stretch", seconds([&] { sigma = detail::vertex_stretch_of(d.mesh, tables, faces); }));
    step("reweight", seconds([&] { detail::reweight_by_stretch(tables, sigma, o.eta, w, threads); }));
    double screened = -1;
    if (o.screening_tolerance > 0 && solver->iterative()) {  // as the library screens each solve
      t_solve = seconds([&] { uv = solver->solve(w, o.screening_tolerance); });
      step("screened solve", t_solve, solver->last_iterations());
      stretch();
      if (m.flipped == 0 && detail::screened_rise_is_clear(m.l2, best, screening_error)) {
        std::printf("  iteration %d: L2 %.10f (screened: a clear rise)\n", it, m.l2);
        break;
      }
      if (m.flipped == 0) screened = m.l2;
      t_solve = seconds([&] { uv = solver->finish(w); });
    } else {
      t_solve = seconds([&] { uv = solver->solve(w); });
    }
    step("reweighted solve", t_solve, solver->last_iterations());
    stretch();
    if (screened > 0 && m.flipped == 0) screening_error = std::max(screening_error, std::abs(screened - m.l2) / m.l2);
    std::printf("  iteration %d: L2 %.10f\n", it, m.l2);
    if (!(m.l2 < best)) break;
    best = m.l2;
  }
}

// The screening of the reweighting solves (ParamOptions::screening_tolerance) step by step: each
// reweighted system solved first to `tolerance`, then on to the full one, with the iterations and
// the L2 of both maps (how far the screened L2 is from the full one decides how safe the rise test
// is), until the full L2 rises. Then the whole map with and without screening: CPU and wall time,
// iterations, L2 and the largest |uv difference|.
void screening(const std::string& name, const test::TestDisk& d, double tolerance, int repeats) {
  ParamOptions o;
  const BoundaryMap map = map_boundary(d.mesh, d.boundary_loop, d.input_vertex, o.boundary_map);
  FixedBoundarySolver solver(d.mesh, map.loop, map.position, o.solver);
  std::vector<double> w = mean_value_weights(d.mesh);
  std::vector<Vec2> uv = solver.solve(w);
  std::printf("%s: %s, %d unknowns, screening tolerance %.0e; mean-value solve %d it\n", name.c_str(),
              backend_name(solver.backend()), solver.unknowns(), tolerance, solver.last_iterations());
  double best = compute_stretch(d.mesh, uv).l2;
  for (int it = 1; it <= o.max_iterations; ++it) {
    detail::reweight_by_stretch(d.mesh, vertex_stretch(d.mesh, uv), o.eta, w);
    uv = solver.solve(w, tolerance);
    const int screened_it = solver.last_iterations();
    const double screened = compute_stretch(d.mesh, uv).l2;
    uv = solver.finish(w);
    const double full = compute_stretch(d.mesh, uv).l2;
    std::printf(
        "  solve %d: screened %3d it L2 %.12f | on to full %3d it L2 %.12f | |dL2|/L2 %.1e | "
        "(L2 - best)/best %+.2e\n",
        it, screened_it, screened, solver.last_iterations(), full, std::abs(screened - full) / full,
        (full - best) / best);
    std::fflush(stdout);
    if (!(full < best)) break;
    best = full;
  }
  for (const bool on : {false, true}) {
    ParamOptions po;
    po.screening_tolerance = on ? tolerance : 0;
    ParamResult r, ref;
    if (on) {
      ParamOptions unscreened;
      unscreened.screening_tolerance = 0;
      ref = parameterize_stretch_minimizing(d.mesh, d.boundary_loop, d.input_vertex, unscreened);
    }
    const Time t =
        best_of(repeats, [&] { r = parameterize_stretch_minimizing(d.mesh, d.boundary_loop, d.input_vertex, po); });
    double duv = 0;
    for (std::size_t i = 0; on && i < r.uv.size(); ++i) duv = std::max(duv, (r.uv[i] - ref.uv[i]).norm());
    std::printf(
        "  whole map, screening %-3s: cpu %.4f s wall %.4f s, %d solves, %d solver iterations, L2 %.12f, "
        "flips %d%s",
        on ? "on" : "off", t.cpu, t.wall, r.iterations + 1, r.solver_iterations, r.stretch.l2, r.stretch.flipped,
        on ? "" : "\n");
    if (on) std::printf(", max |duv| to the unscreened map %.1e\n", duv);
    std::fflush(stdout);
  }
}

bool load(const std::string& file, test::TestDisk& d) {
  const auto path = std::filesystem::path(HCUT_SHARED_MODELS_DIR) / file;
  if (!std::filesystem::exists(path) || !OpenMesh::IO::read_mesh(d.mesh, path.string())) return false;
  d.input_vertex.resize(d.mesh.n_vertices());
  for (size_t i = 0; i < d.input_vertex.size(); ++i) d.input_vertex[i] = static_cast<int>(i);
  d.boundary_loop = test::boundary_loop_of(d.mesh);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "--square-map") {
    ParamOptions o;  // `float`: the multigrid hierarchy in single precision; `unscreened`: no screening
    o.solver.multigrid_single_precision = argc > 3 && std::string(argv[3]) == "float";
    if (argc > 3 && std::string(argv[3]) == "unscreened") o.screening_tolerance = 0;
    square_map(argc > 2 ? std::max(1, std::atoi(argv[2])) : 5, o);
    return 0;
  }
  if (argc > 2 && std::string(argv[1]) == "--disk") {
    saved_disk(argv[2], argc > 3 ? std::max(1, std::atoi(argv[3])) : 1, argc > 4 ? std::atol(argv[4]) : 0);
    return 0;
  }
  if (argc > 2 && std::string(argv[1]) == "--screening") {  // --screening TOL [REPEATS [PREFIX]]
    const double tolerance = std::atof(argv[2]);
    const int repeats = argc > 3 ? std::max(1, std::atoi(argv[3])) : 1;
    if (argc > 4) {
      test::TestDisk d;
      if (!load_saved_disk(argv[4], d)) {
        std::fprintf(stderr, "bench_param: cannot read the disk %s.off / %s.txt\n", argv[4], argv[4]);
        return 1;
      }
      screening(argv[4], d, tolerance, repeats);
      return 0;
    }
    screening("bumpy grid 224x224", test::make_bumpy_grid(224), tolerance, repeats);
    screening("hemisphere 157x320", test::make_hemisphere(157, 320), tolerance, repeats);
    return 0;
  }
  if (argc > 1 && std::string(argv[1]) == "--solvers") {
    const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
    std::printf("bench_param --solvers: best of %d runs, CPU seconds, square boundary\n", repeats);
    test::TestDisk mushroom;
    if (load("mushroom.off", mushroom)) solver_table("mushroom.off", mushroom, repeats, false);
    solver_table("bumpy grid 224x224", test::make_bumpy_grid(224), repeats, false);
    solver_table("hemisphere 157x320", test::make_hemisphere(157, 320), repeats, false);
    if (argc > 3) {  // one more bumpy grid of that many cells across (710: ~1M faces)
      const int n = std::max(2, std::atoi(argv[3]));
      solver_table("bumpy grid " + std::to_string(n) + "x" + std::to_string(n), test::make_bumpy_grid(n), repeats,
                   true);
    }
    return 0;
  }
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  std::printf(
      "bench_param: best of %d runs; one thread; the default linear backend (auto: SparseLU below %d "
      "unknowns, multigrid from there on)\n",
      repeats, FixedBoundarySolverOptions{}.auto_multigrid_unknowns);
  test::TestDisk mushroom;
  if (load("mushroom.off", mushroom))
    run("mushroom.off", mushroom, repeats);
  else
    std::printf("mushroom.off: shared models not found at %s, skipped\n", HCUT_SHARED_MODELS_DIR);
  run("bumpy grid 224x224", test::make_bumpy_grid(224), repeats);
  run("hemisphere 157x320", test::make_hemisphere(157, 320), repeats);
  return 0;
}
