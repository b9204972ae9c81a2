// The GLSL sources of shaders/*.glsl, embedded into the binary at build time
// (third_party/embed_shaders.cmake), so hcut-view runs from any directory.
#pragma once

namespace hcut::view {
// Source text of shaders/<name>, or nullptr when there is no such file.
const char* shader_source(const char* name);
}  // namespace hcut::view
