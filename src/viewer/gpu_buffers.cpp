#include "viewer/gpu_buffers.h"

namespace hcut::view {

GlBuffer::~GlBuffer() {
  if (id_) glDeleteBuffers(1, &id_);
}

void GlBuffer::upload(const void* data, std::size_t bytes, GLenum target) {
  if (!id_) glGenBuffers(1, &id_);
  glBindBuffer(target, id_);
  glBufferData(target, static_cast<GLsizeiptr>(bytes), bytes ? data : nullptr, GL_STATIC_DRAW);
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

GpuSurface::GpuSurface() {
  glGenVertexArrays(2, vao_);
  glGenVertexArrays(1, &vao_indexed_);
}
GpuSurface::~GpuSurface() {
  glDeleteVertexArrays(2, vao_);
  glDeleteVertexArrays(1, &vao_indexed_);
}

void GpuSurface::set_model(const ModelData& model) {
  position_.upload(model.corner_position.data(), model.corner_position.size() * sizeof(glm::vec3));
  normal_.upload(model.corner_normal.data(), model.corner_normal.size() * sizeof(glm::vec3));
  count_ = static_cast<GLsizei>(model.corner_position.size());
  for (int s = 0; s < 2; ++s) {
    attach(vao_[s], 0, position_, 3);
    attach(vao_[s], 1, normal_, 3);
  }
  vertex_position_.upload(model.vertex_position.data(), model.vertex_position.size() * sizeof(glm::vec3));
  vertex_normal_.upload(model.vertex_normal.data(), model.vertex_normal.size() * sizeof(glm::vec3));
  attach(vao_indexed_, 0, vertex_position_, 3);
  attach(vao_indexed_, 1, vertex_normal_, 3);
  glBindVertexArray(vao_indexed_);
  // The element buffer binding is vertex-array state: bind it while the indexed VAO is bound.
  indices_.upload(model.triangle_indices.data(), model.triangle_indices.size() * sizeof(uint32_t),
                  GL_ELEMENT_ARRAY_BUFFER);
  index_count_ = static_cast<GLsizei>(model.triangle_indices.size());
  glDisableVertexAttribArray(3);
  glDisableVertexAttribArray(4);
  glBindVertexArray(0);
  set_distance(nullptr);
  set_param(0, nullptr);
  set_param(1, nullptr);
}

void GpuSurface::set_distance(const FieldDisplay* field) {
  has_distance_ = field && static_cast<GLsizei>(field->corner_distance.size()) == count_;
  if (has_distance_) {
    distance_.upload(field->corner_distance.data(), field->corner_distance.size() * sizeof(float));
    vertex_distance_.upload(field->vertex_distance.data(), field->vertex_distance.size() * sizeof(float));
  } else {
    distance_.upload(nullptr, 0);
    vertex_distance_.upload(nullptr, 0);
  }
  for (int s = 0; s < 2; ++s) attach(vao_[s], 2, distance_, 1);
  attach(vao_indexed_, 2, vertex_distance_, 1);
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

void GpuSurface::draw(int slot, bool per_corner) const {
  // Constant values for attributes without a buffer (context state, so set before each draw).
  if (!has_distance_) glVertexAttrib1f(2, -1.0f);
  if (!per_corner) {
    glVertexAttrib2f(3, 0.0f, 0.0f);
    glVertexAttrib1f(4, -1.0f);
    glBindVertexArray(vao_indexed_);
    glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
    return;
  }
  glBindVertexArray(vao_[slot]);
  if (!has_param_[slot]) {
    glVertexAttrib2f(3, 0.0f, 0.0f);
    glVertexAttrib1f(4, -1.0f);
  }
  glDrawArrays(GL_TRIANGLES, 0, count_);
}

std::size_t GpuSurface::bytes() const {
  std::size_t b = position_.bytes() + normal_.bytes() + distance_.bytes() + vertex_position_.bytes() +
                  vertex_normal_.bytes() + vertex_distance_.bytes() + indices_.bytes();
  for (int s = 0; s < 2; ++s) b += uv_[s].bytes() + stretch_[s].bytes();
  return b;
}

GpuLines::GpuLines() {
  glGenVertexArrays(1, &vao_segments_);  // no attributes: the vertex shader fetches what it needs
  glGenVertexArrays(1, &vao_points_);
  glGenTextures(1, &points_texture_);
  glGenTextures(1, &colours_texture_);
}
GpuLines::~GpuLines() {
  glDeleteVertexArrays(1, &vao_segments_);
  glDeleteVertexArrays(1, &vao_points_);
  glDeleteTextures(1, &points_texture_);
  glDeleteTextures(1, &colours_texture_);
}

namespace {
// One float per texel (GL_RGB32F texture buffers are not core in 3.3): point i is texels 3i..3i+2.
void view_as_texture_buffer(GLuint texture, const GlBuffer& buffer) {
  glBindTexture(GL_TEXTURE_BUFFER, texture);
  glTexBuffer(GL_TEXTURE_BUFFER, GL_R32F, buffer.id());
  glBindTexture(GL_TEXTURE_BUFFER, 0);
}
}  // namespace

void GpuLines::set(const std::vector<glm::vec3>& points) {
  buffer_.upload(points.data(), points.size() * sizeof(glm::vec3));
  count_ = static_cast<GLsizei>(points.size());
  attach(vao_points_, 0, buffer_, 3);
  glBindVertexArray(0);
  view_as_texture_buffer(points_texture_, buffer_);
  set_colours({});
}

void GpuLines::set(const std::vector<glm::vec2>& points) {
  scratch_.clear();
  for (const auto& p : points) scratch_.emplace_back(p, 0.0f);
  set(scratch_);
}

void GpuLines::set_colours(const std::vector<glm::vec3>& per_segment) {
  has_colours_ = !per_segment.empty() && per_segment.size() * 2 == static_cast<std::size_t>(count_);
  colours_.upload(has_colours_ ? per_segment.data() : nullptr,
                  has_colours_ ? per_segment.size() * sizeof(glm::vec3) : 0);
  if (has_colours_) view_as_texture_buffer(colours_texture_, colours_);
}

void GpuLines::draw_segments(GLuint unit) const {
  if (count_ < 2) return;
  glActiveTexture(GL_TEXTURE0 + unit);
  glBindTexture(GL_TEXTURE_BUFFER, points_texture_);
  glActiveTexture(GL_TEXTURE0 + unit + 1);
  glBindTexture(GL_TEXTURE_BUFFER, has_colours_ ? colours_texture_ : 0);
  glActiveTexture(GL_TEXTURE0);
  glBindVertexArray(vao_segments_);
  glDrawArrays(GL_TRIANGLES, 0, 6 * (count_ / 2));
}

void GpuLines::draw_gl_lines() const {
  if (count_ < 2) return;
  glBindVertexArray(vao_points_);
  glDrawArrays(GL_LINES, 0, count_);
}

void GpuLines::draw_points() const {
  if (count_ == 0) return;
  glBindVertexArray(vao_points_);
  glDrawArrays(GL_POINTS, 0, count_);
}

}  // namespace hcut::view
