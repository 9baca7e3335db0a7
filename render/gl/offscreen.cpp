#include "render/gl/offscreen.h"

#include <algorithm>
#include <stb/stb_image_write.h>

#include "core/error/error.h"
#include "render/gl/gl_error.h"

namespace romscope::render {

OffscreenTarget::OffscreenTarget(int width, int height, int samples)
    : requested_samples_(std::max(1, samples)) {
  resize(width, height);
}

void OffscreenTarget::resize(int width, int height) {
  if (width <= 0 || height <= 0) {
    throw Error(
        ErrorKind::Input, "offscreen target",
        "size must be positive, got " + std::to_string(width) + "x" + std::to_string(height));
  }
  width_ = width;
  height_ = height;
  allocate();
}

void OffscreenTarget::allocate() {
  GLint max_samples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples_ = std::clamp(requested_samples_, 1, std::max(1, static_cast<int>(max_samples)));
  allocate(draw_, samples_, true);
  if (samples_ > 1) allocate(resolve_, 1, false);
  checkGl("OffscreenTarget::allocate");
}

void OffscreenTarget::allocate(Attachments& a, int samples, bool depth) {
  GLint previous = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  const auto storage = [&](GLenum format) {
    if (samples > 1) {
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width_, height_);
    } else {
      glRenderbufferStorage(GL_RENDERBUFFER, format, width_, height_);
    }
  };
  glBindRenderbuffer(GL_RENDERBUFFER, a.colour.id());
  storage(GL_RGBA8);
  if (depth) {
    glBindRenderbuffer(GL_RENDERBUFFER, a.depth_stencil.id());
    storage(GL_DEPTH24_STENCIL8);
  }
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, a.framebuffer.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, a.colour.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                            depth ? a.depth_stencil.id() : 0);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw Error(ErrorKind::Internal,
                "offscreen target " + std::to_string(width_) + "x" + std::to_string(height_) +
                    " with " + std::to_string(samples) +
                    " samples: framebuffer incomplete (status " + std::to_string(status) + ")");
  }
}

void OffscreenTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, draw_.framebuffer.id());
  glViewport(0, 0, width_, height_);
}

void OffscreenTarget::resolve() const {
  if (samples_ <= 1) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_.framebuffer.id());
    return;
  }
  // a multisampled blit must cover equal rectangles with GL_NEAREST; no scissor applies to it
  const GLboolean scissor = glIsEnabled(GL_SCISSOR_TEST);
  glDisable(GL_SCISSOR_TEST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_.framebuffer.id());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_.framebuffer.id());
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, resolve_.framebuffer.id());
  if (scissor == GL_TRUE) glEnable(GL_SCISSOR_TEST);
}

void OffscreenTarget::bindForReading() const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER,
                    samples_ > 1 ? resolve_.framebuffer.id() : draw_.framebuffer.id());
}

void OffscreenTarget::bindDefault() {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

std::vector<std::uint8_t> readPixelsRgba(int width, int height) {
  if (width <= 0 || height <= 0) return {};
  const auto row = static_cast<std::size_t>(width) * 4;
  std::vector<std::uint8_t> pixels(row * static_cast<std::size_t>(height));
  GLint previous_alignment = 4;
  glGetIntegerv(GL_PACK_ALIGNMENT, &previous_alignment);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  glPixelStorei(GL_PACK_ALIGNMENT, previous_alignment);
  checkGl("readPixelsRgba");
  for (int y = 0; y < height / 2; ++y) {
    auto top = pixels.begin() + static_cast<std::ptrdiff_t>(row * static_cast<std::size_t>(y));
    auto bottom = pixels.begin() +
                  static_cast<std::ptrdiff_t>(row * static_cast<std::size_t>(height - 1 - y));
    std::swap_ranges(top, top + static_cast<std::ptrdiff_t>(row), bottom);
  }
  return pixels;
}

void writePng(const std::string& path, int width, int height,
              const std::vector<std::uint8_t>& rgba) {
  if (width <= 0 || height <= 0 ||
      rgba.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4) {
    throw Error(ErrorKind::Internal, "writePng " + path,
                std::to_string(rgba.size()) + " bytes do not make a " + std::to_string(width) +
                    "x" + std::to_string(height) + " RGBA image");
  }
  if (stbi_write_png(path.c_str(), width, height, 4, rgba.data(), width * 4) == 0) {
    throw Error(ErrorKind::Input, path, "cannot write the PNG (is the folder there and writable?)");
  }
}

}  // namespace romscope::render
