// The ImGui side of App: the control panel, help, error popup, and the overlays that belong to the
// picture (legend, colour bar, per-view numbers), which screenshots keep even without the panels.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "viewer/gl.h"  // before GLFW: GL prototypes, GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include "viewer/app.h"
#include "viewer/colormap.h"
#include "viewer/palette.h"

namespace hcut::view {
namespace {

ImU32 to_imcolor(const glm::vec3& c, float a = 1.0f) { return ImGui::GetColorU32(ImVec4(c.r, c.g, c.b, a)); }

void swatch(const glm::vec3& c) {
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float h = ImGui::GetTextLineHeight();
  ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(p.x, p.y + 0.35f * h), ImVec2(p.x + 1.6f * h, p.y + 0.75f * h),
                                            to_imcolor(c));
  ImGui::Dummy(ImVec2(1.6f * h, h));
  ImGui::SameLine();
}

const char* method_title(int m) {
  return m == 0 ? "original (Gu et al. 2002)" : m == 1 ? "paths crossing (new)" : "geodesic field";
}

// Into a caller's buffer: the overlays run every frame and must not allocate.
const char* stretch_text(const ParamDisplay* p, char (&buf)[128]) {
  if (!p) return "n/a";
  if (p->flipped > 0 || !std::isfinite(p->l2))
    std::snprintf(buf, sizeof buf, "inf (%d flipped)", p->flipped);
  else
    std::snprintf(buf, sizeof buf, "L2 %.3f  Linf %.3f", p->l2, p->linf);
  return buf;
}

constexpr ImGuiWindowFlags kOverlayFlags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                           ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                           ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoInputs;
}  // namespace

void App::build_ui(bool with_panels, float scale) {
  ImGui::GetIO().FontGlobalScale = 1.0f;
  overlays(scale);
  if (with_panels) {
    panel_controls();
    if (ui_.show_help) panel_help();
    if (ui_.show_browser) {
      if (auto chosen = browser_.draw(&ui_.show_browser)) request_open(*chosen);
    }
  }
  error_popup();
}

