#include "viewer/job.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "geodesic/exact_geodesic.h"
#include "geodesic/isolines.h"
#include "mesh/mesh_io.h"
#include "mesh/shapes.h"
#include "pipeline/geometry_image.h"
#include "pipeline/geometry_image_search.h"
#include "pipeline/pipeline.h"
#include "pipeline/source_search.h"

namespace hcut::view {
namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
// How far (relative) the exact field's largest distance may lie from the approximate one's for the
// exact isolines to be spaced on the exact field's own range (compute_geodesic_with_spaced_isolines):
// well above the approximate algorithm's errors at the progressive tolerance.
constexpr double kIsolineBand = 5e-3;
double largest_distance(const GeodesicField& f) {
  double most = 0;
  for (const double d : f.vertex_distance)
    if (std::isfinite(d)) most = std::max(most, d);
  return most;
}
}  // namespace

std::shared_ptr<const SceneData> run_compute(const ComputeRequest& request, const Progress& progress,
                                             const SceneWorker::Publish& publish) {
  auto scene = std::make_shared<SceneData>();
  if (request.model) {
    scene->model = request.model;
  } else {
    progress.report("loading", 0.0);
    LoadReport report;
    // No file: the built-in model, a torus from the mesh module's shape generators.
    Mesh mesh = request.path.empty() ? make_torus(TorusOptions{96, 48, 1.0, 0.4}) : load_mesh(request.path, &report);
    progress.poll();
    progress.report("preparing", 0.5);
    scene->model =
        make_model_data(request.path.empty() ? kBuiltinModelName : request.path, std::move(mesh), report.warnings);
    progress.poll();
  }
  const ModelData& model = *scene->model;
  if (!request.source) return scene;
  const int source = *request.source;
  if (source < 0 || source >= model.n_vertices)
    throw InputError(model.path + ": source vertex " + std::to_string(source) + " out of range (" +
                     std::to_string(model.n_vertices) + " vertices)");

  PipelineOptions options;
  options.source = source;
  options.classes = request.classes;
  auto asked = [&](CutMethod m) { return request.methods[0] == m || request.methods[1] == m; };
  options.run_gu2002 = asked(CutMethod::Gu2002);
  options.run_crossing = asked(CutMethod::Crossing);
  options.run_tree_cotree = asked(CutMethod::TreeCotree);
  options.run_greedy_basis = asked(CutMethod::GreedyBasis);
  options.distances = request.distances;
  options.param_square = request.param_square;
  options.param_circle = request.param_circle;
  options.approximate = request.approximate;

  // Stage 1: the field alone, handed over at once so the isolines appear before the cuts. The
  // windows are kept only when the pipeline reads them (the hover's window count comes from the
  // edge summaries otherwise); the exact isolines are gathered while the exact field propagates,
  // from the windows near the values of the approximate field shown first (the shader's isolines
  // stand in until then), and spaced on the exact field's own range.
  if (scene->model != request.model) publish(std::make_shared<SceneData>(*scene));
  ExactGeodesicOptions geo;
  geo.progress = progress;
  geo.keep_field = request.run_methods && pipeline_needs_windows(options);
  double iso_range = 0;
  if (request.approximate <= 0 && request.progressive > 0) {
    // The first isolines: the approximate field without windows, replaced by the exact one below.
    ExactGeodesicOptions fast = geo;
    fast.keep_field = false;
    fast.merge_tolerance = request.progressive;
    const auto t0 = std::chrono::steady_clock::now();
    const GeodesicField first = compute_exact_geodesic(model.mesh, model.connectivity, source, fast);
    auto early = std::make_shared<SceneData>(*scene);
    early->field = make_field_display(model, first, seconds_since(t0));
    publish(early);
    iso_range = largest_distance(first);
  }
  geo.merge_tolerance = request.approximate;
  const auto t0 = std::chrono::steady_clock::now();
  GeodesicField field;
  bool field_done = false;
  if (iso_range > 0 && request.isolines > 0) {
    try {
      GeodesicWithIsolines g = compute_geodesic_with_spaced_isolines(model.mesh, model.connectivity, source,
                                                                     request.isolines, iso_range, kIsolineBand, geo);
      field = std::move(g.field);
      scene->isolines = make_isoline_display(source, request.isolines, g.range, g.lines, g.chords, seconds_since(t0));
      field_done = true;
    } catch (const MemoryBudgetError&) {
      // Without the field, the windows kept for the isolines count against the budget too: past it,
      // the field alone (it fails the same way if it is the field that does not fit), and the
      // shader's isolines stand in until an isoline job, which keeps no windows, brings exact ones.
      if (geo.keep_field) throw;
    }
  }
  if (!field_done) field = compute_exact_geodesic(model.mesh, model.connectivity, source, geo);
  scene->field = make_field_display(model, field, seconds_since(t0));
  if (!request.run_methods) return scene;
  publish(std::make_shared<SceneData>(*scene));

  // Stage 2: the two methods with their parameterizations. The pipeline reuses the field when the model
  // is one component, else recomputes it on v_s's component; the viewer then shows the pipeline's.
  options.field = &field;
  const auto t1 = std::chrono::steady_clock::now();
  auto result = std::make_shared<const PipelineResult>(run_pipeline(model.mesh, options, progress));
  scene->pipeline_time_s = seconds_since(t1);
  progress.poll();  // a job cancelled during the last step stops here, before building the view
  progress.report("preparing view", 1.0);
  fill_from_result(model, std::move(result), *scene);
  return scene;
}

