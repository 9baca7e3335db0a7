#pragma once
// ISB anatomical frames from landmarks (docs/anatomical-frames.md §2; Wu 2002, Wu 2005).
// Axes: X anterior, Y superior (proximal), Z to the right, on both sides: a left segment's frame
// is built with s = −1 where the construction uses a lateral-minus-medial vector, so that Z still
// points right and the joint presets mirror left rotations (catalogue.h) to read like right ones.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/joints/catalogue.h"
#include "core/joints/segment.h"

namespace romscope {

// A frame's axes (columns X, Y, Z) and origin, in the coordinates of its parent.
struct RigidFrame {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d o_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d toParent(const Eigen::Vector3d& p) const { return R * p + o_mm; }
  Eigen::Vector3d fromParent(const Eigen::Vector3d& p) const { return R.transpose() * (p - o_mm); }
};

// Landmark positions by ISB key ("LE_R", "IJ", "HJC_L"), all in one coordinate system.
using LandmarkPositions = std::map<std::string, Eigen::Vector3d>;

// A functional hinge axis (SARA) in the same coordinates as the landmarks: for the femur (knee)
// and the humerus (elbow) it replaces the epicondylar line as the frame's medio-lateral direction
// and fixes the distal joint centre as the point of the axis nearest the mid-epicondyle.
struct HingeAxis {
  Eigen::Vector3d point_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
};

struct AnatomicalFrame {
  RigidFrame frame;
  std::string method;  // how it was built, e.g. "ISB femur (HJC, LE, ME)"
};

// The landmark keys a segment's frame needs, in the alternatives it accepts, for messages:
// e.g. pelvis: {"ASIS_R", "ASIS_L", "PSIS_R + PSIS_L or SACRUM"}.
std::vector<std::string> requiredLandmarks(Segment segment, std::optional<Side> side);

// Throws CalibrationError naming the segment and every missing landmark, or when the landmarks
// are collinear or coincident (closer than 5 mm, or the frame's cross products vanish).
AnatomicalFrame buildAnatomicalFrame(Segment segment, std::optional<Side> side,
                                     const LandmarkPositions& landmarks,
                                     const std::optional<HingeAxis>& hinge = std::nullopt);

// Hip joint centre by Harrington et al. 2007 in the ISB pelvis frame (origin mid-ASIS, X anterior,
// Y superior, Z right), mm: the full regression with leg length (ASIS to medial malleolus), the
// single-variable one (pelvic width and depth only) without it. pw = inter-ASIS distance,
// pd = mid-ASIS to mid-PSIS distance.
Eigen::Vector3d harringtonHipCentre(double pw_mm, double pd_mm, std::optional<double> leg_length_mm,
                                    Side side);

}  // namespace romscope
