#pragma once
// The GLFW window and its OpenGL 3.3 core context. app/ owns the window; render/ only draws.
#include <string>

struct GLFWwindow;

namespace romscope::app {

// true when an X11 or Wayland display is named in the environment (GLFW 3.3 needs one).
bool displayNamed();

class Window {
 public:
  // Throws std::runtime_error with GLFW's message when there is no display or no GL 3.3.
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
