#pragma once
// Body segments a carrier can be strapped to (the marker set's "segment"), ISB names.
#include <array>
#include <optional>
#include <string_view>

namespace romscope {

enum class Segment { Pelvis, Thorax, Head, Humerus, Forearm, Hand, Femur, Tibia, Foot };

const std::array<Segment, 9>& allSegments();
std::string_view segmentName(Segment segment);               // "pelvis", "femur", …
std::optional<Segment> parseSegment(std::string_view text);  // case-insensitive
// Pelvis, thorax and head are midline segments: one per subject, no side.
bool segmentIsBilateral(Segment segment);

}  // namespace romscope
