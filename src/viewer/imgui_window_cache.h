// The pixels of Dear ImGui windows kept from one frame to the next, so that a window whose draw list
// is the same as in the last frame is copied instead of drawn again. Text is small textured, blended
// triangles, the dearest pixels of a frame on software OpenGL, and the panel and the captions do
// not change while the camera orbits.
//
// A window (draw list) is cached only where its pixels depend on nothing but its draw list and the
// background beneath it: it uses the font atlas alone (an image window's texture may change) and
// runs no callbacks. Where its box (the pixels it may touch) meets one of the caller's live
// rectangles (the views, drawn anew each frame) or another window's box, it is drawn again (under
// the scissor of those pixels alone) instead of copied. The caller's background colour (what is beneath the windows outside the
// live rectangles), the framebuffer and its size, the display rectangle and scale and the font
// texture are part of the key: a change drops every entry.
// GL thread only.
#pragma once

#include <vector>

#include <glm/glm.hpp>
#include <imgui.h>

#include "viewer/gl.h"

namespace hcut::view {

struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // GL pixels (y up): [x0, x1) x [y0, y1)
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  bool overlaps(const PixelBox& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  PixelBox intersection(const PixelBox& o) const;  // empty() when they do not overlap
  bool operator==(const PixelBox&) const = default;
};

// What the cache needs to know of a frame besides its windows.
struct WindowCacheFrame {
  std::vector<PixelBox> live;  // drawn anew every frame (the views): windows over them are not cached
  glm::vec3 background{0.0f};  // the colour beneath the windows outside the live rectangles
};

class ImGuiWindowCache {
 public:
  ImGuiWindowCache() = default;
  ~ImGuiWindowCache();
  ImGuiWindowCache(const ImGuiWindowCache&) = delete;
  ImGuiWindowCache& operator=(const ImGuiWindowCache&) = delete;

  // Starts a frame drawn into the bound draw framebuffer (fb_w x fb_h pixels); `boxes[n]` bounds
  // the pixels list n may touch. Decides which lists may be cached this frame.
  void begin_frame(const ImDrawData& data, int fb_w, int fb_h, const std::vector<PixelBox>& boxes,
                   const WindowCacheFrame& frame);
  // When the cache holds list n's pixels for this very list, copies them and returns the boxes
  // where the list must still be drawn (its box within the live rectangles and other windows'
  // boxes); else null: draw the whole list. Call in drawing order.
  const std::vector<PixelBox>* copy_if_held(int n);
  // After every list is drawn: keeps the pixels of the cacheable lists that were drawn.
  void end_frame();

  struct Stats {
    int copied = 0;  // windows copied from the cache in the last frame
    int drawn = 0;   // windows drawn
  };
  const Stats& stats() const { return stats_; }

 private:
  struct Command {
    ImVec4 clip;
    ImTextureID texture;
    unsigned vtx_offset, idx_offset, elem_count;
    bool operator==(const Command& o) const {
      return clip.x == o.clip.x && clip.y == o.clip.y && clip.z == o.clip.z && clip.w == o.clip.w &&
             texture == o.texture && vtx_offset == o.vtx_offset && idx_offset == o.idx_offset &&
             elem_count == o.elem_count;
    }
  };
  struct Entry {
    PixelBox box;
    std::vector<PixelBox> excluded;  // as it was when the pixels were kept
    std::vector<ImDrawVert> vertices;
    std::vector<ImDrawIdx> indices;
    std::vector<Command> commands;
  };
  struct FrameKey {
    GLint framebuffer = -1;
    int width = 0, height = 0;
    ImVec2 display_pos{0, 0}, display_size{0, 0}, scale{0, 0};
    ImTextureID font = nullptr;
    glm::vec3 background{0.0f};
    bool operator==(const FrameKey& o) const {
      return framebuffer == o.framebuffer && width == o.width && height == o.height &&
             display_pos.x == o.display_pos.x && display_pos.y == o.display_pos.y &&
             display_size.x == o.display_size.x && display_size.y == o.display_size.y && scale.x == o.scale.x &&
             scale.y == o.scale.y && font == o.font && background == o.background;
    }
  };
  static bool same_list(const Entry& e, const ImDrawList& list);
  static Entry entry_of(const ImDrawList& list, const PixelBox& box);
  void allocate(int width, int height);
  void blit(GLuint from, GLuint to, const PixelBox& box) const;

  GLuint fbo_ = 0, colour_ = 0;  // the kept pixels, the framebuffer's size
  int width_ = 0, height_ = 0;
  FrameKey key_;
  GLint target_ = 0;                 // this frame's draw framebuffer
  const ImDrawData* data_ = nullptr;
  std::vector<PixelBox> boxes_;      // this frame's lists' boxes
  // Per list of this frame: where its pixels depend on more than the list (its box within the live
  // rectangles and within other windows' boxes), disjoint boxes. There it is drawn, not copied.
  std::vector<std::vector<PixelBox>> excluded_;
  std::vector<char> cacheable_;      // per list of this frame
  std::vector<int> held_;            // per list of this frame: its entry in entries_ if copied, else -1
  std::vector<Entry> entries_;       // what the cache texture holds (from earlier frames)
  Stats stats_;
};

}  // namespace hcut::view
