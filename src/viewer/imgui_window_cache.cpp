#include "viewer/imgui_window_cache.h"

#include <algorithm>
#include <cstring>

namespace hcut::view {

PixelBox PixelBox::intersection(const PixelBox& o) const {
  return PixelBox{std::max(x0, o.x0), std::max(y0, o.y0), std::min(x1, o.x1), std::min(y1, o.y1)};
}

namespace {
// a minus b as up to four boxes (rows below and above b, then the parts left and right of it).
void subtract(const PixelBox& a, const PixelBox& b, std::vector<PixelBox>& out) {
  if (!a.overlaps(b)) {
    out.push_back(a);
    return;
  }
  if (b.y0 > a.y0) out.push_back(PixelBox{a.x0, a.y0, a.x1, b.y0});
  if (b.y1 < a.y1) out.push_back(PixelBox{a.x0, b.y1, a.x1, a.y1});
  const int y0 = std::max(a.y0, b.y0), y1 = std::min(a.y1, b.y1);
  if (b.x0 > a.x0) out.push_back(PixelBox{a.x0, y0, b.x0, y1});
  if (b.x1 < a.x1) out.push_back(PixelBox{b.x1, y0, a.x1, y1});
}
}  // namespace

ImGuiWindowCache::~ImGuiWindowCache() {
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  if (colour_) glDeleteTextures(1, &colour_);
}

void ImGuiWindowCache::allocate(int width, int height) {
  if (width == width_ && height == height_ && fbo_) return;
  if (!fbo_) glGenFramebuffers(1, &fbo_);
  if (!colour_) glGenTextures(1, &colour_);
  glBindTexture(GL_TEXTURE_2D, colour_);
  // Unsized, with the window's byte order as the hint: the same layout as a window framebuffer, so
  // that copies back need no conversion (software OpenGL then copies rows instead of drawing).
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, width, height, 0, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour_, 0);
  const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target_));
  width_ = complete ? width : 0;
  height_ = complete ? height : 0;
  entries_.clear();
}

bool ImGuiWindowCache::same_list(const Entry& e, const ImDrawList& list) {
  if (e.vertices.size() != static_cast<std::size_t>(list.VtxBuffer.Size) ||
      e.indices.size() != static_cast<std::size_t>(list.IdxBuffer.Size) ||
      e.commands.size() != static_cast<std::size_t>(list.CmdBuffer.Size))
    return false;
  for (int i = 0; i < list.CmdBuffer.Size; ++i) {
    const ImDrawCmd& c = list.CmdBuffer[i];
    if (!(e.commands[i] == Command{c.ClipRect, c.GetTexID(), c.VtxOffset, c.IdxOffset, c.ElemCount})) return false;
  }
  return std::memcmp(e.vertices.data(), list.VtxBuffer.Data, list.VtxBuffer.size_in_bytes()) == 0 &&
         std::memcmp(e.indices.data(), list.IdxBuffer.Data, list.IdxBuffer.size_in_bytes()) == 0;
}

ImGuiWindowCache::Entry ImGuiWindowCache::entry_of(const ImDrawList& list, const PixelBox& box) {
  Entry e;
  e.box = box;
  e.vertices.assign(list.VtxBuffer.Data, list.VtxBuffer.Data + list.VtxBuffer.Size);
  e.indices.assign(list.IdxBuffer.Data, list.IdxBuffer.Data + list.IdxBuffer.Size);
  for (const ImDrawCmd& c : list.CmdBuffer)
    e.commands.push_back(Command{c.ClipRect, c.GetTexID(), c.VtxOffset, c.IdxOffset, c.ElemCount});
  return e;
}

