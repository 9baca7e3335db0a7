#pragma once
// English and 简体中文, switchable at run time. Text is looked up by its English wording, so the
// code reads naturally and a missing translation falls back to English (a test checks that every
// tr("…") in app/gui has one). The visualiser's own words (buttons, panel titles) are in
// i18n.cpp; clinical names come from core/joints/vocabulary.h, one home shared with the report.
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include "core/joints/catalogue.h"
#include "core/joints/language.h"

namespace romscope::app {

// The one language enum is romscope::Language (core/joints/language.h); the name stays usable
// here for the panels that write app::Language.
using Language = romscope::Language;

class Translator {
 public:
  void setLanguage(Language language) { language_ = language; }
  Language language() const { return language_; }
  bool chinese() const { return language_ == Language::Chinese; }
  // The text in the current language (English itself when untranslated).
  const char* operator()(const char* english) const;
  // A window title with a language-independent ImGui ID ("Device###device").
  std::string window(const char* english, const char* id) const;
  // A direction of motion as this joint's examination names it (wrist flexion: 掌屈), the same
  // name the report gives (core/joints/vocabulary.h directionLabel).
  std::string direction(Joint joint, std::string_view direction) const;
  // While set (tests), every text looked up in 中文 that has no translation is added to *sink.
  void recordUntranslated(std::set<std::string>* sink) { untranslated_ = sink; }

 private:
  Language language_ = Language::English;
  std::set<std::string>* untranslated_ = nullptr;
};

// Every (English, Chinese) pair the visualiser can show, its own words and every clinical term:
// the set of CJK glyphs the font atlas needs. An English word may appear more than once (flexion
// is 屈曲, 掌屈 or 前屈 by joint).
std::span<const std::pair<std::string_view, std::string_view>> translationTable();

}  // namespace romscope::app
