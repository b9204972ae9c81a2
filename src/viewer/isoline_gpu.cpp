// IsolineGpu (see isoline_gpu.h).
#include "viewer/isoline_gpu.h"

namespace hcut::view {

void IsolineGpu::sync(const std::shared_ptr<const IsolineDisplay>& isolines) {
  if (isolines == shown_) return;
  shown_ = isolines;
  if (shown_)
    lines_.set(shown_->segments);
  else
    lines_.clear();
}

void IsolineGpu::draw(Renderer& renderer, const ViewTransform& t, const Viewport& vp, float width_px) const {
  if (empty()) return;
  if (width_px * renderer.scale() < 2.0f) {
    renderer.draw_thin_lines(t, vp, lines_, kExactIsolineColour);
    return;
  }
  Renderer::LineStyle ls;
  ls.color = kExactIsolineColour;
  ls.width_px = width_px;
  ls.hard_edge = true;  // no blended rim: every pixel of the line in its colour
  renderer.draw_lines(t, vp, lines_, ls);
}

}  // namespace hcut::view
