#include "viewer/gl_program.h"

#include <stdexcept>

#include <glm/gtc/type_ptr.hpp>

#include "viewer/shader_sources.h"

namespace hcut::view {
namespace {

GLuint compile(GLenum stage, const std::vector<const char*>& files, const std::string& defines) {
  std::string text;
  std::string names;
  for (const char* f : files) {
    const char* src = shader_source(f);
    if (!src) throw std::runtime_error(std::string("missing embedded shader ") + f);
    text += src;
    text += "\n";
    names += std::string(names.empty() ? "" : "+") + f;
  }
  if (text.rfind("#version", 0) != 0) text = "#version 330 core\n" + text;
  const std::size_t eol = text.find('\n');
  text.insert(eol + 1, defines);
  const GLuint s = glCreateShader(stage);
  const char* p = text.c_str();
  glShaderSource(s, 1, &p, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    glDeleteShader(s);
    throw std::runtime_error("shader " + names + " does not compile:\n" + log);
  }
  return s;
}

}  // namespace

GlProgram::GlProgram(const std::vector<const char*>& vertex, const std::vector<const char*>& geometry,
                     const std::vector<const char*>& fragment, const std::string& defines) {
  std::vector<GLuint> stages;
  stages.push_back(compile(GL_VERTEX_SHADER, vertex, defines));
  if (!geometry.empty()) stages.push_back(compile(GL_GEOMETRY_SHADER, geometry, defines));
  stages.push_back(compile(GL_FRAGMENT_SHADER, fragment, defines));
  id_ = glCreateProgram();
  for (GLuint s : stages) glAttachShader(id_, s);
  glLinkProgram(id_);
  for (GLuint s : stages) glDeleteShader(s);
  GLint ok = 0;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetProgramInfoLog(id_, sizeof log, nullptr, log);
    glDeleteProgram(id_);
    id_ = 0;
    throw std::runtime_error(std::string("shader program does not link:\n") + log);
  }
}

GlProgram::~GlProgram() {
  if (id_) glDeleteProgram(id_);
}

GlProgram& GlProgram::operator=(GlProgram&& o) noexcept {
  if (this != &o) {
    if (id_) glDeleteProgram(id_);
    id_ = o.id_;
    o.id_ = 0;
    cache_ = std::move(o.cache_);
  }
  return *this;
}

GLint GlProgram::loc(const char* name) {
  for (const auto& [n, l] : cache_)
    if (n == name) return l;
  const GLint l = glGetUniformLocation(id_, name);
  cache_.emplace_back(name, l);
  return l;
}

void GlProgram::set(const char* name, const glm::mat4& m) {
  glUniformMatrix4fv(loc(name), 1, GL_FALSE, glm::value_ptr(m));
}

}  // namespace hcut::view