std::shared_ptr<const SceneData> run_source_search(const SourceSearchRequest& request, const Progress& progress) {
  if (!request.scene || !request.scene->model) throw InputError("suggest v_s: no model loaded");
  const ModelData& model = *request.scene->model;
  SourceSearchOptions options;
  options.candidates = request.candidates;
  options.jobs = 1;  // the worker is one thread; the GL thread keeps the other core
  PipelineOptions& p = options.pipeline;
  auto asked = [&](CutMethod m) { return request.methods[0] == m || request.methods[1] == m; };
  p.run_gu2002 = asked(CutMethod::Gu2002);
  p.run_crossing = asked(CutMethod::Crossing);
  p.run_tree_cotree = asked(CutMethod::TreeCotree);
  p.run_greedy_basis = asked(CutMethod::GreedyBasis);
  p.classes = request.classes;
  p.distances = request.distances;
  p.approximate = request.approximate;
  p.param_square = true;
  p.param_circle = false;
  const auto t0 = std::chrono::steady_clock::now();
  auto search = std::make_shared<SourceSearchDisplay>();
  search->result = search_source(model.mesh, options, progress);
  search->time_s = seconds_since(t0);
  for (const SourceCandidate& c : search->result.candidates) {
    if (c.source < 0 || c.source >= model.n_vertices)
      throw AlgorithmError("suggest v_s: candidate " + std::to_string(c.source) + " is not a vertex of the model");
    search->candidate_position.push_back(model.vertex_position[c.source]);
  }
  auto scene = std::make_shared<SceneData>(*request.scene);
  scene->source_search = std::move(search);
  return scene;
}

SceneWorker::Job make_source_search_job(SourceSearchRequest request) {
  return [request = std::move(request)](const Progress& progress, const SceneWorker::Publish&) {
    return run_source_search(request, progress);
  };
}

