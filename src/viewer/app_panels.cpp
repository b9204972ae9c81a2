// The ImGui side of App: the control panel, help, error popup, and the overlays that belong to the
// picture (legend, colour bar, per-view numbers), which screenshots keep even without the panels.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <spawn.h>
#include <sys/wait.h>

#include "viewer/gl.h"  // before GLFW: GL prototypes, GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>
#include <imgui_stdlib.h>

#include "mesh/errors.h"
#include "pipeline/cut_obj.h"
#include "viewer/app.h"
#include "viewer/colormap.h"
#include "viewer/help_content.h"
#include "viewer/output_path.h"
#include "viewer/palette.h"
#include "viewer/text_fit.h"
#include "viewer/ui_widgets.h"

namespace hcut::view {
namespace {

constexpr CutMethod kAllMethods[4] = {CutMethod::Gu2002, CutMethod::Crossing, CutMethod::TreeCotree,
                                      CutMethod::GreedyBasis};
const char* const kMethodItems[4] = {"original (gu2002)", "paths crossing", "tree-cotree", "greedy basis"};
const char* const kMethodShort[4] = {"original", "crossing", "tree-cotree", "greedy"};

// The desktop's file manager on `folder` (xdg-open, detached: the shell backgrounds it and exits).
// False when there is no xdg-open to ask.
bool open_folder(const std::string& folder) {
  const char* argv[] = {
      "sh", "-c",           "command -v xdg-open >/dev/null || exit 1; xdg-open \"$1\" >/dev/null 2>&1 &",
      "sh", folder.c_str(), nullptr};
  pid_t pid = 0;
  if (posix_spawnp(&pid, "sh", nullptr, nullptr, const_cast<char* const*>(argv), environ) != 0) return false;
  int status = 0;
  return waitpid(pid, &status, 0) == pid && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace

void App::build_ui(bool with_panels, float scale) {
  (void)scale;
  ImGui::GetIO().FontGlobalScale = 1.0f;
  audit_.clipped.clear();
  audit_.info_boxes.clear();
  audit_.captions.clear();
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  sidebar_drawn_ = with_panels && ui_.show_panel;
  layout_ = screen(display.x, display.y, with_panels);
  // The view changed shape while the camera still holds Fit's framing: frame it again (interactive).
  const double aspect = first_3d_aspect(layout_);
  if (!offscreen_frame_ && !options_.headless() && !camera_touched_ && aspect > 0 && fit_aspect_ > 0 &&
      std::abs(aspect / fit_aspect_ - 1.0) > 0.01 && scene_ && scene_->model) {
    const ModelData& m = *scene_->model;
    cameras_.fit(m.lo, m.hi, m.vertex_position, aspect, 0.8);
    fit_aspect_ = aspect;
  }
  overlays();
  if (with_panels) {
    if (ui_.show_panel) {
      if (ui_.sidebar_collapsed)
        sidebar_strip();
      else
        panel_controls();
    }
    if (ui_.show_help) panel_help();
    if (ui_.show_geometry_image) geometry_image_window(false);
    if (auto chosen = browser_.draw(&ui_.show_browser)) request_open(*chosen);
  }
  if (options_.geometry_image > 0 && options_.headless()) geometry_image_window(true);
  if (!offscreen_frame_) {
    notice_overlay();
    hover_tooltip();
  }
  error_popup();
}

void App::hover_tooltip() {
  if (!hover_probe_ || hover_probe_->vertex < 0) return;
  const SurfaceProbe& p = *hover_probe_;
  ImGui::BeginTooltip();
  ImGui::Text("vertex %d", p.vertex);
  if (p.distance >= 0)
    ImGui::Text("geodesic distance %.6g", p.distance);
  else if (scene_ && scene_->field)
    ImGui::TextUnformatted("not reached from v_s");
  ImGui::Text("edge %d-%d", p.edge[0], p.edge[1]);
  if (!p.edge_class.empty()) ImGui::Text("class: %s", p.edge_class.c_str());
  if (p.windows >= 0) ImGui::Text("windows on the edge: %d", p.windows);
  for (int s = 0; s < 2; ++s)
    if (p.in_cut[s]) ImGui::Text("in the %s cut", cut_method_name(ui_.slot_method[s]));
  ImGui::EndTooltip();
}

// The collapsed sidebar: a strip with the button that expands it.
void App::sidebar_strip() {
  const Rect& r = layout_.sidebar;
  ImGui::SetNextWindowPos(ImVec2(r.x, r.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(r.w, r.h), ImGuiCond_Always);
  ImGui::Begin("##strip", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoMove);
  audit_.panel = {r.x, r.y, r.w, r.h};
  if (ImGui::Button(">", ImVec2(-1, 0))) ui_.sidebar_collapsed = false;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("expand the sidebar (Tab)");
  ImGui::End();
}

namespace {
// A checkbox that is drawn disabled, showing the value that is drawn, when it has no effect; the
// reason is its tooltip.
bool checkbox_if(const char* label, bool* value, const Availability& a) {
  if (a.enabled) return ImGui::Checkbox(label, value);
  bool shown = false;
  ImGui::BeginDisabled();
  ImGui::Checkbox(label, &shown);
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("%s", a.why_not.c_str());
  return false;
}

// One line of text, cut in the middle with "..." to the room left on the line; the whole text is
// the tooltip when it was cut.
void text_fitted(const std::string& text, bool disabled = false) {
  const float room = ImGui::GetContentRegionAvail().x;
  const std::string shown =
      elide_middle(text, room, [](std::string_view t) { return ImGui::CalcTextSize(t.data(), t.data() + t.size()).x; });
  if (disabled)
    ImGui::TextDisabled("%s", shown.c_str());
  else
    ImGui::TextUnformatted(shown.c_str());
  if (shown != text && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text.c_str());
}

// Widths of the next control, for flow().
float button_w(const char* label) { return ImGui::CalcTextSize(label).x + 2.0f * ImGui::GetStyle().FramePadding.x; }
float checkbox_w(const char* label) {
  return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize(label).x;
}

// An item width that fills the line but leaves room for the label on the right.
float fill_leaving(const char* label) {
  return -(ImGui::CalcTextSize(label).x + ImGui::GetStyle().ItemInnerSpacing.x + 1.0f);
}

// SameLine() when the next control (next_w wide) still fits on this line, else a new line.
void flow(float next_w) {
  const float right = ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + next_w;
  if (right <= ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x) ImGui::SameLine();
}

ImGuiTreeNodeFlags section_flags(bool open_by_default) { return open_by_default ? ImGuiTreeNodeFlags_DefaultOpen : 0; }
}  // namespace

void App::audit_fit(const char* what) {
  const float right_edge = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  if (ImGui::GetItemRectMax().x > right_edge + 1.0f) audit_.clipped.emplace_back(what);
}

SceneFacts App::scene_facts() const {
  SceneFacts f;
  if (!scene_ || model_load_.loading()) return f;
  f.field = scene_->field != nullptr;
  f.classes = scene_->classes != nullptr;
  for (int m = 0; m < 2; ++m) {
    const MethodDisplay* md = scene_->method(ui_.slot_method[m]);
    f.cut[m] = md && !md->cut_segments.empty();
    f.param[m] = md && md->param(ui_.param_circle);
  }
  return f;
}

void App::panel_controls() {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const PanelLayout layout = panel_layout(display.x, display.y);
  // The sidebar owns the left of the window, full height; the user resizes it at its right edge
  // (the views follow), and collapses it to a strip.
  const Rect& side = layout_.sidebar;
  ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
  ImGui::SetNextWindowSizeConstraints(ImVec2(std::min(200.0f, 0.3f * display.x), display.y),
                                      ImVec2(0.45f * display.x, display.y));
  if (!sidebar_sized_ || offscreen_frame_) ImGui::SetNextWindowSize(ImVec2(side.w, side.h), ImGuiCond_Always);
  sidebar_sized_ = true;
  ImGui::SetNextWindowBgAlpha(1.0f);
  // The frame rate goes in the title (measured in the window only: a screenshot has none).
  char title[64];
  audit_.fps_shown = !offscreen_frame_;
  if (audit_.fps_shown)
    std::snprintf(title, sizeof title, "hcut-view   %.1f fps###panel", fps_);
  else
    std::snprintf(title, sizeof title, "hcut-view###panel");
  const bool visible = ImGui::Begin(title, nullptr,
                                    ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
                                        ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus);
  audit_.panel = {ImGui::GetWindowPos().x, ImGui::GetWindowPos().y, ImGui::GetWindowWidth(), ImGui::GetWindowHeight()};
  if (!offscreen_frame_) ui_.sidebar_width = ImGui::GetWindowWidth();  // the user's resize, for the next layout
  if (!visible) {
    ImGui::End();
    return;
  }
  ImGui::SetWindowFontScale(layout.font_scale);
  ImGui::PushTextWrapPos(0.0f);  // wrapped text breaks at the panel's edge
  const ControlAvailability avail = control_availability(ui_, scene_facts());
  auto section = [&](const char* name, bool open_by_default) {
    if (audit_.all_open) ImGui::SetNextItemOpen(true, ImGuiCond_Always);
    return ImGui::CollapsingHeader(name, section_flags(open_by_default));
  };
  const float em = ImGui::GetFontSize();

  if (section("Model", true)) {
    // The same rows while a model loads (the old model's numbers greyed under "loading ...").
    const ModelData* m = scene_ ? scene_->model.get() : nullptr;
    const bool loading = model_load_.loading();
    text_fitted(loading ? "loading " + job_path_ + " ..." : m ? m->path : std::string("no model"), loading || !m);
    if (m) {
      char counts[160];
      std::snprintf(counts, sizeof counts, "%d vertices, %d edges, %d faces; genus %d", m->n_vertices, m->n_edges,
                    m->n_faces, m->genus);
      std::string line = counts;
      if (m->boundary_loops > 0) line += ", " + std::to_string(m->boundary_loops) + " boundary loops";
      if (m->components > 1) line += ", " + std::to_string(m->components) + " components";
      if (loading) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
      ImGui::TextWrapped("%s", line.c_str());
      if (loading) ImGui::PopStyleColor();
      audit_.model_line = line;
      for (const auto& w : m->warnings) ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "warning: %s", w.c_str());
    } else {
      ImGui::TextDisabled(" ");
    }
    if (ImGui::Button("Open...")) ui_.show_browser = true;
    audit_fit("Open...");
    flow(ImGui::GetFrameHeight());
    if (ImGui::BeginCombo("##recent", "recent", ImGuiComboFlags_NoPreview)) {
      for (const auto& p : recent_.list())
        if (ImGui::Selectable(p.c_str())) request_open(p);
      if (recent_.list().empty()) ImGui::TextDisabled("none yet");
      ImGui::EndCombo();
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("recently opened files");
    flow(ImGui::CalcTextSize("or drop a file").x);
    ImGui::TextDisabled("or drop a file");
    audit_fit("or drop a file");
  }

  if (section("Source v_s", true)) {
    ImGui::SetNextItemWidth(7.5f * em);
    const bool enter = ImGui::InputInt("##vertex", &ui_.source_edit, 1, 100, ImGuiInputTextFlags_EnterReturnsTrue);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("v_s: a vertex index of the file (0-based); Enter or Compute");
    ImGui::SameLine();
    if ((ImGui::Button("Compute") || enter) && scene_ && scene_->model) {
      if (ui_.source_edit < 0 || ui_.source_edit >= scene_->model->n_vertices) {
        error_message_ = scene_->model->path + ": vertex " + std::to_string(ui_.source_edit) + " out of range (" +
                         std::to_string(scene_->model->n_vertices) + " vertices)";
        error_pending_ = true;
        error_from_job_ = false;
      } else {
        request_source(ui_.source_edit);
      }
    }
    audit_fit("Compute");
    flow(ImGui::CalcTextSize("or click the surface").x);
    ImGui::TextDisabled("or click the surface");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("a click (no drag) on the surface picks its nearest vertex as v_s");
    audit_fit("or click the surface");
    ImGui::Checkbox("cuts + maps", &ui_.auto_cuts);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("compute cuts + parameterizations after the field");
    audit_fit("cuts + maps");
    bool fast = ui_.approximate > 0;
    flow(checkbox_w("fast (approximate)"));
    if (ImGui::Checkbox("fast (approximate)", &fast)) {
      ui_.approximate = fast ? UiState::kFastApproximate : 0;
      if (scene_ && scene_->field) request_source(scene_->field->source);
    }
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "field, classes and cuts on Surazhsky et al.'s approximate geodesic (windows merged\n"
          "within %g of the bounding-box diagonal: hcut cut --approximate %g); every number\n"
          "then says \"approximate\"",
          fast ? ui_.approximate : UiState::kFastApproximate, fast ? ui_.approximate : UiState::kFastApproximate);
    audit_fit("fast (approximate)");
    suggest_source_button();
    // Always the same two rows (placeholders while there is nothing to say), so nothing below moves.
    const FieldDisplay* f = scene_ && model_load_.show_current_source() ? scene_->field.get() : nullptr;
    char line[160];
    if (f)
      std::snprintf(line, sizeof line, "v_s = %d%s: max distance %.4g, %zu windows", f->source,
                    f->approximate ? " (approximate)" : "", f->max_distance, f->windows);
    else
      std::snprintf(line, sizeof line, "v_s: none yet");
    text_fitted(line, !f);
    if (f) {
      int n = std::snprintf(line, sizeof line, "geodesic%s %.1f ms", f->approximate ? " (approximate)" : "",
                            1000.0 * f->time_s);
      if (scene_->result) n += std::snprintf(line + n, sizeof line - n, ", pipeline %.2f s", scene_->pipeline_time_s);
      if (last_click_to_isolines_ms_ >= 0)
        n += std::snprintf(line + n, sizeof line - n, ", click to isolines %.0f ms", last_click_to_isolines_ms_);
      if (last_click_to_exact_ms_ >= 0)
        std::snprintf(line + n, sizeof line - n, ", exact %.0f ms", last_click_to_exact_ms_);
    } else {
      std::snprintf(line, sizeof line, "timings: none yet");
    }
    text_fitted(line, !f);
    // The job row: a bar with the step while a job runs, the outcome after.
    const float cancel_w = ImGui::CalcTextSize("Cancel").x + 2.0f * ImGui::GetStyle().FramePadding.x;
    const float bar_w = ImGui::GetContentRegionAvail().x - cancel_w - ImGui::GetStyle().ItemSpacing.x;
    const std::string bar_text =
        elide_middle(job_status_.text(), bar_w - 2.0f * ImGui::GetStyle().FramePadding.x,
                     [](std::string_view t) { return ImGui::CalcTextSize(t.data(), t.data() + t.size()).x; });
    ImGui::ProgressBar(job_status_.running() ? job_status_.fraction() : 0.0f, ImVec2(bar_w, 0), bar_text.c_str());
    if (ImGui::IsItemHovered() && !job_status_.text().empty()) ImGui::SetTooltip("%s", job_status_.text().c_str());
    ImGui::SameLine();
    ImGui::BeginDisabled(!job_status_.can_cancel());
    if (ImGui::Button("Cancel")) {
      worker_.cancel();
      job_status_.cancel_requested();
    }
    ImGui::EndDisabled();
    audit_fit("Cancel");
    source_search_panel();
  }

  if (section("View", true)) {
    int lay = static_cast<int>(ui_.layout);
    const char* layouts[] = {"single 3D view", "3D | 3D (two methods)", "UV map of one method", "UV | UV (two methods)",
                             "2x2: 3D above UV, per method"};
    ImGui::SetNextItemWidth(fill_leaving("layout"));
    if (ImGui::Combo("layout", &lay, layouts, 5)) ui_.layout = static_cast<Layout>(lay);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("keys 1-5");
    audit_fit("layout");
    if (shows_both_slots(ui_.layout)) {
      // Any two methods side by side, one combo per view, both on one row.
      const ImGuiStyle& st = ImGui::GetStyle();
      const float labels =
          ImGui::CalcTextSize("left").x + ImGui::CalcTextSize("right").x + 2.0f * st.ItemInnerSpacing.x;
      const float w = std::max(40.0f, 0.5f * (ImGui::GetContentRegionAvail().x - st.ItemSpacing.x - labels) - 1.0f);
      for (int slot = 0; slot < 2; ++slot) {
        const char* label = slot == 0 ? "left" : "right";
        int m = static_cast<int>(ui_.slot_method[slot]);
        if (slot == 1) ImGui::SameLine();
        ImGui::SetNextItemWidth(w);
        if (ImGui::Combo(label, &m, kMethodItems, 4)) {
          ui_.slot_method[slot] = kAllMethods[m];
          slot_methods_changed();
        }
        audit_fit(label);
      }
    } else {
      const char* methods[] = {"geodesic field only", kMethodItems[0], kMethodItems[1], kMethodItems[2],
                               kMethodItems[3]};
      int m = ui_.single_method < 0 ? 0 : 1 + static_cast<int>(ui_.slot_method[ui_.single_method]);
      ImGui::SetNextItemWidth(fill_leaving("method"));
      if (ImGui::Combo("method", &m, methods, 5)) {
        if (m == 0) {
          ui_.single_method = -1;
        } else {
          // Shown in the slot that holds it, else in the right-hand slot.
          const CutMethod chosen = kAllMethods[m - 1];
          ui_.single_method = ui_.slot_method[0] == chosen ? 0 : 1;
          if (ui_.slot_method[ui_.single_method] != chosen) {
            ui_.slot_method[1] = chosen;
            slot_methods_changed();
          }
        }
      }
      audit_fit("method");
    }
    // The tree of the reference cuts (hcut cut --distances), shown while one of them is in a view;
    // a change recomputes the cuts.
    bool tree_method = false;
    for (CutMethod m : ui_.slot_method)
      tree_method = tree_method || m == CutMethod::TreeCotree || m == CutMethod::GreedyBasis;
    if (tree_method) {
      static const char* trees[] = {"graph distances", "exact field"};
      int tree = ui_.tree_distances;
      ImGui::SetNextItemWidth(fill_leaving("tree"));
      if (ImGui::Combo("tree", &tree, trees, 2) && tree != ui_.tree_distances) {
        ui_.tree_distances = tree;
        if (scene_ && scene_->field) request_source(scene_->field->source);
      }
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "tree-cotree and greedy-basis: their spanning tree from v_s by edge-graph distances\n"
            "or along the exact geodesic field's paths (hcut cut --distances graph|exact)");
      audit_fit("tree");
    }
    int shape = ui_.param_circle ? 1 : 0;
    ImGui::TextUnformatted("UV domain:");
    flow(checkbox_w("square"));
    ImGui::RadioButton("square", &shape, 0);
    flow(checkbox_w("circle"));
    ImGui::RadioButton("circle", &shape, 1);
    audit_fit("circle");
    ui_.param_circle = shape == 1;
    const char* colours[] = {"plain", "geodesic distance", "checkerboard (UV)", "stretch L2 per face"};
    int c = static_cast<int>(ui_.style.color);
    ImGui::SetNextItemWidth(fill_leaving("colour"));
    if (ImGui::Combo("colour", &c, colours, 4)) ui_.style.color = static_cast<ColorMode>(c);
    audit_fit("colour");
    bool uv_shown = false;
    for (int i = 0; i < layout_.count; ++i) uv_shown |= layout_.views[i].uv;
    if (uv_shown) {
      int uc = static_cast<int>(ui_.uv_color);
      ImGui::SetNextItemWidth(fill_leaving("UV colour"));
      if (ImGui::Combo("UV colour", &uc, colours, 4)) ui_.uv_color = static_cast<ColorMode>(uc);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("the UV maps' colouring; stretch uses one scale for both methods");
      audit_fit("UV colour");
    }
    checkbox_if("isolines", &ui_.style.isolines, avail.isolines);
    ImGui::SameLine();
    ImGui::BeginDisabled(!shown_value(ui_.style.isolines, avail.isolines));
    ImGui::SetNextItemWidth(fill_leaving("count"));
    if (ImGui::SliderInt("count", &ui_.iso_count, 2, 200))
      ui_.style.iso_spacing = static_cast<float>(isoline_range() / ui_.iso_count);
    ImGui::SetNextItemWidth(fill_leaving("isoline width"));
    ImGui::SliderFloat("isoline width", &ui_.style.iso_width, 0.5f, 5.0f, "%.1f px");
    ImGui::EndDisabled();
    audit_fit("isoline count and width");
    if (ui_.style.color == ColorMode::Checkerboard || (uv_shown && ui_.uv_color == ColorMode::Checkerboard)) {
      ImGui::SetNextItemWidth(fill_leaving("squares per UV unit"));
      ImGui::SliderFloat("squares per UV unit", &ui_.style.checker_count, 2, 128, "%.0f");
      audit_fit("squares per UV unit");
    }
    ImGui::Checkbox("wireframe", &ui_.style.wireframe);
    flow(checkbox_w("v_s marker"));
    ImGui::Checkbox("v_s marker", &ui_.show_marker);
    flow(checkbox_w("ortho"));
    Camera& cam = cameras_.camera(0);
    bool ortho = cam.state().orthographic;
    if (ImGui::Checkbox("ortho", &ortho)) {
      cameras_.camera(0).set_orthographic(ortho);
      cameras_.camera(1).set_orthographic(ortho);
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("orthographic projection (O)");
    audit_fit("ortho");
    if (ImGui::Button("Fit")) fit_cameras();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("frame the model at 80%% of the view's height (F)");
    flow(button_w("Reset camera"));
    if (ImGui::Button("Reset camera")) {
      cameras_.reset();
      uv_camera_ = {};
    }
    flow(checkbox_w("link"));
    bool linked = cameras_.linked();
    if (ImGui::Checkbox("link", &linked)) cameras_.set_linked(linked);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("the side-by-side views share one camera (L)");
    flow(button_w("Help"));
    if (ImGui::Button("Help")) ui_.show_help = !ui_.show_help;
    flow(button_w("GIM"));
    if (ImGui::Button("GIM")) ui_.show_geometry_image = !ui_.show_geometry_image;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("geometry images: the square maps resampled on an N x N grid");
    flow(button_w("<<"));
    if (ImGui::Button("<<")) ui_.sidebar_collapsed = true;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("collapse the sidebar (Tab); the views take its room");
    audit_fit("Help");
  }

  if (section("Edges and cuts", true)) {
    static const char* names_paper[4] = {"green: windows from both sides", "blue: non-propagation",
                                         "red: E~ (green+blue, pruned)", "yellow: E^ (next to E~)"};
    static const char* names_cb[4] = {"bluish green: windows from both sides", "blue: non-propagation",
                                      "vermillion: E~ (green+blue, pruned)", "yellow: E^ (next to E~)"};
    const char* const* names = ui_.colour_blind_palette ? names_cb : names_paper;
    for (int k = 0; k < 4; ++k) {
      // Swatch, box, then the name (the box's label is only its id).
      swatch(palette::class_colour(k, ui_.colour_blind_palette));
      char id[16];
      std::snprintf(id, sizeof id, "##class%d", k);
      checkbox_if(id, &ui_.show_class[k], avail.classes);
      ImGui::SameLine();
      // One row whatever the count (cut short with a tooltip in a narrow panel), so nothing moves.
      char text[96];
      if (scene_ && scene_->classes && model_load_.show_current_source())
        std::snprintf(text, sizeof text, "%s (%d%s)", names[k], scene_->classes->count[k],
                      scene_->field && scene_->field->approximate ? ", approximate" : "");
      else
        std::snprintf(text, sizeof text, "%s", names[k]);
      text_fitted(text, !avail.classes.enabled);
      if (!avail.classes.enabled && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", avail.classes.why_not.c_str());
      audit_fit(names[k]);
    }
    int rule = ui_.locus_classes ? 1 : 0;
    ImGui::TextUnformatted("crossing method's classes:");
    bool changed = ImGui::RadioButton("paper rules", &rule, 0);
    flow(checkbox_w("cut locus"));
    changed |= ImGui::RadioButton("cut locus", &rule, 1);
    audit_fit("cut locus");
    if (changed && (rule == 1) != ui_.locus_classes) {
      ui_.locus_classes = rule == 1;
      if (scene_ && scene_->field) request_source(scene_->field->source);  // recompute with the other detector
    }
    if (scene_ && scene_->classes && model_load_.show_current_source()) {
      char h1[96];
      std::snprintf(h1, sizeof h1, "H1 rank: red %d, red+yellow %d (2g = %d)%s", scene_->classes->h1_red,
                    scene_->classes->h1_rho, 2 * scene_->genus,
                    scene_->field && scene_->field->approximate ? ", approximate" : "");
      text_fitted(h1);
    } else {
      text_fitted("H1 rank: no classes yet", true);  // the row stays, so nothing below moves
    }
    for (int slot = 0; slot < 2; ++slot) {
      char label[96];
      std::snprintf(label, sizeof label, "%s cut (%s)##cut%d", kMethodShort[static_cast<int>(ui_.slot_method[slot])],
                    palette::cut_colour_name(ui_.slot_method[slot], ui_.colour_blind_palette), slot);
      swatch(palette::cut_colour(ui_.slot_method[slot], ui_.colour_blind_palette));
      checkbox_if(label, &ui_.show_cut[slot], avail.cut[slot]);
      audit_fit(label);
    }
    ImGui::SetNextItemWidth(fill_leaving("line width"));
    ImGui::SliderFloat("line width", &ui_.line_width, 1.0f, 8.0f, "%.1f px");
    audit_fit("line width");
    ImGui::Checkbox("colour-blind palette", &ui_.colour_blind_palette);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Okabe-Ito colours for classes and cuts (the paper's are the default)");
    flow(checkbox_w("cut by segment"));
    ImGui::Checkbox("cut by segment", &ui_.cut_by_segment);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("each branch of the cut its own colour, as on the UV boundary (always in the 2x2 layout)");
    audit_fit("cut by segment");
  }

  if (section("Screenshot, camera, export", false)) {
    ImGui::SetNextItemWidth(fill_leaving("png"));
    ImGui::InputText("png", &ui_.screenshot_path);
    audit_fit("png");
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("relative names are in %s; an existing file is never overwritten (name-2.png, ...)",
                        std::filesystem::current_path().string().c_str());
    ImGui::SetNextItemWidth(6.0f * em);
    ImGui::SliderInt("x size", &ui_.screenshot_scale, 1, 4);
    flow(checkbox_w("with panels"));
    ImGui::Checkbox("with panels", &ui_.screenshot_ui);
    audit_fit("with panels");
    if (shows_both_slots(ui_.layout)) {
      flow(checkbox_w("both views"));
      ImGui::Checkbox("both views", &ui_.screenshot_pair);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("both views, or only the one under the mouse");
    }
    flow(button_w("Save (S)"));
    if (ImGui::Button("Save (S)")) ++screenshots_requested_;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("save a screenshot");
    audit_fit("Save (S)");
    ImGui::SetNextItemWidth(fill_leaving("camera"));
    ImGui::InputText("camera", &ui_.camera_path);
    audit_fit("camera");
    if (ImGui::Button("Save camera")) save_camera();
    flow(button_w("Load camera"));
    if (ImGui::Button("Load camera")) load_camera();
    audit_fit("Load camera");
    ImGui::SetNextItemWidth(fill_leaving("obj"));
    ImGui::InputText("obj", &ui_.export_path);
    audit_fit("obj");
    ImGui::TextUnformatted("export:");
    for (int slot = 0; slot < 2; ++slot) {
      // "##slot" keeps the ids apart when both slots hold the same method.
      const char* name = kMethodShort[static_cast<int>(ui_.slot_method[slot])];
      char label[64];
      std::snprintf(label, sizeof label, "%s##export%d", name, slot);
      flow(checkbox_w(name));
      ImGui::RadioButton(label, &ui_.export_method, slot);
    }
    audit_fit("export: method");
    const Availability ex = control_availability(ui_, scene_facts()).export_obj;
    flow(button_w("Export OBJ"));
    ImGui::BeginDisabled(!ex.enabled);
    if (ImGui::Button("Export OBJ")) export_cut_mesh();
    ImGui::EndDisabled();
    if (!ex.enabled && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
      ImGui::SetTooltip("%s", ex.why_not.c_str());
    audit_fit("Export OBJ");
    flow(button_w("both cuts"));
    ImGui::BeginDisabled(!(scene_facts().param[0] && scene_facts().param[1]));
    if (ImGui::Button("both cuts")) {
      // NAME-<method>.obj per slot, each never overwriting.
      const std::string saved_path = ui_.export_path;
      const int saved_method = ui_.export_method;
      const std::filesystem::path base(saved_path);
      for (int slot = 0; slot < 2 && !(slot == 1 && ui_.slot_method[1] == ui_.slot_method[0]); ++slot) {
        ui_.export_method = slot;
        ui_.export_path = (base.parent_path() / (base.stem().string() + "-" + cut_method_name(ui_.slot_method[slot]) +
                                                 base.extension().string()))
                              .string();
        if (!export_cut_mesh()) break;
      }
      ui_.export_path = saved_path;
      ui_.export_method = saved_method;
    }
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
      ImGui::SetTooltip("both methods' cut meshes with UVs: NAME-gu2002.obj, NAME-crossing.obj, ...");
    audit_fit("both cuts");
    flow(button_w("Export report"));
    ImGui::BeginDisabled(!(scene_ && scene_->result && scene_facts().param[0] && scene_facts().param[1]));
    if (ImGui::Button("Export report")) ++reports_requested_;  // after this frame (it renders frames of its own)
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
      ImGui::SetTooltip(
          "hcut-report.png: both methods' 3D and UV views with their numbers; hcut-report.json: the numbers");
    audit_fit("Export report");
  }
  ImGui::PopTextWrapPos();
  audit_.panel_scroll_max = ImGui::GetScrollMaxY();
  audit_.panel_content_h = ImGui::GetCursorPosY();
  ImGui::End();
}

void App::panel_help() {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const PanelLayout layout = panel_layout(display.x, display.y);
  const float w = std::min(560.0f, display.x - layout.panel.right() - 16.0f);
  ImGui::SetNextWindowPos(ImVec2(layout.panel.right() + 8.0f, 8.0f), ImGuiCond_Appearing);
  ImGui::SetNextWindowSize(ImVec2(std::max(w, 320.0f), std::min(640.0f, display.y - 16.0f)), ImGuiCond_Appearing);
  ImGui::SetNextWindowBgAlpha(0.96f);
  if (!ImGui::Begin("Help", &ui_.show_help)) {
    ImGui::End();
    return;
  }
  ImGui::SetWindowFontScale(layout.font_scale);
  ImGui::PushTextWrapPos(0.0f);
  if (ImGui::CollapsingHeader("Workflow", ImGuiTreeNodeFlags_DefaultOpen)) {
    for (const HelpEntry& e : help_workflow()) {
      ImGui::TextUnformatted(e.title);
      ImGui::Indent();
      ImGui::TextWrapped("%s", e.text);
      ImGui::Unindent();
    }
  }
  if (ImGui::CollapsingHeader("What the colours mean", ImGuiTreeNodeFlags_DefaultOpen)) {
    static constexpr glm::vec3 kSwatch[9] = {palette::kGreen,         palette::kBlue,           palette::kRed,
                                             palette::kYellow,        palette::kCutGu2002,      palette::kCutCrossing,
                                             palette::kCutTreeCotree, palette::kCutGreedyBasis, glm::vec3(0.6f)};
    int i = 0;
    for (const HelpEntry& e : help_colours()) {
      swatch(kSwatch[std::min(i++, 8)]);
      ImGui::TextWrapped("%s: %s", e.title, e.text);
    }
    ImGui::TextWrapped(
        "Surface: geodesic distance from v_s (dark = near, light = far); isolines are lines of "
        "equal distance. The ringed dot is v_s.");
  }
  if (ImGui::CollapsingHeader("Mouse and keys", ImGuiTreeNodeFlags_DefaultOpen)) {
    static const char* mouse[][2] = {
        {"left drag", "orbit"},
        {"right / middle drag, shift+left drag", "pan"},
        {"wheel, two-finger scroll", "zoom"},
        {"left click (no drag)", "pick v_s: nearest vertex of the hit face"},
        {"shift+click on a cut edge", "select it: highlighted on the surface and its two copies on the UV boundaries"},
        {"mouse resting on the surface", "vertex, geodesic distance, nearest edge's classes and windows"},
        {"in a UV view: drag, wheel", "pan, zoom (both UV views together)"},
    };
    if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg)) {
      auto row = [](const char* a, const char* b) {
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
        ImGui::TextUnformatted(a);
        ImGui::TableSetColumnIndex(1);
        ImGui::TextWrapped("%s", b);
      };
      for (const auto& r : mouse) row(r[0], r[1]);
      for (const Shortcut& s : shortcuts()) row(s.keys, s.what);
      ImGui::EndTable();
    }
  }
  ImGui::PopTextWrapPos();
  ImGui::End();
}

void App::notice_overlay() {
  if (notice_.text.empty()) return;
  if (glfwGetTime() > notice_.until) {
    notice_ = {};
    return;
  }
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  // Top centre of the room beside the panel (the info boxes are at the bottom, the legend top right).
  ImGui::SetNextWindowPos(ImVec2(0.5f * (layout_.sidebar.right() + display.x), 8.0f), ImGuiCond_Always,
                          ImVec2(0.5f, 0.0f));
  ImGui::SetNextWindowBgAlpha(0.95f);
  ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(0.9f * display.x, display.y));
  ImGui::Begin("##notice", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
  ImGui::TextUnformatted(notice_.text.c_str());
  if (ImGui::IsWindowHovered()) notice_.until = glfwGetTime() + 3.0;  // stays while the mouse is on it
  if (ImGui::Button("Open folder") && !open_folder(notice_.folder)) {
    error_message_ = notice_.folder + ": cannot open the folder (no xdg-open found)";
    error_pending_ = true;
    error_from_job_ = false;
  }
  ImGui::SameLine();
  if (ImGui::Button("Copy path")) ImGui::SetClipboardText(notice_.text.substr(notice_.text.find(' ') + 1).c_str());
  ImGui::SameLine();
  if (ImGui::Button("Close")) notice_ = {};
  ImGui::End();
}

void App::notify_written(const std::string& path) {
  notice_.text = "wrote " + path;
  notice_.folder = std::filesystem::path(path).parent_path().string();
  notice_.until = glfwGetTime() + 8.0;
  job_status_.note("wrote " + path);
}

void App::write_ui_report(const std::string& path) {
  // The screenshot's frame (sections as they start) gives the rectangles and the scroll range; two
  // more frames with every section open measure every control.
  const UiAudit as_drawn = audit_;
  auto frames = [&] {
    offscreen_frame_ = true;
    for (int pass = 0; pass < 3; ++pass) {
      ImGui_ImplOpenGL3_NewFrame();
      ImGui::NewFrame();
      build_ui(true, static_cast<float>(options_.scale));
      ImGui::Render();
    }
    offscreen_frame_ = false;
  };
  // The panel's height while idle, while a job runs, while it is cancelled, while a model loads:
  // equal when the rows stay put.
  const JobStatus saved_status = job_status_;
  const ModelLoad saved_load = model_load_;
  std::vector<std::pair<const char*, float>> heights;
  frames();
  heights.emplace_back("idle", audit_.panel_content_h);
  job_status_.started("computing from v_s = 0");
  job_status_.update(true, "geodesic", 0.4);
  frames();
  heights.emplace_back("running", audit_.panel_content_h);
  job_status_.cancel_requested();
  frames();
  heights.emplace_back("cancelling", audit_.panel_content_h);
  model_load_.started();
  frames();
  heights.emplace_back("loading", audit_.panel_content_h);
  job_status_ = saved_status;
  model_load_ = saved_load;
  audit_.all_open = true;
  frames();
  const std::vector<std::string> clipped = audit_.clipped;
  const float scroll_all_open = audit_.panel_scroll_max;
  audit_ = as_drawn;
  std::ostringstream o;
  const ImVec2 d = ImGui::GetIO().DisplaySize;
  auto rect = [&](const Rect& r) {
    o << "[" << std::lround(r.x) << ", " << std::lround(r.y) << ", " << std::lround(r.w) << ", " << std::lround(r.h)
      << "]";
  };
  o << "{\"display\": [" << std::lround(d.x) << ", " << std::lround(d.y) << "],\n \"panel\": ";
  rect(as_drawn.panel);
  o << ",\n \"panel_scroll_max\": " << std::lround(as_drawn.panel_scroll_max)
    << ",\n \"panel_scroll_max_all_open\": " << std::lround(scroll_all_open) << ",\n \"info_boxes\": [";
  for (std::size_t i = 0; i < as_drawn.info_boxes.size(); ++i) {
    if (i) o << ", ";
    rect(as_drawn.info_boxes[i]);
  }
  o << "],\n \"captions\": [";
  for (std::size_t i = 0; i < as_drawn.captions.size(); ++i)
    o << (i ? ", " : "") << "\"" << as_drawn.captions[i] << "\"";
  o << "],\n \"model_line\": \"" << as_drawn.model_line << "\",\n \"content_heights\": {";
  for (std::size_t i = 0; i < heights.size(); ++i)
    o << (i ? ", " : "") << "\"" << heights[i].first << "\": " << std::lround(heights[i].second);
  o << "},\n \"sidebar\": ";
  rect(layout_.sidebar);
  // The views in the picture's pixels, exactly as drawn.
  o << ",\n \"views\": [";
  for (int i = 0; i < layout_.count; ++i) {
    const auto p = pixel_rect(layout_.views[i].area, static_cast<float>(options_.scale));
    o << (i ? ", " : "") << "[" << p[0] << ", " << p[1] << ", " << p[2] << ", " << p[3] << "]";
  }
  o << "],\n \"view_kinds\": [";
  for (int i = 0; i < layout_.count; ++i) o << (i ? ", " : "") << (layout_.views[i].uv ? "\"uv\"" : "\"3d\"");
  // Per view, the top of the stretch colour scale it is drawn with (one scale for every view).
  o << "],\n \"stretch_top\": [";
  for (int i = 0; i < layout_.count; ++i) o << (i ? ", " : "") << view_style(layout_.views[i]).stretch_max;
  o << "],\n \"fps_shown\": " << (as_drawn.fps_shown ? "true" : "false") << ",\n \"clipped\": [";
  for (std::size_t i = 0; i < clipped.size(); ++i) o << (i ? ", " : "") << "\"" << clipped[i] << "\"";
  o << "]}\n";
  write_file_atomically(path, o.str());
}

void App::error_popup() {
  if (error_pending_) {
    ImGui::OpenPopup("Error");
    error_pending_ = false;
  }
  if (ImGui::BeginPopupModal("Error", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 40);
    ImGui::TextUnformatted(error_message_.c_str());
    ImGui::PopTextWrapPos();
    if (error_from_job_) ImGui::TextDisabled("The previous model stays loaded.");
    if (ImGui::Button("OK")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

// ---- Files ---------------------------------------------------------------------------------------

void App::save_camera() {
  const int view_slot = hover_view_ < layout_.count ? std::max(layout_.views[hover_view_].slot, 0) : 0;
  const CameraState s = cameras_.camera(shows_both_slots(ui_.layout) ? view_slot : 0).state();
  try {
    write_file_atomically(ui_.camera_path, camera_to_json(s));
    notify_written(std::filesystem::absolute(ui_.camera_path).lexically_normal().string());
  } catch (const std::exception& e) {
    error_message_ = e.what();
    error_pending_ = true;
    error_from_job_ = false;
  }
}

void App::load_camera() {
  try {
    std::ifstream in(ui_.camera_path);
    if (!in) throw InputError(ui_.camera_path + ": cannot read the camera file");
    std::stringstream ss;
    ss << in.rdbuf();
    const CameraState s = camera_from_json(ss.str(), ui_.camera_path);
    cameras_.camera(0).set_state(s);
    cameras_.camera(1).set_state(s);
    cameras_.changed(0);
    camera_touched_ = true;
    job_status_.note("camera from " + ui_.camera_path);
  } catch (const std::exception& e) {
    error_message_ = e.what();
    error_pending_ = true;
    error_from_job_ = false;
  }
}

bool App::export_cut_mesh() {
  const MethodDisplay* md = scene_ ? scene_->method(ui_.slot_method[ui_.export_method]) : nullptr;
  const ParamDisplay* p = md ? md->param(ui_.param_circle) : nullptr;
  if (!p || !scene_->result) {
    error_message_ = ui_.export_path + ": no parameterization of that method yet (compute a cut first)";
    error_pending_ = true;
    error_from_job_ = false;
    return false;
  }
  try {
    // Headless --export-obj writes the name it was given (NOTES.md contract); the panel never overwrites.
    const std::string path = options_.headless() ? ui_.export_path : unique_output_path(ui_.export_path).string();
    const MethodResult* method = scene_->result->method(ui_.slot_method[ui_.export_method]);
    const std::optional<ParamResult>& param = ui_.param_circle ? method->circle : method->square;
    if (!param) throw AlgorithmError("export: the parameterization is missing from the result");
    write_cut_obj(path, scene_->model->mesh, *scene_->result, *method, &*param);
    if (!options_.headless()) notify_written(path);
    return true;
  } catch (const std::exception& e) {
    error_message_ = e.what();
    error_pending_ = true;
    error_from_job_ = false;
    return false;
  }
}

// "Suggest v_s": the button (K in its right-click menu), on the row of the cuts checkbox where it fits.
void App::suggest_source_button() {
  const std::string label = "Suggest v_s (" + std::to_string(ui_.suggest_candidates) + ")";
  flow(ImGui::CalcTextSize(label.c_str()).x + 2.0f * ImGui::GetStyle().FramePadding.x);
  ImGui::BeginDisabled(!scene_ || !scene_->model);
  if (ImGui::Button(label.c_str())) request_source_search();
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip(
        "runs both views' methods from K candidate sources (farthest-point sampling on the exact geodesic,\n"
        "square map) and lists their L2 stretch; right-click: K");
  if (ImGui::BeginPopupContextItem("##suggest_k")) {
    ImGui::SetNextItemWidth(8.0f * ImGui::GetFontSize());
    if (ImGui::InputInt("K candidates", &ui_.suggest_candidates, 1, 4))
      ui_.suggest_candidates = std::clamp(ui_.suggest_candidates, 1, 64);
    ImGui::EndPopup();
  }
  audit_fit("Suggest v_s");
}

// After a search: its table (a click on a row sets v_s and reruns) and whether the candidates are
// marked on the surface.
void App::source_search_panel() {
  const SourceSearchDisplay* search = scene_ ? scene_->source_search.get() : nullptr;
  if (!search) return;
  const SourceSearchResult& r = search->result;
  ImGui::Checkbox("mark candidates", &ui_.show_candidates);
  audit_fit("mark candidates");
  const int columns = 1 + static_cast<int>(r.methods.size());
  const int current = scene_->field ? scene_->field->source : -1;
  if (ImGui::BeginTable("candidates", columns, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
    ImGui::TableSetupColumn("v_s");
    for (CutMethod m : r.methods) ImGui::TableSetupColumn((std::string("L2 ") + cut_method_name(m)).c_str());
    ImGui::TableHeadersRow();
    for (std::size_t i = 0; i < r.candidates.size(); ++i) {
      const SourceCandidate& c = r.candidates[i];
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      char label[32];
      std::snprintf(label, sizeof label, "%d##cand%zu", c.source, i);
      if (ImGui::Selectable(label, c.source == current, ImGuiSelectableFlags_SpanAllColumns)) request_source(c.source);
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%s", c.error.empty() ? "set v_s here and rerun" : ("failed: " + c.error).c_str());
      for (std::size_t m = 0; m < r.methods.size(); ++m) {
        ImGui::TableSetColumnIndex(static_cast<int>(m) + 1);
        const bool best = m < r.best.size() && r.best[m] == static_cast<int>(i);
        if (m < c.l2.size() && std::isfinite(c.l2[m]))
          ImGui::Text("%.3f%s", c.l2[m], best ? " *" : "");
        else
          ImGui::TextDisabled("failed");
      }
    }
    ImGui::EndTable();
  }
  char line[96];
  std::snprintf(line, sizeof line, "* lowest per method; search %.1f s", search->time_s);
  text_fitted(line, true);
}

// The geometry images of the two slots' methods side by side, N selectable; `fill`: the window covers
// the whole display (the headless --geometry-image picture).
void App::geometry_image_window(bool fill) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  if (fill) {
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(display);
    ImGui::SetNextWindowBgAlpha(1.0f);
  } else {
    const PanelLayout layout = panel_layout(display.x, display.y);
    ImGui::SetNextWindowPos(ImVec2(layout.panel.right() + 8.0f, 8.0f), ImGuiCond_Appearing);
    ImGui::SetNextWindowSize(
        ImVec2(std::min(720.0f, display.x - layout.panel.right() - 16.0f), std::min(440.0f, display.y - 16.0f)),
        ImGuiCond_Appearing);
  }
  const ImGuiWindowFlags flags = fill ? ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize : 0;
  if (!ImGui::Begin("Geometry image", fill ? nullptr : &ui_.show_geometry_image, flags)) {
    ImGui::End();
    return;
  }
  static const int kSizes[] = {65, 129, 257, 513, 1025};
  static const char* kSizeNames[] = {"65", "129", "257", "513", "1025"};
  int current = 2;
  for (int i = 0; i < 5; ++i)
    if (kSizes[i] == ui_.geometry_image_size) current = i;
  ImGui::SetNextItemWidth(6.0f * ImGui::GetFontSize());
  if (ImGui::Combo("N", &current, kSizeNames, 5)) ui_.geometry_image_size = kSizes[current];
  ImGui::SameLine();
  ImGui::BeginDisabled(!scene_ || !scene_->result);
  if (ImGui::Button("Compute")) request_geometry_image();
  ImGui::EndDisabled();
  const GeometryImageDisplay* g = scene_ ? scene_->geometry_image.get() : nullptr;
  ImGui::SameLine();
  if (!scene_ || !scene_->result)
    ImGui::TextDisabled("no cut yet");
  else if (!g)
    ImGui::TextDisabled("not computed for this v_s");
  else
    ImGui::TextDisabled("%d x %d; colour = position in the bounding box (RGB = xyz)", g->size, g->size);
  if (g) {
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float line = ImGui::GetTextLineHeightWithSpacing();
    const float side =
        std::max(16.0f, std::min(0.5f * avail.x - ImGui::GetStyle().ItemSpacing.x, avail.y - 3 * line));
    for (int slot = 0; slot < 2; ++slot) {
      if (slot == 1) ImGui::SameLine(0.5f * ImGui::GetWindowWidth());  // each method in its half
      ImGui::BeginGroup();
      ImGui::Text("%s", cut_method_name(g->methods[slot]));
      if (!g->rgb[slot].empty()) {
        // What was resampled, as `hcut gim` chooses it: the cut, the boundary and the distance.
        ImGui::TextDisabled("%s, arc boundary%s", g->cut[slot].c_str(), g->mated[slot] ? ", mated" : " (not mated)");
        ImGui::TextDisabled("Hausdorff %.2f%% of the diagonal (best of %d cuts)", 100 * g->fraction[slot],
                            g->candidates[slot]);
      }
      const GLuint tex = gpu_->geometry_image(slot);
      if (tex)
        // Row j of the texture is v = j / (N - 1): v upwards on the screen.
        ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(tex)), ImVec2(side, side), ImVec2(0, 1),
                     ImVec2(1, 0));
      else
        ImGui::TextDisabled("no square map");
      ImGui::EndGroup();
    }
  }
  ImGui::End();
}

}  // namespace hcut::view
