#pragma once
// The UI fonts, found at run time by family through fontconfig (then at the Debian packages'
// paths): DejaVu Sans for Latin text, WenQuanYi Micro Hei (or Noto Sans CJK) merged in for
// 简体中文, and a large face for the live angles.
// Whatever is missing falls back to ImGui's built-in font, with a message saying what to install.
#include <imgui.h>
#include <initializer_list>
#include <string>

namespace romscope::app {

struct UiFonts {
  ImFont* text = nullptr;        // body text (with CJK glyphs when a CJK font was found)
  ImFont* large = nullptr;       // the live angle numbers
  bool cjk = false;              // Chinese glyphs are available
  std::string message;           // empty, or what was missing and which package provides it
  ImVector<ImWchar> cjk_ranges;  // the atlas reads these when it builds: keep them alive
};

// The file of the first of `families` that fontconfig has (a substitute of another family is not
// taken), else the first of `paths` that exists; "" when none.
std::string findFontFile(std::initializer_list<const char*> families,
                         std::initializer_list<const char*> paths);

// Loads into the current ImGui context's atlas (before the renderer builds its texture). fonts
// must outlive the atlas build (the App owns it).
void loadUiFonts(UiFonts* fonts, float scale = 1.0f);

}  // namespace romscope::app
