// Small ImGui pieces shared by the sidebar and the picture's overlays: colour swatches, method
// titles, stretch text. Inline (header only); GL thread.
#pragma once

#include <cmath>
#include <cstdio>

#include <glm/glm.hpp>
#include <imgui.h>

#include "pipeline/pipeline.h"
#include "viewer/panel_layout.h"
#include "viewer/scene_data.h"

namespace hcut::view {

inline ImU32 to_imcolor(const glm::vec3& c, float a = 1.0f) { return ImGui::GetColorU32(ImVec4(c.r, c.g, c.b, a)); }

inline void swatch(const glm::vec3& c) {
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float h = ImGui::GetTextLineHeight();
  ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(p.x, p.y + 0.35f * h), ImVec2(p.x + 1.6f * h, p.y + 0.75f * h),
                                            to_imcolor(c));
  ImGui::Dummy(ImVec2(1.6f * h, h));
  ImGui::SameLine();
}

inline const char* method_title(CutMethod m) {
  switch (m) {
    case CutMethod::Gu2002: return "original (Gu et al. 2002)";
    case CutMethod::Crossing: return "paths crossing (new)";
    case CutMethod::TreeCotree: return "tree-cotree (Eppstein 2003)";
    case CutMethod::GreedyBasis: return "greedy loops at v_s (Erickson & Whittlesey 2005)";
  }
  return "?";
}

// Into a caller's buffer: the overlays run every frame and must not allocate.
inline const char* stretch_text(const ParamDisplay* p, char (&buf)[128]) {
  if (!p) return "n/a";
  if (p->flipped > 0 || !std::isfinite(p->l2))
    std::snprintf(buf, sizeof buf, "inf (%d flipped)", p->flipped);
  else
    std::snprintf(buf, sizeof buf, "L2 %.3f Linf %.3g", p->l2, p->linf);
  return buf;
}

// The overlays' text shrinks with the panel's in small windows.
inline float overlay_font_scale() {
  const ImVec2 d = ImGui::GetIO().DisplaySize;
  return panel_layout(d.x, d.y).font_scale;
}

inline constexpr ImGuiWindowFlags kOverlayFlags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoSavedSettings |
                                                  ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav |
                                                  ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoBringToFrontOnFocus;

}  // namespace hcut::view
