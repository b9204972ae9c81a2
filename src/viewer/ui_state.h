// Everything the panel edits, and its starting values: one set of defaults for the interactive
// viewer and the headless screenshots, so that a screenshot shows what the window shows. GL-free.
#pragma once

#include <array>
#include <string>

#include "viewer/surface_style.h"
#include "viewer/view_options.h"

namespace hcut::view {

// Single: one surface view; SideBySide: 3D|3D of the two slots; UV: one method's map; UVPair: UV|UV;
// Grid: 2x2, a column per slot (surface above, UV map below).
enum class Layout { Single, SideBySide, UV, UVPair, Grid };
constexpr bool shows_both_slots(Layout l) {
  return l == Layout::SideBySide || l == Layout::UVPair || l == Layout::Grid;
}

struct UiState {
  Layout layout = Layout::Single;
  int single_method = -1;  // -1 field only, else the slot shown (also the UV view's method)
  // The method of each slot (left / right side by side): gu2002 and crossing unless chosen otherwise.
  std::array<CutMethod, 2> slot_method{CutMethod::Gu2002, CutMethod::Crossing};
  bool param_circle = false;
  SurfaceStyle style;
  ColorMode uv_color = ColorMode::Stretch;  // the UV views' colouring: stretch is what tells two maps apart
  int iso_count = 20;
  std::array<bool, 4> show_class{false, false, false, false};
  std::array<bool, 2> show_cut{true, true};  // the user's choice; drawn only where the cut exists and is in view
  float line_width = 3.0f;
  bool show_marker = true;
  bool show_candidates = true;       // the suggest-v_s candidates' markers
  int suggest_candidates = 8;        // K of suggest v_s
  bool show_geometry_image = false;  // the geometry-image window
  int geometry_image_size = 257;     // its N (2^k + 1, 65..1025)
  bool show_help = false;
  bool show_browser = false;
  bool show_panel = true;             // the sidebar (P); hidden, the views take the whole window
  bool sidebar_collapsed = false;     // a narrow strip with an expand button
  float sidebar_width = 0;            // logical pixels, as the user resized it; 0: panel_layout's width
  bool colour_blind_palette = false;  // Okabe-Ito colours instead of the paper's (the paper's stay default)
  bool cut_by_segment = false;        // 3D cut coloured by segment (always where a UV map is beside it)
  bool auto_cuts = true;              // after the field, run both methods
  // "fast (approximate)": > 0, the approximate geodesic's merge tolerance for the field, classes and
  // cuts (--approximate T, or kFastApproximate from the panel); 0: exact.
  double approximate = 0;
  static constexpr double kFastApproximate = 1e-4;
  int source_edit = 0;
  std::string screenshot_path = "hcut-view.png";  // relative: to the folder hcut-view started in
  int screenshot_scale = 1;
  bool screenshot_ui = false;
  bool screenshot_pair = true;  // side-by-side: both views (else the view under the mouse)
  std::string camera_path = "hcut-camera.json";
  std::string export_path = "hcut-cut.obj";
  int export_method = 1;
  bool locus_classes = false;  // crossing method's edge classes: cut-locus detector (else the paper's rules)
  // The tree of tree-cotree and greedy-basis (--distances): 0 edge-graph distances, 1 the exact field.
  int tree_distances = 0;
};

// The panel's state at start for these options. The command line chooses layout, method and shape;
// colour, isolines and wireframe are the same in every mode unless --colour / --wireframe say otherwise.
UiState initial_ui_state(const ViewOptions& options);

// The panel's tree choice as the pipeline's option.
CutDistances tree_distances(const UiState& ui);

}  // namespace hcut::view
