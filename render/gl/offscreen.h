#pragma once
// Rendering without a visible window: a framebuffer object with an RGBA8 colour and a
// DEPTH24_STENCIL8 renderbuffer, read back top-down and written as PNG (Debian's libstb).
#include <cstdint>
#include <string>
#include <vector>

#include "render/gl/gl_objects.h"

namespace romscope::render {

class OffscreenTarget {
 public:
  // Throws std::runtime_error when the framebuffer is incomplete or the size is not positive.
  OffscreenTarget(int width, int height);

  void resize(int width, int height);  // contents become undefined
  // Binds the FBO for drawing and reading and sets the viewport to the whole target.
  void bind() const;
  static void bindDefault();  // framebuffer 0
  int width() const { return width_; }
  int height() const { return height_; }
  GLuint framebuffer() const { return framebuffer_.id(); }

 private:
  void allocate();
  Framebuffer framebuffer_;
  Renderbuffer colour_;
  Renderbuffer depth_stencil_;
  int width_ = 0;
  int height_ = 0;
};

// The bound read framebuffer's w×h RGBA pixels from (0,0), rows top-down (GL's are bottom-up).
std::vector<std::uint8_t> readPixelsRgba(int width, int height);
// Writes 8-bit RGBA rows (top-down) as PNG; throws std::runtime_error naming the path on failure.
void writePng(const std::string& path, int width, int height,
              const std::vector<std::uint8_t>& rgba);

}  // namespace romscope::render
