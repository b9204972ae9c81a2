// An offscreen framebuffer (RGBA8 colour + 24-bit depth) for screenshots at 1x-4x the window's
// resolution and for headless rendering, and its read-back. GL thread only.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "viewer/gl.h"

namespace hcut::view {

class OffscreenTarget {
 public:
  OffscreenTarget() = default;
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  // (Re)allocates when the size changes; throws std::runtime_error if the FBO is incomplete
  // (e.g. larger than GL_MAX_RENDERBUFFER_SIZE).
  void resize(int width, int height);
  void bind() const;
  static void bind_default();
  // RGBA rows, top row first (PNG order).
  void read_rgba(std::vector<uint8_t>& out) const;
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  GLuint fbo_ = 0, color_ = 0, depth_ = 0;
  int width_ = 0, height_ = 0;
};

// Writes RGBA pixels as PNG through a temporary file in the same folder and a rename, so a failed
// write never leaves a partial file. Throws hcut::InputError("<path>: ...") on failure.
void write_png_atomically(const std::string& path, int width, int height, const std::vector<uint8_t>& rgba);

}  // namespace hcut::view
