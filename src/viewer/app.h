// hcut-view's application. One class, its rooms in separate files:
//   app.cpp           window and GL context, Dear ImGui, the interactive loop, the worker hand-over
//   app_views.cpp     the screen layout (sidebar, view grid, captions, colour bars) and drawing the views
//   app_input.cpp     the input map: mouse (orbit / pan / zoom / pick per view) and the key actions
//   app_panels.cpp    the sidebar's panels, help, error popup, UI report
//   app_overlays.cpp  what belongs to the picture: per-view captions (numbers, legend), colour bars
//   app_headless.cpp  headless screenshot, export report, and the benchmark runners
// The GPU copies of the scene live in SceneGpu (scene_gpu.h); the layout maths in view_layout.h.
#pragma once

#include <array>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <imgui.h>

#include "viewer/camera_pair.h"
#include "viewer/control_availability.h"
#include "viewer/file_browser.h"
#include "viewer/gl.h"
#include "viewer/imgui_renderer.h"
#include "viewer/isoline_gpu.h"
#include "viewer/job.h"
#include "viewer/job_status.h"
#include "viewer/model_load.h"
#include "viewer/offscreen_target.h"
#include "viewer/panel_layout.h"
#include "viewer/renderer.h"
#include "viewer/scene_gpu.h"
#include "viewer/shortcuts.h"
#include "viewer/surface_probe.h"
#include "viewer/ui_state.h"
#include "viewer/view_layout.h"
#include "viewer/view_options.h"
#include "viewer/viewer_settings.h"

struct GLFWwindow;

namespace hcut::view {

// Pan and zoom of the UV views (all UV views share it: cameras are linked per kind).
struct UvCamera {
  double zoom = 1.0;
  glm::dvec2 offset{0.0};  // in units of the view's half height
};

class App {
 public:
  explicit App(ViewOptions options);
  ~App();
  App(const App&) = delete;
  App& operator=(const App&) = delete;
  // Interactive loop, or the headless job; returns the process exit code.
  int run();

 private:
  // app.cpp
  void init_window(bool visible);
  void init_gl();
  int run_interactive();
  void load_settings();  // interactive only: the remembered settings, the command line winning
  void save_settings() const;
  void request_open(const std::string& path);
  void request_source(int source);
  void request_source_search();  // suggest v_s: search_source() in the worker
  bool run_headless_source_search();
  void request_geometry_image();  // the slots' geometry images in the worker
  bool run_headless_geometry_image();
  void geometry_image_window(bool fill);
  // After a slot's method changed: upload what the scene has, compute the cuts it lacks.
  void slot_methods_changed();
  void poll_worker();
  void apply_scene(std::shared_ptr<const SceneData> scene);
  void sync_gpu();
  // The exact isolines of the field shown for the current count (null: the shader's stand in), the
  // range their values are spaced on, and the worker job for a count that has none yet (app.cpp).
  const IsolineDisplay* exact_isolines() const;
  double isoline_range() const;
  void request_isolines_if_needed();
  void fit_cameras();
  double first_3d_aspect(const ScreenLayout& l) const;  // 0: no 3D view

  // app_views.cpp
  // The layout of a display of this logical size, with the sidebar when `with_sidebar`.
  ScreenLayout screen(float display_w, float display_h, bool with_sidebar) const;
  float sidebar_width(float display_w, float display_h) const;
  // Which colour bars the picture needs (the distance map on a 3D view, the stretch map anywhere).
  bool distance_bar_shown(const ScreenLayout& l) const;
  bool stretch_bar_shown(const ScreenLayout& l) const;
  float shared_stretch_top() const;
  SurfaceStyle view_style(const ViewCell& v) const;
  void draw_views(int fb_w, int fb_h, float px_scale);
  // For ImGui's window cache: the views (drawn anew each frame) and the colour around them, as
  // draw_views leaves the framebuffer.
  WindowCacheFrame window_cache_frame(int fb_h, float px_scale) const;
  // What of a view to draw: all of it; the part two side-by-side 3D views may share (clear, surface,
  // classes); or the rest (the slot's cut, the selection, markers) over it.
  enum class ViewPart { All, Shared, Own };
  void draw_view(const ViewCell& v, const Viewport& vp, ViewPart part = ViewPart::All);
  // The second of two side-by-side 3D views would draw the same surface and classes as the first
  // (same size, camera, style): it copies them instead (the frame's largest cost on software GL).
  bool second_view_copies_first(const Viewport& vp0, const Viewport& vp1) const;
  bool cut_shown(const ViewCell& v) const;
  bool second_view_copied_ = false;  // in the last draw_views (the frame benchmark reports it)
  static Viewport to_viewport(const Rect& r, int fb_h, float px_scale);
  // Offscreen frame: views plus overlays (and the panels when with_panels), width x height pixels at
  // `scale` (pixel sizes and fonts scaled); leaves the pixels in rgba (top row first).
  void render_offscreen(int width, int height, float scale, bool with_panels, std::vector<uint8_t>& rgba);
  void take_ui_screenshot();
  void take_report();  // the panel's Export report: hcut-report.png / .json, never overwriting

