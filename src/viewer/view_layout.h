// Where the sidebar, the views, their captions and the colour bar go in a window (ImGui logical
// pixels, y down). The sidebar owns its width and the views start right of it; each view has a
// caption strip beneath it for its numbers and legend, so neither ever covers the model; a colour
// bar shared by every view keeps its own strip on the right. GL-free.
#pragma once

#include <array>

#include "viewer/panel_layout.h"
#include "viewer/ui_state.h"

namespace hcut::view {

struct ViewCell {
  Rect area;      // where the view draws
  Rect caption;   // beneath it: the view's numbers and legend
  int slot = -1;  // method slot shown (-1: the geodesic field only)
  bool uv = false;
};

struct ScreenLayout {
  Rect sidebar;     // w = 0 when there is none
  Rect colour_bar;  // w = 0 when there is none
  std::array<ViewCell, 4> views{};
  int count = 0;
};

struct ScreenRequest {
  float width = 0, height = 0;  // the window
  float sidebar_w = 0;          // 0: no sidebar
  Layout layout = Layout::Single;
  int single_method = -1;  // the slot of Single and UV (-1: the field; UV then shows slot 1)
  float caption_h = 0;     // room beneath each view
  float colour_bar_w = 0;  // 0: no colour bar
};

ScreenLayout screen_layout(const ScreenRequest& request);

// The whole pixels a rectangle covers at `scale` framebuffer pixels per logical pixel (edges rounded,
// so neighbours share no pixel and leave none out): x, y (down), width, height.
std::array<int, 4> pixel_rect(const Rect& r, float scale);

// The views' grid for a layout: columns and rows.
constexpr std::array<int, 2> grid_shape(Layout l) {
  return l == Layout::Single || l == Layout::UV ? std::array<int, 2>{1, 1}
         : l == Layout::Grid                    ? std::array<int, 2>{2, 2}
                                                : std::array<int, 2>{2, 1};
}

}  // namespace hcut::view
