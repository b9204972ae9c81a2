// The exact isolines' values and segments (see isoline_set.h).
#include "viewer/isoline_set.h"

namespace hcut::view {

std::vector<double> isoline_values(double range, int count) {
  std::vector<double> v;
  if (!(range > 0) || count <= 0) return v;
  for (int k = 1; k <= count + 1; ++k) v.push_back(k * range / count);
  return v;
}

std::shared_ptr<const IsolineDisplay> make_isoline_display(int source, int count, double range,
                                                           const std::vector<std::vector<std::vector<Vec3>>>& lines,
                                                           double time_s) {
  auto d = std::make_shared<IsolineDisplay>();
  d->source = source;
  d->count = count;
  d->range = range;
  d->time_s = time_s;
  for (const auto& value : lines)
    for (const auto& line : value)
      for (std::size_t i = 0; i + 1 < line.size(); ++i) {
        d->segments.emplace_back(float(line[i][0]), float(line[i][1]), float(line[i][2]));
        d->segments.emplace_back(float(line[i + 1][0]), float(line[i + 1][1]), float(line[i + 1][2]));
      }
  return d;
}

}  // namespace hcut::view
