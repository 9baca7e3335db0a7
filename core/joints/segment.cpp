#include "core/joints/segment.h"

#include <cctype>
#include <string>

namespace romscope {

const std::array<Segment, 9>& allSegments() {
  static const std::array<Segment, 9> all = {Segment::Pelvis,  Segment::Thorax,  Segment::Head,
                                             Segment::Humerus, Segment::Forearm, Segment::Hand,
                                             Segment::Femur,   Segment::Tibia,   Segment::Foot};
  return all;
}

std::string_view segmentName(Segment segment) {
  switch (segment) {
    case Segment::Pelvis:
      return "pelvis";
    case Segment::Thorax:
      return "thorax";
    case Segment::Head:
      return "head";
    case Segment::Humerus:
      return "humerus";
    case Segment::Forearm:
      return "forearm";
    case Segment::Hand:
      return "hand";
    case Segment::Femur:
      return "femur";
    case Segment::Tibia:
      return "tibia";
    case Segment::Foot:
      return "foot";
  }
  return "?";
}

std::optional<Segment> parseSegment(std::string_view text) {
  std::string t(text);
  for (char& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (Segment s : allSegments())
    if (segmentName(s) == t) return s;
  return std::nullopt;
}

bool segmentIsBilateral(Segment segment) {
  return segment != Segment::Pelvis && segment != Segment::Thorax && segment != Segment::Head;
}

}  // namespace romscope
