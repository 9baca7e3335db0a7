#pragma once
// English and 简体中文, switchable at run time. Text is looked up by its English wording, so the
// code reads naturally and a missing translation falls back to English (a test checks that every
// tr("…") in app/gui has one).
#include <span>
#include <string>
#include <string_view>
#include <utility>

namespace romscope::app {

enum class Language { English, Chinese };

class Translator {
 public:
  void setLanguage(Language language) { language_ = language; }
  Language language() const { return language_; }
  bool chinese() const { return language_ == Language::Chinese; }
  // The text in the current language (English itself when untranslated).
  const char* operator()(const char* english) const;
  // A window title with a language-independent ImGui ID ("Device###device").
  std::string window(const char* english, const char* id) const;

 private:
  Language language_ = Language::English;
};

// Every (English, Chinese) pair; also the set of CJK glyphs the font atlas needs.
std::span<const std::pair<std::string_view, std::string_view>> translationTable();

}  // namespace romscope::app
