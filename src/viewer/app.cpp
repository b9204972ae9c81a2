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

#include <filesystem>

#include "mesh/mesh_io.h"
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
  imgui_renderer_.reset();
  gpu_.reset();
  isoline_gpu_.reset();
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
  imgui_renderer_ = std::make_unique<ImGuiRenderer>();
  gpu_ = std::make_unique<SceneGpu>();
  isoline_gpu_ = std::make_unique<IsolineGpu>();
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
  r.run_methods =
      options_.headless() ? options_.method != ViewMethod::Field || options_.view == ViewKind::UV : ui_.auto_cuts;
  r.classes = ui_.locus_classes ? ClassRule::Locus : ClassRule::Paper;
  r.methods = ui_.slot_method;
  r.distances = tree_distances(ui_);
  r.approximate = ui_.approximate;
  r.isolines = ui_.iso_count;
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
  r.distances = tree_distances(ui_);
  r.approximate = ui_.approximate;
  r.isolines = ui_.iso_count;
  job_path_ = scene_->model->path;
  job_id_ = worker_.submit(make_compute_job(std::move(r)));
  job_status_.started("computing from v_s = " + std::to_string(source));
  ui_.source_edit = source;
}

void App::request_source_search() {
  if (!scene_ || !scene_->model) return;
  SourceSearchRequest r;
  r.scene = scene_;
  r.candidates = std::clamp(ui_.suggest_candidates, 1, 64);
  r.methods = ui_.slot_method;
  r.classes = ui_.locus_classes ? ClassRule::Locus : ClassRule::Paper;
  r.distances = tree_distances(ui_);
  r.approximate = ui_.approximate;
  job_path_ = scene_->model->path;
  const std::string what = "suggest v_s: " + std::to_string(r.candidates) + " candidates";
  job_id_ = worker_.submit(make_source_search_job(std::move(r)));
  job_status_.started(what);
}

void App::request_geometry_image() {
  if (!scene_ || !scene_->result) return;
  GeometryImageRequest r;
  r.scene = scene_;
  r.size = ui_.geometry_image_size;
  r.methods = ui_.slot_method;
  job_path_ = scene_->model->path;
  const std::string what = "geometry image " + std::to_string(r.size) + " x " + std::to_string(r.size);
  job_id_ = worker_.submit(make_geometry_image_job(std::move(r)));
  job_status_.started(what);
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
  const bool new_model = !scene_ || scene->model != scene_->model;
  // The suggest-v_s table stays while v_s changes on the same model (picking a candidate reruns).
  if (!new_model && !scene->source_search && scene_->source_search) {
    auto kept = std::make_shared<SceneData>(*scene);
    kept->source_search = scene_->source_search;
    scene = std::move(kept);
  }
  const bool new_field = !scene_ || scene->field != scene_->field;
  scene_ = std::move(scene);
  if (new_model) {
    model_load_.model_arrived();
    last_click_to_isolines_ms_ = last_click_to_exact_ms_ = -1;
    if (scene_->model->path != kBuiltinModelName && !options_.headless()) recent_.add(scene_->model->path);
    const auto folder = std::filesystem::path(scene_->model->path).parent_path();
    browser_.set_directory(folder.empty() ? std::filesystem::current_path() : folder);
  }
  if (new_field && scene_->field) {
    const float maxd = static_cast<float>(std::max(scene_->field->max_distance, 1e-12));
    ui_.style.max_distance = maxd;
    ui_.source_edit = scene_->field->source;
  }
  if (scene_->field)
    ui_.style.iso_spacing = static_cast<float>(std::max(isoline_range(), 1e-12) / std::max(ui_.iso_count, 1));
  sync_gpu();
  if (new_model) {
    fit_cameras();
    // The camera of the last run, when this is the model it was on (once: later opens fit).
    std::error_code ec;
    const auto abs = std::filesystem::absolute(scene_->model->path, ec).lexically_normal().string();
    if (remembered_camera_ && !ec && remembered_camera_->model == abs) {
      cameras_.camera(0).set_state(remembered_camera_->state);
      cameras_.camera(1).set_state(remembered_camera_->state);
      camera_touched_ = true;
    }
    remembered_camera_.reset();
  }
}

