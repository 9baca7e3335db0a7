#pragma once
// Anatomical landmarks by their ISB abbreviations (docs/anatomical-frames.md §2), the segment each
// belongs to, and the marker-set keys that name them: "LE_R", "ASIS_L", "IJ", "HJC_R", …
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/joints/catalogue.h"
#include "core/joints/segment.h"

namespace romscope {

struct LandmarkInfo {
  std::string_view abbreviation;  // "LE"
  Segment segment;                // the bone it is on (whose carrier it is expressed in)
  bool bilateral;                 // keyed "_R"/"_L"
  bool joint_centre;              // HJC, GH: a centre, not a palpated point
  std::string_view description;   // "lateral femoral epicondyle"
};

struct LandmarkKey {
  const LandmarkInfo* info = nullptr;
  std::optional<Side> side;  // set for bilateral landmarks
  std::string key() const;   // "LE_R"
};

std::span<const LandmarkInfo> allLandmarks();
// "LE_R" → lateral epicondyle, right; "IJ" → incisura jugularis; nullopt for anything else
// (unknown abbreviation, a bilateral one without _R/_L, a midline one with a side).
std::optional<LandmarkKey> parseLandmarkKey(std::string_view key);
std::string landmarkKey(std::string_view abbreviation, std::optional<Side> side);

}  // namespace romscope
