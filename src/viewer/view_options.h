// Command line of hcut-view (NOTES.md §2):
//   hcut-view [MESH] [--source V] [--method gu2002|crossing|compare] [--param square|circle]
//             [--screenshot OUT.png] [--size WxH]
// plus --method tree-cotree|greedy-basis (the reference cuts) and --compare A,B (any two methods
// side by side; implies --method compare), --distances graph|exact (their trees, as hcut cut's),
// plus viewer extensions: --view 3d|uv, --ui (screenshot with the panels), --scale 1..4,
// --camera CAM.json, --colour plain|distance|checker|stretch, --classes (draw the edge classes),
//   --classes-rule paper|locus (which detector the crossing method uses),
// --wireframe, --export-obj CUT.obj, --benchmark-frames N (orbit N frames and print fps), --benchmark-pick,
// --geometry-image N (headless: the picture shows the two methods' geometry images),
// --suggest-source K (headless: the suggest-v_s search, its candidates marked and its table printed),
// --ui-report OUT.json (with --screenshot --ui: the panel's rectangle, scroll range, info boxes and
// the controls that do not fit its width), --approximate T (the "fast (approximate)" choice: the
// field, classes and cuts on the approximate geodesic, as hcut cut --approximate T).
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <array>
#include <vector>

#include "pipeline/pipeline.h"

namespace hcut::view {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class ViewMethod { Field, Gu2002, Crossing, TreeCotree, GreedyBasis, Compare };
enum class ViewKind { Surface3D, UV, SurfaceAndUV };  // --view 3d | uv | 3d+uv (the 2x2 of compare)

struct ViewOptions {
  std::string mesh_path;      // empty: the bundled default model
  std::optional<int> source;  // v_s (input vertex index)
  ViewMethod method = ViewMethod::Field;
  bool method_given = false;
  std::array<CutMethod, 2> compare{CutMethod::Gu2002, CutMethod::Crossing};  // left, right (--compare)
  bool param_circle = false;                                                 // --param circle (default square)
  ViewKind view = ViewKind::Surface3D;
  std::string screenshot;  // headless when set
  int width = 1280, height = 800;
  int scale = 1;               // screenshot resolution multiplier, 1..4
  bool screenshot_ui = false;  // include the control panel in the screenshot
  std::string camera_json;     // restore this camera before drawing
  int colour = -1;             // -1: the view's default; else ColorMode (0 plain .. 3 stretch)
  bool show_classes = false;   // green, blue, red, yellow edge classes
  bool locus_classes = false;  // --classes-rule locus: the cut-locus detector instead of the paper's rules
  // --distances graph|exact: the tree of tree-cotree and greedy-basis, as hcut cut's (default graph)
  CutDistances distances = CutDistances::Graph;
  bool wireframe = false;
  bool colour_blind = false;    // --palette colour-blind (default: paper)
  int checker = 0;              // --checker N: squares per UV unit of the checkerboard (0: default)
  std::string export_report;    // --export-report OUT.png: both methods' 3D and UV views with their
                                // numbers, and OUT.json (the numbers of `hcut cut --json`)
  std::string export_obj;       // headless: also write the cut mesh with UVs (OBJ) of the method
  int benchmark_frames = 0;     // headless fps measurement while orbiting
  bool benchmark_pick = false;  // headless click-to-isolines measurement
  int suggest_source = 0;       // headless: run "suggest v_s" with K candidates, mark them, print the table
  int geometry_image = 0;       // headless: the picture is the geometry-image window at N x N (needs cuts)
  std::string ui_report;        // headless: also write the panel's layout facts (JSON) for the tests
  double approximate = 0;       // --approximate T: the approximate geodesic's merge tolerance (0: exact)
  bool help = false;

  bool headless() const {
    return !screenshot.empty() || !export_report.empty() || benchmark_frames > 0 || benchmark_pick;
  }
};

// Throws UsageError with a message suitable after "hcut-view: error: ".
ViewOptions parse_view_options(const std::vector<std::string>& args);
const char* view_usage();

}  // namespace hcut::view
