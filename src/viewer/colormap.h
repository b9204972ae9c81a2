// CPU copies of the shaders' colour maps (shaders/colormap.glsl), for the colour bars and tests.
#pragma once

#include <glm/glm.hpp>

namespace hcut::view {
glm::vec3 distance_colormap(float t);  // t in [0, 1]
glm::vec3 stretch_colormap(float t);   // t in [0, 1] (0 = stretch 1, the ideal)
}  // namespace hcut::view
