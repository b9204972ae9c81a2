#include "viewer/view_options.h"

#include "pipeline/geometry_image.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <initializer_list>
#include <utility>

namespace hcut::view {
namespace {
int to_int(const std::string& text, const std::string& flag) {
  int v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size())
    throw UsageError(flag + ": not an integer: '" + text + "'");
  return v;
}
// The value of an option that takes one of a few names: the one `text` names, or a UsageError
// "FLAG: expected a, b or c, got 'text'" listing them.
template <typename T>
T one_of(const std::string& flag, const std::string& text, std::initializer_list<std::pair<const char*, T>> choices) {
  std::string names;
  std::size_t k = 0;
  for (const auto& [name, value] : choices) {
    if (text == name) return value;
    if (k > 0) names += k + 1 == choices.size() ? " or " : ", ";
    names += name;
    ++k;
  }
  throw UsageError(flag + ": expected " + names + ", got '" + text + "'");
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
         "                 [--approximate T]\n"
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
      o.method_given = true;
      o.method = one_of<ViewMethod>(a, value(),
                                    {{"gu2002", ViewMethod::Gu2002},
                                     {"crossing", ViewMethod::Crossing},
                                     {"tree-cotree", ViewMethod::TreeCotree},
                                     {"greedy-basis", ViewMethod::GreedyBasis},
                                     {"compare", ViewMethod::Compare}});
      if (compare_given && o.method != ViewMethod::Compare)
        throw UsageError("--compare goes with --method compare (or alone)");
    } else if (a == "--compare") {
      const std::string& pair = value();
      const std::size_t comma = pair.find(',');
      CutMethod left, right;
      if (comma == std::string::npos || !parse_cut_method(pair.substr(0, comma), left) ||
          !parse_cut_method(pair.substr(comma + 1), right))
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
      o.param_circle = one_of<bool>(a, value(), {{"square", false}, {"circle", true}});
    } else if (a == "--view") {
      o.view = one_of<ViewKind>(a, value(),
                                {{"3d", ViewKind::Surface3D}, {"uv", ViewKind::UV}, {"3d+uv", ViewKind::SurfaceAndUV}});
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
      o.colour = one_of<int>("--colour", value(), {{"plain", 0}, {"distance", 1}, {"checker", 2}, {"stretch", 3}});
    } else if (a == "--classes") {
      o.show_classes = true;
    } else if (a == "--classes-rule") {
      o.locus_classes = one_of<bool>(a, value(), {{"paper", false}, {"locus", true}});
    } else if (a == "--distances") {
      o.distances = one_of<CutDistances>(a, value(), {{"graph", CutDistances::Graph}, {"exact", CutDistances::Exact}});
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
    } else if (a == "--approximate") {
      const std::string& t = value();
      char* end = nullptr;
      o.approximate = std::strtod(t.c_str(), &end);
      if (t.empty() || *end != '\0' || !(o.approximate > 0) || !std::isfinite(o.approximate))
        throw UsageError("--approximate needs a tolerance T > 0 (got '" + t + "')");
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
