#include "app/gui/fonts.h"

#include <algorithm>
#include <filesystem>
#include <fontconfig/fontconfig.h>
#include <imgui.h>
#include <initializer_list>
#include <string>

#include "app/gui/i18n.h"
#include "app/gui/panels.h"
#include "core/joints/catalogue.h"

namespace romscope::app {

// The file of the first family fontconfig has, asked by name. fontconfig substitutes a family it
// lacks with whatever is near, so a match of another family is not taken; then the Debian paths.
std::string findFontFile(std::initializer_list<const char*> families,
                         std::initializer_list<const char*> debian_paths) {
  if (FcInit()) {
    for (const char* family : families) {
      FcPattern* pattern = FcNameParse(reinterpret_cast<const FcChar8*>(family));
      if (!pattern) continue;
      FcConfigSubstitute(nullptr, pattern, FcMatchPattern);
      FcDefaultSubstitute(pattern);
      FcResult result = FcResultNoMatch;
      FcPattern* match = FcFontMatch(nullptr, pattern, &result);
      std::string path;
      bool same_family = false;  // a font has its family in several languages: any of them
      FcChar8* name = nullptr;
      for (int n = 0; match && FcPatternGetString(match, FC_FAMILY, n, &name) == FcResultMatch; ++n)
        same_family =
            same_family || FcStrCmpIgnoreCase(name, reinterpret_cast<const FcChar8*>(family)) == 0;
      FcChar8* file = nullptr;
      if (same_family && FcPatternGetString(match, FC_FILE, 0, &file) == FcResultMatch)
        path = reinterpret_cast<const char*>(file);
      if (match) FcPatternDestroy(match);
      FcPatternDestroy(pattern);
      if (!path.empty()) return path;
    }
  }
  std::error_code ec;
  for (const char* p : debian_paths)
    if (std::filesystem::is_regular_file(p, ec)) return p;
  return "";
}

namespace {

// The presentation's names and directions: ASCII, and the CJK glyphs of every angle name and
// direction the catalogue has (a few hundred, not the 3500 of the body text: it is a big size).
void loadPresentationFonts(UiFonts* fonts, const char* latin, const char* cjk, float scale) {
  ImGuiIO& io = ImGui::GetIO();
  static const ImWchar value_ranges[] = {0x0020, 0x0039, 0x00B0, 0x00B0, 0x2014,
                                         0x2014, 0x2212, 0x2212, 0};
  fonts->present_value =
      io.Fonts->AddFontFromFileTTF(latin, kPresentValuePx * scale, nullptr, value_ranges);
  static const ImWchar label_latin[] = {0x0020, 0x00FF, 0x2012, 0x2014, 0x2212, 0x2212, 0};
  if (cjk) {
    Translator zh;
    zh.setLanguage(Language::Chinese);
    ImFontGlyphRangesBuilder builder;
    for (Joint j : allJoints())
      for (Side s : {Side::Right, Side::Left}) {
        const JointPreset preset = jointPreset(j, s);
        builder.AddText(presetTitle(preset, zh).c_str());
        for (const auto& a : preset.angles) {
          builder.AddText(a.name_zh.c_str());
          builder.AddText(zh.direction(j, a.positive).c_str());
          builder.AddText(zh.direction(j, a.negative).c_str());
        }
      }
    for (const char* word :
         {"ROM", "normal", "F11: the technician's layout",
          "the carriers are probably misaligned with the anatomy; a calibration removes it"})
      builder.AddText(zh(word));
    fonts->label_ranges.clear();
    builder.BuildRanges(&fonts->label_ranges);
  }
  for (std::size_t i = 0; i < kPresentLabelSteps.size(); ++i) {
    const float px = kPresentLabelPx * kPresentLabelSteps[i] * scale;
    ImFont* face = io.Fonts->AddFontFromFileTTF(latin, px, nullptr, label_latin);
    fonts->present_label_steps[i] = face;
    if (!face || !cjk) continue;
    ImFontConfig merge;
    merge.MergeMode = true;
    io.Fonts->AddFontFromFileTTF(cjk, px, &merge, fonts->label_ranges.Data);
  }
  fonts->present_label = fonts->present_label_steps[0];
}

}  // namespace

void loadUiFonts(UiFonts* out, float scale) {
  ImGuiIO& io = ImGui::GetIO();
  UiFonts& fonts = *out;
  fonts.scale = scale;
  const std::string latin_file =
      findFontFile({"DejaVu Sans"}, {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"});
  const std::string cjk_file =
      findFontFile({"WenQuanYi Micro Hei", "WenQuanYi Zen Hei", "Noto Sans CJK SC"},
                   {"/usr/share/fonts/truetype/wqy/wqy-microhei.ttc",
                    "/usr/share/fonts/truetype/wqy/wqy-zenhei.ttc",
                    "/usr/share/fonts/opentype/noto/NotoSansCJK-Regular.ttc"});
  const char* latin = latin_file.empty() ? nullptr : latin_file.c_str();
  const char* cjk = cjk_file.empty() ? nullptr : cjk_file.c_str();
  const float size = 15.0f * scale;
  if (latin) {
    // Latin, Greek (σ), arrows, math (± ≤ ≥ − °), box glyphs and dingbats (✓ of a digitised
    // landmark) the panels use
    static const ImWchar latin_ranges[] = {0x0020, 0x024F, 0x0370, 0x03FF, 0x2000,
                                           0x22FF, 0x2500, 0x27BF, 0};
    fonts.text = io.Fonts->AddFontFromFileTTF(latin, size, nullptr, latin_ranges);
  }
  if (!fonts.text) fonts.text = io.Fonts->AddFontDefault();
  if (cjk) {
    // the glyphs the translations and the joint catalogue use, and the ~3500 common hanzi that
    // subjects' and examiners' names are written in
    ImFontGlyphRangesBuilder builder;
    builder.AddRanges(io.Fonts->GetGlyphRangesChineseSimplifiedCommon());
    for (const auto& [en, zh] : translationTable())
      builder.AddText(zh.data(), zh.data() + zh.size());
    for (Joint j : allJoints())
      for (Side s : {Side::Right, Side::Left})
        for (const auto& a : jointPreset(j, s).angles) builder.AddText(a.name_zh.c_str());
    fonts.cjk_ranges.clear();
    builder.BuildRanges(&fonts.cjk_ranges);
    ImFontConfig merge;
    merge.MergeMode = true;
    merge.FontNo = 0;
    fonts.cjk = io.Fonts->AddFontFromFileTTF(cjk, size, &merge, fonts.cjk_ranges.Data) != nullptr;
  }
  if (!fonts.cjk)
    fonts.message =
        "no CJK font found (apt-get install fonts-wqy-microhei): 简体中文 text shows as boxes";
  if (latin) {
    static const ImWchar number_ranges[] = {0x0020, 0x007F, 0x00B0, 0x00B1, 0x2014,
                                            0x2014, 0x2212, 0x2212, 0};  // — for "no reading"
    fonts.large = io.Fonts->AddFontFromFileTTF(latin, 34.0f * scale, nullptr, number_ranges);
  } else {
    if (!fonts.message.empty()) fonts.message += "; ";
    fonts.message +=
        "DejaVu Sans not found (apt-get install fonts-dejavu-core): built-in font used";
  }
  if (!fonts.large) fonts.large = fonts.text;
  if (latin) loadPresentationFonts(&fonts, latin, cjk, scale);
  if (!fonts.present_value) fonts.present_value = fonts.large;
  if (!fonts.present_label) fonts.present_label = fonts.large;
}

LabelFace presentLabelFace(const UiFonts& fonts, float fit) {
  LabelFace face{fonts.present_label, std::min(fit, 1.0f)};
  if (fit >= 1.0f) return {fonts.present_label, 1.0f};
  // 2 % to spare: a smaller size's hinted advances are not exactly proportional
  for (std::size_t i = 0; i < kPresentLabelSteps.size(); ++i) {
    ImFont* step = fonts.present_label_steps[i];
    if (!step) continue;
    face = {step, fit / kPresentLabelSteps[i]};
    if (kPresentLabelSteps[i] <= 0.98f * fit) return {step, 1.0f};
  }
  return face;  // the smallest step, scaled the rest of the way
}

}  // namespace romscope::app