// Brings the GPU copies up to date (slots' methods, shape, palette); uploads only what changed.
void App::sync_gpu() {
  if (!scene_) return;
  isoline_gpu_->sync(exact_isolines() ? scene_->isolines : nullptr);
  const SceneGpu::Changes c = gpu_->sync(*scene_, ui_.slot_method, ui_.param_circle, ui_.colour_blind_palette);
  if (c.model || c.field) selected_edge_.reset();
  // The highlight follows the cuts and the shape (uploaded on a change only, like the rest).
  if (c.model || c.field || c.cuts) gpu_->set_selection(*scene_, selected_edge_);
}

const IsolineDisplay* App::exact_isolines() const {
  if (!scene_ || !scene_->field || !scene_->isolines || scene_->field->approximate) return nullptr;
  const IsolineDisplay& d = *scene_->isolines;
  return d.source == scene_->field->source && d.count == ui_.iso_count ? &d : nullptr;
}

// The exact isolines' range when the field has some (the approximate field's largest distance),
// else the field's own: the shader's isolines use the same spacing, so they stand in for the exact
// ones at the same values.
double App::isoline_range() const {
  if (!scene_ || !scene_->field) return 0;
  const IsolineDisplay* d = scene_->isolines.get();
  if (d && d->source == scene_->field->source && !scene_->field->approximate) return d->range;
  return scene_->field->max_distance;
}

// Isolines shown, an exact field without exact isolines for this count, the worker idle (a job
// running may be the pipeline's: it is not cancelled for this): the exact propagation again for
// the new values, once per field and count. Meanwhile the shader's isolines are drawn.
void App::request_isolines_if_needed() {
  if (!scene_ || !scene_->field || scene_->field->approximate || !ui_.style.isolines || exact_isolines()) return;
  const std::pair<const void*, int> key{scene_->field.get(), ui_.iso_count};
  if (key == isolines_asked_ || worker_.busy()) return;
  isolines_asked_ = key;
  IsolineRequest r;
  r.scene = scene_;
  r.count = ui_.iso_count;
  r.range = isoline_range();
  if (!(r.range > 0)) return;
  job_path_ = scene_->model->path;
  job_id_ = worker_.submit(make_isoline_job(std::move(r)));
  job_status_.started("exact isolines (" + std::to_string(ui_.iso_count) + ")");
}

// Both 3D cameras frame the model at 80% of the first 3D view's height (or width, when that limits).
double App::first_3d_aspect(const ScreenLayout& l) const {
  for (int i = 0; i < l.count; ++i)
    if (!l.views[i].uv) return double(l.views[i].area.w) / std::max(double(l.views[i].area.h), 1.0);
  return 0;
}

void App::fit_cameras() {
  if (!scene_ || !scene_->model) return;
  const ModelData& m = *scene_->model;
  float w = float(options_.width), h = float(options_.height);
  if (!options_.headless()) {
    int ww = 0, wh = 0;
    glfwGetWindowSize(window_, &ww, &wh);
    w = float(std::max(ww, 1)), h = float(std::max(wh, 1));
  }
  const ScreenLayout l = screen(w, h, options_.headless() ? options_.screenshot_ui : ui_.show_panel);
  const double aspect = first_3d_aspect(l);
  cameras_.fit(m.lo, m.hi, m.vertex_position, aspect > 0 ? aspect : 1.0, 0.8);
  uv_camera_ = {};
  camera_touched_ = false;
  fit_aspect_ = aspect;
}

// ---- Loops -----------------------------------------------------------------------------------------

