#include "viewer/job.h"

#include <chrono>

#include "geodesic/exact_geodesic.h"
#include "mesh/mesh_io.h"
#include "mesh/shapes.h"
#include "pipeline/pipeline.h"
#include "pipeline/source_search.h"

namespace hcut::view {
namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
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

  // Stage 1: the field alone, handed over at once so the isolines appear before the cuts.
  if (scene->model != request.model) publish(std::make_shared<SceneData>(*scene));
  ExactGeodesicOptions geo;
  geo.progress = progress;
  const auto t0 = std::chrono::steady_clock::now();
  GeodesicField field = compute_exact_geodesic(model.mesh, source, geo);
  scene->field = make_field_display(model, field, seconds_since(t0));
  if (!request.run_methods) return scene;
  publish(std::make_shared<SceneData>(*scene));

  // Stage 2: the two methods with their parameterizations. The pipeline reuses the field when the model
  // is one component, else recomputes it on v_s's component; the viewer then shows the pipeline's.
  PipelineOptions options;
  options.source = source;
  options.field = &field;
  options.classes = request.classes;
  auto asked = [&](CutMethod m) { return request.methods[0] == m || request.methods[1] == m; };
  options.run_gu2002 = asked(CutMethod::Gu2002);
  options.run_crossing = asked(CutMethod::Crossing);
  options.run_tree_cotree = asked(CutMethod::TreeCotree);
  options.run_greedy_basis = asked(CutMethod::GreedyBasis);
  options.distances = request.distances;
  options.param_square = request.param_square;
  options.param_circle = request.param_circle;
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

SceneWorker::Job make_compute_job(ComputeRequest request) {
  return [request = std::move(request)](const Progress& progress, const SceneWorker::Publish& publish) {
    return run_compute(request, progress, publish);
  };
}

}  // namespace hcut::view