void App::panel_controls() {
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(340, 0), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.88f);
  if (!ImGui::Begin("hcut-view", &ui_.show_panel)) {
    ImGui::End();
    return;
  }
  // Model
  if (ImGui::CollapsingHeader("Model", ImGuiTreeNodeFlags_DefaultOpen)) {
    if (scene_ && scene_->model) {
      const ModelData& m = *scene_->model;
      ImGui::TextWrapped("%s", m.path.c_str());
      ImGui::Text("%d vertices, %d edges, %d faces", m.n_vertices, m.n_edges, m.n_faces);
      if (scene_->result) ImGui::Text("genus %d, %d boundary loops", scene_->genus, scene_->boundary_loops);
      for (const auto& w : m.warnings) ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "warning: %s", w.c_str());
    } else {
      ImGui::TextDisabled("no model");
    }
    if (ImGui::Button("Open...")) ui_.show_browser = true;
    ImGui::SameLine();
    if (ImGui::BeginCombo("##recent", "recent files", ImGuiComboFlags_NoPreview)) {
      for (const auto& p : recent_.list())
        if (ImGui::Selectable(p.c_str())) request_open(p);
      if (recent_.list().empty()) ImGui::TextDisabled("none yet");
      ImGui::EndCombo();
    }
    ImGui::SameLine();
    ImGui::TextDisabled("recent; or drop a file");
  }
  // Source and job
  if (ImGui::CollapsingHeader("Source v_s", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::TextDisabled("click the surface to pick the nearest vertex");
    ImGui::SetNextItemWidth(120);
    const bool enter = ImGui::InputInt("vertex", &ui_.source_edit, 1, 100, ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if ((ImGui::Button("Compute") || enter) && scene_ && scene_->model) {
      if (ui_.source_edit < 0 || ui_.source_edit >= scene_->model->n_vertices) {
        error_message_ = scene_->model->path + ": vertex " + std::to_string(ui_.source_edit) + " out of range (" +
                         std::to_string(scene_->model->n_vertices) + " vertices)";
        error_pending_ = true;
      } else {
        request_source(ui_.source_edit);
      }
    }
    ImGui::Checkbox("compute cuts + parameterizations too", &ui_.auto_cuts);
    if (scene_ && scene_->field) {
      ImGui::Text("v_s = %d: max distance %.4g, %zu windows", scene_->field->source, scene_->field->max_distance,
                  scene_->field->windows);
      ImGui::Text("geodesic %.1f ms", 1000.0 * scene_->field->time_s);
      if (scene_->result) ImGui::Text("pipeline %.2f s", scene_->pipeline_time_s);
    }
    if (last_click_to_isolines_ms_ >= 0) ImGui::Text("last click to isolines: %.0f ms", last_click_to_isolines_ms_);
    if (worker_.busy()) {
      const std::string step = worker_.progress().step();
      ImGui::ProgressBar(static_cast<float>(worker_.progress().fraction()), ImVec2(-70, 0),
                         step.empty() ? "starting" : step.c_str());
      ImGui::SameLine();
      if (ImGui::Button("Cancel")) {
        worker_.cancel();
        status_ = "cancelled";
      }
    } else if (!status_.empty()) {
      ImGui::TextDisabled("%s", status_.c_str());
    }
  }
  // View
  if (ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) {
    int layout = static_cast<int>(ui_.layout);
    ImGui::RadioButton("single", &layout, 0);
    ImGui::SameLine();
    ImGui::RadioButton("side by side", &layout, 1);
    ImGui::SameLine();
    ImGui::RadioButton("UV", &layout, 2);
    ui_.layout = static_cast<Layout>(layout);
    if (ui_.layout != Layout::SideBySide) {
      const char* methods[] = {"geodesic field only", "original (gu2002)", "paths crossing"};
      int m = ui_.single_method + 1;
      if (ImGui::Combo("method", &m, methods, 3)) ui_.single_method = m - 1;
    }
    int shape = ui_.param_circle ? 1 : 0;
    ImGui::RadioButton("square", &shape, 0);
    ImGui::SameLine();
    ImGui::RadioButton("circle", &shape, 1);
    ui_.param_circle = shape == 1;
    const char* colours[] = {"plain", "geodesic distance", "checkerboard (UV)", "stretch L2 per face"};
    int c = static_cast<int>(ui_.style.color);
    if (ImGui::Combo("colour", &c, colours, 4)) ui_.style.color = static_cast<ColorMode>(c);
    ImGui::Checkbox("isolines", &ui_.style.isolines);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(110);
    if (ImGui::SliderInt("count", &ui_.iso_count, 2, 200)) {
      ui_.style.iso_spacing = ui_.style.max_distance / static_cast<float>(ui_.iso_count);
    }
    ImGui::SetNextItemWidth(150);
    ImGui::SliderFloat("isoline width", &ui_.style.iso_width, 0.5f, 5.0f, "%.1f px");
    if (ui_.style.color == ColorMode::Checkerboard) ImGui::SliderFloat("squares", &ui_.style.checker_count, 2, 64);
    ImGui::Checkbox("wireframe", &ui_.style.wireframe);
    ImGui::SameLine();
    ImGui::Checkbox("v_s marker", &ui_.show_marker);
    Camera& cam = cameras_.camera(0);
    bool ortho = cam.state().orthographic;
    if (ImGui::Checkbox("orthographic", &ortho)) {
      cameras_.camera(0).set_orthographic(ortho);
      cameras_.camera(1).set_orthographic(ortho);
    }
    ImGui::SameLine();
    bool linked = cameras_.linked();
    if (ImGui::Checkbox("link cameras", &linked)) cameras_.set_linked(linked);
    if (ImGui::Button("Fit") && scene_ && scene_->model) cameras_.fit(scene_->model->lo, scene_->model->hi);
    ImGui::SameLine();
    if (ImGui::Button("Reset camera")) cameras_.reset();
    ImGui::SameLine();
    if (ImGui::Button("Help")) ui_.show_help = !ui_.show_help;
  }
  // Edge sets
  if (ImGui::CollapsingHeader("Edges and cuts", ImGuiTreeNodeFlags_DefaultOpen)) {
    static const char* names[4] = {"green: windows from both sides", "blue: non-propagation",
                                   "red: E~ (green+blue, pruned)", "yellow: E^ (next to E~)"};
    static constexpr glm::vec3 colours4[4] = {palette::kGreen, palette::kBlue, palette::kRed, palette::kYellow};
    for (int k = 0; k < 4; ++k) {
      swatch(colours4[k]);
      char label[96];
      std::snprintf(label, sizeof label, "%s (%d)", names[k], scene_ && scene_->classes ? scene_->classes->count[k] : 0);
      ImGui::Checkbox(label, &ui_.show_class[k]);
    }
    int rule = ui_.locus_classes ? 1 : 0;
    ImGui::TextUnformatted("crossing method's classes:");
    ImGui::SameLine();
    bool changed = ImGui::RadioButton("paper rules", &rule, 0);
    ImGui::SameLine();
    changed |= ImGui::RadioButton("cut locus", &rule, 1);
    if (changed && (rule == 1) != ui_.locus_classes) {
      ui_.locus_classes = rule == 1;
      if (scene_ && scene_->field) request_source(scene_->field->source);  // recompute with the other detector
    }
    if (scene_ && scene_->classes)
      ImGui::Text("H1 rank: red %d, red+yellow %d (2g = %d)", scene_->classes->h1_red, scene_->classes->h1_rho,
                  2 * scene_->genus);
    swatch(palette::kCutGu2002);
    ImGui::Checkbox("cut of the original (yellow)", &ui_.show_cut[0]);
    swatch(palette::kCutCrossing);
    ImGui::Checkbox("cut of paths crossing (red)", &ui_.show_cut[1]);
    ImGui::SetNextItemWidth(150);
    ImGui::SliderFloat("line width", &ui_.line_width, 1.0f, 8.0f, "%.1f px");
  }
  // Output
  if (ImGui::CollapsingHeader("Screenshot, camera, export")) {
    ImGui::InputText("png", &ui_.screenshot_path);
    ImGui::SetNextItemWidth(100);
    ImGui::SliderInt("x resolution", &ui_.screenshot_scale, 1, 4);
    ImGui::Checkbox("include panels", &ui_.screenshot_ui);
    if (ui_.layout == Layout::SideBySide) {
      ImGui::SameLine();
      ImGui::Checkbox("both views", &ui_.screenshot_pair);
    }
    if (ImGui::Button("Save screenshot (S)")) screenshot_requested_ = true;
    ImGui::Separator();
    ImGui::InputText("camera", &ui_.camera_path);
    if (ImGui::Button("Save camera")) save_camera();
    ImGui::SameLine();
    if (ImGui::Button("Load camera")) load_camera();
    ImGui::Separator();
    ImGui::InputText("obj", &ui_.export_path);
    ImGui::RadioButton("original", &ui_.export_method, 0);
    ImGui::SameLine();
    ImGui::RadioButton("crossing", &ui_.export_method, 1);
    ImGui::SameLine();
    if (ImGui::Button("Export cut mesh + UV")) export_cut_mesh();
  }
  ImGui::Text("%.1f fps", fps_);
  ImGui::End();
}

void App::panel_help() {
  ImGui::SetNextWindowPos(ImVec2(360, 8), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Help", &ui_.show_help, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::End();
    return;
  }
  static const char* rows[][2] = {
      {"left drag", "orbit"},
      {"right / middle drag, shift+left drag", "pan"},
      {"wheel, two-finger scroll", "zoom"},
      {"left click (no drag)", "pick v_s: nearest vertex of the hit face"},
      {"F", "fit model"},
      {"R", "reset camera"},
      {"O", "perspective / orthographic"},
      {"W", "wireframe"},
      {"I", "isolines"},
      {"C", "cycle colour: plain, distance, checkerboard, stretch"},
      {"M", "cycle method: field, original, crossing"},
      {"1 / 2 / 3", "single view / side by side / UV layout"},
      {"L", "link / unlink the side-by-side cameras"},
      {"S", "save screenshot"},
      {"Ctrl+O", "open file browser (or drop a file on the window)"},
      {"P", "show / hide the panel"},
      {"Esc", "cancel the running job"},
      {"H, F1", "this help"},
  };
  if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg)) {
    for (const auto& r : rows) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::TextUnformatted(r[0]);
      ImGui::TableSetColumnIndex(1);
      ImGui::TextUnformatted(r[1]);
    }
    ImGui::EndTable();
  }
  ImGui::End();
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
    ImGui::TextDisabled("The previous model stays loaded.");
    if (ImGui::Button("OK")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

// ---- Overlays (part of the picture) --------------------------------------------------------------

void App::overlays(float scale) {
  if (!scene_ || !scene_->model) return;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  std::array<ViewSlot, 2> views;
  const int n = layout_views(static_cast<int>(display.x), static_cast<int>(display.y), 1.0f, views);
  for (int i = 0; i < n; ++i) overlay_numbers(views[i], i, scale);
  overlay_legend(scale);
  overlay_colour_bar(scale);
}

void App::overlay_numbers(const ViewSlot& v, int index, float /*scale*/) {
  char name[32];
  std::snprintf(name, sizeof name, "##numbers%d", index);
  const float x = static_cast<float>(v.vp.x), w = static_cast<float>(v.vp.width);
  const float bottom = ImGui::GetIO().DisplaySize.y;
  ImGui::SetNextWindowPos(ImVec2(x + 0.5f * w, bottom - 8.0f), ImGuiCond_Always, ImVec2(0.5f, 1.0f));
  ImGui::SetNextWindowBgAlpha(0.65f);
  ImGui::Begin(name, nullptr, kOverlayFlags);
  const MethodDisplay* md = v.method >= 0 ? scene_->method(v.method == 0 ? CutMethod::Gu2002 : CutMethod::Crossing) : nullptr;
  if (v.method >= 0) {
    swatch(v.method == 0 ? palette::kCutGu2002 : palette::kCutCrossing);
    ImGui::Text("%s%s", method_title(v.method), v.uv ? (ui_.param_circle ? ", UV circle" : ", UV square") : "");
  } else {
    ImGui::TextUnformatted(method_title(-1));
  }
  if (md) {
    ImGui::Text("cut length %.4g (%.4g before shortening), %d cut edges", md->length, md->length_before, md->cut_edges);
    ImGui::Text("time %.3f s (cut %.3f, shorten %.3f, param %.3f)", md->time_s, md->times.cut, md->times.shorten,
                md->times.param);
    char buf[128];
    ImGui::Text("square: %s", stretch_text(md->param(false), buf));
    ImGui::Text("circle: %s", stretch_text(md->param(true), buf));
  } else if (v.method >= 0) {
    ImGui::TextDisabled(worker_.busy() ? "computing..." : "no cut computed");
  }
  if (scene_->field) {
    ImGui::Text("v_s = %d, geodesic %.1f ms", scene_->field->source, 1000.0 * scene_->field->time_s);
  }
  ImGui::End();
}

void App::overlay_legend(float /*scale*/) {
  // Which line sets are visible anywhere in the picture.
  std::array<ViewSlot, 2> views;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const int n = layout_views(static_cast<int>(display.x), static_cast<int>(display.y), 1.0f, views);
  bool cut[2] = {false, false};
  bool any3d = false;
  for (int i = 0; i < n; ++i) {
    if (views[i].uv) continue;
    any3d = true;
    if (views[i].method >= 0 && ui_.show_cut[views[i].method] && cut_lines_[views[i].method]->count() > 0)
      cut[views[i].method] = true;
  }
  bool classes = false;
  for (int k = 0; k < 4; ++k) classes |= any3d && ui_.show_class[k] && class_lines_[k]->count() > 0;
  const bool uv = n == 1 && views[0].uv;
  if (!cut[0] && !cut[1] && !classes && !uv) return;
  ImGui::SetNextWindowPos(ImVec2(display.x - 8.0f, 8.0f), ImGuiCond_Always, ImVec2(1.0f, 0.0f));
  ImGui::SetNextWindowBgAlpha(0.65f);
  ImGui::Begin("##legend", nullptr, kOverlayFlags);
  if (cut[0]) {
    swatch(palette::kCutGu2002);
    ImGui::TextUnformatted("cut, original method (Gu et al. 2002): yellow");
  }
  if (cut[1]) {
    swatch(palette::kCutCrossing);
    ImGui::TextUnformatted("cut, paths-crossing method (new): red");
  }
  const bool any_cut = cut[0] || cut[1];
  static const char* names[4] = {"green: windows from both sides", "blue: non-propagation",
                                 "red: E~ (green + blue, pruned)", "yellow: E^ (neighbours of E~)"};
  static constexpr glm::vec3 colours4[4] = {palette::kGreen, palette::kBlue, palette::kRed, palette::kYellow};
  for (int k = 0; k < 4; ++k) {
    if (!any3d || !ui_.show_class[k] || class_lines_[k]->count() == 0) continue;
    const bool pale = k == kYellow && any_cut;
    swatch(pale ? palette::kPaleYellow : colours4[k]);
    if (pale) ImGui::TextUnformatted("pale yellow: E^ (not a cut; yellow is also the original's cut)");
    else ImGui::TextUnformatted(names[k]);
  }
  if (any_cut && (ui_.show_class[kRed] && class_lines_[kRed]->count() > 0))
    ImGui::TextDisabled("thin red = E~ class, thick red = crossing cut");
  if (uv) {
    swatch(palette::kUVBoundary);
    ImGui::TextUnformatted("disk boundary (the cut, opened)");
  }
  ImGui::End();
}

void App::overlay_colour_bar(float /*scale*/) {
  const ColorMode mode = ui_.style.color;
  const bool distance = mode == ColorMode::Distance && scene_->field;
  const MethodDisplay* md = nullptr;
  std::array<ViewSlot, 2> views;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const int n = layout_views(static_cast<int>(display.x), static_cast<int>(display.y), 1.0f, views);
  for (int i = 0; i < n && !md; ++i)
    if (views[i].method >= 0) md = scene_->method(views[i].method == 0 ? CutMethod::Gu2002 : CutMethod::Crossing);
  const ParamDisplay* p = md ? md->param(ui_.param_circle) : nullptr;
  const bool stretch = mode == ColorMode::Stretch && p;
  if (!distance && !stretch) return;
  const float lo = distance ? 0.0f : 1.0f;
  const float hi = distance ? static_cast<float>(scene_->field->max_distance) : p->stretch_max_shown;
  ImGui::SetNextWindowPos(ImVec2(display.x - 8.0f, 0.5f * display.y), ImGuiCond_Always, ImVec2(1.0f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.65f);
  ImGui::Begin("##colourbar", nullptr, kOverlayFlags);
  ImGui::TextUnformatted(distance ? "geodesic distance" : "stretch L2(T)");
  const float bar_h = std::min(260.0f, 0.5f * display.y), bar_w = 18.0f;
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const int steps = 32;
  for (int i = 0; i < steps; ++i) {
    // Top = high values.
    const float t1 = 1.0f - float(i) / steps, t0 = 1.0f - float(i + 1) / steps;
    const glm::vec3 c1 = distance ? distance_colormap(t1) : stretch_colormap(t1);
    const glm::vec3 c0 = distance ? distance_colormap(t0) : stretch_colormap(t0);
    const float y0 = p0.y + bar_h * i / steps, y1 = p0.y + bar_h * (i + 1) / steps;
    dl->AddRectFilledMultiColor(ImVec2(p0.x, y0), ImVec2(p0.x + bar_w, y1), to_imcolor(c1), to_imcolor(c1),
                                to_imcolor(c0), to_imcolor(c0));
  }
  const int ticks = 5;
  for (int i = 0; i < ticks; ++i) {
    const float t = float(i) / (ticks - 1);
    const float y = p0.y + bar_h * (1.0f - t);
    dl->AddLine(ImVec2(p0.x + bar_w, y), ImVec2(p0.x + bar_w + 5, y), IM_COL32(230, 230, 230, 255));
    char label[32];
    std::snprintf(label, sizeof label, "%.3g%s", lo + t * (hi - lo), (!distance && i == ticks - 1) ? "+" : "");
    dl->AddText(ImVec2(p0.x + bar_w + 8, y - 0.5f * ImGui::GetTextLineHeight()), IM_COL32(230, 230, 230, 255), label);
  }
  ImGui::Dummy(ImVec2(bar_w + 70.0f, bar_h));
  if (distance && ui_.style.isolines)
    ImGui::Text("isolines every %.3g", ui_.style.iso_spacing);
  ImGui::End();
}

// ---- Files ---------------------------------------------------------------------------------------

void App::save_camera() {
  const CameraState s = cameras_.camera(ui_.layout == Layout::SideBySide ? hover_view_ : 0).state();
  try {
    write_file_atomically(ui_.camera_path, camera_to_json(s));
    status_ = "wrote " + ui_.camera_path;
  } catch (const std::exception& e) {
    error_message_ = e.what();
    error_pending_ = true;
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
    status_ = "camera from " + ui_.camera_path;
  } catch (const std::exception& e) {
    error_message_ = e.what();
    error_pending_ = true;
  }
}

bool App::export_cut_mesh() {
  const MethodDisplay* md = scene_ ? scene_->method(ui_.export_method == 0 ? CutMethod::Gu2002 : CutMethod::Crossing)
                                   : nullptr;
  const ParamDisplay* p = md ? md->param(ui_.param_circle) : nullptr;
  if (!p || !scene_->result) {
    error_message_ = ui_.export_path + ": no parameterization of that method yet (compute a cut first)";
    error_pending_ = true;
    return false;
  }
  try {
    save_obj(ui_.export_path, scene_->result->mesh, &p->obj_uv);
    status_ = "wrote " + ui_.export_path;
    return true;
  } catch (const std::exception& e) {
    error_message_ = e.what();
    error_pending_ = true;
    return false;
  }
}

}  // namespace hcut::view
