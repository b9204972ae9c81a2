// Draws views of the scene with the viewer's shaders: the shaded surface (colour modes, isolines,
// wireframe), thick line sets (screen-space quads), thin ones (GL_LINES), the v_s marker, and the 2D UV layout. GL thread only.
#pragma once

#include <array>
#include <memory>

#include <glm/glm.hpp>

#include "viewer/camera.h"
#include "viewer/gl_program.h"
#include "viewer/gpu_buffers.h"
#include "viewer/surface_style.h"

namespace hcut::view {

struct Viewport {
  int x = 0, y = 0, width = 1, height = 1;  // framebuffer pixels, y from the bottom (GL)
  double aspect() const { return double(width) / double(height > 0 ? height : 1); }
};

struct ViewTransform {
  glm::mat4 model_view{1.0f};
  glm::mat4 projection{1.0f};
  bool orthographic = false;
};

ViewTransform transform_3d(const Camera& camera, const Viewport& vp);
// The UV view: the box [lo, hi] centred in the viewport, filling a fraction `fill` of its smaller side,
// then zoomed by `zoom` about the centre and moved by `offset` (in half heights of the view).
ViewTransform transform_uv(const glm::vec2& lo, const glm::vec2& hi, const Viewport& vp, float fill = 0.9f,
                           float zoom = 1.0f, glm::vec2 offset = glm::vec2(0.0f));

class Renderer {
 public:
  Renderer();  // compiles the shaders (throws std::runtime_error with the log)

  // Sets viewport + scissor, clears it.
  void begin_view(const Viewport& vp, const glm::vec3& background);
  void draw_surface(const ViewTransform& t, const Viewport& vp, const GpuSurface& surface, int slot,
                    const SurfaceStyle& style);
  struct LineStyle {
    glm::vec3 color{1.0f};
    float width_px = 2.0f;
    float alpha = 1.0f;
    bool hard_edge = false;    // no anti-aliased rim (line sets drawn over each other keep their own colours)
    float outline_px = 0.0f;   // dark rim on each side (cuts), 0: none
    bool per_segment = false;  // the set's own colours, where it has them
  };
  void draw_lines(const ViewTransform& t, const Viewport& vp, const GpuLines& lines, const LineStyle& style);
  // Thin opaque lines: one pixel wide (GL_LINES, the cheapest primitive software OpenGL draws), in
  // screenshots at scale s > 1 hard-edged quads s pixels wide, so the picture is the window's enlarged.
  void draw_thin_lines(const ViewTransform& t, const Viewport& vp, const GpuLines& lines, const glm::vec3& colour);
  void draw_marker(const ViewTransform& t, const GpuLines& point, float size_px,
                   const glm::vec3& fill = glm::vec3(1.0f));
  float scale() const { return scale_; }
  // Pixel sizes (line widths, marker) are multiplied by this, for 2x-4x screenshots.
  void set_scale(float s) { scale_ = s; }

 private:
  // The surface program specialised for a style (colour mode, lighting, isolines, wireframe, one side),
  // compiled on first use.
  GlProgram& mesh_program(const SurfaceStyle& style, bool isolines);
  std::array<std::unique_ptr<GlProgram>, 64> mesh_;
  // The line program specialised for hard edges and an outline, compiled on first use.
  GlProgram& lines_program(bool hard_edge, bool outline);
  std::array<std::unique_ptr<GlProgram>, 4> lines_;
  GlProgram thin_lines_;
  GlProgram point_;  // no geometry stages: they are slow on software OpenGL
  float scale_ = 1.0f;
};

}  // namespace hcut::view
