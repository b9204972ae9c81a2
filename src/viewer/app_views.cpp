// The screen layout of App (sidebar, view grid, captions, colour bars) and drawing the views.
#include <algorithm>
#include <cmath>

#include "viewer/app.h"
#include "viewer/gl.h"  // before GLFW: GL prototypes, GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui_impl_opengl3.h>

#include "viewer/output_path.h"
#include "viewer/palette.h"
#include "viewer/stretch_scale.h"

namespace hcut::view {
namespace {
constexpr glm::vec3 kSeparator{0.07f, 0.07f, 0.08f};  // between views and behind the captions
constexpr float kStripWidth = 30.0f;                  // the collapsed sidebar
}  // namespace

float App::sidebar_width(float display_w, float display_h) const {
  const PanelLayout pl = panel_layout(display_w, display_h);
  if (ui_.sidebar_collapsed) return kStripWidth * pl.font_scale;
  const float w = ui_.sidebar_width > 0 ? ui_.sidebar_width : pl.panel.w + 8.0f;
  return std::clamp(w, std::min(200.0f, 0.3f * display_w), 0.45f * display_w);
}

ScreenLayout App::screen(float display_w, float display_h, bool with_sidebar) const {
  ScreenRequest r;
  r.width = display_w;
  r.height = display_h;
  r.sidebar_w = with_sidebar && ui_.show_panel ? sidebar_width(display_w, display_h) : 0.0f;
  r.layout = ui_.layout;
  r.single_method = ui_.single_method;
  const float fs = panel_layout(display_w, display_h).font_scale;
  r.caption_h = 112.0f * fs;
  ScreenLayout l = screen_layout(r);
  const int bars = (distance_bar_shown(l) ? 1 : 0) + (stretch_bar_shown(l) ? 1 : 0);
  if (bars > 0) {
    r.colour_bar_w = 118.0f * fs;
    l = screen_layout(r);
  }
  return l;
}

SurfaceStyle App::view_style(const ViewCell& v) const {
  SurfaceStyle s = ui_.style;
  if (!gpu_) return s;
  const GpuSurface& surface = gpu_->surface();
  const int slot = v.slot >= 0 ? v.slot : 0;
  if (v.uv) s.color = ui_.uv_color;
  if ((s.color == ColorMode::Checkerboard || s.color == ColorMode::Stretch) && !surface.has_param(slot))
    s.color = surface.has_distance() ? ColorMode::Distance : ColorMode::Plain;
  if (s.color == ColorMode::Distance && !surface.has_distance()) s.color = ColorMode::Plain;
  s.isolines = s.isolines && isolines_drawn_with(s.color);
  s.stretch_max = shared_stretch_top();
  s.uv_layout = v.uv;
  // A closed surface (consistently oriented: the loader repairs orientation) never shows the sides of
  // its faces that look inward, unless the camera is inside it (then its walls vanish instead of
  // showing their back colour).
  // Faces wound inward stay drawn as before (their visible sides are back faces, in the back colour).
  if (scene_ && scene_->model && scene_->model->boundary_loops == 0 && scene_->model->outward) s.cull = 1;
  return s;
}

float App::shared_stretch_top() const {
  if (!scene_) return 2.0f;
  auto param = [&](int slot) {
    const MethodDisplay* md = scene_->method(ui_.slot_method[slot]);
    return md ? md->param(ui_.param_circle) : nullptr;
  };
  return hcut::view::shared_stretch_top({param(0), param(1)});
}

bool App::distance_bar_shown(const ScreenLayout& l) const {
  if (!scene_ || !scene_->field) return false;
  for (int i = 0; i < l.count; ++i)
    if (view_style(l.views[i]).color == ColorMode::Distance) return true;
  return false;
}

bool App::stretch_bar_shown(const ScreenLayout& l) const {
  if (!scene_) return false;
  for (int i = 0; i < l.count; ++i)
    if (view_style(l.views[i]).color == ColorMode::Stretch) return true;
  return false;
}

Viewport App::to_viewport(const Rect& r, int fb_h, float s) {
  const auto [x, y, w, h] = pixel_rect(r, s);
  return Viewport{x, fb_h - (y + h), w, h};
}

// Whether the view shows its slot's cut (and what the classes' colours depend on).
bool App::cut_shown(const ViewCell& v) const {
  const ControlAvailability avail = control_availability(ui_, scene_facts());
  return v.slot >= 0 && shown_value(ui_.show_cut[v.slot], avail.cut[v.slot]) && gpu_->cut_lines(v.slot).count() > 0;
}

void App::draw_view(const ViewCell& v, const Viewport& vp, ViewPart part) {
  if (part != ViewPart::Own) renderer_->begin_view(vp, palette::kBackground);
  if (!scene_ || !scene_->model) return;
  const int slot = v.slot >= 0 ? v.slot : 0;
  const SurfaceStyle style = view_style(v);
  const GpuSurface& surface = gpu_->surface();
  const bool cb = ui_.colour_blind_palette;
  if (v.uv) {
    const MethodDisplay* md = scene_->method(ui_.slot_method[slot]);
    const ParamDisplay* p = md ? md->param(ui_.param_circle) : nullptr;
    if (!p) return;
    const ViewTransform t =
        transform_uv(p->uv_lo, p->uv_hi, vp, 0.9f, float(uv_camera_.zoom), glm::vec2(uv_camera_.offset));
    // The exact isolines mapped into this map, when the field has them, instead of the shader's
    // (one more draw call: isoline_gpu.h).
    const bool exact_isolines_drawn = style.isolines && exact_isolines() && !isoline_gpu_->empty();
    SurfaceStyle surface_style = style;
    surface_style.isolines = style.isolines && !exact_isolines_drawn;
    renderer_->draw_surface(t, vp, surface, slot, surface_style);
    if (exact_isolines_drawn) isoline_gpu_->draw_uv(*renderer_, t, vp, style.iso_width, slot, *p);
    Renderer::LineStyle boundary;
    boundary.color = palette::kUVBoundary;
    boundary.width_px = 1.5f * ui_.line_width;
    boundary.outline_px = 1.0f;
    boundary.per_segment = true;  // each cut segment's colour, as on the surface
    renderer_->draw_lines(t, vp, gpu_->uv_boundary(slot), boundary);
    Renderer::LineStyle selected;
    selected.color = glm::vec3(1.0f);
    selected.width_px = 3.0f * ui_.line_width + 2.0f;
    selected.outline_px = 1.5f;
    renderer_->draw_lines(t, vp, gpu_->selected_uv(slot), selected);
    return;
  }
  const int camera = shows_both_slots(ui_.layout) ? slot : 0;
  const ViewTransform t = transform_3d(cameras_.camera(camera), vp);
  const ControlAvailability avail = control_availability(ui_, scene_facts());
  const bool shows_cut = cut_shown(v);
  bool any_class = false;
  for (int k = 0; k < 4; ++k) any_class |= ui_.show_class[k] && avail.classes.enabled;
  if (part != ViewPart::Own) {
    // The exact isolines, when the field has them for this count, instead of the shader's.
    const bool exact_isolines_drawn = style.isolines && exact_isolines() && !isoline_gpu_->empty();
    SurfaceStyle surface_style = style;
    surface_style.isolines = style.isolines && !exact_isolines_drawn;
    renderer_->draw_surface(t, vp, surface, slot, surface_style);
    if (exact_isolines_drawn) isoline_gpu_->draw(*renderer_, t, vp, style.iso_width);
    // Classes thin, under the cut; Ê paler when a cut is shown too (the paper's yellow is also the
    // original's cut). Ê and Ẽ first, then the raw detections (green, blue) narrower on top: Ẽ is
    // pruned from green ∪ blue, so its edges show as a red rim around their green or blue line.
    static constexpr int kOrder[4] = {kYellow, kRed, kBlue, kGreen};
    for (int k : kOrder) {
      if (!ui_.show_class[k] || !avail.classes.enabled) continue;
      const glm::vec3 colour = (k == kYellow && shows_cut && !cb) ? palette::kPaleYellow : palette::class_colour(k, cb);
      if (k == kGreen || k == kBlue) {
        renderer_->draw_thin_lines(t, vp, gpu_->class_lines(k), colour);  // one pixel
        continue;
      }
      Renderer::LineStyle ls;
      ls.color = colour;
      ls.width_px = k == kRed ? 0.8f * ui_.line_width : 0.65f * ui_.line_width;
      // Hard-edged, so that where sets overlap each keeps its colour instead of blending into one the
      // legend does not have.
      ls.hard_edge = true;
      renderer_->draw_lines(t, vp, gpu_->class_lines(k), ls);
    }
  }
  if (part == ViewPart::Shared) return;
  if (shows_cut) {
    // The cut: a thick line with a dark rim (a tube), in its method's colour, or by segment where
    // the UV map is beside it (the same colours as the map's boundary).
    Renderer::LineStyle ls;
    ls.color = palette::cut_colour(ui_.slot_method[v.slot], cb);
    ls.width_px = 1.5f * ui_.line_width + 2.5f;
    ls.outline_px = 1.25f;
    ls.hard_edge = any_class;
    ls.per_segment = ui_.cut_by_segment || ui_.layout == Layout::Grid;
    renderer_->draw_lines(t, vp, gpu_->cut_lines(v.slot), ls);
  }
  Renderer::LineStyle selected;
  selected.color = glm::vec3(1.0f);
  selected.width_px = 3.0f * ui_.line_width + 2.0f;
  selected.outline_px = 1.5f;
  renderer_->draw_lines(t, vp, gpu_->selected_3d(), selected);
  if (ui_.show_candidates && scene_->source_search)
    renderer_->draw_marker(t, gpu_->candidates(), 16.0f, palette::kCandidate);
  if (ui_.show_marker && model_load_.show_current_source()) renderer_->draw_marker(t, gpu_->marker(), 14.0f);
}

bool App::second_view_copies_first(const Viewport& vp0, const Viewport& vp1) const {
  if (layout_.count != 2 || !scene_ || !scene_->model || !gpu_) return false;
  const ViewCell& a = layout_.views[0];
  const ViewCell& b = layout_.views[1];
  if (a.uv || b.uv || a.slot < 0 || b.slot < 0) return false;
  if (vp0.width != vp1.width || vp0.height != vp1.height) return false;
  // Per-slot colourings (UVs, stretch) differ between the two views.
  const SurfaceStyle sa = view_style(a);
  if (!(sa == view_style(b)) || sa.color == ColorMode::Checkerboard || sa.color == ColorMode::Stretch) return false;
  // Ê's colour depends on whether the view shows its cut.
  if (ui_.show_class[kYellow] && cut_shown(a) != cut_shown(b)) return false;
  const int ca = shows_both_slots(ui_.layout) ? a.slot : 0, cb = shows_both_slots(ui_.layout) ? b.slot : 0;
  const ViewTransform ta = transform_3d(cameras_.camera(ca), vp0), tb = transform_3d(cameras_.camera(cb), vp1);
  return ta.model_view == tb.model_view && ta.projection == tb.projection && ta.orthographic == tb.orthographic;
}

void App::draw_views(int fb_w, int fb_h, float px_scale) {
  renderer_->set_scale(px_scale);
  renderer_->begin_view(Viewport{0, 0, fb_w, fb_h}, kSeparator);
  const Viewport vp0 = layout_.count > 0 ? to_viewport(layout_.views[0].area, fb_h, px_scale) : Viewport{};
  const Viewport vp1 = layout_.count > 1 ? to_viewport(layout_.views[1].area, fb_h, px_scale) : Viewport{};
  second_view_copied_ = second_view_copies_first(vp0, vp1);
  if (second_view_copied_) {
    // The shared part once, copied (colour and depth, so the second view's own lines and markers
    // are hidden where its surface hides them), then each view's own part.
    draw_view(layout_.views[0], vp0, ViewPart::Shared);
    glDisable(GL_SCISSOR_TEST);  // the blit's destination is scissored too
    glBlitFramebuffer(vp0.x, vp0.y, vp0.x + vp0.width, vp0.y + vp0.height, vp1.x, vp1.y, vp1.x + vp1.width,
                      vp1.y + vp1.height, GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    glEnable(GL_SCISSOR_TEST);
    draw_view(layout_.views[0], vp0, ViewPart::Own);
    glViewport(vp1.x, vp1.y, vp1.width, vp1.height);
    glScissor(vp1.x, vp1.y, vp1.width, vp1.height);
    draw_view(layout_.views[1], vp1, ViewPart::Own);
  } else {
    for (int i = 0; i < layout_.count; ++i)
      draw_view(layout_.views[i], to_viewport(layout_.views[i].area, fb_h, px_scale));
  }
  glDisable(GL_SCISSOR_TEST);
  glViewport(0, 0, fb_w, fb_h);
  glBindVertexArray(0);
}

WindowCacheFrame App::window_cache_frame(int fb_h, float px_scale) const {
  WindowCacheFrame f;
  f.background = kSeparator;
  for (int i = 0; i < layout_.count; ++i) {
    const Viewport vp = to_viewport(layout_.views[i].area, fb_h, px_scale);
    f.live.push_back(PixelBox{vp.x, vp.y, vp.x + vp.width, vp.y + vp.height});
  }
  return f;
}

void App::render_offscreen(int width, int height, float scale, bool with_panels, std::vector<uint8_t>& rgba) {
  offscreen_->resize(width, height);
  offscreen_->bind();
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(width / scale, height / scale);
  io.DisplayFramebufferScale = ImVec2(scale, scale);
  io.DeltaTime = 1.0f / 60.0f;
  io.FontGlobalScale = 1.0f;
  offscreen_frame_ = true;
  // Three passes: ImGui sizes auto-resizing windows in their first frame and shows them in the next.
  for (int pass = 0; pass < 3; ++pass) {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    build_ui(with_panels, scale);
    ImGui::Render();
  }
  offscreen_frame_ = false;
  draw_views(width, height, scale);
  imgui_renderer_->draw(ImGui::GetDrawData());
  glFinish();
  offscreen_->read_rgba(rgba);
  OffscreenTarget::bind_default();
}

void App::take_ui_screenshot() {
  int w, h;
  glfwGetFramebufferSize(window_, &w, &h);
  const float s = static_cast<float>(ui_.screenshot_scale);
  const Layout saved_layout = ui_.layout;
  const int saved_method = ui_.single_method;
  const CameraState saved_camera = cameras_.camera(0).state();
  const ViewCell hovered = hover_view_ < layout_.count ? layout_.views[hover_view_] : ViewCell{};
  if (shows_both_slots(ui_.layout) && !ui_.screenshot_pair) {
    // Only the view under the mouse, alone in the picture, from its own camera.
    ui_.layout = hovered.uv ? Layout::UV : Layout::Single;
    ui_.single_method = hovered.slot < 0 ? 0 : hovered.slot;
    cameras_.camera(0).set_state(cameras_.camera(ui_.single_method).state());
  }
  try {
    const std::string path = unique_output_path(ui_.screenshot_path).string();
    render_offscreen(static_cast<int>(w * s), static_cast<int>(h * s), s, ui_.screenshot_ui, pixels_);
    write_png_atomically(path, static_cast<int>(w * s), static_cast<int>(h * s), pixels_);
    notify_written(path);
  } catch (const std::exception& e) {
    error_message_ = e.what();
    error_pending_ = true;
    error_from_job_ = false;
  }
  ui_.layout = saved_layout;
  ui_.single_method = saved_method;
  cameras_.camera(0).set_state(saved_camera);
  cameras_.changed(0);
}

void App::take_report() {
  try {
    const std::string png = unique_output_path("hcut-report.png").string();
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    export_report(png, w, h, 1.0f);
    notify_written(png);
  } catch (const std::exception& e) {
    error_message_ = e.what();
    error_pending_ = true;
    error_from_job_ = false;
  }
}

}  // namespace hcut::view
