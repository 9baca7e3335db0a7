#pragma once
// Move-only owners of GL object names (one per kind) and a shader program that reports its
// compile/link log. Every constructor and destructor needs a current context.
#include <string>
#include <utility>
#include <vector>

#include "render/gl/gl.h"

namespace romscope::render {

// GlName<Kind>: generates a name on construction, deletes it on destruction.
template <typename Kind>
class GlName {
 public:
  GlName() : id_(Kind::create()) {}
  ~GlName() {
    if (id_ != 0) Kind::destroy(id_);
  }
  GlName(GlName&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
  GlName& operator=(GlName&& other) noexcept {
    if (this != &other) {
      if (id_ != 0) Kind::destroy(id_);
      id_ = std::exchange(other.id_, 0);
    }
    return *this;
  }
  GlName(const GlName&) = delete;
  GlName& operator=(const GlName&) = delete;

  GLuint id() const { return id_; }

 private:
  GLuint id_ = 0;
};

struct BufferKind {
  static GLuint create();
  static void destroy(GLuint id);
};
struct VertexArrayKind {
  static GLuint create();
  static void destroy(GLuint id);
};
struct FramebufferKind {
  static GLuint create();
  static void destroy(GLuint id);
};
struct RenderbufferKind {
  static GLuint create();
  static void destroy(GLuint id);
};
struct TextureKind {
  static GLuint create();
  static void destroy(GLuint id);
};

using Buffer = GlName<BufferKind>;
using VertexArray = GlName<VertexArrayKind>;
using Framebuffer = GlName<FramebufferKind>;
using Renderbuffer = GlName<RenderbufferKind>;
using Texture = GlName<TextureKind>;

struct ShaderStage {
  GLenum type = GL_VERTEX_SHADER;  // GL_VERTEX_SHADER, GL_FRAGMENT_SHADER, GL_GEOMETRY_SHADER
  std::string source;              // complete GLSL, starting with #version
  std::string name;                // for error messages, e.g. "skinned.vert"
};

class ShaderProgram {
 public:
  // Compiles and links; throws std::runtime_error naming the stage (or "link") with GL's info
  // log. feedback_varyings, when given, are captured interleaved (GL_INTERLEAVED_ATTRIBS).
  explicit ShaderProgram(const std::vector<ShaderStage>& stages,
                         const std::vector<std::string>& feedback_varyings = {});
  ~ShaderProgram();
  ShaderProgram(ShaderProgram&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
  ShaderProgram& operator=(ShaderProgram&& other) noexcept;
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  GLuint id() const { return id_; }
  void use() const;
  GLint uniform(const char* name) const;  // −1 when absent or optimised out
  // Routes a named uniform block to a binding point (GL 3.3 has no layout(binding)); no-op when
  // the program does not use the block.
  void bindUniformBlock(const char* block, GLuint binding) const;

 private:
  GLuint id_ = 0;
};

// A program from embedded shader assets (assets/shaders/<name>), #include "x" expanded.
ShaderProgram programFromAssets(const std::vector<std::pair<GLenum, std::string>>& stages,
                                const std::vector<std::string>& feedback_varyings = {});

}  // namespace romscope::render
