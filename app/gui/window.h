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
  // Throws NoDisplay when GLFW cannot open a display, romscope::Error (kind Display, GLFW's
  // message) when there is no OpenGL 3.3 core context. samples > 1: a multisampled default
  // framebuffer (MSAA), or a plain one where the display has no such visual.
  Window(int width, int height, const std::string& title, bool visible, int samples = 0);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  GLFWwindow* handle() const { return window_; }
  bool shouldClose() const;
  bool iconified() const;
  void framebufferSize(int* width, int* height) const;
  void swap();
  void setVsync(bool on);
  void show();  // a window made hidden (while the antialiasing was chosen) appears
  // The monitor's content scale (HiDPI: 2 on a 200 % display), kept current by GLFW's
  // content-scale callback when the window moves to another monitor or the setting changes.
  float contentScale() const { return content_scale_; }
  // Full screen on the window's monitor (presentation mode); false restores the window.
  void setFullScreen(bool on);

 private:
  static void onContentScale(GLFWwindow* window, float x_scale, float y_scale);
  GLFWwindow* window_ = nullptr;
  float content_scale_ = 1.0f;
  int windowed_x_ = 0, windowed_y_ = 0, windowed_w_ = 0, windowed_h_ = 0;
};

}  // namespace romscope::app