void App::load_settings() {
  const auto path = settings_path();
  std::ifstream in(path);
  if (path.empty() || !in) return;
  std::stringstream text;
  text << in.rdbuf();
  const UiState from_cli = ui_;
  remembered_camera_ = settings_from_text(text.str(), ui_);
  if (options_.method_given || options_.view != ViewKind::Surface3D) {
    ui_.layout = from_cli.layout;
    ui_.single_method = from_cli.single_method;
    ui_.slot_method = from_cli.slot_method;
  }
  if (options_.colour >= 0) {
    ui_.style.color = from_cli.style.color;
    ui_.uv_color = from_cli.uv_color;
  }
  if (options_.wireframe) ui_.style.wireframe = true;
  if (options_.colour_blind) ui_.colour_blind_palette = true;
  if (options_.param_circle) ui_.param_circle = true;
}

void App::save_settings() const {
  const auto path = settings_path();
  if (path.empty()) return;
  std::optional<RememberedCamera> camera;
  if (scene_ && scene_->model && scene_->model->path != kBuiltinModelName) {
    std::error_code ec;
    const auto abs = std::filesystem::absolute(scene_->model->path, ec);
    if (!ec) camera = RememberedCamera{abs.lexically_normal().string(), cameras_.camera(0).state()};
  }
  try {
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    write_file_atomically(path.string(), settings_to_text(ui_, camera));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hcut-view: warning: %s\n", e.what());  // not worth failing the exit for
  }
}

int App::run_interactive() {
  load_settings();
  request_open(options_.mesh_path);
  if (!options_.camera_json.empty()) ui_.camera_path = options_.camera_json;
  auto last = std::chrono::steady_clock::now();
  double fps_accum = 0;
  int fps_frames = 0;
  while (!glfwWindowShouldClose(window_)) {
    // Idle: wait for events (with a timeout so progress bars still move); busy: keep drawing.
    if (worker_.busy() || ImGui::IsMouseDragging(0) || ImGui::IsMouseDragging(1))
      glfwPollEvents();
    else
      glfwWaitEventsTimeout(0.1);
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
    request_isolines_if_needed();
    sync_gpu();
    build_ui(true, 1.0f);
    ImGui::Render();
    int fb_w, fb_h;
    glfwGetFramebufferSize(window_, &fb_w, &fb_h);
    OffscreenTarget::bind_default();
    const float px_scale = fb_w / std::max(ImGui::GetIO().DisplaySize.x, 1.0f);
    draw_views(fb_w, fb_h, px_scale);
    const WindowCacheFrame cache_frame = window_cache_frame(fb_h, px_scale);
    imgui_renderer_->draw(ImGui::GetDrawData(), &cache_frame);
    glfwSwapBuffers(window_);
    // The first isolines of a click (approximate, progressive), then the exact ones (none come
    // after an approximate field when "fast (approximate)" is chosen: the first are final).
    if (pick_source_ >= 0 && scene_ && scene_->field && scene_->field->source == pick_source_) {
      glFinish();
      if (last_click_to_isolines_ms_ < 0) last_click_to_isolines_ms_ = ms_since(pick_time_);
      if (!scene_->field->approximate) last_click_to_exact_ms_ = ms_since(pick_time_);
      if (!scene_->field->approximate || ui_.approximate > 0) pick_source_ = -1;
    }
    for (; screenshots_requested_ > 0; --screenshots_requested_) take_ui_screenshot();  // each press is one file
    for (; reports_requested_ > 0; --reports_requested_) take_report();
    const auto now = std::chrono::steady_clock::now();
    fps_accum += std::chrono::duration<double>(now - last).count();
    last = now;
    if (++fps_frames == 20) {
      fps_ = fps_frames / std::max(fps_accum, 1e-9);
      fps_frames = 0;
      fps_accum = 0;
    }
  }
  save_settings();
  return 0;
}

}  // namespace hcut::view
