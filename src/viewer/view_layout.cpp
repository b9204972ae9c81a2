#include "viewer/view_layout.h"

#include <algorithm>
#include <cmath>

namespace hcut::view {
namespace {
constexpr float kGap = 2.0f;  // between views, so that two backgrounds do not read as one view
}  // namespace

ScreenLayout screen_layout(const ScreenRequest& r) {
  ScreenLayout out;
  const float side = std::clamp(r.sidebar_w, 0.0f, 0.5f * r.width);
  if (side > 0) out.sidebar = {0, 0, side, r.height};
  float right = r.width;
  if (r.colour_bar_w > 0) {
    const float bar = std::min(r.colour_bar_w, 0.25f * (r.width - side));
    out.colour_bar = {r.width - bar, 0, bar, r.height};
    right -= bar;
  }
  const float x0 = side > 0 ? side + kGap : 0.0f;
  const auto [cols, rows] = grid_shape(r.layout);
  const float cell_w = std::max((right - x0 - kGap * (cols - 1)) / cols, 1.0f);
  const float cell_h = std::max((r.height - kGap * (rows - 1)) / rows, 1.0f);
  const float caption = std::min(r.caption_h, cell_h / 3.0f);
  for (int row = 0; row < rows; ++row)
    for (int col = 0; col < cols; ++col) {
      ViewCell& v = out.views[out.count++];
      const float x = x0 + col * (cell_w + kGap), y = row * (cell_h + kGap);
      v.area = {x, y, cell_w, cell_h - caption};
      v.caption = {x, y + cell_h - caption, cell_w, caption};
      switch (r.layout) {
        case Layout::Single: v.slot = r.single_method; break;
        case Layout::UV:
          v.slot = r.single_method < 0 ? 1 : r.single_method;
          v.uv = true;
          break;
        case Layout::SideBySide: v.slot = col; break;
        case Layout::UVPair:
          v.slot = col;
          v.uv = true;
          break;
        case Layout::Grid:  // a column per method: its surface above, its UV map below
          v.slot = col;
          v.uv = row == 1;
          break;
      }
    }
  return out;
}

std::array<int, 4> pixel_rect(const Rect& r, float s) {
  const int x0 = static_cast<int>(std::lround(r.x * s)), x1 = static_cast<int>(std::lround(r.right() * s));
  const int y0 = static_cast<int>(std::lround(r.y * s)), y1 = static_cast<int>(std::lround((r.y + r.h) * s));
  return {x0, y0, std::max(x1 - x0, 1), std::max(y1 - y0, 1)};
}

}  // namespace hcut::view
