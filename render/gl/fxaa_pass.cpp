#include "render/gl/fxaa_pass.h"

#include <string>

#include "core/error/error.h"
#include "render/gl/gl_error.h"

namespace romscope::render {

FxaaPass::FxaaPass(int width, int height)
    : program_(
          programFromAssets({{GL_VERTEX_SHADER, "fxaa.vert"}, {GL_FRAGMENT_SHADER, "fxaa.frag"}})) {
  scene_uniform_ = program_.uniform("u_scene");
  texel_uniform_ = program_.uniform("u_texel");
  uv_min_uniform_ = program_.uniform("u_uv_min");
  uv_max_uniform_ = program_.uniform("u_uv_max");
  resize(width, height);
}

void FxaaPass::resize(int width, int height) {
  if (width <= 0 || height <= 0) {
    throw Error(
        ErrorKind::Input, "FXAA pass",
        "size must be positive, got " + std::to_string(width) + "x" + std::to_string(height));
  }
  if (width == width_ && height == height_) return;
  width_ = width;
  height_ = height;
  allocate();
}

void FxaaPass::allocate() {
  GLint previous_texture = 0, previous_framebuffer = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous_texture);
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous_framebuffer);
  glBindTexture(GL_TEXTURE_2D, colour_.id());
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width_, height_, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  // linear: the half-texel taps read the mean of 2x2 pixels in one fetch
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previous_texture));
  glBindRenderbuffer(GL_RENDERBUFFER, depth_stencil_.id());
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width_, height_);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour_.id(), 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                            depth_stencil_.id());
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous_framebuffer));
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw Error(ErrorKind::Internal,
                "FXAA pass " + std::to_string(width_) + "x" + std::to_string(height_) +
                    ": framebuffer incomplete (status " + std::to_string(status) + ")");
  }
  checkGl("FxaaPass::allocate");
}

void FxaaPass::bindForScene() const {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
}

void FxaaPass::apply(GLuint destination, int x, int y, int w, int h) const {
  glBindFramebuffer(GL_FRAMEBUFFER, destination);
  if (w <= 0 || h <= 0) return;
  glViewport(x, y, w, h);
  glScissor(x, y, w, h);
  glEnable(GL_SCISSOR_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  program_.use();
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, colour_.id());
  const float tx = 1.0f / static_cast<float>(width_), ty = 1.0f / static_cast<float>(height_);
  glUniform1i(scene_uniform_, 0);
  glUniform2f(texel_uniform_, tx, ty);
  glUniform2f(uv_min_uniform_, (static_cast<float>(x) + 0.5f) * tx,
              (static_cast<float>(y) + 0.5f) * ty);
  glUniform2f(uv_max_uniform_, (static_cast<float>(x + w) - 0.5f) * tx,
              (static_cast<float>(y + h) - 0.5f) * ty);
  glBindVertexArray(empty_vertex_array_.id());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glUseProgram(0);
  checkGl("FxaaPass::apply");
}

}  // namespace romscope::render
