// What the surface holds under the mouse, for the hover tooltip: the nearest vertex and its geodesic
// distance, the nearest edge of the hit face with its class, its window count in the exact field,
// and whether each slot's cut uses it. Read from the scene (the pipeline's PipelineResult); no geometry.
#pragma once

#include <array>
#include <string>

#include "pipeline/pipeline.h"
#include "viewer/bvh.h"
#include "viewer/scene_data.h"

namespace hcut::view {

struct SurfaceProbe {
  int vertex = -1;                           // input index
  double distance = -1;                      // at that vertex; -1 without a field or where it does not reach
  std::array<int, 2> edge{-1, -1};           // input indices of the nearest edge's ends
  std::string edge_class;                    // its classes ("green, red (E~)", ...; "none"); empty without classes
  int windows = -1;                          // on that edge; -1 without the pipeline's field
  std::array<bool, 2> in_cut{false, false};  // per slot
};

SurfaceProbe probe_surface(const SceneData& scene, const RayHit& hit, const std::array<CutMethod, 2>& slots);

}  // namespace hcut::view
