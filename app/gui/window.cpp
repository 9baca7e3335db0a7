#include "app/gui/window.h"

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <thread>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace romscope::app {
namespace {

// GLFW reports errors through a C callback; the last one is kept for the exception text. One
// thread (the frame loop) talks to GLFW.
thread_local std::string t_glfw_error;

extern "C" void onGlfwError(int code, const char* text) {
  t_glfw_error =
      std::string(text ? text : "unknown") + " (GLFW error " + std::to_string(code) + ")";
}

}  // namespace

bool displayNamed() {
  const char* x = std::getenv("DISPLAY");
  const char* w = std::getenv("WAYLAND_DISPLAY");
  return (x && *x) || (w && *w);
}

Window::Window(int width, int height, const std::string& title, bool visible) {
  glfwSetErrorCallback(onGlfwError);
  // a display that is resetting (an X server whose last client just left) refuses for a moment:
  // a few tries a tenth of a second apart before calling it absent
  bool initialised = false;
  for (int attempt = 0; attempt < 5 && !initialised; ++attempt) {
    if (attempt > 0) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    initialised = glfwInit() == GLFW_TRUE;
  }
  if (!initialised) throw NoDisplay("cannot open a window: " + t_glfw_error);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_SAMPLES, 0);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    const std::string why = t_glfw_error;
    glfwTerminate();
    throw std::runtime_error("cannot create an OpenGL 3.3 core window: " + why);
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);
}

Window::~Window() {
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

bool Window::shouldClose() const {
  return glfwWindowShouldClose(window_) != 0;
}
bool Window::iconified() const {
  return glfwGetWindowAttrib(window_, GLFW_ICONIFIED) != 0;
}
void Window::framebufferSize(int* width, int* height) const {
  glfwGetFramebufferSize(window_, width, height);
}
void Window::swap() {
  glfwSwapBuffers(window_);
}
void Window::setVsync(bool on) {
  glfwSwapInterval(on ? 1 : 0);
}

}  // namespace romscope::app
