// The stretch colour scale that every view shares, so that equal colours mean equal stretch in
// both methods' maps: from the ideal 1 to the highest of the shown parameterizations' robust tops
// (ParamDisplay::stretch_max_shown, a 98th percentile). GL-free.
#pragma once

#include <algorithm>
#include <initializer_list>

#include "viewer/scene_data.h"

namespace hcut::view {

// Null entries (no parameterization in that view) are skipped; none at all gives the default top 2.
inline float shared_stretch_top(std::initializer_list<const ParamDisplay*> shown) {
  float top = 0;
  for (const ParamDisplay* p : shown)
    if (p) top = std::max(top, p->stretch_max_shown);
  return top > 0 ? top : 2.0f;
}

}  // namespace hcut::view
