#pragma once
// A hidden GLFW window whose OpenGL 3.3 core (forward-compatible) context is current: for tests,
// `romscope gui --screenshot` and bench runs, which render into an OffscreenTarget. Needs an X
// display (Xvfb under CI, tests/run_with_display.sh).
#include <string>

struct GLFWwindow;

namespace romscope::render {

class HiddenGlContext {
 public:
  // Throws std::runtime_error with GLFW's message when there is no display or no 3.3 context.
  explicit HiddenGlContext(int width = 64, int height = 64);
  ~HiddenGlContext();
  HiddenGlContext(HiddenGlContext&& other) noexcept;
  HiddenGlContext& operator=(HiddenGlContext&& other) noexcept;
  HiddenGlContext(const HiddenGlContext&) = delete;
  HiddenGlContext& operator=(const HiddenGlContext&) = delete;

  GLFWwindow* window() const { return window_; }
  void makeCurrent() const;

 private:
  void release() noexcept;
  GLFWwindow* window_ = nullptr;
};

// GL_VERSION and GL_RENDERER of the current context, e.g. "4.5 (Core Profile) Mesa 22.3.6",
// "llvmpipe (LLVM 15.0.6, 256 bits)".
std::string glVersionString();
std::string glRendererString();

}  // namespace romscope::render
