#include "render/gl/offscreen.h"

#include <algorithm>
#include <stb/stb_image_write.h>
#include <stdexcept>

#include "render/gl/gl_error.h"

namespace romscope::render {

OffscreenTarget::OffscreenTarget(int width, int height) {
  resize(width, height);
}

void OffscreenTarget::resize(int width, int height) {
  if (width <= 0 || height <= 0) {
    throw std::runtime_error("OffscreenTarget: size must be positive, got " +
                             std::to_string(width) + "x" + std::to_string(height));
  }
  width_ = width;
  height_ = height;
  allocate();
}

void OffscreenTarget::allocate() {
  GLint previous = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  glBindRenderbuffer(GL_RENDERBUFFER, colour_.id());
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_, height_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_stencil_.id());
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width_, height_);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                            depth_stencil_.id());
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error("OffscreenTarget " + std::to_string(width_) + "x" +
                             std::to_string(height_) + ": framebuffer incomplete (status " +
                             std::to_string(status) + ")");
  }
  checkGl("OffscreenTarget::allocate");
}

void OffscreenTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
  glViewport(0, 0, width_, height_);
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
    throw std::runtime_error("writePng " + path + ": " + std::to_string(rgba.size()) +
                             " bytes do not make a " + std::to_string(width) + "x" +
                             std::to_string(height) + " RGBA image");
  }
  if (stbi_write_png(path.c_str(), width, height, 4, rgba.data(), width * 4) == 0) {
    throw std::runtime_error("writePng: cannot write " + path);
  }
}

}  // namespace romscope::render
