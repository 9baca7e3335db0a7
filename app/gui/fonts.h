#pragma once
// The UI fonts, found at run time by family through fontconfig (then at the Debian packages'
// paths): DejaVu Sans for Latin text, WenQuanYi Micro Hei (or Noto Sans CJK) merged in for
// 简体中文, and a large face for the live angles.
// Whatever is missing falls back to ImGui's built-in font, with a message saying what to install.
#include <array>
#include <imgui.h>
#include <initializer_list>
#include <string>

namespace romscope::app {

struct UiFonts {
  ImFont* text = nullptr;   // body text (with CJK glyphs when a CJK font was found)
  ImFont* large = nullptr;  // the live angle numbers
  // presentation mode, at 1080p and content scale 1: the angle values with digits ≥ 64 px tall
  // (kPresentValuePx), the angle names and directions (kPresentLabelPx, with their CJK glyphs)
  ImFont* present_value = nullptr;
  ImFont* present_label = nullptr;
  // the label face again at kPresentLabelSteps of its size (the first is present_label): a name
  // too wide for its cell is drawn at the step that fits, sharp, instead of scaled down by the
  // texture's filtering (a projector at 1280x720)
  std::array<ImFont*, 4> present_label_steps{};
  bool cjk = false;              // Chinese glyphs are available
  std::string message;           // empty, or what was missing and which package provides it
  ImVector<ImWchar> cjk_ranges;  // the atlas reads these when it builds: keep them alive
  ImVector<ImWchar> label_ranges;
  float scale = 1.0f;  // the content scale they were loaded at
};

// DejaVu Sans' digits are 0.63 of the pixel height ImGui loads a font at: 104 px gives 65 px.
inline constexpr float kPresentValuePx = 104.0f;
inline constexpr float kPresentLabelPx = 40.0f;
inline constexpr std::array<float, 4> kPresentLabelSteps = {1.0f, 0.8f, 0.64f, 0.5f};

// The presentation label face for text that fits at `fit` (≤ 1) of the full label size: the
// largest step at or below it, and the scale still to apply (1 unless even the smallest step is
// too large).
struct LabelFace {
  ImFont* font = nullptr;
  float scale = 1.0f;
};
LabelFace presentLabelFace(const UiFonts& fonts, float fit);

// The file of the first of `families` that fontconfig has (a substitute of another family is not
// taken), else the first of `paths` that exists; "" when none.
std::string findFontFile(std::initializer_list<const char*> families,
                         std::initializer_list<const char*> paths);

// Loads into the current ImGui context's atlas (before the renderer builds its texture), every
// size multiplied by scale (the window's content scale). fonts must outlive the atlas build (the
// App owns it). A new scale: clear the atlas, load again, rebuild the renderer's texture.
void loadUiFonts(UiFonts* fonts, float scale = 1.0f);

}  // namespace romscope::app
