#include "pipeline/source_search.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "geodesic/exact_geodesic.h"
#include "mesh/component.h"
#include "mesh/errors.h"

namespace hcut {
namespace {

// Farthest-point sampling on the component of the first referenced vertex, in input indices.
std::vector<int> farthest_point_sources(const Mesh& input, int count, const Progress& progress) {
  int first = -1;
  for (auto v : input.vertices())
    if (!input.is_isolated(v)) {
      first = v.idx();
      break;
    }
  if (first < 0) throw InputError("the mesh has no face");
  const Submesh sub = extract_component(input, first);
  const int nv = static_cast<int>(sub.mesh.n_vertices());
  count = std::min(count, nv);
  std::vector<double> nearest(nv, std::numeric_limits<double>::infinity());
  std::vector<int> chosen{0};  // submesh vertex 0 is `first` (the submesh keeps the order)
  while (static_cast<int>(chosen.size()) < count) {
    progress.poll();
    ExactGeodesicOptions go;
    go.progress = progress;
    go.keep_field = false;  // only the vertex distances are read
    go.edge_summaries = false;
    const GeodesicField field = compute_exact_geodesic(sub.mesh, chosen.back(), go);
    for (int v = 0; v < nv; ++v) nearest[v] = std::min(nearest[v], field.vertex_distance[v]);
    int far = -1;
    for (int v = 0; v < nv; ++v)
      if (std::isfinite(nearest[v]) && (far < 0 || nearest[v] > nearest[far])) far = v;
    if (far < 0 || !(nearest[far] > 0)) break;  // every vertex is already a candidate
    chosen.push_back(far);
  }
  std::vector<int> out;
  for (int v : chosen) out.push_back(sub.input_vertex[v]);
  return out;
}

}  // namespace

SourceSearchResult search_source(const Mesh& input, const SourceSearchOptions& options, const Progress& progress) {
  if (options.candidates < 1) throw std::invalid_argument("source search: at least one candidate is needed");
  if (options.jobs < 1 || options.jobs > 64) throw std::invalid_argument("source search: jobs must be in 1..64");
  SourceSearchResult r;
  const PipelineOptions& p = options.pipeline;
  if (p.run_gu2002) r.methods.push_back(CutMethod::Gu2002);
  if (p.run_crossing) r.methods.push_back(CutMethod::Crossing);
  if (p.run_tree_cotree) r.methods.push_back(CutMethod::TreeCotree);
  if (p.run_greedy_basis) r.methods.push_back(CutMethod::GreedyBasis);
  if (r.methods.empty()) throw std::invalid_argument("source search: no cut method requested");

  progress.report("source candidates", 0.0);
  for (int s : farthest_point_sources(input, options.candidates, progress)) r.candidates.push_back({s, {}, {}});

  const int n = static_cast<int>(r.candidates.size());
  std::atomic<int> next{0};
  std::mutex failure_mutex;
  std::exception_ptr stop;  // cancellation stops every worker
  auto worker = [&] {
    for (int c = next++; c < n; c = next++) {
      SourceCandidate& cand = r.candidates[c];
      PipelineOptions o = p;
      o.source = cand.source;
      o.param_square = true;
      o.param_circle = false;      // the choice is by the square map
      o.compute_homology = false;  // a diagnostic of the edge classes, not needed here
      o.field = nullptr;
      Progress quiet;
      quiet.cancel = progress.cancel;
      try {
        const PipelineResult res = run_pipeline(input, o, quiet);
        for (CutMethod m : r.methods) cand.l2.push_back(res.method(m)->square->stretch.l2);
      } catch (const Cancelled&) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        stop = std::current_exception();
        next = n;
      } catch (const std::exception& e) {
        cand.error = e.what();
        cand.l2.assign(r.methods.size(), std::numeric_limits<double>::infinity());
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(options.jobs, n); ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (stop) std::rethrow_exception(stop);

  for (std::size_t k = 0; k < r.methods.size(); ++k) {
    int best = -1;
    for (int c = 0; c < n; ++c)
      if (r.candidates[c].error.empty() && (best < 0 || r.candidates[c].l2[k] < r.candidates[best].l2[k])) best = c;
    if (best < 0)
      throw InputError("source search: every candidate failed (first: source " +
                       std::to_string(r.candidates[0].source) + ": " + r.candidates[0].error + ")");
    r.best.push_back(best);
  }
  progress.report("source candidates", 1.0);
  return r;
}

}  // namespace hcut
