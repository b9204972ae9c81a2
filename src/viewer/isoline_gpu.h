// The exact isolines on the GPU (uploaded when they change, never per frame) and their draw calls:
// opaque lines over the surface, each pixel in kExactIsolineColour: one pixel wide GL_LINES (the
// thin-lines program, the cheapest lines on software OpenGL) for widths below 2 px, else
// hard-edged lines of the isoline width. In the 3D views from their positions; in the UV view of
// slot 0 or 1 mapped through that slot's map (isoline_uv_segments), mapped again when the isolines
// or the map change. GL thread only.
#pragma once

#include <array>
#include <memory>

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
  // The UV view of `slot` showing `param` (its corner_uv): maps and uploads the isolines first when
  // they or the map are not the ones this slot holds.
  void draw_uv(Renderer& renderer, const ViewTransform& t, const Viewport& vp, float width_px, int slot,
               const ParamDisplay& param);

 private:
  struct UvLines {
    GpuLines lines;
    const IsolineDisplay* isolines = nullptr;  // what they were mapped from
    const ParamDisplay* param = nullptr;
  };
  void draw_lines(Renderer& renderer, const ViewTransform& t, const Viewport& vp, float width_px,
                  const GpuLines& lines) const;
  GpuLines lines_;
  std::shared_ptr<const IsolineDisplay> shown_;
  std::array<UvLines, 2> uv_;
};

}  // namespace hcut::view
