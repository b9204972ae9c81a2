// The viewer's one kind of job, run on the worker thread: load a model (or reuse the loaded one),
// compute the geodesic field from v_s and hand it over at once (so isolines show without waiting
// for the cuts), then run the whole pipeline (the two methods asked for, square and circle) and
// hand over the full scene. Progressive: before the exact field, a fast approximate one (Surazhsky
// et al.'s merging) is handed over first, marked approximate, and replaced by the exact one. With
// ComputeRequest::approximate the whole pipeline runs on the approximate field instead. The exact
// propagation also gathers the exact isolines (isoline_set.h).
// Engine calls only: load_mesh, compute_exact_geodesic, compute_geodesic_with_isolines and
// compute_geodesic_with_spaced_isolines, run_pipeline (and search_source for "suggest v_s", make_geometry_image for the geometry images).
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "pipeline/pipeline.h"
#include "viewer/scene_data.h"
#include "viewer/worker.h"

namespace hcut::view {

inline constexpr const char* kBuiltinModelName = "(built-in torus)";

struct ComputeRequest {
  std::string path;                        // file to load when model is null; empty: built-in torus
  std::shared_ptr<const ModelData> model;  // the loaded model to reuse
  std::optional<int> source;               // v_s (input index); none: load only
  bool run_methods = true;                 // cuts and parameterizations after the field
  bool param_square = true, param_circle = true;
  ClassRule classes = ClassRule::Paper;  // edge classes for the crossing method (paper | locus)
  std::array<CutMethod, 2> methods{CutMethod::Gu2002, CutMethod::Crossing};  // the cuts to compute
  CutDistances distances = CutDistances::Graph;  // the trees of tree-cotree and greedy-basis
  // 0: exact. T > 0: the field, classes and cuts on the approximate geodesic with merge tolerance T
  // (PipelineOptions::approximate); every number and caption then says "approximate".
  double approximate = 0;
  // With approximate = 0: the merge tolerance of the first, approximate field handed over before
  // the exact one (0: none, the exact field only).
  double progressive = kProgressiveTolerance;
  static constexpr double kProgressiveTolerance = 1e-4;
  // The exact isolines (isoline_set.h) gathered during the exact propagation, for this isoline
  // count: with approximate = 0 and progressive > 0 only (0: none).
  int isolines = 20;
};

using SceneWorker = Worker<SceneData>;

// Throws hcut::InputError (bad file, v_s out of range), AlgorithmError, Cancelled.
std::shared_ptr<const SceneData> run_compute(const ComputeRequest& request, const Progress& progress,
                                             const SceneWorker::Publish& publish);

// "Suggest v_s": search_source() on the scene's model with K candidates and the two methods of
// the request (square map), on the worker thread with its progress and cancellation. The result
// is the scene as it was with the candidate table added.
struct SourceSearchRequest {
  std::shared_ptr<const SceneData> scene;  // must hold a model
  int candidates = 8;
  std::array<CutMethod, 2> methods{CutMethod::Gu2002, CutMethod::Crossing};
  ClassRule classes = ClassRule::Paper;
  CutDistances distances = CutDistances::Graph;
  double approximate = 0;  // as ComputeRequest::approximate
};
// Throws hcut::InputError (no model, or every candidate failed), Cancelled.
std::shared_ptr<const SceneData> run_source_search(const SourceSearchRequest& request, const Progress& progress);
SceneWorker::Job make_source_search_job(SourceSearchRequest request);

// The geometry images of two methods' cuts at N x N, as `hcut gim` makes them (search_geometry_image
// from the scene's shortened cut, geometry_image_search.h), on the worker thread. The result is
// the scene with the images added.
struct GeometryImageRequest {
  std::shared_ptr<const SceneData> scene;  // must hold a pipeline result
  int size = 257;                          // 2^k + 1, 65..1025
  std::array<CutMethod, 2> methods{CutMethod::Gu2002, CutMethod::Crossing};
};
// Throws InputError (no result, or neither method has a square map), std::invalid_argument (bad
// size), AlgorithmError, Cancelled.
std::shared_ptr<const SceneData> run_geometry_image(const GeometryImageRequest& request, const Progress& progress);
SceneWorker::Job make_geometry_image_job(GeometryImageRequest request);

// The exact isolines for another count (the viewer's slider) on the scene's exact field: the exact
// propagation from its v_s again, without the window field, gathering the crossings of
// isoline_values(range, count). The result is the scene with its isolines replaced.
struct IsolineRequest {
  std::shared_ptr<const SceneData> scene;  // must hold a model and an exact field
  int count = 20;
  double range = 0;  // > 0
};
// Throws InputError (no model or field, an approximate field, range <= 0, count < 1), Cancelled.
std::shared_ptr<const SceneData> run_isolines(const IsolineRequest& request, const Progress& progress);
SceneWorker::Job make_isoline_job(IsolineRequest request);

// Convenience for submit(): a Job that runs run_compute(request).
SceneWorker::Job make_compute_job(ComputeRequest request);

}  // namespace hcut::view
