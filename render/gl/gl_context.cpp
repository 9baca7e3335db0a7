#include "render/gl/gl_context.h"

#include <utility>

#include "core/error/error.h"
#include "render/gl/gl.h"
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace romscope::render {
namespace {

std::string lastGlfwError() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description != nullptr ? description : "unknown GLFW error";
}

std::string glString(GLenum name) {
  const auto* text = reinterpret_cast<const char*>(glGetString(name));
  return text != nullptr ? text : "";
}

}  // namespace

HiddenGlContext::HiddenGlContext(int width, int height) {
  // glfwInit/glfwTerminate are reference-free in GLFW: one live context per process at a time.
  if (glfwInit() != GLFW_TRUE)
    throw Error(ErrorKind::Display, "hidden OpenGL context",
                "GLFW cannot start (no display?): " + lastGlfwError());
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  window_ = glfwCreateWindow(width, height, "romscope (hidden)", nullptr, nullptr);
  if (window_ == nullptr) {
    const std::string message = lastGlfwError();
    glfwTerminate();
    throw Error(ErrorKind::Display, "hidden OpenGL context",
                "cannot create a hidden OpenGL 3.3 core window: " + message);
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(0);
}

HiddenGlContext::~HiddenGlContext() {
  release();
}

HiddenGlContext::HiddenGlContext(HiddenGlContext&& other) noexcept
    : window_(std::exchange(other.window_, nullptr)) {}

HiddenGlContext& HiddenGlContext::operator=(HiddenGlContext&& other) noexcept {
  if (this != &other) {
    release();
    window_ = std::exchange(other.window_, nullptr);
  }
  return *this;
}

void HiddenGlContext::makeCurrent() const {
  glfwMakeContextCurrent(window_);
}

void HiddenGlContext::release() noexcept {
  if (window_ == nullptr) return;
  glfwDestroyWindow(std::exchange(window_, nullptr));
  glfwTerminate();
}

std::string glVersionString() {
  return glString(GL_VERSION);
}
std::string glRendererString() {
  return glString(GL_RENDERER);
}

}  // namespace romscope::render
