// Where the control panel goes for a window of a given size (ImGui logical pixels): its width follows
// the window's, between a minimum that fits the controls and a maximum, and its height is at most the
// window's. The per-view info boxes start to the right of the panel. GL-free.
#pragma once

namespace hcut::view {

struct Rect {
  float x = 0, y = 0, w = 0, h = 0;
  float right() const { return x + w; }
  bool overlaps(const Rect& o) const { return x < o.x + o.w && o.x < x + w && y < o.y + o.h && o.y < y + h; }
};

struct PanelLayout {
  Rect panel;            // position and size limit (the height shrinks to the content)
  float font_scale = 1;  // smaller fonts in small windows
};

PanelLayout panel_layout(float display_w, float display_h);

// Left edge of an info box of width box_w that is centred under a view at view_centre_x, moved to
// the right of the panel when they would overlap (and kept inside the display when it can be).
float info_box_left(float view_centre_x, float box_w, float panel_right, float display_w);

// The per-view info boxes (sizes w, h; x, y are set here), bottom-aligned: each centred under its
// view (view_centre_x), right of the panel; when two would overlap, they are stacked at the right
// edge instead (the second view's box at the bottom).
void place_info_boxes(Rect* boxes, const float* view_centre_x, int n, float panel_right, float display_w,
                      float display_h);

}  // namespace hcut::view