void ImGuiWindowCache::begin_frame(const ImDrawData& data, int fb_w, int fb_h, const std::vector<PixelBox>& boxes,
                                   const WindowCacheFrame& frame) {
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target_);
  FrameKey key;
  key.framebuffer = target_;
  key.width = fb_w;
  key.height = fb_h;
  key.display_pos = data.DisplayPos;
  key.display_size = data.DisplaySize;
  key.scale = data.FramebufferScale;
  key.font = ImGui::GetIO().Fonts->TexID;
  key.background = frame.background;
  if (!(key == key_)) entries_.clear();
  key_ = key;
  allocate(fb_w, fb_h);
  data_ = &data;
  boxes_ = boxes;
  const int n_lists = data.CmdListsCount;
  cacheable_.assign(n_lists, 0);
  held_.assign(n_lists, -1);
  stats_ = Stats{};
  if (width_ == 0) return;  // no cache texture: everything is drawn
  excluded_.assign(n_lists, {});
  for (int n = 0; n < n_lists; ++n) {
    const ImDrawList& list = *data.CmdLists[n];
    const PixelBox& box = boxes_[n];
    bool ok = !box.empty();
    for (const ImDrawCmd& c : list.CmdBuffer) ok = ok && !c.UserCallback && c.GetTexID() == key.font;
    cacheable_[n] = ok ? 1 : 0;
    if (!ok) continue;
    // Where the list's pixels also depend on something else: the live rectangles and the other
    // windows. Kept as disjoint boxes, so that drawing the list in each draws each pixel once.
    std::vector<PixelBox> over;
    for (const PixelBox& live : frame.live) over.push_back(box.intersection(live));
    for (int m = 0; m < n_lists; ++m)
      if (m != n) over.push_back(box.intersection(boxes_[m]));
    std::vector<PixelBox>& ex = excluded_[n];
    for (const PixelBox& o : over) {
      if (o.empty()) continue;
      std::vector<PixelBox> pieces{o}, rest;
      for (const PixelBox& e : ex) {
        rest.clear();
        for (const PixelBox& p : pieces) subtract(p, e, rest);
        pieces.swap(rest);
      }
      ex.insert(ex.end(), pieces.begin(), pieces.end());
    }
  }
}

void ImGuiWindowCache::blit(GLuint from, GLuint to, const PixelBox& b) const {
  const GLboolean scissor = glIsEnabled(GL_SCISSOR_TEST);
  glDisable(GL_SCISSOR_TEST);  // it would clip the blit's destination
  glBindFramebuffer(GL_READ_FRAMEBUFFER, from);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to);
  // The cache holds the rows upside down (row y at height - 1 - y): Mesa stores a window's rows top
  // first and a texture's bottom first, so a copy that flips in GL terms is a plain row copy in
  // memory, and a plain GL copy would be drawn as a textured quad.
  const bool to_cache = to == fbo_;
  const PixelBox c{b.x0, height_ - b.y1, b.x1, height_ - b.y0};  // the box's rows in the cache
  if (to_cache)
    glBlitFramebuffer(b.x0, b.y0, b.x1, b.y1, c.x0, c.y1, c.x1, c.y0, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  else
    glBlitFramebuffer(c.x0, c.y1, c.x1, c.y0, b.x0, b.y0, b.x1, b.y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target_));
  if (scissor) glEnable(GL_SCISSOR_TEST);
}

const std::vector<PixelBox>* ImGuiWindowCache::copy_if_held(int n) {
  if (n < 0 || n >= static_cast<int>(cacheable_.size())) return nullptr;
  if (cacheable_[n]) {
    const ImDrawList& list = *data_->CmdLists[n];
    for (std::size_t i = 0; i < entries_.size(); ++i) {
      const Entry& e = entries_[i];
      if (!(e.box == boxes_[n]) || e.excluded != excluded_[n] || !same_list(e, list)) continue;
      std::vector<PixelBox> copy{boxes_[n]}, rest;
      for (const PixelBox& ex : excluded_[n]) {
        rest.clear();
        for (const PixelBox& c : copy) subtract(c, ex, rest);
        copy.swap(rest);
      }
      for (const PixelBox& c : copy) blit(fbo_, static_cast<GLuint>(target_), c);
      held_[n] = static_cast<int>(i);
      ++stats_.copied;
      return &excluded_[n];
    }
  }
  ++stats_.drawn;
  return nullptr;
}

void ImGuiWindowCache::end_frame() {
  std::vector<Entry> kept;
  for (int n = 0; n < static_cast<int>(cacheable_.size()); ++n) {
    if (!cacheable_[n]) continue;
    if (held_[n] >= 0) {
      kept.push_back(std::move(entries_[held_[n]]));
    } else {
      blit(static_cast<GLuint>(target_), fbo_, boxes_[n]);
      kept.push_back(entry_of(*data_->CmdLists[n], boxes_[n]));
      kept.back().excluded = excluded_[n];
    }
  }
  entries_ = std::move(kept);
  data_ = nullptr;
}

}  // namespace hcut::view
