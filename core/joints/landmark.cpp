#include "core/joints/landmark.h"

#include <array>

namespace romscope {
namespace {

constexpr std::array<LandmarkInfo, 26> kLandmarks = {{
    {"ASIS", Segment::Pelvis, true, false, "anterior superior iliac spine"},
    {"PSIS", Segment::Pelvis, true, false, "posterior superior iliac spine"},
    {"SACRUM", Segment::Pelvis, false, false, "sacral marker (mid-PSIS)"},
    {"HJC", Segment::Femur, true, true, "hip joint centre"},
    {"LE", Segment::Femur, true, false, "lateral femoral epicondyle"},
    {"ME", Segment::Femur, true, false, "medial femoral epicondyle"},
    {"LM", Segment::Tibia, true, false, "lateral malleolus"},
    {"MM", Segment::Tibia, true, false, "medial malleolus"},
    {"LC", Segment::Tibia, true, false, "lateral tibial condyle"},
    {"MC", Segment::Tibia, true, false, "medial tibial condyle"},
    {"CAL", Segment::Foot, true, false, "calcaneus (heel)"},
    {"MH1", Segment::Foot, true, false, "first metatarsal head"},
    {"MH5", Segment::Foot, true, false, "fifth metatarsal head"},
    {"IJ", Segment::Thorax, false, false, "incisura jugularis (suprasternal notch)"},
    {"PX", Segment::Thorax, false, false, "processus xiphoideus"},
    {"C7", Segment::Thorax, false, false, "7th cervical spinous process"},
    {"T8", Segment::Thorax, false, false, "8th thoracic spinous process"},
    {"GH", Segment::Humerus, true, true, "glenohumeral joint centre"},
    {"EL", Segment::Humerus, true, false, "lateral humeral epicondyle"},
    {"EM", Segment::Humerus, true, false, "medial humeral epicondyle"},
    {"RS", Segment::Forearm, true, false, "radial styloid"},
    {"US", Segment::Forearm, true, false, "ulnar styloid"},
    {"MCP2", Segment::Hand, true, false, "second metacarpal head"},
    {"MCP5", Segment::Hand, true, false, "fifth metacarpal head"},
    {"TRAG", Segment::Head, true, false, "tragion"},
    {"IO", Segment::Head, true, false, "infraorbital point"},
}};

}  // namespace

std::span<const LandmarkInfo> allLandmarks() {
  return kLandmarks;
}

std::string landmarkKey(std::string_view abbreviation, std::optional<Side> side) {
  std::string key(abbreviation);
  if (side) key += *side == Side::Right ? "_R" : "_L";
  return key;
}

std::string LandmarkKey::key() const {
  return info ? landmarkKey(info->abbreviation, side) : std::string();
}

std::optional<LandmarkKey> parseLandmarkKey(std::string_view key) {
  std::optional<Side> side;
  std::string_view base = key;
  if (key.size() > 2 && key[key.size() - 2] == '_') {
    const char s = key.back();
    if (s == 'R') side = Side::Right;
    if (s == 'L') side = Side::Left;
    if (side) base = key.substr(0, key.size() - 2);
  }
  for (const LandmarkInfo& info : kLandmarks)
    if (info.abbreviation == base) {
      if (info.bilateral != side.has_value()) return std::nullopt;
      return LandmarkKey{&info, side};
    }
  return std::nullopt;
}

}  // namespace romscope
