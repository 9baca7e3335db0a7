// Tests core/joints/vocabulary.cpp: every clinical id of the catalogue has a name in both
// languages, the Chinese names are Chinese, and the visualiser (app/gui/i18n) and the report
// (render/report/report_text) give one id the same name.
#include "core/joints/vocabulary.h"

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "app/gui/i18n.h"
#include "core/joints/segment.h"
#include "render/report/report_text.h"

using namespace romscope;

namespace {

bool asciiOnly(std::string_view text) {
  return std::all_of(text.begin(), text.end(),
                     [](char c) { return static_cast<unsigned char>(c) < 0x80; });
}

// The catalogue's presets in both modes and on both sides.
std::vector<JointPreset> everyPreset() {
  std::vector<JointPreset> out;
  for (Joint j : allJoints())
    for (Side s : {Side::Right, Side::Left})
      for (AngleMode m : {AngleMode::Isb, AngleMode::Paper}) out.push_back(jointPreset(j, s, m));
  return out;
}

// A direction named in Chinese: not ASCII-only and not its own English.
void checkChinese(const std::string& english, const std::string& chinese) {
  INFO(english << " → " << chinese);
  CHECK_FALSE(chinese.empty());
  CHECK_FALSE(asciiOnly(chinese));
}

}  // namespace

TEST_CASE("every catalogue joint, side, direction and angle has an English and a Chinese name") {
  for (Joint j : allJoints()) {
    CHECK(jointLabel(j, Language::English) == jointName(j));
    checkChinese(std::string(jointName(j)), std::string(jointLabel(j, Language::Chinese)));
    checkChinese(std::string(jointName(j)), std::string(jointShortLabel(j, Language::Chinese)));
  }
  for (Side s : {Side::Right, Side::Left})
    checkChinese(std::string(sideName(s)), std::string(sideLabel(s, Language::Chinese)));
  for (Segment seg : allSegments())
    checkChinese(std::string(segmentName(seg)), segmentLabel(segmentName(seg), Language::Chinese));
  for (const JointPreset& p : everyPreset()) {
    INFO(p.name);
    for (const ClinicalAngle& a : p.angles) {
      checkChinese(a.name, axisLabel(p.joint, a.name, Language::Chinese));
      CHECK(a.name_zh == axisLabel(p.joint, a.name, Language::Chinese));
      CHECK(axisLabel(p.joint, a.name, Language::English) == a.name);
      for (const std::string& d : {a.positive, a.negative}) {
        if (d.empty()) continue;  // elevation has one direction
        checkChinese(d, directionLabel(p.joint, d, Language::Chinese));
        CHECK(directionLabel(p.joint, d, Language::English) == d);
      }
    }
  }
}

TEST_CASE("flexion and extension are named as each joint's examination names them") {
  CHECK(directionLabel(Joint::Wrist, "flexion", Language::Chinese) == "掌屈");
  CHECK(directionLabel(Joint::Wrist, "extension", Language::Chinese) == "背伸");
  CHECK(directionLabel(Joint::Shoulder, "flexion", Language::Chinese) == "前屈");
  CHECK(directionLabel(Joint::Hip, "extension", Language::Chinese) == "后伸");
  CHECK(directionLabel(Joint::Elbow, "flexion", Language::Chinese) == "屈曲");
  CHECK(directionLabel(Joint::Knee, "extension", Language::Chinese) == "伸展");
  CHECK(axisLabel(Joint::Wrist, "flexion/extension", Language::Chinese) == "掌屈/背伸");
  CHECK(axisLabel(Joint::Neck, "flexion/extension", Language::Chinese) == "前屈/后伸");
  CHECK(axisLabel(Joint::Shoulder, "internal/external rotation", Language::Chinese) == "内旋/外旋");
  CHECK(axisLabel(Joint::Wrist, "ulnar/radial deviation", Language::Chinese) == "尺偏/桡偏");
}

TEST_CASE("a slug reads as the direction it names; an unknown term is kept as given") {
  CHECK(directionLabel(Joint::Hip, "internal_rotation", Language::English) == "internal rotation");
  CHECK(directionLabel(Joint::Hip, "internal_rotation", Language::Chinese) == "内旋");
  CHECK(directionLabel(Joint::Knee, "no_such_motion", Language::Chinese) == "no_such_motion");
  CHECK(segmentLabel("scapula", Language::Chinese) == "scapula");
  CHECK(axisLabel(Joint::Knee, "no/such axis", Language::Chinese) == "no/such axis");
}

TEST_CASE("the languages parse from their codes and back") {
  CHECK(parseLanguage("en") == Language::English);
  CHECK(parseLanguage("zh") == Language::Chinese);
  CHECK_FALSE(parseLanguage("fr"));
  CHECK_FALSE(parseLanguage("ZH "));
  for (Language l : {Language::English, Language::Chinese})
    CHECK(parseLanguage(languageCode(l)) == l);
}

TEST_CASE("the visualiser and the report give one id the same name") {
  app::Translator tr;
  for (Language lang : {Language::English, Language::Chinese}) {
    tr.setLanguage(lang);
    INFO(languageCode(lang));
    for (const JointPreset& p : everyPreset()) {
      INFO(p.name);
      for (const ClinicalAngle& a : p.angles)
        for (const std::string& d : {a.positive, a.negative}) {
          if (d.empty()) continue;
          std::string slug = d;
          std::replace(slug.begin(), slug.end(), ' ', '_');
          CHECK(tr.direction(p.joint, d) == report::directionLabel(lang, p.joint, slug));
        }
      for (const std::string& seg : {p.proximal_segment, p.distal_segment})
        CHECK(std::string(tr(seg.c_str())) == report::segmentLabel(lang, seg));
    }
    for (Side s : {Side::Right, Side::Left}) {
      // the report capitalises the English side ("Right elbow"); the word is the same
      std::string gui = tr(std::string(sideName(s)).c_str());
      std::string rep = report::sideLabel(lang, s);
      rep[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(rep[0])));
      CHECK(gui == rep);
    }
    // the visualiser shows a joint's short name ("肘"), the report the long one ("肘关节")
    for (Joint j : allJoints()) {
      CHECK(std::string(tr(std::string(jointName(j)).c_str())) == jointShortLabel(j, lang));
      CHECK(report::jointLabel(lang, j) == jointLabel(j, lang));
    }
  }
}
