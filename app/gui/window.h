#pragma once
// The GLFW window and its OpenGL 3.3 core context. app/ owns the window; render/ only draws.
#include <stdexcept>
#include <string>

#include "core/error/error.h"

struct GLFWwindow;

namespace romscope::app {

// true when an X11 or Wayland display is named in the environment (GLFW 3.3 needs one).
bool displayNamed();

// GLFW could not reach a display (none named, or the one named does not answer).
class NoDisplay : public Error {
 public:
  explicit NoDisplay(const std::string& what) : Error(ErrorKind::Display, what) {}
};

class Window {
 public:
  // Throws NoDisplay when GLFW cannot open a display, std::runtime_error (GLFW's message)
  // when there is no OpenGL 3.3 core context.
  Window(int width, int height, const std::string& title, bool visible);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  GLFWwindow* handle() const { return window_; }
  bool shouldClose() const;
  bool iconified() const;
  void framebufferSize(int* width, int* height) const;
  void swap();
  void setVsync(bool on);

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace romscope::app
