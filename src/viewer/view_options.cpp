#include "viewer/view_options.h"

#include "pipeline/geometry_image.h"

#include <charconv>

namespace hcut::view {
namespace {
int to_int(const std::string& text, const std::string& flag) {
  int v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size())
    throw UsageError(flag + ": not an integer: '" + text + "'");
  return v;
}
// The CLI's method names (pipeline.h's cut_method_name), parsed here so that the options need no
// engine library.
bool parse_method_name(const std::string& name, CutMethod& m) {
  if (name == "gu2002")
    m = CutMethod::Gu2002;
  else if (name == "crossing")
    m = CutMethod::Crossing;
  else if (name == "tree-cotree")
    m = CutMethod::TreeCotree;
  else if (name == "greedy-basis")
    m = CutMethod::GreedyBasis;
  else
    return false;
  return true;
}
}  // namespace

const char* view_usage() {
  return "usage: hcut-view [MESH] [--source V]\n"
         "                 [--method gu2002|crossing|tree-cotree|greedy-basis|compare] [--compare A,B]\n"
         "                 [--param square|circle] [--screenshot OUT.png] [--size WxH]\n"
         "                 [--view 3d|uv|3d+uv] [--scale 1-4] [--ui] [--camera CAM.json]\n"
         "                 [--colour plain|distance|checker|stretch] [--classes] [--wireframe]\n"
         "                 [--classes-rule paper|locus] [--distances graph|exact]\n"
         "                 [--palette paper|colour-blind] [--checker N]\n"
         "                 [--export-report OUT.png]\n"
         "                 [--export-obj CUT.obj] [--suggest-source K] [--geometry-image N]\n"
         "                 [--benchmark-frames N] [--benchmark-pick] [--ui-report OUT.json]\n"
         "       hcut-view --version\n";
}

