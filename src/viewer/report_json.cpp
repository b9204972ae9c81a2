#include "viewer/report_json.h"

#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace hcut::view {
namespace {
std::string num(double d) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", d);
  return buf;
}
std::string quoted(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      o += buf;
      continue;
    }
    o += c;
  }
  return o + "\"";
}
}  // namespace

std::string report_json(const PipelineResult& r, const std::string& model_path, int source,
                        const std::array<CutMethod, 2>& methods, bool circle, ClassRule rule,
                        const std::string& picture) {
  std::ostringstream o;
  o << "{\"model\": " << quoted(model_path) << ", \"source\": " << source << ", \"genus\": " << r.genus
    << ", \"param\": \"" << (circle ? "circle" : "square") << "\""
    << ", \"geodesic\": \"" << (r.field.merge_tolerance > 0 ? "approximate" : "exact") << "\",\n \"methods\": [";
  for (int i = 0; i < 2; ++i) {
    const MethodResult* m = r.method(methods[i]);
    if (!m) throw std::invalid_argument(std::string("report: no cut of ") + cut_method_name(methods[i]));
    const auto& param = circle ? m->circle : m->square;
    if (!param)
      throw std::invalid_argument(std::string("report: no parameterization of ") + cut_method_name(methods[i]));
    o << (i ? ",\n  " : "\n  ") << "{\"method\": \"" << cut_method_name(methods[i]) << "\", \"cut_edges\": [";
    const auto edges = input_edges(r, m->cut.in_cut);
    for (std::size_t k = 0; k < edges.size(); ++k)
      o << (k ? ", " : "") << "[" << edges[k][0] << ", " << edges[k][1] << "]";
    o << "],\n   \"cut_length\": " << num(m->length) << ", \"cut_length_before_shortening\": " << num(m->length_before)
      << ",\n   \"disk\": {\"vertices\": " << m->disk_check.vertices << ", \"faces\": " << m->disk_check.faces
      << ", \"euler\": " << m->disk_check.euler << ", \"boundary_loops\": " << m->disk_check.boundary_loops << "}"
      << ",\n   \"stretch\": {\"shape\": \"" << (circle ? "circle" : "square")
      << "\", \"l2\": " << num(param->stretch.l2) << ", \"linf\": " << num(param->stretch.linf)
      << ", \"flipped\": " << param->stretch.flipped << ", \"iterations\": " << param->iterations << "}"
      << ",\n   \"classes\": {\"rule\": \"" << (rule == ClassRule::Locus ? "locus" : "paper")
      << "\", \"green\": " << r.classes.n_green << ", \"blue\": " << r.classes.n_blue
      << ", \"red\": " << r.classes.n_red << ", \"yellow\": " << r.classes.n_yellow
      << ", \"h1_red\": " << r.classes.h1_red << ", \"h1_rho\": " << r.classes.h1_rho << "}"
      << ",\n   \"time_s\": {\"geodesic\": " << num(r.geodesic_time) << ", \"classify\": " << num(r.classify_time)
      << ", \"cut\": " << num(m->time.cut) << ", \"shorten\": " << num(m->time.shorten)
      << ", \"param\": " << num(m->time.param) << ", \"total\": " << num(m->time.total) << "}}";
  }
  o << "\n ]";
  if (!picture.empty()) o << ",\n \"picture\": " << picture;
  o << "}\n";
  return o.str();
}

}  // namespace hcut::view
