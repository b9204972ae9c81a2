// hcut-view's application: the GLFW window and GL 3.3 core context, Dear ImGui, the render loop,
// input (orbit / pan / zoom / pick, shortcuts, drag-and-drop), the worker hand-over, and the
// headless screenshot and benchmark modes. Panels are in app_panels.cpp.
#pragma once

#include <array>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "viewer/camera_pair.h"
#include "viewer/file_browser.h"
#include "viewer/gl.h"
#include "viewer/gpu_buffers.h"
#include "viewer/job.h"
#include "viewer/job_status.h"
#include "viewer/model_load.h"
#include "viewer/offscreen_target.h"
#include "viewer/panel_layout.h"
#include "viewer/renderer.h"
#include "viewer/shortcuts.h"
#include "viewer/ui_state.h"
#include "viewer/control_availability.h"
#include <imgui.h>
#include "viewer/view_options.h"

struct GLFWwindow;

namespace hcut::view {

class App {
 public:
  explicit App(ViewOptions options);
  ~App();
  App(const App&) = delete;
  App& operator=(const App&) = delete;
  // Interactive loop, or the headless job; returns the process exit code.
  int run();

 private:
  struct ViewSlot {
    Viewport vp;   // framebuffer pixels
    int camera = 0;
    int method = -1;
    bool uv = false;
  };

  void init_window(bool visible);
  void init_gl();
  int run_interactive();
  int run_headless();
  bool open_and_wait();
  int run_benchmark_frames();
  int run_benchmark_pick();

  void request_open(const std::string& path);
  void request_source(int source);
  // After a slot's method changed: upload what the scene has, compute the cuts it lacks.
  void slot_methods_changed();
  void poll_worker();
  void apply_scene(std::shared_ptr<const SceneData> scene);
  void upload_params();
  void handle_input();
  void apply_action(Action a, int camera);
  void pick_at(double fb_x, double fb_y);

  // px_scale: framebuffer pixels per logical (ImGui) pixel, for the room kept under the views.
  int layout_views(int fb_w, int fb_h, float px_scale, std::array<ViewSlot, 2>& out) const;
  void draw_views(int fb_w, int fb_h, float scale);
  void draw_view(const ViewSlot& v);
  // Offscreen frame: views plus overlays (and the panels when with_panels), width x height pixels at
  // `scale` (pixel sizes and fonts scaled); leaves the pixels in rgba (top row first).
  void render_offscreen(int width, int height, float scale, bool with_panels, std::vector<uint8_t>& rgba);
  void take_ui_screenshot();

  // app_panels.cpp
  void build_ui(bool with_panels, float scale);
  void panel_controls();
  void panel_help();
  void overlays(float scale);
  void overlay_colour_bar(float scale);
  void overlay_legend(float scale);
  void overlay_numbers(const ViewSlot& v, int index, ImVec2 top_left);
  void error_popup();
  void notice_overlay();
  // After a widget: records it when it reaches past the window's right edge (for --ui-report).
  void audit_fit(const char* what);
  SceneFacts scene_facts() const;
  void write_ui_report(const std::string& path);
  // Tells where a file was written, with a button that opens its folder.
  void notify_written(const std::string& path);
  void save_camera();
  void load_camera();
  // Writes ui_.export_path; returns false (and sets error_message_) when it cannot.
  bool export_cut_mesh();

  ViewOptions options_;
  UiState ui_;
  GLFWwindow* window_ = nullptr;
  bool imgui_ready_ = false;

  SceneWorker worker_;
  std::shared_ptr<const SceneData> scene_;
  std::string job_path_;            // file of the running job (for error messages)
  uint64_t job_id_ = 0;

  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<GpuSurface> surface_;
  std::array<std::unique_ptr<GpuLines>, 4> class_lines_;
  std::array<std::unique_ptr<GpuLines>, 2> cut_lines_, uv_boundary_;
  std::unique_ptr<GpuLines> marker_;
  std::unique_ptr<OffscreenTarget> offscreen_;
  const void* uploaded_model_ = nullptr;   // identity of what is on the GPU, to skip re-uploads
  const void* uploaded_field_ = nullptr;
  const void* uploaded_classes_ = nullptr;
  const void* uploaded_methods_[2] = {nullptr, nullptr};
  bool uploaded_param_circle_ = false;
  const void* uploaded_params_[2] = {nullptr, nullptr};

  CameraPair cameras_;
  int hover_view_ = 0;
  FileBrowser browser_;
  RecentFiles recent_;
  std::string error_message_;       // shown in the error popup
  bool error_pending_ = false;
  bool error_from_job_ = false;     // the error is a failed load or computation (the popup says the old model stays)
  JobStatus job_status_;            // the panel's job row: progress, then the outcome
  ModelLoad model_load_;            // a new model is loading: the old v_s and its timings are not shown
  KeyQueue keys_;                   // presses from GLFW's key callback
  struct Notice {
    std::string text, folder;
    double until = 0;               // glfwGetTime() when it goes away
  } notice_;
  // What --ui-report writes: the panel's rectangle and scroll range, the info boxes, and the
  // controls that did not fit the panel's width.
  struct UiAudit {
    bool all_open = false;          // every section opened (so every control is measured)
    Rect panel;
    float panel_scroll_max = 0;
    float panel_content_h = 0;
    std::vector<Rect> info_boxes;
    std::vector<std::string> clipped;
    std::string model_line;         // the panel's counts and genus row
    bool fps_shown = false;         // the frame-rate line (a screenshot has none)
  } audit_;
  bool offscreen_frame_ = false;    // the frame being built goes to a screenshot
  std::array<ImVec2, 2> info_box_size_{};  // last frame's sizes of the per-view info boxes
  float panel_right_ = 0;           // right edge of the panel in this frame (0: no panel)  // last frame's widths of the per-view info boxes
  int screenshots_requested_ = 0;
  std::vector<std::string> dropped_;

  // Click-to-isolines timing: from the click to the first frame that shows the new field.
  std::chrono::steady_clock::time_point pick_time_;
  int pick_source_ = -1;
  double last_click_to_isolines_ms_ = -1;
  double fps_ = 0;
  std::vector<uint8_t> pixels_;     // screenshot read-back, reused

  friend void on_drop(GLFWwindow*, int, const char**);
  friend void on_key(GLFWwindow*, int, int, int, int);
};

}  // namespace hcut::view
