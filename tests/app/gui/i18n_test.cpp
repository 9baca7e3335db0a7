// Every tr("…") in the visualiser has a Chinese translation, and switching the language works.
#include "app/gui/i18n.h"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <doctest/doctest.h>

#include "app/gui/fonts.h"

using namespace romscope::app;

TEST_CASE("every tr() text in app/gui has a translation") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(ROMSCOPE_TEST_DATA_DIR) / "../../app/gui";
  REQUIRE(fs::is_directory(dir));
  std::set<std::string> keys;
  for (const auto& table : translationTable()) keys.insert(std::string(table.first));
  int found = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".cpp") continue;
    std::ifstream in(entry.path());
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    // every literal call tr("…") (not ctx.tr.window or names ending in tr)
    for (std::size_t at = text.find("tr(\""); at != std::string::npos;
         at = text.find("tr(\"", at + 1)) {
      const char before = at > 0 ? text[at - 1] : ' ';
      if (std::isalnum(static_cast<unsigned char>(before)) || before == '_') continue;
      const std::size_t open = at + 4, close = text.find('"', open);
      if (close == std::string::npos || text.compare(close, 2, "\")") != 0) continue;
      const std::string key = text.substr(open, close - open);
      ++found;
      INFO(entry.path().filename().string());
      CHECK_MESSAGE(keys.count(key) == 1, "no translation for \"" << key << "\"");
    }
  }
  CHECK(found > 80);
}

TEST_CASE("the translator switches at run time and falls back to English") {
  Translator tr;
  CHECK(std::string(tr("Capture neutral")) == "Capture neutral");
  tr.setLanguage(Language::Chinese);
  CHECK(std::string(tr("Capture neutral")) == "采集中立位");
  CHECK(std::string(tr("not a known text")) == "not a known text");
  CHECK(tr.window("Device", "###device") == "设备###device");
}

TEST_CASE("the UI fonts are found by family through fontconfig, a substitute is not taken") {
  const std::string dejavu = findFontFile({"DejaVu Sans"}, {});
  CHECK(dejavu.find("DejaVuSans") != std::string::npos);
  const std::string cjk = findFontFile({"WenQuanYi Micro Hei"}, {});
  CHECK(cjk.find("wqy-microhei") != std::string::npos);
  // fontconfig would offer some other font for a family it lacks: none is taken, the path is
  CHECK(findFontFile({"No Such Family 2026"}, {}).empty());
  CHECK(findFontFile({"No Such Family 2026"}, {"/nonexistent.ttf", dejavu.c_str()}) == dejavu);
  CHECK(findFontFile({"No Such Family 2026", "DejaVu Sans"}, {}) == dejavu);
}
