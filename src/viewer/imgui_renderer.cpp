#include "viewer/imgui_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>

namespace hcut::view {
namespace {
// Integer pixel coordinate within a rounding error, else -1.
int whole_pixel(float v) {
  const float r = std::round(v);
  return std::abs(v - r) < 1e-3f ? static_cast<int>(r) : -1;
}
}  // namespace

std::optional<ImGuiRenderer::PixelRect> ImGuiRenderer::opaque_rect(const ImDrawList& list, const ImDrawCmd& cmd,
                                                                   unsigned first, const ImVec2& white_uv,
                                                                   const ImVec2& off, const ImVec2& scale) {
  if (cmd.ElemCount < first + 6) return std::nullopt;
  const ImDrawIdx* idx = list.IdxBuffer.Data + cmd.IdxOffset + first;
  // ImDrawList::PrimRect: corners k..k+3 clockwise from the top left, triangles (k, k+1, k+2), (k, k+2, k+3).
  const unsigned k = idx[0];
  if (idx[1] != k + 1 || idx[2] != k + 2 || idx[3] != k || idx[4] != k + 2 || idx[5] != k + 3) return std::nullopt;
  if (cmd.VtxOffset + k + 3 >= static_cast<unsigned>(list.VtxBuffer.Size)) return std::nullopt;
  const ImDrawVert* v = list.VtxBuffer.Data + cmd.VtxOffset + k;
  for (int i = 0; i < 4; ++i)
    if (v[i].col != v[0].col || v[i].uv.x != white_uv.x || v[i].uv.y != white_uv.y) return std::nullopt;
  if ((v[0].col & IM_COL32_A_MASK) != IM_COL32_A_MASK) return std::nullopt;  // blended: not a plain fill
  if (v[0].pos.y != v[1].pos.y || v[1].pos.x != v[2].pos.x || v[2].pos.y != v[3].pos.y || v[3].pos.x != v[0].pos.x)
    return std::nullopt;
  PixelRect r;
  r.x0 = whole_pixel((v[0].pos.x - off.x) * scale.x);
  r.y0 = whole_pixel((v[0].pos.y - off.y) * scale.y);
  r.x1 = whole_pixel((v[2].pos.x - off.x) * scale.x);
  r.y1 = whole_pixel((v[2].pos.y - off.y) * scale.y);
  // Edges off the pixel grid: which pixels the triangles cover is the rasterizer's to decide.
  if (r.x0 < 0 || r.y0 < 0 || r.x1 < 0 || r.y1 < 0 || r.x1 <= r.x0 || r.y1 <= r.y0) return std::nullopt;
  const ImU32 c = v[0].col;
  r.colour = ImVec4(float((c >> IM_COL32_R_SHIFT) & 0xFF) / 255.0f, float((c >> IM_COL32_G_SHIFT) & 0xFF) / 255.0f,
                    float((c >> IM_COL32_B_SHIFT) & 0xFF) / 255.0f, 1.0f);
  return r;
}

ImGuiRenderer::ImGuiRenderer() : program_({"imgui.vert.glsl"}, {}, {"imgui.frag.glsl"}) {
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vertices_);
  glGenBuffers(1, &indices_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vertices_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_);  // vertex-array state
  const GLsizei stride = sizeof(ImDrawVert);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(ImDrawVert, pos)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(ImDrawVert, uv)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, reinterpret_cast<void*>(offsetof(ImDrawVert, col)));
  glBindVertexArray(0);
}

ImGuiRenderer::~ImGuiRenderer() {
  glDeleteVertexArrays(1, &vao_);
  glDeleteBuffers(1, &vertices_);
  glDeleteBuffers(1, &indices_);
}

void ImGuiRenderer::set_state(const ImDrawData* data, int fb_w, int fb_h) {
  glViewport(0, 0, fb_w, fb_h);
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_SCISSOR_TEST);
  // Pixel coordinates of the display rectangle to clip space, y down.
  const float l = data->DisplayPos.x, r = l + data->DisplaySize.x;
  const float t = data->DisplayPos.y, b = t + data->DisplaySize.y;
  glm::mat4 projection(0.0f);
  projection[0][0] = 2.0f / (r - l);
  projection[1][1] = 2.0f / (t - b);
  projection[2][2] = -1.0f;
  projection[3][0] = (r + l) / (l - r);
  projection[3][1] = (t + b) / (b - t);
  projection[3][3] = 1.0f;
  program_.use();
  program_.set("u_projection", projection);
  program_.set("u_texture", 0);
  glActiveTexture(GL_TEXTURE0);
  glBindVertexArray(vao_);
}

