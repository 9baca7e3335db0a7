#pragma once
// FXAA for the 3D view (render/gl/antialiasing.h says when): the scene is drawn into this pass's
// own single-sample framebuffer (an RGBA8 texture and a depth/stencil renderbuffer), then apply()
// draws the scene's rectangle, antialiased (assets/shaders/fxaa.frag), into the destination
// framebuffer at the same place. The panels draw over the destination afterwards, untouched.
#include "render/gl/gl_objects.h"

namespace romscope::render {

class FxaaPass {
 public:
  // Throws romscope::Error (kind Input) for a size that is not positive, (kind Internal) when
  // the driver cannot make the framebuffer, (kind Display) when the shader does not build.
  FxaaPass(int width, int height);

  void resize(int width, int height);  // no-op at the same size; contents become undefined
  // Binds the pass's framebuffer for drawing the scene; the viewport is the caller's.
  void bindForScene() const;
  // The rectangle x, y, w, h (GL pixels, origin bottom-left) of the scene into `destination`
  // (0: the window). Leaves `destination` bound, blending and depth test off, the viewport and
  // scissor on the rectangle.
  void apply(GLuint destination, int x, int y, int w, int h) const;

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void allocate();

  ShaderProgram program_;
  VertexArray empty_vertex_array_;  // core profile: a draw needs a vertex array bound
  Framebuffer framebuffer_;
  Texture colour_;
  Renderbuffer depth_stencil_;
  GLint scene_uniform_ = -1, texel_uniform_ = -1, uv_min_uniform_ = -1, uv_max_uniform_ = -1;
  int width_ = 0, height_ = 0;
};

}  // namespace romscope::render
