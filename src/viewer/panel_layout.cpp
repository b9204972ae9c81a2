#include "viewer/panel_layout.h"

#include <algorithm>

namespace hcut::view {
namespace {
constexpr float kMargin = 8.0f;
}  // namespace

PanelLayout panel_layout(float display_w, float display_h) {
  PanelLayout l;
  // Fonts (and so every control) shrink in windows smaller than 1100x700, down to 80%.
  l.font_scale = std::clamp(std::min(display_w / 1100.0f, display_h / 700.0f), 0.8f, 1.0f);
  const float min_w = 300.0f * l.font_scale, max_w = 460.0f;
  l.panel.w = std::clamp(0.26f * display_w, min_w, std::max(min_w, max_w));
  l.panel.x = kMargin;
  l.panel.y = kMargin;
  l.panel.h = std::max(display_h - 2.0f * kMargin, 50.0f);
  return l;
}

float info_box_left(float view_centre_x, float box_w, float panel_right, float display_w) {
  float left = view_centre_x - 0.5f * box_w;
  if (panel_right > 0) left = std::max(left, panel_right + kMargin);
  // Inside the display unless the box is wider than what is left of it.
  left = std::min(left, display_w - kMargin - box_w);
  if (panel_right > 0) left = std::max(left, std::min(panel_right + kMargin, display_w - box_w));
  return std::max(left, 0.0f);
}

void place_info_boxes(Rect* boxes, const float* view_centre_x, int n, float panel_right, float display_w,
                      float display_h) {
  for (int i = 0; i < n; ++i) {
    boxes[i].x = info_box_left(view_centre_x[i], boxes[i].w, panel_right, display_w);
    boxes[i].y = display_h - kMargin - boxes[i].h;
  }
  if (n == 2 && boxes[0].overlaps(boxes[1])) {
    boxes[1].x = std::max(display_w - kMargin - boxes[1].w, 0.0f);
    boxes[0].x = std::max(display_w - kMargin - boxes[0].w, 0.0f);
    boxes[0].y = boxes[1].y - kMargin - boxes[0].h;
  }
}

}  // namespace hcut::view
