#include "param/stretch_minimizing.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "param/detail/face_stretch.h"
#include "param/detail/stretch_reweighting.h"
#include "param/fixed_boundary_solver.h"
#include "param/mean_value_weights.h"
#include "param/sliding_boundary.h"
#include "param/stretch.h"

namespace hcut {

namespace {
// Cap of sigma(v): far above any stretch of a usable map, far below overflow of the weights.
constexpr double kMaxVertexStretch = 1e12;
}  // namespace

namespace detail {

std::vector<double> vertex_stretch_of(const Mesh& disk, const std::vector<TriangleStretch>& faces) {
  return vertex_stretch_of(disk, disk_tables(disk, true, false), faces);
}

std::vector<double> vertex_stretch_of(const Mesh& disk, const DiskTables& tables,
                                      const std::vector<TriangleStretch>& faces) {
  const size_t nv = disk.n_vertices();
  std::vector<double> num(nv, 0.0), den(nv, 0.0);
  double sum_a2 = 0, sum_a3 = 0;
  for (std::size_t f = 0; f < tables.face_vertex.size(); ++f) {
    const TriangleStretch& t = faces[f];
    sum_a2 += std::abs(t.area2d);
    if (t.degenerate3d || t.flipped) continue;
    sum_a3 += t.area3d;
    for (const int v : tables.face_vertex[f]) {
      num[v] += t.l2 * t.l2 * t.area3d;
      den[v] += t.area3d;
    }
  }
  // Normalized like the mesh value, so that 1 (the value of a vertex without usable faces) is
  // neutral.
  const double scale = sum_a3 > 0 && sum_a2 > 0 ? std::sqrt(sum_a2 / sum_a3) : 1.0;
  // A face squashed to (almost) zero UV area has an overflowing or NaN stretch; such a vertex gets
  // the largest sigma we allow rather than inf (which would zero every weight towards it).
  std::vector<double> sigma(nv, 1.0);
  for (size_t v = 0; v < nv; ++v) {
    if (!(den[v] > 0)) continue;
    const double s = std::sqrt(num[v] / den[v]) * scale;
    sigma[v] = std::isnan(s) ? kMaxVertexStretch : std::clamp(s, 1e-12, kMaxVertexStretch);
  }
  return sigma;
}

}  // namespace detail

std::vector<double> vertex_stretch(const Mesh& disk, const std::vector<Vec2>& uv) {
  return detail::vertex_stretch_of(disk, detail::face_stretches(disk, uv, "vertex_stretch"));
}

namespace detail {

void reweight_by_stretch(const Mesh& disk, const std::vector<double>& sigma, double eta, std::vector<double>& w,
                         const PassThreads& threads) {
  reweight_by_stretch(disk_tables(disk, false, true), sigma, eta, w, threads);
}

void reweight_by_stretch(const DiskTables& tables, const std::vector<double>& sigma, double eta,
                         std::vector<double>& w, const PassThreads& threads) {
  const long nv = static_cast<long>(sigma.size());
  std::vector<double> divisor(nv);  // sigma(v_j)^eta, once per vertex
  for_halves(
      nv, [&](long begin, long end) { for (long v = begin; v < end; ++v) divisor[v] = std::pow(sigma[v], eta); },
      threads);
  // Vertex v rewrites only the weights of its own outgoing halfedges.
  for_halves(
      static_cast<long>(tables.outgoing_begin.size()) - 1,
      [&](long begin, long end) {
        const int* halfedge = tables.outgoing_halfedge.data();
        const int* to = tables.outgoing_to.data();
        for (long i = begin; i < end; ++i) {
          const int first = tables.outgoing_begin[i], last = tables.outgoing_begin[i + 1];
          double sum = 0;
          for (int k = first; k < last; ++k) sum += w[halfedge[k]] / divisor[to[k]];
          if (!(sum > 0) || !std::isfinite(sum)) continue;
          for (int k = first; k < last; ++k) {
            double& wij = w[halfedge[k]];
            wij = wij / divisor[to[k]] / sum;
          }
        }
      },
      threads);
}

void run_stretch_reweighting(const Mesh& disk, FixedBoundarySolver& solver, std::vector<double>& w, double eta,
                             int max_iterations, const Progress& progress, ParamResult& best,
                             std::vector<TriangleStretch> faces, double screening_tolerance,
                             const DiskTables* tables) {
  const bool screen = screening_tolerance > 0 && solver.iterative();
  const PassThreads threads = solver.pass_threads();
  if (max_iterations <= 0) return;
  DiskTables own;
  if (!tables) {
    own = disk_tables(disk);
    tables = &own;
  }
  // faces: of the kept map; latest: of the last solve's (their buffers swap when it is kept). The
  // per-face values of best.stretch are filled in once, for the map finally kept.
  if (faces.empty()) face_stretches(disk, *tables, best.uv, "stretch minimizing", faces, threads);
  // Sized here, in a serial stretch anyway, rather than right after the first solve.
  std::vector<TriangleStretch> latest(faces.size());
  std::vector<Vec2> uv;
  bool improved = false;
  double screening_error = -1;  // see screened_rise_is_clear()
  for (int it = 1; it <= max_iterations; ++it) {
    progress.poll();
    progress.report("param", static_cast<double>(it) / (max_iterations + 1));
    reweight_by_stretch(*tables, vertex_stretch_of(disk, *tables, faces), eta, w, threads);
    best.iterations = it;
    double screened_l2 = NAN;
    if (screen) {
      // A clear rise ends the iteration without the rest of the solve; anything else is solved
      // on to the full tolerance from there and decided on that map.
      uv = solver.solve(w, screening_tolerance);
      best.solver_iterations += solver.last_iterations();
      face_stretches(disk, *tables, uv, "stretch minimizing", latest, threads);
      const StretchMetrics screened = stretch_metrics(latest, false);
      if (screened.flipped == 0 && screened_rise_is_clear(screened.l2, best.stretch.l2, screening_error)) {
        best.l2_history.push_back(screened.l2);
        break;
      }
      if (screened.flipped == 0) screened_l2 = screened.l2;
      uv = solver.finish(w);
    } else {
      uv = solver.solve(w);
    }
    best.solver_iterations += solver.last_iterations();
    face_stretches(disk, *tables, uv, "stretch minimizing", latest, threads);
    StretchMetrics m = stretch_metrics(latest, false);
    if (std::isfinite(screened_l2) && m.flipped == 0 && std::isfinite(m.l2) && m.l2 > 0)
      screening_error = std::max(screening_error, std::abs(screened_l2 - m.l2) / m.l2);
    best.l2_history.push_back(m.l2);
    if (!(m.l2 < best.stretch.l2)) break;  // rose (or stalled, or flipped): keep the best
    best.uv.swap(uv);
    best.stretch = std::move(m);
    faces.swap(latest);
    best.best_iteration = it;
    improved = true;
  }
  if (improved) best.stretch = stretch_metrics(faces);
}

}  // namespace detail

ParamResult parameterize_stretch_minimizing(const Mesh& disk, const std::vector<int>& boundary_loop,
                                            const std::vector<int>& input_vertex, const ParamOptions& options,
                                            const Progress& progress) {
  if (!(options.eta >= 0)) throw std::invalid_argument("stretch minimizing: eta must be >= 0");
  if (options.max_iterations < 0) throw std::invalid_argument("stretch minimizing: max_iterations must be >= 0");
  // Hook: the optimized boundary runs the same iteration with sliding boundary vertices.
  if (options.boundary == BoundaryPlacement::Optimized) {
    SlidingBoundaryOptions sliding;
    sliding.shape = options.boundary_map.shape;
    sliding.eta = options.eta;
    sliding.max_iterations = options.max_iterations;
    sliding.solver = options.solver;
    return parameterize_sliding_boundary(disk, boundary_loop, input_vertex, sliding, progress);
  }
  progress.poll();
  progress.report("param", 0.0);
  const BoundaryMap map = map_boundary(disk, boundary_loop, input_vertex, options.boundary_map);
  // Allocated (and zeroed), and the disk's tables built, before the solver has its worker: between
  // the solve's passes and the per-face pass, a long serial stretch would let the worker fall
  // asleep (the pass runs whole).
  std::vector<TriangleStretch> faces(disk.n_faces());
  const detail::DiskTables tables = detail::disk_tables(disk);
  FixedBoundarySolver solver(disk, map.loop, map.position, options.solver);
  std::vector<double> w = mean_value_weights(disk, solver.pass_threads());

  ParamResult best;
  best.shape = options.boundary_map.shape;
  best.corners = map.corners;
  best.bulged_chords = map.bulged_chords;
  best.uv = solver.solve(w);
  best.solver_iterations = solver.last_iterations();
  detail::face_stretches(disk, tables, best.uv, "stretch minimizing", faces, solver.pass_threads());
  best.stretch = detail::stretch_metrics(faces);
  best.l2_history.push_back(best.stretch.l2);

  if (best.stretch.flipped > 0) return best;  // only without bulging: an invalid start stays as is

  detail::run_stretch_reweighting(disk, solver, w, options.eta, options.max_iterations, progress, best,
                                  std::move(faces), options.screening_tolerance, &tables);
  progress.report("param", 1.0);
  return best;
}

}  // namespace hcut
