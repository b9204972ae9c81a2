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
  // The UV copies are mapped again at their next draw (and an old map's address is never
  // compared with a new one's: new isolines come with every new field).
  for (UvLines& u : uv_) {
    u.lines.clear();
    u.isolines = nullptr;
    u.param = nullptr;
  }
}

void IsolineGpu::draw(Renderer& renderer, const ViewTransform& t, const Viewport& vp, float width_px) const {
  draw_lines(renderer, t, vp, width_px, lines_);
}

void IsolineGpu::draw_uv(Renderer& renderer, const ViewTransform& t, const Viewport& vp, float width_px, int slot,
                         const ParamDisplay& param) {
  if (!shown_ || slot < 0 || slot >= int(uv_.size())) return;
  UvLines& u = uv_[slot];
  if (u.isolines != shown_.get() || u.param != &param) {
    u.lines.set(isoline_uv_segments(*shown_, param.corner_uv));
    u.isolines = shown_.get();
    u.param = &param;
  }
  draw_lines(renderer, t, vp, width_px, u.lines);
}

void IsolineGpu::draw_lines(Renderer& renderer, const ViewTransform& t, const Viewport& vp, float width_px,
                            const GpuLines& lines) const {
  if (lines.count() < 2) return;
  if (width_px * renderer.scale() < 2.0f) {
    renderer.draw_thin_lines(t, vp, lines, kExactIsolineColour);
    return;
  }
  Renderer::LineStyle ls;
  ls.color = kExactIsolineColour;
  ls.width_px = width_px;
  ls.hard_edge = true;  // no blended rim: every pixel of the line in its colour
  renderer.draw_lines(t, vp, lines, ls);
}

}  // namespace hcut::view
