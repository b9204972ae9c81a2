#include "viewer/app.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include "viewer/gl.h"  // before GLFW: GL prototypes, GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "viewer/output_path.h"
#include "viewer/palette.h"

namespace hcut::view {
namespace {
constexpr double kClickSlopPx = 4.0;  // a press-release moving less than this is a click (pick)

void glfw_error(int code, const char* text) { std::fprintf(stderr, "hcut-view: GLFW error %d: %s\n", code, text); }

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

void on_drop(GLFWwindow* window, int count, const char** paths) {
  auto* app = static_cast<App*>(glfwGetWindowUserPointer(window));
  for (int i = 0; i < count; ++i) app->dropped_.emplace_back(paths[i]);
}

// Installed before ImGui's backend, which chains to it: every press reaches the queue, however short.
void on_key(GLFWwindow* window, int key, int scancode, int action, int mods) {
  static_cast<App*>(glfwGetWindowUserPointer(window))->keys_.on_key(key, scancode, action, mods);
}

App::App(ViewOptions options) : options_(std::move(options)), ui_(initial_ui_state(options_)) {}

App::~App() {
  // GPU objects go before the context.
  renderer_.reset();
  surface_.reset();
  for (auto& l : class_lines_) l.reset();
  for (auto& l : cut_lines_) l.reset();
  for (auto& l : uv_boundary_) l.reset();
  marker_.reset();
  offscreen_.reset();
  if (imgui_ready_) {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

void App::init_window(bool visible) {
  glfwSetErrorCallback(glfw_error);
  if (!glfwInit()) throw std::runtime_error("cannot initialize GLFW (is there a display? try xvfb-run)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_SAMPLES, 0);
  window_ = glfwCreateWindow(options_.width, options_.height, "hcut-view", nullptr, nullptr);
  if (!window_) throw std::runtime_error("cannot create an OpenGL 3.3 core window");
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(options_.headless() ? 0 : 1);
  glfwSetWindowUserPointer(window_, this);
  glfwSetDropCallback(window_, on_drop);
  glfwSetKeyCallback(window_, on_key);
}

void App::init_gl() {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini next to whatever the user runs from
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window_, !options_.headless());
  ImGui_ImplOpenGL3_Init("#version 330 core");
  imgui_ready_ = true;
  renderer_ = std::make_unique<Renderer>();
  surface_ = std::make_unique<GpuSurface>();
  for (auto& l : class_lines_) l = std::make_unique<GpuLines>();
  for (auto& l : cut_lines_) l = std::make_unique<GpuLines>();
  for (auto& l : uv_boundary_) l = std::make_unique<GpuLines>();
  marker_ = std::make_unique<GpuLines>();
  offscreen_ = std::make_unique<OffscreenTarget>();
}

int App::run() {
  if (options_.headless()) {
    init_window(options_.benchmark_frames > 0);
    init_gl();
    if (options_.benchmark_frames > 0) return run_benchmark_frames();
    if (options_.benchmark_pick) return run_benchmark_pick();
    return run_headless();
  }
  init_window(true);
  init_gl();
  return run_interactive();
}

// ---- Jobs ------------------------------------------------------------------------------------------

void App::request_open(const std::string& path) {
  ComputeRequest r;
  r.path = path;
  // The frame benchmark without --source measures plain shading (no field to wait for).
  // The pick benchmark starts from no field (every pick is a fresh click).
  if (!(options_.benchmark_frames > 0 && !options_.source) && !options_.benchmark_pick)
    r.source = options_.source.value_or(0);
  r.run_methods = options_.headless() ? options_.method != ViewMethod::Field || options_.view == ViewKind::UV
                                      : ui_.auto_cuts;
  r.classes = ui_.locus_classes ? ClassRule::Locus : ClassRule::Paper;
  r.methods = ui_.slot_method;
  job_path_ = path.empty() ? kBuiltinModelName : path;
  job_id_ = worker_.submit(make_compute_job(std::move(r)));
  job_status_.started("opening " + job_path_);
  model_load_.started();
  pick_source_ = -1;
}

void App::request_source(int source) {
  if (!scene_ || !scene_->model) return;
  ComputeRequest r;
  r.model = scene_->model;
  r.source = source;
  r.run_methods = ui_.auto_cuts;
  r.classes = ui_.locus_classes ? ClassRule::Locus : ClassRule::Paper;
  r.methods = ui_.slot_method;
  job_path_ = scene_->model->path;
  job_id_ = worker_.submit(make_compute_job(std::move(r)));
  job_status_.started("computing from v_s = " + std::to_string(source));
  ui_.source_edit = source;
}

void App::slot_methods_changed() {
  if (!scene_) return;
  apply_scene(scene_);
  const bool lacking = !scene_->method(ui_.slot_method[0]) || !scene_->method(ui_.slot_method[1]);
  if (lacking && scene_->field && !worker_.busy()) request_source(scene_->field->source);
}

void App::poll_worker() {
  std::optional<SceneWorker::Outcome> out = worker_.take();
  if (!out) return;
  if (!out->error.empty()) {
    // The loader's messages already begin with the file name.
    const std::string& e = out->error;
    error_message_ = e.rfind(job_path_, 0) == 0 ? e : job_path_ + ": " + e;
    error_pending_ = true;
    error_from_job_ = true;
    job_status_.finished("failed: " + error_message_);
    model_load_.ended_without_model();  // the previous model stays, with its v_s
    return;
  }
  if (out->value) apply_scene(out->value);
  if (out->final) job_status_.finished("done");
}

void App::apply_scene(std::shared_ptr<const SceneData> scene) {
  const bool new_model = scene->model.get() != uploaded_model_;
  if (new_model) {
    surface_->set_model(*scene->model);
    cameras_.fit(scene->model->lo, scene->model->hi);
    uploaded_model_ = scene->model.get();
    uploaded_field_ = uploaded_classes_ = nullptr;
    uploaded_methods_[0] = uploaded_methods_[1] = nullptr;
    uploaded_params_[0] = uploaded_params_[1] = nullptr;
    model_load_.model_arrived();
    last_click_to_isolines_ms_ = -1;
    if (scene->model->path != kBuiltinModelName && !options_.headless()) recent_.add(scene->model->path);
    browser_.set_directory(std::filesystem::path(scene->model->path).parent_path().empty()
                               ? std::filesystem::current_path()
                               : std::filesystem::path(scene->model->path).parent_path());
  }
  if (scene->field.get() != uploaded_field_) {
    surface_->set_distance(scene->field.get());
    uploaded_field_ = scene->field.get();
    if (scene->field) {
      const float maxd = static_cast<float>(std::max(scene->field->max_distance, 1e-12));
      ui_.style.max_distance = maxd;
      ui_.style.iso_spacing = maxd / static_cast<float>(std::max(ui_.iso_count, 1));
      const int s = scene->field->source;
      ui_.source_edit = s;
      std::vector<glm::vec3> p;
      if (s >= 0 && s < scene->model->n_vertices) {
        const Vec3& q = scene->model->mesh.point(scene->model->mesh.vertex_handle(s));
        p.emplace_back(float(q[0]), float(q[1]), float(q[2]));
      }
      marker_->set(p);
    } else {
      marker_->clear();
    }
  }
  if (scene->classes.get() != uploaded_classes_) {
    for (int k = 0; k < kEdgeClassCount; ++k) {
      if (scene->classes) class_lines_[k]->set(scene->classes->segments[k]);
      else class_lines_[k]->clear();
    }
    uploaded_classes_ = scene->classes.get();
  }
  for (int m = 0; m < 2; ++m) {
    const MethodDisplay* md = scene->method(ui_.slot_method[m]);
    if (md != uploaded_methods_[m]) {
      if (md) cut_lines_[m]->set(md->cut_segments);
      else cut_lines_[m]->clear();
      uploaded_methods_[m] = md;
    }
  }
  scene_ = std::move(scene);
  upload_params();
}

// UV / stretch buffers of both slots for the chosen boundary shape; uploads only on change.
void App::upload_params() {
  if (!scene_) return;
  for (int m = 0; m < 2; ++m) {
    const MethodDisplay* md = scene_->method(ui_.slot_method[m]);
    const ParamDisplay* p = md ? md->param(ui_.param_circle) : nullptr;
    if (p == uploaded_params_[m] && ui_.param_circle == uploaded_param_circle_) continue;
    surface_->set_param(m, p);
    if (p) uv_boundary_[m]->set(p->boundary_segments);
    else uv_boundary_[m]->clear();
    uploaded_params_[m] = p;
  }
  uploaded_param_circle_ = ui_.param_circle;
}

// ---- Views -----------------------------------------------------------------------------------------

int App::layout_views(int fb_w, int fb_h, float px_scale, std::array<ViewSlot, 2>& out) const {
  if (ui_.layout == Layout::SideBySide) {
    // The numbers go under each view, so the views start above them.
    const int half = fb_w / 2;
    const int under = std::min(static_cast<int>(std::lround(112.0f * px_scale)), fb_h / 3);
    out[0] = {Viewport{0, under, half, fb_h - under}, 0, 0, false};
    out[1] = {Viewport{half, under, fb_w - half, fb_h - under}, 1, 1, false};
    return 2;
  }
  if (ui_.layout == Layout::UV) {
    // Room for the numbers below and the colour bar on the right.
    const int under = std::min(static_cast<int>(std::lround(112.0f * px_scale)), fb_h / 3);
    const int right = std::min(static_cast<int>(std::lround(150.0f * px_scale)), fb_w / 3);
    out[0] = {Viewport{0, under, fb_w - right, fb_h - under}, 0, ui_.single_method < 0 ? 1 : ui_.single_method, true};
    return 1;
  }
  // A method's view keeps room for its numbers below; the field view uses the whole window.
  const int under = ui_.single_method >= 0 ? std::min(static_cast<int>(std::lround(112.0f * px_scale)), fb_h / 3) : 0;
  out[0] = {Viewport{0, under, fb_w, fb_h - under}, 0, ui_.single_method, false};
  return 1;
}

void App::draw_view(const ViewSlot& v) {
  renderer_->begin_view(v.vp, palette::kBackground);
  if (!scene_ || !scene_->model) return;
  const int slot = v.method >= 0 ? v.method : 0;
  SurfaceStyle style = ui_.style;
  if ((style.color == ColorMode::Checkerboard || style.color == ColorMode::Stretch) && !surface_->has_param(slot))
    style.color = surface_->has_distance() ? ColorMode::Distance : ColorMode::Plain;
  if (style.color == ColorMode::Distance && !surface_->has_distance()) style.color = ColorMode::Plain;
  style.isolines = style.isolines && isolines_drawn_with(style.color);
  if (style.color == ColorMode::Stretch) {
    const MethodDisplay* md = scene_->method(ui_.slot_method[slot]);
    if (const ParamDisplay* p = md ? md->param(ui_.param_circle) : nullptr) style.stretch_max = p->stretch_max_shown;
  }
  if (v.uv) {
    const MethodDisplay* md = scene_->method(ui_.slot_method[slot]);
    const ParamDisplay* p = md ? md->param(ui_.param_circle) : nullptr;
    if (!p) return;
    const ViewTransform t = transform_uv(p->uv_lo, p->uv_hi, v.vp);
    style.uv_layout = true;
    style.isolines = style.isolines && style.color == ColorMode::Distance;
    renderer_->draw_surface(t, v.vp, *surface_, slot, style);
    renderer_->draw_lines(t, v.vp, *uv_boundary_[slot], palette::kUVBoundary, ui_.line_width);
    return;
  }
  const ViewTransform t = transform_3d(cameras_.camera(v.camera), v.vp);
  renderer_->draw_surface(t, v.vp, *surface_, slot, style);
  const bool cut_shown = v.method >= 0 && ui_.show_cut[v.method] && cut_lines_[v.method]->count() > 0;
  // Classes under the cut; Ê paler when a cut (yellow for the original method) is shown too.
  static constexpr glm::vec3 kClassColour[4] = {palette::kGreen, palette::kBlue, palette::kRed, palette::kYellow};
  // Ê and Ẽ first, then the raw detections (green, blue) narrower on top, so all stay visible.
  static constexpr int kOrder[4] = {kYellow, kRed, kBlue, kGreen};
  const bool classes_shown = control_availability(ui_, scene_facts()).classes.enabled;
  // Hard-edged (no anti-aliased rim) while classes are shown, so that where sets overlap each keeps
  // its colour (a blue core in a red line) instead of blending into one the legend does not have.
  bool any_class = false;
  for (int k : kOrder) {
    if (!ui_.show_class[k] || !classes_shown) continue;
    any_class = true;
    const glm::vec3 c = (k == kYellow && cut_shown) ? palette::kPaleYellow : kClassColour[k];
    const float w = k == kRed ? ui_.line_width : k == kYellow ? 0.75f * ui_.line_width : 0.55f * ui_.line_width;
    renderer_->draw_lines(t, v.vp, *class_lines_[k], c, w, 1.0f, true);
  }
  if (cut_shown && shown_value(ui_.show_cut[v.method], control_availability(ui_, scene_facts()).cut[v.method]))
    renderer_->draw_lines(t, v.vp, *cut_lines_[v.method], palette::cut_colour(ui_.slot_method[v.method]),
                          ui_.line_width * 1.2f, 1.0f, any_class);
  if (ui_.show_marker && model_load_.show_current_source()) renderer_->draw_marker(t, *marker_, 14.0f);
}

void App::draw_views(int fb_w, int fb_h, float scale) {
  renderer_->set_scale(scale);
  renderer_->begin_view(Viewport{0, 0, fb_w, fb_h}, palette::kBackground);
  std::array<ViewSlot, 2> views;
  const int n = layout_views(fb_w, fb_h, scale, views);
  for (int i = 0; i < n; ++i) draw_view(views[i]);
  glDisable(GL_SCISSOR_TEST);
  glViewport(0, 0, fb_w, fb_h);
  glBindVertexArray(0);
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
  // Three passes: ImGui sizes auto-resizing windows in their first frame and shows them in the next;
  // the info boxes are placed from their sizes in the frame before.
  for (int pass = 0; pass < 3; ++pass) {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    build_ui(with_panels, scale);
    ImGui::Render();
  }
  offscreen_frame_ = false;
  draw_views(width, height, scale);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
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
  if (ui_.layout == Layout::SideBySide && !ui_.screenshot_pair) {
    // Only the view under the mouse, alone in the picture, from its own camera.
    ui_.layout = Layout::Single;
    ui_.single_method = hover_view_;
    cameras_.camera(0).set_state(cameras_.camera(hover_view_).state());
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

// ---- Input -----------------------------------------------------------------------------------------

void App::pick_at(double fb_x, double fb_y) {
  if (!scene_ || !scene_->model) return;
  int fb_w, fb_h;
  glfwGetFramebufferSize(window_, &fb_w, &fb_h);
  int win_w, win_h;
  glfwGetWindowSize(window_, &win_w, &win_h);
  std::array<ViewSlot, 2> views;
  const int n = layout_views(fb_w, fb_h, win_h > 0 ? float(fb_h) / win_h : 1.0f, views);
  const double gl_y = fb_h - fb_y;
  for (int i = 0; i < n; ++i) {
    const Viewport& vp = views[i].vp;
    if (views[i].uv || fb_x < vp.x || fb_x >= vp.x + vp.width || gl_y < vp.y || gl_y >= vp.y + vp.height) continue;
    const Ray ray = cameras_.camera(views[i].camera)
                        .ray_through_pixel(fb_x - vp.x, (vp.y + vp.height) - gl_y, vp.width, vp.height);
    const auto hit = scene_->model->bvh.intersect(ray);
    if (!hit) return;
    const int v = scene_->model->bvh.nearest_vertex(*hit);
    pick_time_ = std::chrono::steady_clock::now();
    pick_source_ = v;
    request_source(v);
    return;
  }
}

void App::handle_input() {
  ImGuiIO& io = ImGui::GetIO();
  for (const std::string& p : dropped_) request_open(p);
  dropped_.clear();
  int win_w, win_h, fb_w, fb_h;
  glfwGetWindowSize(window_, &win_w, &win_h);
  glfwGetFramebufferSize(window_, &fb_w, &fb_h);
  const double sx = win_w > 0 ? double(fb_w) / win_w : 1.0, sy = win_h > 0 ? double(fb_h) / win_h : 1.0;
  const double mx = io.MousePos.x * sx, my = io.MousePos.y * sy;
  if (ui_.layout == Layout::SideBySide) hover_view_ = mx < fb_w / 2 ? 0 : 1;
  else hover_view_ = 0;
  const int cam = ui_.layout == Layout::SideBySide ? hover_view_ : 0;
  const double view_h = fb_h;

  if (!io.WantCaptureMouse && ui_.layout != Layout::UV) {
    Camera& c = cameras_.camera(cam);
    bool changed = false;
    const ImVec2 d = io.MouseDelta;
    const bool pan_mod = io.KeyShift || io.KeyCtrl;
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left, kClickSlopPx) && (d.x != 0 || d.y != 0)) {
      if (pan_mod) c.pan(d.x * sx, d.y * sy, view_h);
      else c.orbit(d.x * sx, d.y * sy, view_h);
      changed = true;
    }
    if ((ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0.0f) || ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0.0f)) &&
        (d.x != 0 || d.y != 0)) {
      c.pan(d.x * sx, d.y * sy, view_h);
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
    if (changed) cameras_.changed(cam);
    if (ImGui::IsMouseReleased(ImGuiMouseButton_Left) && !pan_mod) {
      const ImVec2 drag = ImGui::GetMouseDragDelta(ImGuiMouseButton_Left, 0.0f);
      if (std::hypot(drag.x, drag.y) < kClickSlopPx) pick_at(mx, my);
    }
  }
  for (Action a : keys_.take(io.WantCaptureKeyboard)) apply_action(a, cam);
}

void App::apply_action(Action a, int cam) {
  Camera& c = cameras_.camera(cam);
  switch (a) {
    case Action::FitModel:
      if (scene_ && scene_->model) cameras_.fit(scene_->model->lo, scene_->model->hi);
      break;
    case Action::ResetCamera: cameras_.reset(); break;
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
    case Action::CycleMethod: ui_.single_method = ui_.single_method >= 1 ? -1 : ui_.single_method + 1; break;
    case Action::CycleColour:
      ui_.style.color = static_cast<ColorMode>((static_cast<int>(ui_.style.color) + 1) % 4);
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

// ---- Loops -----------------------------------------------------------------------------------------

int App::run_interactive() {
  request_open(options_.mesh_path);
  if (!options_.camera_json.empty()) ui_.camera_path = options_.camera_json;
  auto last = std::chrono::steady_clock::now();
  double fps_accum = 0;
  int fps_frames = 0;
  while (!glfwWindowShouldClose(window_)) {
    // Idle: wait for events (with a timeout so progress bars still move); busy: keep drawing.
    if (worker_.busy() || ImGui::IsMouseDragging(0) || ImGui::IsMouseDragging(1)) glfwPollEvents();
    else glfwWaitEventsTimeout(0.1);
    poll_worker();
    {
      const bool busy = worker_.busy();
      job_status_.update(busy, worker_.progress().step(), worker_.progress().fraction());
      if (!busy) model_load_.ended_without_model();  // a load that ended without a model (cancelled) leaves the old one
    }
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    handle_input();
    upload_params();
    build_ui(ui_.show_panel, 1.0f);
    ImGui::Render();
    int fb_w, fb_h;
    glfwGetFramebufferSize(window_, &fb_w, &fb_h);
    OffscreenTarget::bind_default();
    draw_views(fb_w, fb_h, 1.0f);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    glfwSwapBuffers(window_);
    if (pick_source_ >= 0 && scene_ && scene_->field && scene_->field->source == pick_source_) {
      glFinish();
      last_click_to_isolines_ms_ = ms_since(pick_time_);
      pick_source_ = -1;
    }
    for (; screenshots_requested_ > 0; --screenshots_requested_) take_ui_screenshot();  // each press is one file
    const auto now = std::chrono::steady_clock::now();
    fps_accum += std::chrono::duration<double>(now - last).count();
    last = now;
    if (++fps_frames == 20) {
      fps_ = fps_frames / std::max(fps_accum, 1e-9);
      fps_frames = 0;
      fps_accum = 0;
    }
  }
  return 0;
}

// Headless modes: opens options_.mesh_path in the worker, waits for it (the UI thread only waits)
// and shows the result; on failure prints "hcut-view: error: <file>: <what>" and returns false.
bool App::open_and_wait() {
  request_open(options_.mesh_path);
  worker_.wait_idle();
  std::optional<SceneWorker::Outcome> out = worker_.take();
  if (!out || !out->error.empty() || !out->value) {
    const std::string e = out && !out->error.empty() ? out->error : "no result";
    std::fprintf(stderr, "hcut-view: error: %s\n", (e.rfind(job_path_, 0) == 0 ? e : job_path_ + ": " + e).c_str());
    return false;
  }
  apply_scene(out->value);
  job_status_.finished("done");
  return true;
}

// Loads and computes in the worker, then draws one frame offscreen.
int App::run_headless() {
  if (!open_and_wait()) return 1;
  const bool need_cuts = options_.method != ViewMethod::Field || options_.view == ViewKind::UV;
  if (need_cuts) {
    auto missing = [&](int slot) { return scene_->method(ui_.slot_method[slot]) == nullptr; };
    const int shown = ui_.single_method < 0 ? 1 : ui_.single_method;  // the UV view's slot without a method
    if (options_.method == ViewMethod::Compare ? missing(0) || missing(1) : missing(shown)) {
      std::fprintf(stderr, "hcut-view: error: %s: the pipeline returned no cut for the requested method\n",
                   job_path_.c_str());
      return 1;
    }
  }
  if (!options_.camera_json.empty()) {
    try {
      std::ifstream in(options_.camera_json);
      if (!in) throw InputError(options_.camera_json + ": cannot read the camera file");
      std::stringstream ss;
      ss << in.rdbuf();
      cameras_.camera(0).set_state(camera_from_json(ss.str(), options_.camera_json));
      cameras_.changed(0);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "hcut-view: error: %s\n", e.what());
      return 1;
    }
  }
  const int w = options_.width * options_.scale, h = options_.height * options_.scale;
  try {
    render_offscreen(w, h, static_cast<float>(options_.scale), options_.screenshot_ui, pixels_);
    write_png_atomically(options_.screenshot, w, h, pixels_);
    if (!options_.ui_report.empty()) write_ui_report(options_.ui_report);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hcut-view: error: %s\n", e.what());
    return 1;
  }
  if (!options_.export_obj.empty()) {
    ui_.export_path = options_.export_obj;
    ui_.export_method = options_.method == ViewMethod::Gu2002 ? 0 : 1;
    if (!export_cut_mesh()) {
      std::fprintf(stderr, "hcut-view: error: %s\n", error_message_.c_str());
      return 1;
    }
  }
  return 0;
}

// Orbits the camera by a fixed step per frame in a visible window (swap interval 0) and prints
// the frame rate: the "fps while orbiting" measurement.
int App::run_benchmark_frames() {
  if (!open_and_wait()) return 1;
  int fb_w, fb_h;
  glfwGetFramebufferSize(window_, &fb_w, &fb_h);
  auto frame = [&] {
    glfwPollEvents();
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    build_ui(ui_.show_panel, 1.0f);
    ImGui::Render();
    OffscreenTarget::bind_default();
    draw_views(fb_w, fb_h, 1.0f);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    glfwSwapBuffers(window_);
  };
  // The same orbit with each surface style, in the same run (so machine load hits all alike).
  struct Config {
    const char* name;
    bool isolines, wireframe, panel;
  };
  const Config configs[] = {{"isolines", true, false, true},
                            {"isolines + wireframe", true, true, true},
                            {"isolines, no panel", true, false, false}};
  const auto& m = *scene_->model;
  for (const Config& cfg : configs) {
    ui_.style.isolines = cfg.isolines;
    ui_.style.wireframe = cfg.wireframe;
    ui_.show_panel = cfg.panel;
    for (int i = 0; i < 3; ++i) frame();  // warm-up (shader compilation, first uploads)
    glFinish();
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < options_.benchmark_frames; ++i) {
      cameras_.camera(0).orbit(8.0, 1.0, fb_h);
      cameras_.changed(0);
      frame();
    }
    glFinish();
    const double s = ms_since(t0) / 1000.0;
    std::printf("benchmark: %s: %d faces, %dx%d, %s: %d frames orbiting in %.3f s: %.2f fps (%.1f ms/frame)\n",
                m.path.c_str(), m.n_faces, fb_w, fb_h, cfg.name, options_.benchmark_frames, s,
                options_.benchmark_frames / s, 1000.0 * s / options_.benchmark_frames);
  }
  return 0;
}

// Simulates clicks at several pixels: ray cast, geodesic job in the worker, upload, one drawn frame.
int App::run_benchmark_pick() {
  options_.method = ViewMethod::Field;
  ui_.auto_cuts = false;
  if (!open_and_wait()) return 1;
  const int w = options_.width, h = options_.height;
  render_offscreen(w, h, 1.0f, false, pixels_);  // warm-up
  // Spread over the view (a torus seen from above has nothing at the centre).
  const double px[5][2] = {{0.5, 0.5}, {0.3, 0.5}, {0.7, 0.5}, {0.5, 0.25}, {0.5, 0.75}};
  std::vector<double> total;
  for (const auto& p : px) {
    const auto t0 = std::chrono::steady_clock::now();
    const Ray ray = cameras_.camera(0).ray_through_pixel(p[0] * w, p[1] * h, w, h);
    const auto hit = scene_->model->bvh.intersect(ray);
    if (!hit) continue;
    const int v = scene_->model->bvh.nearest_vertex(*hit);
    const double pick_ms = ms_since(t0);
    request_source(v);
    worker_.wait_idle();
    auto o = worker_.take();
    if (!o || !o->value) continue;
    const double compute_ms = ms_since(t0) - pick_ms;
    apply_scene(o->value);
    render_offscreen(w, h, 1.0f, false, pixels_);
    const double all = ms_since(t0);
    total.push_back(all);
    std::printf("benchmark: pick v_s=%d: ray cast %.2f ms, geodesic job %.1f ms (geodesic %.1f ms), "
                "upload+draw+readback %.1f ms, click-to-isolines %.1f ms\n",
                v, pick_ms, compute_ms, 1000.0 * scene_->field->time_s, all - pick_ms - compute_ms, all);
  }
  if (total.empty()) {
    std::fprintf(stderr, "hcut-view: error: no pick hit the model\n");
    return 1;
  }
  std::sort(total.begin(), total.end());
  std::printf("benchmark: %s: %d faces: median click-to-isolines %.1f ms over %zu picks\n",
              scene_->model->path.c_str(), scene_->model->n_faces, total[total.size() / 2], total.size());
  return 0;
}

}  // namespace hcut::view
