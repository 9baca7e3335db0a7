#pragma once
// The languages romscope speaks: one enum for the visualiser, the report and the CLI's --lang.
// Clinical names in each language live in core/joints/vocabulary.h.
#include <optional>
#include <string_view>

namespace romscope {

enum class Language { English, Chinese };

// "en" → English, "zh" → Chinese (简体中文); anything else: none.
std::optional<Language> parseLanguage(std::string_view code);
// The code parseLanguage() reads: "en", "zh".
std::string_view languageCode(Language language);

}  // namespace romscope
