#pragma once
// One home for the clinical names in every language: joints, sides, directions of motion, the
// catalogue's angle (axis) names and the segments. The visualiser (app/gui/i18n), the report
// (render/report/report_text) and the catalogue (name_zh) all read them here, by the catalogue's
// own English ids, so one id has one name everywhere. docs/vocabulary.md: how to add a term.
#include <span>
#include <string>
#include <string_view>

#include "core/joints/catalogue.h"
#include "core/joints/language.h"

namespace romscope {

// One clinical term in both languages. Both are string literals (data() is NUL-terminated).
struct Term {
  std::string_view english;
  std::string_view chinese;
};

// "elbow" / "肘关节", "neck" / "颈部": the name a report or a sentence uses.
std::string_view jointLabel(Joint joint, Language language);
// "elbow" / "肘": the short name of a menu or a title beside a side ("右肘").
std::string_view jointShortLabel(Joint joint, Language language);
// "right" / "右".
std::string_view sideLabel(Side side, Language language);

// A direction of motion by its catalogue name ("flexion", "internal rotation") or its slug
// ("internal_rotation"), named as that joint's examination names it: flexion is 掌屈 at the
// wrist, 前屈 at the shoulder, hip, neck and waist, 屈曲 elsewhere. English comes with spaces; a
// direction the vocabulary does not know is returned as given.
std::string directionLabel(Joint joint, std::string_view direction, Language language);
// A catalogue angle (axis) name: "flexion/extension" → wrist "掌屈/背伸"; unknown: as given.
std::string axisLabel(Joint joint, std::string_view axis, Language language);
// A body segment (core/joints/segment.h): "femur" → "股骨"; unknown: as given.
std::string segmentLabel(std::string_view segment, Language language);

// Every term whose Chinese does not depend on the joint (joints' short names, sides, directions,
// segments): what the visualiser's translator falls back to for a clinical word.
std::span<const Term> clinicalTerms();
// The same terms, plus every joint's own direction and axis names and the joints' long names: the
// set of Chinese words a font atlas needs.
std::span<const Term> everyClinicalTerm();

}  // namespace romscope
