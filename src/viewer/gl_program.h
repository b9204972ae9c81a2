// A linked GLSL program built from embedded shader files, with cached uniform locations.
// GL thread only.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "viewer/gl.h"

namespace hcut::view {

class GlProgram {
 public:
  GlProgram() = default;
  // Each stage: list of shader file names concatenated in order (e.g. {"colormap.glsl",
  // "mesh.frag.glsl"}; a fragment stage without its own #version gets "#version 330 core").
  // Throws std::runtime_error with the compiler's log.
  // `defines` ("#define X 1\n" lines) go right after each stage's #version line.
  GlProgram(const std::vector<const char*>& vertex, const std::vector<const char*>& geometry,
            const std::vector<const char*>& fragment, const std::string& defines = "");
  ~GlProgram();
  GlProgram(GlProgram&& o) noexcept { *this = std::move(o); }
  GlProgram& operator=(GlProgram&& o) noexcept;
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;

  void use() const { glUseProgram(id_); }
  // Location of a uniform (name must be a string literal: cached by pointer).
  GLint loc(const char* name);
  void set(const char* name, int v) { glUniform1i(loc(name), v); }
  void set(const char* name, float v) { glUniform1f(loc(name), v); }
  void set(const char* name, const glm::vec2& v) { glUniform2f(loc(name), v.x, v.y); }
  void set(const char* name, const glm::vec3& v) { glUniform3f(loc(name), v.x, v.y, v.z); }
  void set(const char* name, const glm::vec4& v) { glUniform4f(loc(name), v.x, v.y, v.z, v.w); }
  void set(const char* name, const glm::mat4& m);

 private:
  GLuint id_ = 0;
  std::vector<std::pair<const char*, GLint>> cache_;
};

}  // namespace hcut::view