std::shared_ptr<const SceneData> run_geometry_image(const GeometryImageRequest& request, const Progress& progress) {
  if (!request.scene || !request.scene->result) throw InputError("geometry image: no cut computed yet");
  if (!valid_geometry_image_size(request.size))
    throw std::invalid_argument("geometry image: size " + std::to_string(request.size) +
                                " is not 2^k + 1 between 65 and 1025");
  const PipelineResult& r = *request.scene->result;
  auto gim = std::make_shared<GeometryImageDisplay>();
  gim->size = request.size;
  gim->methods = request.methods;
  const std::size_t n = static_cast<std::size_t>(request.size);
  bool any = false;
  for (int slot = 0; slot < 2; ++slot) {
    progress.report("geometry image", 0.5 * slot);
    const MethodResult* m = r.method(request.methods[slot]);
    if (!m || !m->square) continue;
    if (slot == 1 && request.methods[1] == request.methods[0]) {
      gim->rgb[1] = gim->rgb[0];
      gim->cut[1] = gim->cut[0], gim->mated[1] = gim->mated[0];
      gim->fraction[1] = gim->fraction[0], gim->candidates[1] = gim->candidates[0];
      continue;
    }
    const auto t0 = std::chrono::steady_clock::now();
    // What `hcut gim` resamples (geometry_image_search.h): the search from the scene's shortened
    // cut and its arc-boundary map (the viewer's pipeline runs neither augmentation nor the
    // optimized boundary).
    GeometryImageSearchOptions options;
    options.image.size = request.size;
    const GeometryImageSearchResult found = search_geometry_image(r, request.methods[slot], options, progress);
    const GeometryImage& g = found.image;
    const GeometryImageCandidate& kept = found.candidates[found.kept];
    gim->cut[slot] = kept.paths == 0 ? "shortened cut"
                                     : kept.cut + " augmentation, " + std::to_string(kept.paths) +
                                           (kept.paths == 1 ? " path" : " paths");
    gim->mated[slot] = found.mated.mated;
    gim->fraction[slot] = kept.fraction;
    gim->candidates[slot] = static_cast<int>(found.candidates.size());
    progress.poll();
    std::vector<uint8_t>& rgb = gim->rgb[slot];
    rgb.resize(n * n * 3);
    for (std::size_t i = 0; i < n * n; ++i)
      for (int k = 0; k < 3; ++k) {
        const double extent = g.box_max[k] - g.box_min[k];
        const double t = extent > 0 ? (g.position[i][k] - g.box_min[k]) / extent : 0.5;
        rgb[3 * i + k] = static_cast<uint8_t>(std::lround(255.0 * std::clamp(t, 0.0, 1.0)));
      }
    gim->time_s[slot] = seconds_since(t0);
    any = true;
  }
  if (!any) throw InputError("geometry image: neither method has a square map");
  auto scene = std::make_shared<SceneData>(*request.scene);
  scene->geometry_image = std::move(gim);
  return scene;
}

SceneWorker::Job make_geometry_image_job(GeometryImageRequest request) {
  return [request = std::move(request)](const Progress& progress, const SceneWorker::Publish&) {
    return run_geometry_image(request, progress);
  };
}

std::shared_ptr<const SceneData> run_isolines(const IsolineRequest& request, const Progress& progress) {
  if (!request.scene || !request.scene->model || !request.scene->field)
    throw InputError("isolines: no geodesic field yet");
  const FieldDisplay& shown = *request.scene->field;
  if (shown.approximate) throw InputError("isolines: the field shown is approximate");
  if (!(request.range > 0) || request.count < 1)
    throw InputError("isolines: count " + std::to_string(request.count) + " on range " + std::to_string(request.range) +
                     " gives no values");
  const ModelData& model = *request.scene->model;
  ExactGeodesicOptions geo;
  geo.progress = progress;
  geo.keep_field = false;
  const auto t0 = std::chrono::steady_clock::now();
  const GeodesicWithIsolines g = compute_geodesic_with_isolines(model.mesh, model.connectivity, shown.source,
                                                                isoline_values(request.range, request.count), geo);
  auto scene = std::make_shared<SceneData>(*request.scene);
  scene->isolines =
      make_isoline_display(shown.source, request.count, request.range, g.lines, g.chords, seconds_since(t0));
  return scene;
}

SceneWorker::Job make_isoline_job(IsolineRequest request) {
  return [request = std::move(request)](const Progress& progress, const SceneWorker::Publish&) {
    return run_isolines(request, progress);
  };
}

SceneWorker::Job make_compute_job(ComputeRequest request) {
  return [request = std::move(request)](const Progress& progress, const SceneWorker::Publish& publish) {
    return run_compute(request, progress, publish);
  };
}

}  // namespace hcut::view
