// The mesh and the request the cancellation tests run: a small genus-2 surface, both methods with
// their square maps, so one run passes through every pipeline step in a fraction of a second.
#pragma once

#include "mesh/genus_surface.h"
#include "pipeline/pipeline.h"

namespace hcut::reliability {

inline const Mesh& cancellation_mesh() {
  static const Mesh m = [] {
    GenusSurfaceOptions g;
    g.genus = 2;
    g.resolution = 10;
    g.improvement_rounds = 2;
    return make_genus_surface(g).mesh;
  }();
  return m;
}

inline PipelineOptions cancellation_options(int source) {
  PipelineOptions o;
  o.source = source;
  o.run_gu2002 = o.run_crossing = true;
  o.param_square = true;
  return o;
}

}  // namespace hcut::reliability
