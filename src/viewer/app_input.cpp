// The input map of App: mouse per view (3D: orbit, pan, zoom, click to pick v_s; UV: pan, zoom) and
// the key actions of shortcuts.h.
#include <algorithm>
#include <cmath>

#include "viewer/app.h"
#include "viewer/gl.h"  // before GLFW: GL prototypes, GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace hcut::view {
namespace {
constexpr double kClickSlopPx = 4.0;  // a press-release moving less than this is a click (pick)

bool inside(const Rect& r, double x, double y) { return x >= r.x && x < r.right() && y >= r.y && y < r.y + r.h; }
}  // namespace

void App::pick_at(const ViewCell& v, double x, double y) {
  if (!scene_ || !scene_->model || v.uv) return;
  const int camera = shows_both_slots(ui_.layout) ? std::max(v.slot, 0) : 0;
  const Ray ray = cameras_.camera(camera).ray_through_pixel(x, y, v.area.w, v.area.h);
  const auto hit = scene_->model->bvh.intersect(ray);
  if (!hit) return;
  const int vertex = scene_->model->bvh.nearest_vertex(*hit);
  pick_time_ = std::chrono::steady_clock::now();
  pick_source_ = vertex;
  last_click_to_isolines_ms_ = last_click_to_exact_ms_ = -1;
  request_source(vertex);
}

void App::handle_input() {
  ImGuiIO& io = ImGui::GetIO();
  for (const std::string& p : dropped_) request_open(p);
  dropped_.clear();
  const double mx = io.MousePos.x, my = io.MousePos.y;
  // The view under the mouse; a drag stays with the view it started in.
  int under = -1;
  for (int i = 0; i < layout_.count; ++i)
    if (inside(layout_.views[i].area, mx, my)) under = i;
  const bool dragging = ImGui::IsMouseDown(ImGuiMouseButton_Left) || ImGui::IsMouseDown(ImGuiMouseButton_Right) ||
                        ImGui::IsMouseDown(ImGuiMouseButton_Middle);
  if (!dragging && under >= 0) hover_view_ = under;
  const bool in_view = hover_view_ < layout_.count && (under >= 0 || dragging);
  const ViewCell view = hover_view_ < layout_.count ? layout_.views[hover_view_] : ViewCell{};
  const int cam = shows_both_slots(ui_.layout) ? std::max(view.slot, 0) : 0;

  // Hover: after the mouse rests on a 3D view, what the surface holds there (tooltip).
  if (io.MouseDelta.x != 0 || io.MouseDelta.y != 0) mouse_moved_at_ = glfwGetTime();
  hover_probe_.reset();
  if (!io.WantCaptureMouse && under >= 0 && !dragging && !view.uv && scene_ && scene_->model &&
      glfwGetTime() - mouse_moved_at_ > 0.35) {
    const Ray ray =
        cameras_.camera(cam).ray_through_pixel(mx - view.area.x, my - view.area.y, view.area.w, view.area.h);
    if (const auto hit = scene_->model->bvh.intersect(ray))
      hover_probe_ = probe_surface(*scene_, *hit, ui_.slot_method);
  }
  if (!io.WantCaptureMouse && in_view) {
    const double view_h = view.area.h;
    const ImVec2 d = io.MouseDelta;
    const bool pan_mod = io.KeyShift || io.KeyCtrl;
    const bool left_drag = ImGui::IsMouseDragging(ImGuiMouseButton_Left, kClickSlopPx) && (d.x != 0 || d.y != 0);
    const bool other_drag = (ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0.0f) ||
                             ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0.0f)) &&
                            (d.x != 0 || d.y != 0);
    if (view.uv) {
      // The UV views share one pan and zoom.
      if (left_drag || other_drag) uv_camera_.offset += glm::dvec2(2.0 * d.x / view_h, -2.0 * d.y / view_h);
      if (io.MouseWheel != 0.0f)
        uv_camera_.zoom = std::clamp(uv_camera_.zoom * std::pow(1.1, io.MouseWheel), 0.2, 50.0);
    } else {
      Camera& c = cameras_.camera(cam);
      bool changed = false;
      if (left_drag) {
        if (pan_mod)
          c.pan(d.x, d.y, view_h);
        else
          c.orbit(d.x, d.y, view_h);
        changed = true;
      }
      if (other_drag) {
        c.pan(d.x, d.y, view_h);
        changed = true;
      }
      if (io.MouseWheel != 0.0f) {  // mouse wheel and two-finger trackpad scroll
        c.zoom(io.MouseWheel);
        changed = true;
      }
      if (io.MouseWheelH != 0.0f) {
        c.orbit(-io.MouseWheelH * 20.0, 0.0, view_h);
        changed = true;
      }
      if (changed) {
        cameras_.changed(cam);
        camera_touched_ = true;
      }
      // Shift+click (no drag) on a cut edge selects it: highlighted here and its two copies in the UV views.
      if (ImGui::IsMouseReleased(ImGuiMouseButton_Left) && io.KeyShift && under == hover_view_ && scene_ &&
          scene_->model) {
        const ImVec2 drag = ImGui::GetMouseDragDelta(ImGuiMouseButton_Left, 0.0f);
        if (std::hypot(drag.x, drag.y) < kClickSlopPx) {
          const Ray ray = c.ray_through_pixel(mx - view.area.x, my - view.area.y, view.area.w, view.area.h);
          selected_edge_.reset();
          if (const auto hit = scene_->model->bvh.intersect(ray)) {
            const SurfaceProbe p = probe_surface(*scene_, *hit, ui_.slot_method);
            if (p.in_cut[0] || p.in_cut[1]) selected_edge_ = p.edge;
          }
          gpu_->set_selection(*scene_, selected_edge_);
        }
      }
      if (ImGui::IsMouseReleased(ImGuiMouseButton_Left) && !pan_mod && under == hover_view_) {
        const ImVec2 drag = ImGui::GetMouseDragDelta(ImGuiMouseButton_Left, 0.0f);
        if (std::hypot(drag.x, drag.y) < kClickSlopPx) pick_at(view, mx - view.area.x, my - view.area.y);
      }
    }
  }
  for (Action a : keys_.take(io.WantCaptureKeyboard)) apply_action(a, cam);
}