namespace {
// The scissor box of a command (GL pixels, y up), as the backend sets it.
PixelBox scissor_box(const ImDrawCmd& cmd, const ImVec2& off, const ImVec2& scale, int fb_h) {
  const float x0 = (cmd.ClipRect.x - off.x) * scale.x, y0 = (cmd.ClipRect.y - off.y) * scale.y;
  const float x1 = (cmd.ClipRect.z - off.x) * scale.x, y1 = (cmd.ClipRect.w - off.y) * scale.y;
  if (x1 <= x0 || y1 <= y0) return PixelBox{};
  const int gx = static_cast<int>(x0), gy = static_cast<int>(fb_h - y1);
  return PixelBox{gx, gy, gx + static_cast<int>(x1 - x0), gy + static_cast<int>(y1 - y0)};
}
}  // namespace

void ImGuiRenderer::draw(const ImDrawData* data, const WindowCacheFrame* cache) {
  if (!data || data->CmdListsCount == 0) return;
  const int fb_w = static_cast<int>(data->DisplaySize.x * data->FramebufferScale.x);
  const int fb_h = static_cast<int>(data->DisplaySize.y * data->FramebufferScale.y);
  if (fb_w <= 0 || fb_h <= 0) return;
  // Every window's vertices and indices, one after the other.
  vertex_data_.resize(0);
  index_data_.resize(0);
  for (int n = 0; n < data->CmdListsCount; ++n) {
    const ImDrawList* list = data->CmdLists[n];
    const int v = vertex_data_.Size, i = index_data_.Size;
    vertex_data_.resize(v + list->VtxBuffer.Size);
    index_data_.resize(i + list->IdxBuffer.Size);
    if (list->VtxBuffer.Size) std::memcpy(vertex_data_.Data + v, list->VtxBuffer.Data, list->VtxBuffer.size_in_bytes());
    if (list->IdxBuffer.Size) std::memcpy(index_data_.Data + i, list->IdxBuffer.Data, list->IdxBuffer.size_in_bytes());
  }
  if (index_data_.empty()) return;
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vertices_);
  glBufferData(GL_ARRAY_BUFFER, vertex_data_.size_in_bytes(), vertex_data_.Data, GL_STREAM_DRAW);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, index_data_.size_in_bytes(), index_data_.Data, GL_STREAM_DRAW);

  set_state(data, fb_w, fb_h);
  const ImVec2 off = data->DisplayPos, scale = data->FramebufferScale;
  if (cache) {
    // Each window's pixels lie within the scissor boxes of its commands that draw (and within the
    // framebuffer).
    boxes_.assign(data->CmdListsCount, PixelBox{});
    for (int n = 0; n < data->CmdListsCount; ++n) {
      PixelBox& u = boxes_[n];
      const ImDrawList& list = *data->CmdLists[n];
      for (const ImDrawCmd& cmd : list.CmdBuffer) {
        if (cmd.ElemCount == 0 && !cmd.UserCallback) continue;  // draws nothing
        PixelBox b = scissor_box(cmd, off, scale, fb_h);
        if (!cmd.UserCallback) {
          // Window backgrounds are drawn under a scissor of the whole display: the box of the
          // command's vertices bounds the pixels too (covered pixels have their centres inside).
          float lo_x = 1e30f, lo_y = 1e30f, hi_x = -1e30f, hi_y = -1e30f;
          for (unsigned i = 0; i < cmd.ElemCount; ++i) {
            const unsigned k = cmd.VtxOffset + list.IdxBuffer[static_cast<int>(cmd.IdxOffset + i)];
            if (k >= static_cast<unsigned>(list.VtxBuffer.Size)) continue;
            const ImVec2 p = list.VtxBuffer[static_cast<int>(k)].pos;
            lo_x = std::min(lo_x, p.x), hi_x = std::max(hi_x, p.x);
            lo_y = std::min(lo_y, p.y), hi_y = std::max(hi_y, p.y);
          }
          if (hi_x < lo_x) continue;
          const int vx0 = static_cast<int>(std::floor((lo_x - off.x) * scale.x));
          const int vx1 = static_cast<int>(std::ceil((hi_x - off.x) * scale.x));
          const int vy0 = fb_h - static_cast<int>(std::ceil((hi_y - off.y) * scale.y));
          const int vy1 = fb_h - static_cast<int>(std::floor((lo_y - off.y) * scale.y));
          b = b.intersection(PixelBox{vx0, vy0, vx1, vy1});
        }
        b = b.intersection(PixelBox{0, 0, fb_w, fb_h});
        if (b.empty()) continue;
        u = u.empty() ? b : PixelBox{std::min(u.x0, b.x0), std::min(u.y0, b.y0), std::max(u.x1, b.x1),
                                     std::max(u.y1, b.y1)};
      }
    }
    cache_.begin_frame(*data, fb_w, fb_h, boxes_, *cache);
  }
  const GLenum index_type = sizeof(ImDrawIdx) == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT;
  const ImFontAtlas* atlas = ImGui::GetIO().Fonts;
  const ImTextureID white_texture = atlas->TexID;  // holds the white texel at white_uv
  const ImVec2 white_uv = atlas->TexUvWhitePixel;
  std::size_t list_vertex = 0, list_index = 0;  // where each window's data start
  const std::vector<PixelBox> whole{PixelBox{0, 0, fb_w, fb_h}};
  for (int n = 0; n < data->CmdListsCount; ++n) {
    const ImDrawList* list = data->CmdLists[n];
    // A window copied from the cache is still drawn where it lies over a view (under the scissor
    // of those pixels alone): what it blends with there is new in each frame.
    const std::vector<PixelBox>* copied = cache ? cache_.copy_if_held(n) : nullptr;
    const std::vector<PixelBox>& clips = copied ? *copied : whole;
    for (const ImDrawCmd& cmd : list->CmdBuffer) {
      if (cmd.UserCallback) {
        if (cmd.UserCallback == ImDrawCallback_ResetRenderState)
          set_state(data, fb_w, fb_h);
        else
          cmd.UserCallback(list, &cmd);
        continue;
      }
      for (const PixelBox& clip : clips) {
        const PixelBox box = scissor_box(cmd, off, scale, fb_h).intersection(clip);
        if (box.empty()) continue;
        const int gx = box.x0, gy = box.y0, gw = box.x1 - box.x0, gh = box.y1 - box.y0;
        // Leading opaque fills (window backgrounds) as clears of the pixels they cover: a textured,
        // blended rectangle costs software OpenGL far more per pixel, and writes the same colour.
        unsigned first = 0;
        if (cmd.GetTexID() == white_texture)
          while (const auto rect = opaque_rect(*list, cmd, first, white_uv, off, scale)) {
            // The rectangle's rows in GL pixels: [fb_h - y1, fb_h - y0).
            const int cx0 = std::max(rect->x0, gx), cx1 = std::min(rect->x1, gx + gw);
            const int cy0 = std::max(fb_h - rect->y1, gy), cy1 = std::min(fb_h - rect->y0, gy + gh);
            if (cx1 > cx0 && cy1 > cy0) {
              glScissor(cx0, cy0, cx1 - cx0, cy1 - cy0);
              glClearColor(rect->colour.x, rect->colour.y, rect->colour.z, rect->colour.w);
              glClear(GL_COLOR_BUFFER_BIT);
            }
            first += 6;
          }
        if (first == cmd.ElemCount) continue;
        glScissor(gx, gy, gw, gh);
        glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(reinterpret_cast<std::intptr_t>(cmd.GetTexID())));
        glDrawElementsBaseVertex(GL_TRIANGLES, static_cast<GLsizei>(cmd.ElemCount - first), index_type,
                                 reinterpret_cast<void*>((list_index + cmd.IdxOffset + first) * sizeof(ImDrawIdx)),
                                 static_cast<GLint>(list_vertex + cmd.VtxOffset));
      }
    }
    list_vertex += static_cast<std::size_t>(list->VtxBuffer.Size);
    list_index += static_cast<std::size_t>(list->IdxBuffer.Size);
  }
  if (cache) cache_.end_frame();
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_BLEND);
  glBindVertexArray(0);
  glUseProgram(0);
}

}  // namespace hcut::view
