// How the surface is coloured and decorated (what the panel edits and the renderer reads). GL-free.
#pragma once

namespace hcut::view {

enum class ColorMode { Plain = 0, Distance = 1, Checkerboard = 2, Stretch = 3 };

// Isolines are drawn on the plain and distance colourings only (on a checkerboard or a stretch map
// they would hide what the map shows).
constexpr bool isolines_drawn_with(ColorMode m) { return m == ColorMode::Plain || m == ColorMode::Distance; }

struct SurfaceStyle {
  ColorMode color = ColorMode::Distance;
  bool isolines = true;
  float iso_spacing = 0.1f;  // model units
  float iso_width = 1.5f;    // pixels
  bool wireframe = false;
  float wire_width = 1.0f;
  float checker_count = 16.0f;
  float max_distance = 1.0f;
  float stretch_max = 2.0f;
  bool uv_layout = false;  // draw at the UV coordinates (2D view), unlit
  int cull = 0;            // a closed surface in 3D: 1 cull GL_BACK, -1 GL_FRONT (faces wind inward), 0 none
  bool operator==(const SurfaceStyle&) const = default;
};

}  // namespace hcut::view