ViewOptions parse_view_options(const std::vector<std::string>& args) {
  ViewOptions o;
  bool compare_given = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
      return args[++i];
    };
    if (a == "--help" || a == "-h") {
      o.help = true;
    } else if (a == "--source") {
      const int v = to_int(value(), a);
      if (v < 0) throw UsageError("--source: vertex index must be >= 0");
      o.source = v;
    } else if (a == "--method") {
      const std::string& m = value();
      o.method_given = true;
      if (m == "gu2002")
        o.method = ViewMethod::Gu2002;
      else if (m == "crossing")
        o.method = ViewMethod::Crossing;
      else if (m == "tree-cotree")
        o.method = ViewMethod::TreeCotree;
      else if (m == "greedy-basis")
        o.method = ViewMethod::GreedyBasis;
      else if (m == "compare")
        o.method = ViewMethod::Compare;
      else
        throw UsageError("--method: expected gu2002, crossing, tree-cotree, greedy-basis or compare, got '" + m + "'");
      if (compare_given && o.method != ViewMethod::Compare)
        throw UsageError("--compare goes with --method compare (or alone)");
    } else if (a == "--compare") {
      const std::string& pair = value();
      const std::size_t comma = pair.find(',');
      CutMethod left, right;
      if (comma == std::string::npos || !parse_method_name(pair.substr(0, comma), left) ||
          !parse_method_name(pair.substr(comma + 1), right))
        throw UsageError(
            "--compare: expected two methods A,B among gu2002, crossing, tree-cotree, greedy-basis, got '" + pair +
            "'");
      o.compare = {left, right};
      compare_given = true;
      if (o.method_given && o.method != ViewMethod::Compare)
        throw UsageError("--compare goes with --method compare (or alone)");
      o.method = ViewMethod::Compare;
      o.method_given = true;
    } else if (a == "--param") {
      const std::string& p = value();
      if (p == "square")
        o.param_circle = false;
      else if (p == "circle")
        o.param_circle = true;
      else
        throw UsageError("--param: expected square or circle, got '" + p + "'");
    } else if (a == "--view") {
      const std::string& v = value();
      if (v == "3d")
        o.view = ViewKind::Surface3D;
      else if (v == "uv")
        o.view = ViewKind::UV;
      else if (v == "3d+uv")
        o.view = ViewKind::SurfaceAndUV;
      else
        throw UsageError("--view: expected 3d, uv or 3d+uv, got '" + v + "'");
    } else if (a == "--screenshot") {
      o.screenshot = value();
      if (o.screenshot.empty()) throw UsageError("--screenshot: empty file name");
    } else if (a == "--size") {
      const std::string& s = value();
      const std::size_t x = s.find('x');
      if (x == std::string::npos) throw UsageError("--size: expected WxH, got '" + s + "'");
      o.width = to_int(s.substr(0, x), a);
      o.height = to_int(s.substr(x + 1), a);
      if (o.width < 16 || o.height < 16 || o.width > 8192 || o.height > 8192)
        throw UsageError("--size: width and height must be in 16..8192");
    } else if (a == "--scale") {
      o.scale = to_int(value(), a);
      if (o.scale < 1 || o.scale > 4) throw UsageError("--scale: expected 1, 2, 3 or 4");
    } else if (a == "--ui") {
      o.screenshot_ui = true;
    } else if (a == "--camera") {
      o.camera_json = value();
    } else if (a == "--colour" || a == "--color") {
      const std::string& c = value();
      if (c == "plain")
        o.colour = 0;
      else if (c == "distance")
        o.colour = 1;
      else if (c == "checker")
        o.colour = 2;
      else if (c == "stretch")
        o.colour = 3;
      else
        throw UsageError("--colour: expected plain, distance, checker or stretch, got '" + c + "'");
    } else if (a == "--classes") {
      o.show_classes = true;
    } else if (a == "--classes-rule") {
      const std::string& c = value();
      if (c != "paper" && c != "locus") throw UsageError("--classes-rule: expected paper or locus, got '" + c + "'");
      o.locus_classes = c == "locus";
    } else if (a == "--distances") {
      const std::string& d = value();
      if (d == "graph")
        o.distances = CutDistances::Graph;
      else if (d == "exact")
        o.distances = CutDistances::Exact;
      else
        throw UsageError("--distances: expected graph or exact, got '" + d + "'");
    } else if (a == "--palette") {
      const std::string& p = value();
      if (p != "paper" && p != "colour-blind" && p != "color-blind")
        throw UsageError("--palette: expected paper or colour-blind, got '" + p + "'");
      o.colour_blind = p != "paper";
    } else if (a == "--checker") {
      o.checker = to_int(value(), a);
      if (o.checker < 1 || o.checker > 256) throw UsageError("--checker: expected 1..256 squares per UV unit");
    } else if (a == "--export-report") {
      o.export_report = value();
      if (o.export_report.size() < 5 || o.export_report.substr(o.export_report.size() - 4) != ".png")
        throw UsageError("--export-report: expected a file name ending in .png (the JSON goes beside it)");
    } else if (a == "--wireframe") {
      o.wireframe = true;
    } else if (a == "--export-obj") {
      o.export_obj = value();
    } else if (a == "--benchmark-frames") {
      o.benchmark_frames = to_int(value(), a);
      if (o.benchmark_frames < 1) throw UsageError("--benchmark-frames: expected N >= 1");
    } else if (a == "--ui-report") {
      o.ui_report = value();
      if (o.ui_report.empty()) throw UsageError("--ui-report: empty file name");
    } else if (a == "--benchmark-pick") {
      o.benchmark_pick = true;
    } else if (a == "--geometry-image") {
      o.geometry_image = to_int(value(), a);
      if (!valid_geometry_image_size(o.geometry_image))
        throw UsageError("--geometry-image: N must be 2^k + 1 between 65 and 1025 (got " +
                         std::to_string(o.geometry_image) + ")");
    } else if (a == "--suggest-source") {
      o.suggest_source = to_int(value(), a);
      if (o.suggest_source < 1 || o.suggest_source > 64)
        throw UsageError("--suggest-source: expected K candidates, 1 <= K <= 64");
    } else if (a.size() > 1 && a[0] == '-') {
      throw UsageError("unknown option '" + a + "'");
    } else {
      if (!o.mesh_path.empty()) throw UsageError("more than one mesh given ('" + o.mesh_path + "', '" + a + "')");
      o.mesh_path = a;
    }
  }
  if (!o.export_obj.empty() && o.screenshot.empty())
    throw UsageError("--export-obj goes with --screenshot (headless mode)");
  if (!o.ui_report.empty() && (o.screenshot.empty() || !o.screenshot_ui))
    throw UsageError("--ui-report goes with --screenshot and --ui (it measures the panel in the screenshot)");
  if (!o.export_obj.empty() && o.method == ViewMethod::Field) o.method = ViewMethod::Crossing;
  if (o.view == ViewKind::UV && o.method == ViewMethod::Field)
    o.method = ViewMethod::Crossing;  // the UV layout belongs to a method's cut
  if (o.view == ViewKind::SurfaceAndUV) {
    if (o.method_given && o.method != ViewMethod::Compare)
      throw UsageError("--view 3d+uv shows both methods (the 2x2 of --method compare), not --method alone");
    o.method = ViewMethod::Compare;
  }
  if (!o.export_report.empty()) {
    if (!o.screenshot.empty()) throw UsageError("--export-report is a headless run of its own: without --screenshot");
    if (o.method_given && o.method != ViewMethod::Compare)
      throw UsageError("--export-report compares two methods: --method compare or --compare A,B, or neither");
    o.method = ViewMethod::Compare;
    o.view = ViewKind::SurfaceAndUV;
  }
  return o;
}

}  // namespace hcut::view
