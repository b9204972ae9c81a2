// App's headless runners: the screenshot (NOTES.md §2), the export report, and the benchmarks
// (frames while orbiting, click to isolines). The GL context is a hidden window's (or a visible
// one's for the frame benchmark, which measures swaps too).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include <time.h>

#include "viewer/app.h"
#include "viewer/gl.h"  // before GLFW: GL prototypes, GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "viewer/output_path.h"
#include "viewer/report_json.h"

namespace hcut::view {
namespace {
// CPU time of the whole process (every thread: llvmpipe's rasterizer threads too), seconds. On a
// machine shared with other work the wall-clock rate drops while this stays put.
double process_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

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

// --suggest-source K: the search in the worker (as the panel's button), then its table on stdout.
bool App::run_headless_source_search() {
  ui_.suggest_candidates = options_.suggest_source;
  request_source_search();
  worker_.wait_idle();
  std::optional<SceneWorker::Outcome> out = worker_.take();
  if (!out || !out->error.empty() || !out->value || !out->value->source_search) {
    const std::string e = out && !out->error.empty() ? out->error : "no result";
    std::fprintf(stderr, "hcut-view: error: %s: suggest v_s: %s\n", job_path_.c_str(), e.c_str());
    return false;
  }
  apply_scene(out->value);
  job_status_.finished("done");
  const SourceSearchResult& r = scene_->source_search->result;
  std::printf("suggest v_s: %zu candidates:", r.candidates.size());
  for (CutMethod m : r.methods) std::printf(" l2_%s", cut_method_name(m));
  std::printf("\n");
  for (const SourceCandidate& c : r.candidates) {
    std::printf("candidate %d", c.source);
    for (double l2 : c.l2) std::printf(" %.6g", l2);
    std::printf("\n");
  }
  return true;
}

// --geometry-image N: the slots' geometry images in the worker (as the window's Compute button).
bool App::run_headless_geometry_image() {
  ui_.geometry_image_size = options_.geometry_image;
  if (!scene_->result) {
    std::fprintf(stderr, "hcut-view: error: %s: --geometry-image needs the cuts (--method or --view uv)\n",
                 job_path_.c_str());
    return false;
  }
  request_geometry_image();
  worker_.wait_idle();
  std::optional<SceneWorker::Outcome> out = worker_.take();
  if (!out || !out->error.empty() || !out->value || !out->value->geometry_image) {
    const std::string e = out && !out->error.empty() ? out->error : "no result";
    std::fprintf(stderr, "hcut-view: error: %s: geometry image: %s\n", job_path_.c_str(), e.c_str());
    return false;
  }
  apply_scene(out->value);
  job_status_.finished("done");
  const GeometryImageDisplay& g = *scene_->geometry_image;
  for (int slot = 0; slot < 2; ++slot)
    std::printf("geometry image: %s: %d x %d%s\n", cut_method_name(g.methods[slot]), g.size, g.size,
                g.rgb[slot].empty() ? " (no square map)" : "");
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
  if (options_.suggest_source > 0 && !run_headless_source_search()) return 1;
  if (options_.geometry_image > 0 && !run_headless_geometry_image()) return 1;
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
  if (!options_.export_report.empty()) {
    try {
      export_report(options_.export_report, w, h, static_cast<float>(options_.scale));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "hcut-view: error: %s\n", e.what());
      return 1;
    }
    return 0;
  }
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
  // The panel's frame rate is refreshed every 20 frames, as in the interactive loop (so its window
  // changes as often as there).
  auto last = std::chrono::steady_clock::now();
  int fps_frames = 0;
  auto frame = [&] {
    if (++fps_frames == 20) {
      fps_ = fps_frames / std::max(ms_since(last) / 1000.0, 1e-9);
      fps_frames = 0;
      last = std::chrono::steady_clock::now();
    }
    glfwPollEvents();
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    build_ui(true, 1.0f);
    ImGui::Render();
    OffscreenTarget::bind_default();
    const float px_scale = fb_w / std::max(ImGui::GetIO().DisplaySize.x, 1.0f);
    draw_views(fb_w, fb_h, px_scale);
    const WindowCacheFrame cache_frame = window_cache_frame(fb_h, px_scale);
    imgui_renderer_->draw(ImGui::GetDrawData(), &cache_frame);
    glfwSwapBuffers(window_);
  };
  // The same orbit with each style, in the same run (so machine load hits all alike). The layout and
  // what is shown otherwise come from the command line (e.g. --method compare --classes).
  struct Config {
    const char* name;
    bool isolines, wireframe, panel, classes;
  };
  const bool classes =
      ui_.show_class[kRed] || ui_.show_class[kGreen] || ui_.show_class[kBlue] || ui_.show_class[kYellow];
  const std::array<bool, 4> shown_classes = ui_.show_class;
  const Config configs[] = {{"isolines", true, false, true, false},
                            {"isolines + classes", true, false, true, true},
                            {"isolines + wireframe", true, true, true, false},
                            {"isolines + classes, no panel", true, false, false, true}};
  const auto& m = *scene_->model;
  for (const Config& cfg : configs) {
    if (cfg.classes && !classes) continue;
    ui_.style.isolines = cfg.isolines;
    ui_.style.wireframe = cfg.wireframe;
    ui_.show_panel = cfg.panel;
    ui_.show_class = cfg.classes ? shown_classes : std::array<bool, 4>{false, false, false, false};
    for (int i = 0; i < 3; ++i) frame();  // warm-up (shader compilation, first uploads)
    glFinish();
    const auto t0 = std::chrono::steady_clock::now();
    const double cpu0 = process_cpu_s();
    for (int i = 0; i < options_.benchmark_frames; ++i) {
      cameras_.camera(0).orbit(8.0, 1.0, fb_h);
      cameras_.changed(0);
      frame();
    }
    glFinish();
    const double s = ms_since(t0) / 1000.0, cpu = process_cpu_s() - cpu0;
    std::printf(
        "benchmark: %s: %d faces, %dx%d, %d views%s, %s: %d frames orbiting in %.3f s: %.2f fps (%.1f ms/frame, "
        "%.1f ms CPU/frame; ImGui windows copied %d, drawn %d in the last frame)\n",
        m.path.c_str(), m.n_faces, fb_w, fb_h, layout_.count,
        second_view_copied_ ? " (the second copies the first's surface)" : "", cfg.name, options_.benchmark_frames, s,
        options_.benchmark_frames / s, 1000.0 * s / options_.benchmark_frames,
        1000.0 * cpu / options_.benchmark_frames, imgui_renderer_->cache_stats().copied,
        imgui_renderer_->cache_stats().drawn);
  }
  std::printf(
      "benchmark: %s: GPU buffers %.1f MB, %.1f bytes per face (surface, both methods' UV and stretch, lines)\n",
      m.path.c_str(), gpu_->bytes() / 1e6, double(gpu_->bytes()) / std::max(m.n_faces, 1));
  int class_segments = 0;
  for (int k = 0; k < kEdgeClassCount; ++k)
    if (shown_classes[k]) class_segments += gpu_->class_lines(k).count() / 2;
  std::printf("benchmark: %s: segments per view: %d of the classes shown, %d and %d of the two cuts\n", m.path.c_str(),
              class_segments, gpu_->cut_lines(0).count() / 2, gpu_->cut_lines(1).count() / 2);
  const IsolineDisplay* iso = exact_isolines();
  std::printf("benchmark: %s: isolines: %s (%zu segments)\n", m.path.c_str(), iso ? "exact" : "the shader's (linear)",
              iso ? iso->segments.size() / 2 : std::size_t(0));
  return 0;
}

// Simulates clicks at several pixels: ray cast, geodesic job in the worker, upload, one drawn frame;
// timed to the first isolines (the progressive approximate field) and to the exact ones.
int App::run_benchmark_pick() {
  options_.method = ViewMethod::Field;
  ui_.auto_cuts = false;
  if (!open_and_wait()) return 1;
  const int w = options_.width, h = options_.height;
  render_offscreen(w, h, 1.0f, false, pixels_);  // warm-up
  // Spread over the view (a torus seen from above has nothing at the centre).
  const double px[5][2] = {{0.5, 0.5}, {0.3, 0.5}, {0.7, 0.5}, {0.5, 0.25}, {0.5, 0.75}};
  std::vector<double> first_all, exact_all;
  const char* final_name = ui_.approximate > 0 ? "approximate (final)" : "exact";
  for (const auto& p : px) {
    const auto t0 = std::chrono::steady_clock::now();
    const Ray ray = cameras_.camera(0).ray_through_pixel(p[0] * w, p[1] * h, w, h);
    const auto hit = scene_->model->bvh.intersect(ray);
    if (!hit) continue;
    const int v = scene_->model->bvh.nearest_vertex(*hit);
    const double pick_ms = ms_since(t0);
    request_source(v);
    double first_ms = -1, final_ms = -1, first_geodesic_ms = -1, final_geodesic_ms = -1;
    bool first_approximate = false;
    for (bool done = false; !done;) {
      const bool idle = !worker_.busy();
      auto o = worker_.take();
      if (!o) {
        if (idle) break;
        std::this_thread::sleep_for(std::chrono::microseconds(500));
        continue;
      }
      done = o->final;
      if (!o->value || !o->value->field || o->value->field->source != v) continue;
      apply_scene(o->value);
      render_offscreen(w, h, 1.0f, false, pixels_);
      const FieldDisplay& f = *scene_->field;
      if (first_ms < 0)
        first_ms = ms_since(t0), first_geodesic_ms = 1000.0 * f.time_s, first_approximate = f.approximate;
      if (!f.approximate || ui_.approximate > 0) final_ms = ms_since(t0), final_geodesic_ms = 1000.0 * f.time_s;
    }
    if (final_ms < 0) continue;
    first_all.push_back(first_ms);
    exact_all.push_back(final_ms);
    std::printf(
        "benchmark: pick v_s=%d: ray cast %.2f ms, click-to-first-isolines %.1f ms (%s geodesic %.1f ms), "
        "click-to-%s %.1f ms (geodesic %.1f ms)\n",
        v, pick_ms, first_ms, first_approximate ? "approximate" : "exact", first_geodesic_ms, final_name, final_ms,
        final_geodesic_ms);
  }
  if (exact_all.empty()) {
    std::fprintf(stderr, "hcut-view: error: no pick hit the model\n");
    return 1;
  }
  std::sort(first_all.begin(), first_all.end());
  std::sort(exact_all.begin(), exact_all.end());
  std::printf(
      "benchmark: %s: %d faces: median click-to-first-isolines %.1f ms, median click-to-%s %.1f ms over %zu picks\n",
      scene_->model->path.c_str(), scene_->model->n_faces, first_all[first_all.size() / 2], final_name,
      exact_all[exact_all.size() / 2], exact_all.size());
  return 0;
}

void App::export_report(const std::string& png_path, int width, int height, float scale) {
  if (!scene_ || !scene_->result || !scene_->field)
    throw InputError(png_path + ": nothing to report yet (compute both cuts first)");
  const std::string json_path = png_path.substr(0, png_path.size() - 4) + ".json";
  const Layout saved = ui_.layout;
  ui_.layout = Layout::Grid;  // each method's surface above its UV map, the numbers beneath each
  render_offscreen(width, height, scale, false, pixels_);
  ui_.layout = saved;
  // Both outputs are made before either is written, so a failure leaves neither.
  std::ostringstream picture;
  picture << "{\"width\": " << width << ", \"height\": " << height << ", \"views\": [";
  for (int i = 0; i < layout_.count; ++i) {
    const auto p = pixel_rect(layout_.views[i].area, scale);
    picture << (i ? ", " : "") << "[" << p[0] << ", " << p[1] << ", " << p[2] << ", " << p[3] << ", \""
            << (layout_.views[i].uv ? "uv" : "3d") << "\", \""
            << cut_method_name(ui_.slot_method[layout_.views[i].slot]) << "\"]";
  }
  picture << "]}";
  const std::string json =
      report_json(*scene_->result, scene_->model->path, scene_->field->source, ui_.slot_method, ui_.param_circle,
                  ui_.locus_classes ? ClassRule::Locus : ClassRule::Paper, picture.str());
  write_png_atomically(png_path, width, height, pixels_);
  try {
    write_file_atomically(json_path, json);
  } catch (...) {
    std::remove(png_path.c_str());  // no half report
    throw;
  }
}

}  // namespace hcut::view