void App::apply_action(Action a, int cam) {
  Camera& c = cameras_.camera(cam);
  switch (a) {
    case Action::FitModel: fit_cameras(); break;
    case Action::ResetCamera:
      cameras_.reset();
      uv_camera_ = {};
      break;
    case Action::ToggleOrthographic:
      c.set_orthographic(!c.state().orthographic);
      cameras_.changed(cam);
      break;
    case Action::ToggleWireframe: ui_.style.wireframe = !ui_.style.wireframe; break;
    case Action::ToggleIsolines: ui_.style.isolines = !ui_.style.isolines; break;
    case Action::ToggleLinkedCameras: cameras_.set_linked(!cameras_.linked()); break;
    case Action::LayoutSingle: ui_.layout = Layout::Single; break;
    case Action::LayoutSideBySide: ui_.layout = Layout::SideBySide; break;
    case Action::LayoutUV: ui_.layout = Layout::UV; break;
    case Action::LayoutUVPair: ui_.layout = Layout::UVPair; break;
    case Action::LayoutGrid: ui_.layout = Layout::Grid; break;
    case Action::ToggleSidebar: ui_.sidebar_collapsed = !ui_.sidebar_collapsed; break;
    case Action::CycleMethod: ui_.single_method = ui_.single_method >= 1 ? -1 : ui_.single_method + 1; break;
    case Action::CycleColour:
      ui_.style.color = static_cast<ColorMode>((static_cast<int>(ui_.style.color) + 1) % 4);
      ui_.uv_color = ui_.style.color;
      break;
    case Action::TogglePanel: ui_.show_panel = !ui_.show_panel; break;
    case Action::SaveScreenshot: ++screenshots_requested_; break;
    case Action::OpenBrowser: ui_.show_browser = true; break;
    case Action::CancelJob:
      if (worker_.busy()) {
        worker_.cancel();
        job_status_.cancel_requested();
      }
      break;
    case Action::ToggleHelp: ui_.show_help = !ui_.show_help; break;
  }
}

}  // namespace hcut::view
