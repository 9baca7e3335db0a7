#include "render/gl/gl_objects.h"

#include "core/error/error.h"
#include "render/gl/shader_sources.h"

namespace romscope::render {

GLuint BufferKind::create() {
  GLuint id = 0;
  glGenBuffers(1, &id);
  return id;
}
void BufferKind::destroy(GLuint id) {
  glDeleteBuffers(1, &id);
}

GLuint VertexArrayKind::create() {
  GLuint id = 0;
  glGenVertexArrays(1, &id);
  return id;
}
void VertexArrayKind::destroy(GLuint id) {
  glDeleteVertexArrays(1, &id);
}

GLuint FramebufferKind::create() {
  GLuint id = 0;
  glGenFramebuffers(1, &id);
  return id;
}
void FramebufferKind::destroy(GLuint id) {
  glDeleteFramebuffers(1, &id);
}

GLuint RenderbufferKind::create() {
  GLuint id = 0;
  glGenRenderbuffers(1, &id);
  return id;
}
void RenderbufferKind::destroy(GLuint id) {
  glDeleteRenderbuffers(1, &id);
}

GLuint TextureKind::create() {
  GLuint id = 0;
  glGenTextures(1, &id);
  return id;
}
void TextureKind::destroy(GLuint id) {
  glDeleteTextures(1, &id);
}

namespace {

std::string shaderLog(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(length > 0 ? length : 0), '\0');
  if (length > 0) glGetShaderInfoLog(shader, length, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

std::string programLog(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(length > 0 ? length : 0), '\0');
  if (length > 0) glGetProgramInfoLog(program, length, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

// Owns the shader objects only until they are linked.
class CompiledShaders {
 public:
  ~CompiledShaders() {
    for (GLuint shader : shaders_) glDeleteShader(shader);
  }
  void compile(const ShaderStage& stage) {
    const GLuint shader = glCreateShader(stage.type);
    if (shader == 0)
      throw Error(ErrorKind::Display, "shader " + stage.name,
                  "the OpenGL driver cannot create a shader (glCreateShader returned 0)");
    shaders_.push_back(shader);
    const char* text = stage.source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
      throw Error(ErrorKind::Display, "shader " + stage.name,
                  "the OpenGL driver cannot compile it:\n" + shaderLog(shader));
    }
  }
  const std::vector<GLuint>& shaders() const { return shaders_; }

 private:
  std::vector<GLuint> shaders_;
};

}  // namespace

ShaderProgram::ShaderProgram(const std::vector<ShaderStage>& stages,
                             const std::vector<std::string>& feedback_varyings) {
  CompiledShaders compiled;
  for (const ShaderStage& stage : stages) compiled.compile(stage);
  id_ = glCreateProgram();
  if (id_ == 0)
    throw Error(ErrorKind::Display, "shader program",
                "the OpenGL driver cannot create a program (glCreateProgram returned 0)");
  for (GLuint shader : compiled.shaders()) glAttachShader(id_, shader);
  if (!feedback_varyings.empty()) {
    std::vector<const char*> names;
    for (const std::string& name : feedback_varyings) names.push_back(name.c_str());
    glTransformFeedbackVaryings(id_, static_cast<GLsizei>(names.size()), names.data(),
                                GL_INTERLEAVED_ATTRIBS);
  }
  glLinkProgram(id_);
  GLint ok = GL_FALSE;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  for (GLuint shader : compiled.shaders()) glDetachShader(id_, shader);
  if (ok != GL_TRUE) {
    std::string names;
    for (const ShaderStage& stage : stages) names += (names.empty() ? "" : " + ") + stage.name;
    const std::string log = programLog(id_);
    glDeleteProgram(id_);
    id_ = 0;
    throw Error(ErrorKind::Display, "shader program " + names,
                "the OpenGL driver cannot link it:\n" + log);
  }
}

ShaderProgram::~ShaderProgram() {
  if (id_ != 0) glDeleteProgram(id_);
}

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& other) noexcept {
  if (this != &other) {
    if (id_ != 0) glDeleteProgram(id_);
    id_ = std::exchange(other.id_, 0);
  }
  return *this;
}

void ShaderProgram::use() const {
  glUseProgram(id_);
}

GLint ShaderProgram::uniform(const char* name) const {
  return glGetUniformLocation(id_, name);
}

void ShaderProgram::bindUniformBlock(const char* block, GLuint binding) const {
  const GLuint index = glGetUniformBlockIndex(id_, block);
  if (index != GL_INVALID_INDEX) glUniformBlockBinding(id_, index, binding);
}

ShaderProgram programFromAssets(const std::vector<std::pair<GLenum, std::string>>& stages,
                                const std::vector<std::string>& feedback_varyings) {
  std::vector<ShaderStage> sources;
  for (const auto& [type, name] : stages) {
    sources.push_back(ShaderStage{type, expandedShaderSource(name), name});
  }
  return ShaderProgram(sources, feedback_varyings);
}

}  // namespace romscope::render