  // app_input.cpp
  void handle_input();
  void apply_action(Action a, int camera);
  void pick_at(const ViewCell& v, double x, double y);  // logical pixels inside v.area

  // app_panels.cpp
  void build_ui(bool with_panels, float scale);
  void panel_controls();
  void sidebar_strip();
  void panel_help();
  void error_popup();
  void notice_overlay();
  void hover_tooltip();
  // After a widget: records it when it reaches past the window's right edge (for --ui-report).
  void audit_fit(const char* what);
  void suggest_source_button();
  void source_search_panel();
  SceneFacts scene_facts() const;
  void write_ui_report(const std::string& path);
  // Tells where a file was written, with a button that opens its folder.
  void notify_written(const std::string& path);
  void save_camera();
  void load_camera();
  // Writes ui_.export_path; returns false (and sets error_message_) when it cannot.
  bool export_cut_mesh();

  // app_overlays.cpp
  void overlays();
  void overlay_caption(const ViewCell& v, int index);
  void isoline_legend(const SurfaceStyle& style) const;  // in a view's caption (3D and UV)
  void overlay_colour_bars();

  // app_headless.cpp
  int run_headless();
  bool open_and_wait();
  int run_benchmark_frames();
  int run_benchmark_pick();
  // The report of both methods: the 2x2 picture with the numbers beneath (PNG) and the numbers
  // (JSON, as `hcut cut --json`), beside each other: png_path and png_path less ".png" plus ".json".
  void export_report(const std::string& png_path, int width, int height, float scale);

  ViewOptions options_;
  UiState ui_;
  GLFWwindow* window_ = nullptr;
  bool imgui_ready_ = false;

  SceneWorker worker_;
  std::shared_ptr<const SceneData> scene_;
  std::string job_path_;  // file of the running job (for error messages)
  uint64_t job_id_ = 0;

  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<ImGuiRenderer> imgui_renderer_;  // draws ImGui's draw data (not the backend's RenderDrawData)
  std::unique_ptr<SceneGpu> gpu_;
  std::unique_ptr<IsolineGpu> isoline_gpu_;
  // The (field, count) the last isoline job was asked for: each is asked once.
  std::pair<const void*, int> isolines_asked_{nullptr, 0};
  std::unique_ptr<OffscreenTarget> offscreen_;

  CameraPair cameras_;
  std::optional<RememberedCamera> remembered_camera_;  // from the settings file: used when its model opens
  UvCamera uv_camera_;
  // Fit's framing follows the view's shape (sidebar resized, layout or window changed) until the user
  // moves a camera.
  bool camera_touched_ = false;
  double fit_aspect_ = 0;
  int hover_view_ = 0;  // the view under the mouse (index into the layout)
  std::optional<SurfaceProbe> hover_probe_;
  std::optional<std::array<int, 2>>
      selected_edge_;  // a cut edge Shift+clicked: highlighted with its UV copies  // what the surface holds under a resting mouse
  double mouse_moved_at_ = 0;   // glfwGetTime() of the last mouse motion
  ScreenLayout layout_;         // this frame's layout (logical pixels), set by build_ui
  bool sidebar_sized_ = false;  // the sidebar's first width is set; after that the user's resize wins
  FileBrowser browser_;
  RecentFiles recent_;
  std::string error_message_;  // shown in the error popup
  bool error_pending_ = false;
  bool error_from_job_ = false;  // the error is a failed load or computation (the popup says the old model stays)
  JobStatus job_status_;         // the panel's job row: progress, then the outcome
  ModelLoad model_load_;         // a new model is loading: the old v_s and its timings are not shown
  KeyQueue keys_;                // presses from GLFW's key callback
  struct Notice {
    std::string text, folder;
    double until = 0;  // glfwGetTime() when it goes away
  } notice_;
  // What --ui-report writes: the panel's rectangle and scroll range, the info boxes, and the
  // controls that did not fit the panel's width.
  struct UiAudit {
    bool all_open = false;  // every section opened (so every control is measured)
    Rect panel;
    float panel_scroll_max = 0;
    float panel_content_h = 0;
    std::vector<Rect> info_boxes;
    std::vector<std::string> clipped;
    std::string model_line;             // the panel's counts and genus row
    std::vector<std::string> captions;  // each view caption's title line
    bool fps_shown = false;             // the frame-rate line (a screenshot has none)
  } audit_;
  bool offscreen_frame_ = false;  // the frame being built goes to a screenshot
  bool sidebar_drawn_ = false;    // this frame has the sidebar (with panels and not hidden)
  int screenshots_requested_ = 0;
  int reports_requested_ = 0;  // "Export report" presses, done after the frame
  std::vector<std::string> dropped_;

  // Click-to-isolines timing: from the click to the first frame that shows the new field.
  std::chrono::steady_clock::time_point pick_time_;
  int pick_source_ = -1;
  double last_click_to_isolines_ms_ = -1;  // to the first isolines (approximate while the exact ones compute)
  double last_click_to_exact_ms_ = -1;     // to the exact isolines
  double fps_ = 0;
  std::vector<uint8_t> pixels_;  // screenshot read-back, reused

  friend void on_drop(GLFWwindow*, int, const char**);
  friend void on_key(GLFWwindow*, int, int, int, int);
};

}  // namespace hcut::view
