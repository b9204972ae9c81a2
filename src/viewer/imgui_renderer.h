// Draws Dear ImGui's draw data (the panels, captions, colour bars) in place of the OpenGL3 backend's
// RenderDrawData, with the same shading and blending, so the pictures are the same. The backend
// rewrites one buffer object per window (glBufferSubData over data an earlier draw of the frame still
// reads, which a driver may only do once those draws are done); here all windows' vertices and
// indices go into fresh storage once per frame (glBufferData). Opaque rectangles of one colour at
// the start of a draw command (the windows' backgrounds) are cleared instead of drawn: a textured,
// blended rectangle costs software OpenGL far more per pixel.
// With a WindowCacheFrame, windows unchanged since the last frame are copied from their kept pixels
// (imgui_window_cache.h) instead of drawn.
// The backend still creates the font texture (ImGui_ImplOpenGL3_NewFrame). GL thread only.
#pragma once

#include <optional>

#include <imgui.h>

#include "viewer/gl_program.h"
#include "viewer/imgui_window_cache.h"

namespace hcut::view {

class ImGuiRenderer {
 public:
  ImGuiRenderer();  // compiles its shaders (throws std::runtime_error with the log)
  ~ImGuiRenderer();
  ImGuiRenderer(const ImGuiRenderer&) = delete;
  ImGuiRenderer& operator=(const ImGuiRenderer&) = delete;

  // Draws into the bound framebuffer (of DisplaySize x FramebufferScale pixels). Leaves blending,
  // depth test, culling and the scissor test off and no vertex array bound. With `cache`, windows
  // whose draw lists are the same as in the last call with a cache are copied instead of drawn.
  void draw(const ImDrawData* data, const WindowCacheFrame* cache = nullptr);
  const ImGuiWindowCache::Stats& cache_stats() const { return cache_.stats(); }

 private:
  struct PixelRect {
    int x0, y0, x1, y1;  // pixels covered: [x0, x1) x [y0, y1), y down
    ImVec4 colour;
  };
  // The rectangle drawn by indices first..first+5 of cmd when they are one (two triangles over four
  // corners on whole pixels, one opaque colour, the atlas's white texel), else nothing.
  static std::optional<PixelRect> opaque_rect(const ImDrawList& list, const ImDrawCmd& cmd, unsigned first,
                                              const ImVec2& white_uv, const ImVec2& off, const ImVec2& scale);
  void set_state(const ImDrawData* data, int fb_w, int fb_h);  // blending, scissor, program, projection
  GlProgram program_;
  GLuint vao_ = 0, vertices_ = 0, indices_ = 0;
  ImVector<ImDrawVert> vertex_data_;
  ImVector<ImDrawIdx> index_data_;
  ImGuiWindowCache cache_;
  std::vector<PixelBox> boxes_;  // per window: the union of its scissor boxes
};

}  // namespace hcut::view
