#pragma once
// Rendering without a visible window: a framebuffer object with an RGBA8 colour and a
// DEPTH24_STENCIL8 renderbuffer, read back top-down and written as PNG (Debian's libstb). With
// samples > 1 the drawing framebuffer is multisampled (MSAA) and resolve() blits it into a
// single-sample one that reads back.
#include <cstdint>
#include <string>
#include <vector>

#include "render/gl/gl_objects.h"

namespace romscope::render {

inline constexpr int kDefaultSamples = 4;  // MSAA 4×: the visualiser's antialiasing

class OffscreenTarget {
 public:
  // Throws romscope::Error (kind Input) when the size is not positive, (kind Internal) when the
  // driver cannot make the framebuffer (naming the size, the sample count and the status).
  OffscreenTarget(int width, int height, int samples = 1);

  void resize(int width, int height);  // contents become undefined
  // Binds the (multisampled) FBO for drawing and reading and sets the viewport to the target.
  void bind() const;
  // Multisampled: resolves the drawing into the single-sample framebuffer and binds that for
  // reading (readPixelsRgba reads it). Single-sample: binds the FBO for reading.
  void resolve() const;
  // Binds for reading what resolve() last produced (the single-sample picture), so a read-back
  // after the panels were drawn over the resolved scene does not blit the samples over them.
  void bindForReading() const;
  static void bindDefault();  // framebuffer 0
  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }  // what the driver gave (≤ what was asked)
  GLuint framebuffer() const { return draw_.framebuffer.id(); }

 private:
  struct Attachments {
    Framebuffer framebuffer;
    Renderbuffer colour;
    Renderbuffer depth_stencil;
  };
  void allocate();
  void allocate(Attachments& a, int samples, bool depth);
  Attachments draw_;     // what the scene and the panels draw into
  Attachments resolve_;  // multisampled only: the resolved colour
  int width_ = 0;
  int height_ = 0;
  int requested_samples_ = 1;
  int samples_ = 1;
};

// The bound read framebuffer's w×h RGBA pixels from (0,0), rows top-down (GL's are bottom-up).
std::vector<std::uint8_t> readPixelsRgba(int width, int height);
// Writes 8-bit RGBA rows (top-down) as PNG; throws romscope::Error naming the path on failure
// (kind Input when the file cannot be written).
void writePng(const std::string& path, int width, int height,
              const std::vector<std::uint8_t>& rgba);

}  // namespace romscope::render
