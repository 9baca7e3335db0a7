#include "app/gui/window.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <thread>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "core/error/error.h"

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

Window::Window(int width, int height, const std::string& title, bool visible, int samples) {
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
  // MSAA on the default framebuffer when asked (the App asks on a GPU; a software renderer gets
  // FXAA, render/gl/antialiasing.h); a display without multisampled visuals gets a plain one
  glfwWindowHint(GLFW_SAMPLES, samples > 1 ? samples : 0);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_ && samples > 1) {
    glfwWindowHint(GLFW_SAMPLES, 0);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  }
  if (!window_) {
    const std::string why = t_glfw_error;
    glfwTerminate();
    throw Error(ErrorKind::Display, "cannot create an OpenGL 3.3 core window: " + why);
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);
  float x_scale = 1.0f, y_scale = 1.0f;
  glfwGetWindowContentScale(window_, &x_scale, &y_scale);
  content_scale_ = std::max(1.0f, std::max(x_scale, y_scale));
  glfwSetWindowUserPointer(window_, this);
  glfwSetWindowContentScaleCallback(window_, &Window::onContentScale);
}

void Window::onContentScale(GLFWwindow* window, float x_scale, float y_scale) {
  if (auto* self = static_cast<Window*>(glfwGetWindowUserPointer(window)))
    self->content_scale_ = std::max(1.0f, std::max(x_scale, y_scale));
}

void Window::setFullScreen(bool on) {
  const bool full = glfwGetWindowMonitor(window_) != nullptr;
  if (on == full) return;
  if (!on) {
    glfwSetWindowMonitor(window_, nullptr, windowed_x_, windowed_y_, windowed_w_, windowed_h_, 0);
    return;
  }
  GLFWmonitor* monitor = glfwGetPrimaryMonitor();
  const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr;
  if (!mode) return;  // no monitor to fill: stay a window
  glfwGetWindowPos(window_, &windowed_x_, &windowed_y_);
  glfwGetWindowSize(window_, &windowed_w_, &windowed_h_);
  glfwSetWindowMonitor(window_, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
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
void Window::show() {
  glfwShowWindow(window_);
}
void Window::setVsync(bool on) {
  glfwSwapInterval(on ? 1 : 0);
}

}  // namespace romscope::app
