// The exact isolines on the GPU (uploaded when they change, never per frame) and their draw call:
// opaque lines over the surface, each pixel in kExactIsolineColour: one pixel wide GL_LINES (the
// thin-lines program, the cheapest lines on software OpenGL) for widths below 2 px, else
// hard-edged lines of the isoline width. GL thread only.
#pragma once

#include "viewer/gpu_buffers.h"
#include "viewer/isoline_set.h"
#include "viewer/renderer.h"

namespace hcut::view {

class IsolineGpu {
 public:
  // Uploads `isolines` unless they are the ones on the GPU already; null clears.
  void sync(const std::shared_ptr<const IsolineDisplay>& isolines);
  bool empty() const { return lines_.count() < 2; }
  void draw(Renderer& renderer, const ViewTransform& t, const Viewport& vp, float width_px) const;

 private:
  GpuLines lines_;
  std::shared_ptr<const IsolineDisplay> shown_;
};

}  // namespace hcut::view
