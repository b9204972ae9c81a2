// GPU copies of the scene: the surface (per-corner attributes in separate buffers, so changing v_s
// re-uploads only distances, changing method only UVs/stretch) and line sets. Uploads happen when the
// data change, never per frame. GL thread only.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "viewer/gl.h"
#include "viewer/scene_data.h"

namespace hcut::view {

class GlBuffer {
 public:
  GlBuffer() = default;
  ~GlBuffer();
  GlBuffer(const GlBuffer&) = delete;
  GlBuffer& operator=(const GlBuffer&) = delete;
  void upload(const void* data, std::size_t bytes, GLenum target = GL_ARRAY_BUFFER);  // STATIC_DRAW
  GLuint id() const { return id_; }
  bool empty() const { return bytes_ == 0; }
  std::size_t bytes() const { return bytes_; }

 private:
  GLuint id_ = 0;
  std::size_t bytes_ = 0;
};

// The surface, twice: indexed per-vertex arrays (position, normal, distance: a third of the vertex
// work, which bounds the frame rate on software OpenGL), and 3 vertices per face for per-corner
// data (UVs split along the cut, per-face stretch), with two slots for UV/stretch (left and right
// view of the side-by-side).
class GpuSurface {
 public:
  GpuSurface();
  ~GpuSurface();
  GpuSurface(const GpuSurface&) = delete;
  GpuSurface& operator=(const GpuSurface&) = delete;

  void set_model(const ModelData& model);
  void set_distance(const FieldDisplay* field);         // null: unreached everywhere
  void set_param(int slot, const ParamDisplay* param);  // null: no UV / stretch
  bool has_distance() const { return has_distance_; }
  bool has_param(int slot) const { return has_param_[slot]; }
  // Draws the indexed form, or with per_corner the slot's per-corner form (constant attributes
  // stand in for missing data).
  void draw(int slot, bool per_corner) const;
  GLsizei vertex_count() const { return count_; }
  std::size_t bytes() const;  // GPU memory of all its buffers

 private:
  GLuint vao_[2] = {0, 0};
  GLuint vao_indexed_ = 0;
  GlBuffer position_, normal_, distance_, uv_[2], stretch_[2];
  GlBuffer vertex_position_, vertex_normal_, vertex_distance_, indices_;
  GLsizei index_count_ = 0;
  GLsizei count_ = 0;
  bool has_distance_ = false;
  bool has_param_[2] = {false, false};
};

// A set of segments (2 points each) drawn as screen-space quads (lines.vert.glsl: no geometry
// stage), optionally with a colour per segment; or a set of points (the v_s marker). The quads are
// one non-instanced draw of 6 vertices per segment that fetch their end points from the point
// buffer seen as a texture buffer: software OpenGL runs its whole vertex pipeline once per instance,
// so one instance per segment cost more than the lines' pixels.
class GpuLines {
 public:
  GpuLines();
  ~GpuLines();
  GpuLines(const GpuLines&) = delete;
  GpuLines& operator=(const GpuLines&) = delete;
  void set(const std::vector<glm::vec3>& points);
  void set(const std::vector<glm::vec2>& points);  // 2D (z = 0), for the UV view
  // One colour per segment (empty: the draw call's colour).
  void set_colours(const std::vector<glm::vec3>& per_segment);
  bool has_colours() const { return has_colours_; }
  void clear() { count_ = 0; }
  // Binds the point and colour texture buffers to texture units `unit` and `unit` + 1, and draws
  // 6 vertices per segment.
  void draw_segments(GLuint unit) const;
  // The segments as GL_LINES (one pixel wide: thin lines) from the same point buffer.
  void draw_gl_lines() const;
  void draw_points() const;
  GLsizei count() const { return count_; }  // points (2 per segment)
  std::size_t bytes() const { return buffer_.bytes() + colours_.bytes(); }

 private:
  GLuint vao_segments_ = 0, vao_points_ = 0;         // vao_points_: the points as a vertex attribute
  GLuint points_texture_ = 0, colours_texture_ = 0;  // texture buffers over buffer_ and colours_
  GlBuffer buffer_, colours_;
  GLsizei count_ = 0;
  bool has_colours_ = false;
  std::vector<glm::vec3> scratch_;  // reused for 2D uploads
};

}  // namespace hcut::view
