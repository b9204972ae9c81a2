#include "viewer/colormap.h"

#include <algorithm>

namespace hcut::view {

glm::vec3 distance_colormap(float t) {
  static const glm::vec3 c[5] = {{0.19f, 0.07f, 0.35f},
                                 {0.26f, 0.30f, 0.62f},
                                 {0.25f, 0.58f, 0.68f},
                                 {0.55f, 0.80f, 0.72f},
                                 {0.94f, 0.97f, 0.88f}};
  t = std::clamp(t, 0.0f, 1.0f) * 4.0f;
  const int i = std::min(3, static_cast<int>(t));
  return glm::mix(c[i], c[i + 1], t - static_cast<float>(i));
}

glm::vec3 stretch_colormap(float t) {
  static const glm::vec3 s[3] = {{0.97f, 0.97f, 0.95f}, {0.98f, 0.62f, 0.25f}, {0.50f, 0.05f, 0.40f}};
  t = std::clamp(t, 0.0f, 1.0f) * 2.0f;
  const int i = std::min(1, static_cast<int>(t));
  return glm::mix(s[i], s[i + 1], t - static_cast<float>(i));
}

}  // namespace hcut::view
