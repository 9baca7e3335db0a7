#include "render/gl/gl_error.h"

#include "core/error/error.h"
#include "render/gl/gl.h"

namespace romscope::render {
namespace {

std::string errorName(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    case GL_STACK_UNDERFLOW:
      return "GL_STACK_UNDERFLOW";
    case GL_STACK_OVERFLOW:
      return "GL_STACK_OVERFLOW";
    default:
      return "GL error 0x" + [&] {
        static constexpr char kHex[] = "0123456789abcdef";
        std::string hex;
        for (int shift = 12; shift >= 0; shift -= 4) hex += kHex[(error >> shift) & 0xfu];
        return hex;
      }();
  }
}

}  // namespace

std::string glErrors() {
  std::string list;
  // Bounded: without a current context glGetError may keep returning an error forever.
  for (int i = 0; i < 32; ++i) {
    const GLenum error = glGetError();
    if (error == GL_NO_ERROR) break;
    if (!list.empty()) list += ", ";
    list += errorName(error);
  }
  return list;
}

void checkGl(const char* where) {
  const std::string errors = glErrors();
  if (!errors.empty()) throw Error(ErrorKind::Internal, where, errors);
}

}  // namespace romscope::render
