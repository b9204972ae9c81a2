// The exact isolines' values and segments (see isoline_set.h).
#include "viewer/isoline_set.h"

#include <stdexcept>

namespace hcut::view {

std::vector<double> isoline_values(double range, int count) {
  std::vector<double> v;
  if (!(range > 0) || count <= 0) return v;
  for (int k = 1; k <= count + 1; ++k) v.push_back(k * range / count);
  return v;
}

std::shared_ptr<const IsolineDisplay> make_isoline_display(
    int source, int count, double range, const std::vector<std::vector<std::vector<Vec3>>>& lines,
    const std::vector<std::vector<std::vector<IsolineChord>>>& chords, double time_s) {
  if (chords.size() != lines.size()) throw std::invalid_argument("make_isoline_display: chords do not match the lines");
  auto d = std::make_shared<IsolineDisplay>();
  d->source = source;
  d->count = count;
  d->range = range;
  d->time_s = time_s;
  auto to_vec3 = [](const auto& p) { return glm::vec3(float(p[0]), float(p[1]), float(p[2])); };
  for (std::size_t k = 0; k < lines.size(); ++k) {
    if (chords[k].size() != lines[k].size())
      throw std::invalid_argument("make_isoline_display: chords do not match the lines");
    for (std::size_t i = 0; i < lines[k].size(); ++i) {
      const auto& line = lines[k][i];
      const auto& chord = chords[k][i];
      if (chord.size() + 1 != line.size())
        throw std::invalid_argument("make_isoline_display: chords do not match the lines");
      for (std::size_t j = 0; j + 1 < line.size(); ++j) {
        d->segments.push_back(to_vec3(line[j]));
        d->segments.push_back(to_vec3(line[j + 1]));
        d->segment_face.push_back(chord[j].face);
        d->segment_bary.push_back(to_vec3(chord[j].bary[0]));
        d->segment_bary.push_back(to_vec3(chord[j].bary[1]));
      }
    }
  }
  return d;
}

std::vector<glm::vec2> isoline_uv_segments(const IsolineDisplay& isolines, std::span<const glm::vec2> corner_uv) {
  std::vector<glm::vec2> out;
  out.reserve(2 * isolines.segment_face.size());
  const std::size_t faces = corner_uv.size() / 3;
  for (std::size_t i = 0; i < isolines.segment_face.size(); ++i) {
    const int f = isolines.segment_face[i];
    if (f < 0 || std::size_t(f) >= faces) continue;
    const glm::vec2* c = corner_uv.data() + 3 * std::size_t(f);
    for (int end = 0; end < 2; ++end) {
      const glm::vec3& b = isolines.segment_bary[2 * i + end];
      out.push_back(b[0] * c[0] + b[1] * c[1] + b[2] * c[2]);
    }
  }
  return out;
}

}  // namespace hcut::view
