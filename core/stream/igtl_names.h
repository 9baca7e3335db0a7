#pragma once
// OpenIGTLink device names (≤ 20 characters, the header's DEVICE_NAME field), as PLUS names its
// transforms (<From>To<To>, CamelCase frame names) and as 3D Slicer names the nodes it makes.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "core/joints/catalogue.h"

namespace romscope {

inline constexpr std::size_t kIgtlNameMax = 20;

// "left thigh" / "left_thigh" → "LeftThigh": words joined, each capitalised, non-alnum dropped.
std::string igtlFrameName(std::string_view text);
// "<Carrier>ToTracker", the carrier part cut so the whole fits: "DistalToTracker".
std::string igtlCarrierTransformName(std::string_view carrier);
// The carriers' names, unique: a carrier whose cut name an earlier one already has ends its
// frame part in its number instead ("LeftThighClu2ToTracker"), so no node in Slicer is fed by two.
std::vector<std::string> igtlCarrierTransformNames(const std::vector<std::string>& carriers);
// "<Distal>To<Proximal>" ("DistalToProximal"); without a proximal carrier the rotation is from
// the distal carrier's neutral pose: "<Distal>ToNeutral". The longer part is cut to fit.
std::string igtlJointTransformName(std::string_view distal, std::string_view proximal);
// A clinical angle: side letter, joint, positive motion: "RKneeFlexion", "RKneeIntRotation"
// (long words abbreviated to fit; the angle's name where the positive side is a direction, as
// the shoulder's "RShoulderPlaneOfElev"); no side letter for the neck and the waist. Without a
// preset: "JointAngle1" … "JointAngle3".
std::string igtlAngleName(const JointPreset* preset, int k);

}  // namespace romscope
