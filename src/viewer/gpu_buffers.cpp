#include "viewer/gpu_buffers.h"

namespace hcut::view {

GlBuffer::~GlBuffer() {
  if (id_) glDeleteBuffers(1, &id_);
}

void GlBuffer::upload(const void* data, std::size_t bytes) {
  if (!id_) glGenBuffers(1, &id_);
  glBindBuffer(GL_ARRAY_BUFFER, id_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), bytes ? data : nullptr, GL_STATIC_DRAW);
  bytes_ = bytes;
}

namespace {
void attach(GLuint vao, GLuint location, const GlBuffer& buffer, int components) {
  glBindVertexArray(vao);
  if (buffer.empty()) {
    glDisableVertexAttribArray(location);
    return;
  }
  glBindBuffer(GL_ARRAY_BUFFER, buffer.id());
  glVertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(location);
}
}  // namespace

GpuSurface::GpuSurface() { glGenVertexArrays(2, vao_); }
GpuSurface::~GpuSurface() { glDeleteVertexArrays(2, vao_); }

void GpuSurface::set_model(const ModelData& model) {
  position_.upload(model.corner_position.data(), model.corner_position.size() * sizeof(glm::vec3));
  normal_.upload(model.corner_normal.data(), model.corner_normal.size() * sizeof(glm::vec3));
  count_ = static_cast<GLsizei>(model.corner_position.size());
  for (int s = 0; s < 2; ++s) {
    attach(vao_[s], 0, position_, 3);
    attach(vao_[s], 1, normal_, 3);
  }
  set_distance(nullptr);
  set_param(0, nullptr);
  set_param(1, nullptr);
}

void GpuSurface::set_distance(const FieldDisplay* field) {
  has_distance_ = field && static_cast<GLsizei>(field->corner_distance.size()) == count_;
  if (has_distance_)
    distance_.upload(field->corner_distance.data(), field->corner_distance.size() * sizeof(float));
  else
    distance_.upload(nullptr, 0);
  for (int s = 0; s < 2; ++s) attach(vao_[s], 2, distance_, 1);
}

void GpuSurface::set_param(int slot, const ParamDisplay* param) {
  has_param_[slot] = param && static_cast<GLsizei>(param->corner_uv.size()) == count_;
  if (has_param_[slot]) {
    uv_[slot].upload(param->corner_uv.data(), param->corner_uv.size() * sizeof(glm::vec2));
    stretch_[slot].upload(param->corner_stretch.data(), param->corner_stretch.size() * sizeof(float));
  } else {
    uv_[slot].upload(nullptr, 0);
    stretch_[slot].upload(nullptr, 0);
  }
  attach(vao_[slot], 3, uv_[slot], 2);
  attach(vao_[slot], 4, stretch_[slot], 1);
}

void GpuSurface::draw(int slot) const {
  glBindVertexArray(vao_[slot]);
  // Constant values for attributes without a buffer (context state, so set before each draw).
  if (!has_distance_) glVertexAttrib1f(2, -1.0f);
  if (!has_param_[slot]) {
    glVertexAttrib2f(3, 0.0f, 0.0f);
    glVertexAttrib1f(4, -1.0f);
  }
  glDrawArrays(GL_TRIANGLES, 0, count_);
}

GpuLines::GpuLines() { glGenVertexArrays(1, &vao_); }
GpuLines::~GpuLines() { glDeleteVertexArrays(1, &vao_); }

void GpuLines::set(const std::vector<glm::vec3>& points) {
  buffer_.upload(points.data(), points.size() * sizeof(glm::vec3));
  count_ = static_cast<GLsizei>(points.size());
  attach(vao_, 0, buffer_, 3);
}

void GpuLines::set(const std::vector<glm::vec2>& points) {
  scratch_.clear();
  for (const auto& p : points) scratch_.emplace_back(p, 0.0f);
  set(scratch_);
}

void GpuLines::draw(GLenum mode) const {
  if (count_ == 0) return;
  glBindVertexArray(vao_);
  glDrawArrays(mode, 0, count_);
}

}  // namespace hcut::view
