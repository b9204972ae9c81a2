#include "viewer/renderer.h"

#include <algorithm>
#include <string>

#include "viewer/palette.h"

namespace hcut::view {

ViewTransform transform_3d(const Camera& camera, const Viewport& vp) {
  ViewTransform t;
  t.model_view = glm::mat4(camera.view_matrix());
  t.projection = glm::mat4(camera.projection_matrix(vp.aspect()));
  t.orthographic = camera.state().orthographic;
  return t;
}

ViewTransform transform_uv(const glm::vec2& lo, const glm::vec2& hi, const Viewport& vp, float fill, float zoom,
                           glm::vec2 offset) {
  const glm::vec2 centre = 0.5f * (lo + hi);
  const glm::vec2 size = glm::max(hi - lo, glm::vec2(1e-6f));
  const float aspect = static_cast<float>(vp.aspect());
  // Half extents of the visible region so the box fills `fill` of the limiting side.
  float half_h = 0.5f * std::max(size.y, size.x / aspect) / (fill * std::max(zoom, 1e-3f));
  float half_w = half_h * aspect;
  ViewTransform t;
  t.model_view = glm::mat4(1.0f);
  t.projection = glm::mat4(1.0f);
  t.projection[0][0] = 1.0f / half_w;
  t.projection[1][1] = 1.0f / half_h;
  t.projection[2][2] = -1.0f;
  t.projection[3][0] = -centre.x / half_w + offset.x / aspect;
  t.projection[3][1] = -centre.y / half_h + offset.y;
  t.orthographic = true;
  return t;
}

Renderer::Renderer()
    : thin_lines_({"thin_lines.vert.glsl"}, {}, {"thin_lines.frag.glsl"}),
      point_({"point.vert.glsl"}, {}, {"point.frag.glsl"}) {}

GlProgram& Renderer::lines_program(bool hard_edge, bool outline) {
  const int key = (hard_edge ? 1 : 0) | (outline ? 2 : 0);
  if (!lines_[key]) {
    const std::string defines = std::string("#define HCUT_HARD_EDGE ") + (hard_edge ? "1" : "0") +
                                "\n#define HCUT_OUTLINE " + (outline ? "1" : "0") + "\n";
    lines_[key] = std::make_unique<GlProgram>(std::vector<const char*>{"lines.vert.glsl"}, std::vector<const char*>{},
                                              std::vector<const char*>{"lines.frag.glsl"}, defines);
  }
  return *lines_[key];
}

GlProgram& Renderer::mesh_program(const SurfaceStyle& s, bool isolines) {
  const int colour = static_cast<int>(s.color) & 3;
  const bool lighting = !s.uv_layout;
  // Back faces culled (GL_BACK): only front faces reach the fragment shader.
  const bool one_sided = s.cull > 0 && !s.uv_layout;
  const int key = colour | (lighting ? 4 : 0) | (isolines ? 8 : 0) | (s.wireframe ? 16 : 0) | (one_sided ? 32 : 0);
  if (!mesh_[key]) {
    const std::string defines = "#define HCUT_COLOR " + std::to_string(colour) + "\n#define HCUT_LIGHTING " +
                                (lighting ? "1" : "0") + "\n#define HCUT_ISOLINES " + (isolines ? "1" : "0") +
                                "\n#define HCUT_WIREFRAME " + (s.wireframe ? "1" : "0") +
                                "\n#define HCUT_ONE_SIDED " + (one_sided ? "1" : "0") + "\n";
    mesh_[key] = std::make_unique<GlProgram>(std::vector<const char*>{"mesh.vert.glsl"}, std::vector<const char*>{},
                                             std::vector<const char*>{"colormap.glsl", "mesh.frag.glsl"}, defines);
  }
  return *mesh_[key];
}

void Renderer::begin_view(const Viewport& vp, const glm::vec3& background) {
  glViewport(vp.x, vp.y, vp.width, vp.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(vp.x, vp.y, vp.width, vp.height);
  glClearColor(background.r, background.g, background.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void Renderer::draw_surface(const ViewTransform& t, const Viewport& vp, const GpuSurface& surface, int slot,
                            const SurfaceStyle& s) {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  // A closed surface's back faces are always hidden behind its front faces: culling them halves the
  // triangles software OpenGL sets up and rasterizes. Open surfaces show them in their own colour.
  if (s.cull != 0 && !s.uv_layout) {
    glEnable(GL_CULL_FACE);
    glCullFace(s.cull > 0 ? GL_BACK : GL_FRONT);
  } else {
    glDisable(GL_CULL_FACE);
  }
  GlProgram& prog = mesh_program(s, s.isolines && surface.has_distance() && s.iso_spacing > 0.0f);
  prog.use();
  prog.set("u_model_view", t.model_view);
  prog.set("u_projection", t.projection);
  prog.set("u_viewport", glm::vec2(vp.width, vp.height));
  prog.set("u_uv_layout", s.uv_layout ? 1 : 0);
  prog.set("u_orthographic", t.orthographic ? 1 : 0);
  prog.set("u_base_color", palette::kSurface);
  prog.set("u_back_color", palette::kBackFace);
  prog.set("u_max_distance", s.max_distance);
  prog.set("u_iso_spacing", s.iso_spacing);
  prog.set("u_iso_width", s.iso_width * scale_);
  prog.set("u_wire_width", s.wire_width * scale_);
  prog.set("u_checker_count", s.checker_count);
  prog.set("u_stretch_max", s.stretch_max);
  // Per-corner data only where it matters: UVs (checkerboard, UV layout), per-face stretch, and the
  // wireframe's barycentrics; else the indexed form (a third of the vertex work).
  const bool per_corner =
      s.uv_layout || s.color == ColorMode::Checkerboard || s.color == ColorMode::Stretch || s.wireframe;
  surface.draw(slot, per_corner);
}

void Renderer::draw_lines(const ViewTransform& t, const Viewport& vp, const GpuLines& lines, const LineStyle& ls) {
  if (lines.count() < 2) return;
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  // Hard-edged opaque lines write their colour as is: blending would only read the target back.
  if (ls.hard_edge && ls.alpha >= 1.0f) {
    glDisable(GL_BLEND);
  } else {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  }
  glDepthMask(GL_FALSE);  // overlapping line sets blend instead of hiding each other
  GlProgram& prog = lines_program(ls.hard_edge, ls.outline_px > 0.0f);
  prog.use();
  prog.set("u_mvp", t.projection * t.model_view);
  prog.set("u_viewport", glm::vec2(vp.width, vp.height));
  prog.set("u_width", ls.width_px * scale_);
  // The quad reaches a quarter pixel beyond the last pixel the fragment shader keeps (the half pixel of
  // the anti-aliased rim, none for hard edges), so that rasterization never decides an edge pixel.
  prog.set("u_fringe", ls.hard_edge ? 0.25f : 0.75f);
  prog.set("u_depth_bias", t.orthographic ? 2e-3f : 1e-3f);
  prog.set("u_color", glm::vec4(ls.color, ls.alpha));
  prog.set("u_outline", ls.outline_px * scale_);
  prog.set("u_per_segment_colour", ls.per_segment && lines.has_colours() ? 1 : 0);
  prog.set("u_points", 1);  // units 1 and 2: unit 0 stays ImGui's
  prog.set("u_colours", 2);
  lines.draw_segments(1);
  glDepthMask(GL_TRUE);
}

void Renderer::draw_thin_lines(const ViewTransform& t, const Viewport& vp, const GpuLines& lines,
                               const glm::vec3& colour) {
  if (lines.count() < 2) return;
  if (scale_ > 1.0f) {
    LineStyle ls;
    ls.color = colour;
    ls.width_px = 1.0f;  // times the scale in draw_lines
    ls.hard_edge = true;
    draw_lines(t, vp, lines, ls);
    return;
  }
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_BLEND);
  glDepthMask(GL_FALSE);  // as the thick lines: line sets drawn later are not hidden by this one
  thin_lines_.use();
  thin_lines_.set("u_mvp", t.projection * t.model_view);
  thin_lines_.set("u_depth_bias", t.orthographic ? 2e-3f : 1e-3f);
  thin_lines_.set("u_color", colour);
  lines.draw_gl_lines();
  glDepthMask(GL_TRUE);
}

void Renderer::draw_marker(const ViewTransform& t, const GpuLines& point, float size_px, const glm::vec3& fill) {
  if (point.count() == 0) return;
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_PROGRAM_POINT_SIZE);
  point_.use();
  point_.set("u_model_view", t.model_view);
  point_.set("u_projection", t.projection);
  point_.set("u_size", size_px * scale_);
  point_.set("u_fill", fill);
  point_.set("u_depth_bias", 4e-3f);
  point.draw_points();
}

}  // namespace hcut::view
