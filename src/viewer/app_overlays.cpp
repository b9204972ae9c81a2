// What belongs to the picture (screenshots keep it without the panels): each view's caption beneath
// it (its numbers and a legend of exactly what the view draws) and the colour bars in their own strip.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "viewer/app.h"
#include "viewer/colormap.h"
#include "viewer/palette.h"
#include "viewer/ui_widgets.h"

namespace hcut::view {
namespace {
// A legend entry: swatch and text, on this line when it fits, else on the next.
void legend_item(const glm::vec3& colour, const char* text) {
  const float w =
      1.6f * ImGui::GetTextLineHeight() + ImGui::CalcTextSize(text).x + 2.0f * ImGui::GetStyle().ItemSpacing.x;
  const float right = ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + w;
  if (right <= ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x) ImGui::SameLine();
  swatch(colour);
  ImGui::TextUnformatted(text);
}
}  // namespace

// The isolines' legend entry of a view that draws them (3D or UV: the same isolines): exact (solved
// on the windows), or the shader's linear interpolation of the vertex distances while the exact
// ones compute (the worker is busy: they come after its job) or on an approximate field.
void App::isoline_legend(const SurfaceStyle& style) const {
  if (!style.isolines || !scene_->field) return;
  char text[96];
  const char* kind = exact_isolines()                                ? "exact"
                     : !scene_->field->approximate && worker_.busy() ? "linear; exact ones computing"
                                                                     : "linear";
  std::snprintf(text, sizeof text, "isolines every %.3g (%s)", ui_.style.iso_spacing, kind);
  legend_item(glm::vec3(0.45f, 0.45f, 0.50f), text);  // the lines are near-black: a grey swatch reads
}

void App::overlays() {
  if (!scene_ || !scene_->model) return;
  for (int i = 0; i < layout_.count; ++i) overlay_caption(layout_.views[i], i);
  overlay_colour_bars();
}

void App::overlay_caption(const ViewCell& v, int index) {
  if (v.caption.h < 1.0f) return;
  char name[32];
  std::snprintf(name, sizeof name, "##caption%d", index);
  ImGui::SetNextWindowPos(ImVec2(v.caption.x, v.caption.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(v.caption.w, v.caption.h), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(1.0f);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(6, 3));
  ImGui::PushStyleVar(ImGuiStyleVar_ItemSpacing, ImVec2(6, 1));
  ImGui::Begin(name, nullptr, kOverlayFlags | ImGuiWindowFlags_NoScrollbar);
  ImGui::SetWindowFontScale(overlay_font_scale());
  const bool cb = ui_.colour_blind_palette;
  const MethodDisplay* md = v.slot >= 0 ? scene_->method(ui_.slot_method[v.slot]) : nullptr;
  // Everything in the picture comes from the approximate geodesic when the field does.
  const char* approximate = scene_->field && scene_->field->approximate ? " (approximate)" : "";
  char title[128];
  if (v.slot >= 0) {
    swatch(palette::cut_colour(ui_.slot_method[v.slot], cb));
    std::snprintf(title, sizeof title, "%s: %s%s", method_title(ui_.slot_method[v.slot]),
                  v.uv ? (ui_.param_circle ? "UV map, circle" : "UV map, square") : "surface", approximate);
  } else {
    std::snprintf(title, sizeof title, "geodesic field%s", approximate);
  }
  ImGui::TextUnformatted(title);
  audit_.captions.push_back(title);
  if (md) {
    ImGui::Text("cut length %.4g (%.4g before shortening), %d edges", md->length, md->length_before, md->cut_edges);
    char sq[128], ci[128];
    ImGui::Text("square %s; circle %s", stretch_text(md->param(false), sq), stretch_text(md->param(true), ci));
    ImGui::Text("time %.3f s (cut %.3f, shorten %.3f, param %.3f)", md->time_s, md->times.cut, md->times.shorten,
                md->times.param);
  } else if (v.slot >= 0) {
    ImGui::TextDisabled(worker_.busy() ? "computing..." : "no cut computed");
  }
  if (scene_->field && !md)
    ImGui::Text("v_s = %d, max distance %.4g, geodesic %.1f ms", scene_->field->source, scene_->field->max_distance,
                1000.0 * scene_->field->time_s);
  // The legend: what this view draws, nothing else.
  const SurfaceStyle style = view_style(v);
  ImGui::TextDisabled("shows:");
  if (v.uv) {
    if (md && md->param(ui_.param_circle)) {
      char text[96];
      std::snprintf(text, sizeof text, "boundary: %d cut segments, as on the surface", md->segment_count);
      legend_item(palette::segment_colour(0, cb), text);
      isoline_legend(style);
    }
  } else {
    const ControlAvailability avail = control_availability(ui_, scene_facts());
    if (v.slot >= 0 && md && shown_value(ui_.show_cut[v.slot], avail.cut[v.slot])) {
      char text[96];
      if (ui_.cut_by_segment || ui_.layout == Layout::Grid)
        std::snprintf(text, sizeof text, "cut (thick): %d segments, each its colour", md->segment_count);
      else
        std::snprintf(text, sizeof text, "cut (thick, %s)", palette::cut_colour_name(ui_.slot_method[v.slot], cb));
      legend_item(ui_.cut_by_segment || ui_.layout == Layout::Grid ? palette::segment_colour(0, cb)
                                                                   : palette::cut_colour(ui_.slot_method[v.slot], cb),
                  text);
    }
    static const char* kClassText[4] = {"green (thin)", "blue (thin)", "E~ (thin)", "E^ (thin)"};
    const bool cut_drawn = v.slot >= 0 && md && shown_value(ui_.show_cut[v.slot], avail.cut[v.slot]);
    for (int k = 0; k < 4; ++k) {
      if (!ui_.show_class[k] || !avail.classes.enabled || gpu_->class_lines(k).count() == 0) continue;
      const glm::vec3 c = (k == kYellow && cut_drawn && !cb) ? palette::kPaleYellow : palette::class_colour(k, cb);
      legend_item(c, kClassText[k]);
    }
    isoline_legend(style);
    if (ui_.show_marker && scene_->field && model_load_.show_current_source()) legend_item(glm::vec3(1.0f), "v_s");
    if (ui_.show_candidates && scene_->source_search) legend_item(palette::kCandidate, "suggested v_s candidates");
  }
  if (selected_edge_) {
    char text[96];
    std::snprintf(text, sizeof text, "selected cut edge %d-%d%s", (*selected_edge_)[0], (*selected_edge_)[1],
                  v.uv ? ": its two copies" : "");
    legend_item(glm::vec3(1.0f), text);
  }
  static const char* kFill[4] = {"plain surface", "distance colours", "checkerboard of the UVs", "stretch colours"};
  ImGui::SameLine();
  ImGui::TextDisabled("%s%s", kFill[static_cast<int>(style.color)], style.wireframe ? ", wireframe" : "");
  audit_.info_boxes.push_back(v.caption);
  ImGui::End();
  ImGui::PopStyleVar(2);
}

void App::overlay_colour_bars() {
  const Rect& strip = layout_.colour_bar;
  if (strip.w < 1.0f) return;
  const bool distance = distance_bar_shown(layout_);
  const bool stretch = stretch_bar_shown(layout_);
  ImGui::SetNextWindowPos(ImVec2(strip.x, strip.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(strip.w, strip.h), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(1.0f);
  ImGui::Begin("##colourbars", nullptr, kOverlayFlags | ImGuiWindowFlags_NoScrollbar);
  ImGui::SetWindowFontScale(overlay_font_scale());
  const int bars = (distance ? 1 : 0) + (stretch ? 1 : 0);
  const float bar_h =
      std::min(260.0f, 0.6f * strip.h / std::max(bars, 1) - 3.0f * ImGui::GetTextLineHeightWithSpacing());
  auto bar = [&](bool is_distance) {
    const float lo = is_distance ? 0.0f : 1.0f;
    const float hi = is_distance ? static_cast<float>(scene_->field->max_distance) : shared_stretch_top();
    ImGui::TextUnformatted(is_distance ? "geodesic\ndistance" : "stretch L2(T)\nall views");
    const float w = 16.0f;
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const int steps = 32;
    for (int i = 0; i < steps; ++i) {
      const float t1 = 1.0f - float(i) / steps, t0 = 1.0f - float(i + 1) / steps;  // top = high values
      const glm::vec3 c1 = is_distance ? distance_colormap(t1) : stretch_colormap(t1);
      const glm::vec3 c0 = is_distance ? distance_colormap(t0) : stretch_colormap(t0);
      const float y0 = p0.y + bar_h * i / steps, y1 = p0.y + bar_h * (i + 1) / steps;
      dl->AddRectFilledMultiColor(ImVec2(p0.x, y0), ImVec2(p0.x + w, y1), to_imcolor(c1), to_imcolor(c1),
                                  to_imcolor(c0), to_imcolor(c0));
    }
    for (int i = 0; i < 5; ++i) {
      const float t = i / 4.0f, y = p0.y + bar_h * (1.0f - t);
      dl->AddLine(ImVec2(p0.x + w, y), ImVec2(p0.x + w + 4, y), IM_COL32(230, 230, 230, 255));
      char label[32];
      std::snprintf(label, sizeof label, "%.3g%s", lo + t * (hi - lo), (!is_distance && i == 4) ? "+" : "");
      dl->AddText(ImVec2(p0.x + w + 6, y - 0.5f * ImGui::GetTextLineHeight()), IM_COL32(230, 230, 230, 255), label);
    }
    ImGui::Dummy(ImVec2(w + 60.0f, bar_h + 0.5f * ImGui::GetTextLineHeight()));
  };
  if (distance) bar(true);
  if (stretch) bar(false);
  ImGui::End();
}

}  // namespace hcut::view
