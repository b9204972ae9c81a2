#include "viewer/viewer_settings.h"

#include <charconv>
#include <cstdlib>
#include <sstream>

namespace hcut::view {
namespace {
bool to_int(const std::string& s, int& out, int lo, int hi) {
  int v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || v < lo || v > hi) return false;
  out = v;
  return true;
}
bool to_float(const std::string& s, float& out, float lo, float hi) {
  char* end = nullptr;
  const float v = std::strtof(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !(v >= lo && v <= hi)) return false;
  out = v;
  return true;
}
}  // namespace

std::string settings_to_text(const UiState& ui, const std::optional<RememberedCamera>& camera) {
  std::ostringstream o;
  o << "[hcut-view]\n"
    << "layout=" << static_cast<int>(ui.layout) << "\n"
    << "colour=" << static_cast<int>(ui.style.color) << "\n"
    << "uv_colour=" << static_cast<int>(ui.uv_color) << "\n"
    << "isolines=" << (ui.style.isolines ? 1 : 0) << "\n"
    << "iso_count=" << ui.iso_count << "\n"
    << "iso_width=" << ui.style.iso_width << "\n"
    << "wireframe=" << (ui.style.wireframe ? 1 : 0) << "\n"
    << "checker=" << ui.style.checker_count << "\n"
    << "line_width=" << ui.line_width << "\n"
    << "param_circle=" << (ui.param_circle ? 1 : 0) << "\n"
    << "colour_blind=" << (ui.colour_blind_palette ? 1 : 0) << "\n"
    << "cut_by_segment=" << (ui.cut_by_segment ? 1 : 0) << "\n"
    << "sidebar_width=" << ui.sidebar_width << "\n"
    << "sidebar_collapsed=" << (ui.sidebar_collapsed ? 1 : 0) << "\n";
  if (camera) {
    std::string json = camera_to_json(camera->state);
    if (!json.empty() && json.back() == '\n') json.pop_back();
    o << "camera_model=" << camera->model << "\n"
      << "camera=" << json << "\n";
  }
  return o.str();
}

std::optional<RememberedCamera> settings_from_text(const std::string& text, UiState& ui) {
  std::istringstream in(text);
  std::string line, camera_model, camera_json;
  while (std::getline(in, line)) {
    const std::size_t eq = line.find('=');
    if (eq == std::string::npos) continue;
    const std::string k = line.substr(0, eq), v = line.substr(eq + 1);
    int i = 0;
    float f = 0;
    if (k == "layout" && to_int(v, i, 0, 4))
      ui.layout = static_cast<Layout>(i);
    else if (k == "colour" && to_int(v, i, 0, 3))
      ui.style.color = static_cast<ColorMode>(i);
    else if (k == "uv_colour" && to_int(v, i, 0, 3))
      ui.uv_color = static_cast<ColorMode>(i);
    else if (k == "isolines" && to_int(v, i, 0, 1))
      ui.style.isolines = i == 1;
    else if (k == "iso_count" && to_int(v, i, 2, 200))
      ui.iso_count = i;
    else if (k == "iso_width" && to_float(v, f, 0.5f, 5.0f))
      ui.style.iso_width = f;
    else if (k == "wireframe" && to_int(v, i, 0, 1))
      ui.style.wireframe = i == 1;
    else if (k == "checker" && to_float(v, f, 1.0f, 256.0f))
      ui.style.checker_count = f;
    else if (k == "line_width" && to_float(v, f, 1.0f, 8.0f))
      ui.line_width = f;
    else if (k == "param_circle" && to_int(v, i, 0, 1))
      ui.param_circle = i == 1;
    else if (k == "colour_blind" && to_int(v, i, 0, 1))
      ui.colour_blind_palette = i == 1;
    else if (k == "cut_by_segment" && to_int(v, i, 0, 1))
      ui.cut_by_segment = i == 1;
    else if (k == "sidebar_width" && to_float(v, f, 0.0f, 4000.0f))
      ui.sidebar_width = f;
    else if (k == "sidebar_collapsed" && to_int(v, i, 0, 1))
      ui.sidebar_collapsed = i == 1;
    else if (k == "camera_model")
      camera_model = v;
    else if (k == "camera")
      camera_json = v;
  }
  if (camera_model.empty() || camera_json.empty()) return std::nullopt;
  try {
    return RememberedCamera{camera_model, camera_from_json(camera_json, "settings")};
  } catch (const std::exception&) {
    return std::nullopt;  // a damaged camera line: fit the model instead
  }
}

std::filesystem::path settings_path() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  if (xdg && *xdg) return std::filesystem::path(xdg) / "hcut" / "hcut-view.ini";
  const char* home = std::getenv("HOME");
  if (!home || !*home) return {};
  return std::filesystem::path(home) / ".config" / "hcut" / "hcut-view.ini";
}

}  // namespace hcut::view
