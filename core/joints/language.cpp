#include "core/joints/language.h"

namespace romscope {

std::optional<Language> parseLanguage(std::string_view code) {
  if (code == "en") return Language::English;
  if (code == "zh") return Language::Chinese;
  return std::nullopt;
}

std::string_view languageCode(Language language) {
  return language == Language::Chinese ? "zh" : "en";
}

}  // namespace romscope
