#pragma once
// Anatomical calibration (CAST, docs/anatomical-frames.md §1): from a static trial (and optional
// functional trials), each segment's carrier layout, its landmarks in the carrier's frame, and its
// ISB anatomical frame in that carrier frame, so that the anatomical frames can be rebuilt every
// frame from the carriers alone: R_AF(t) = R_TF(t)·R_AF^TF.
#include <optional>
#include <string>
#include <vector>

#include "core/calibration/anatomical_frame.h"
#include "core/calibration/functional.h"
#include "core/io/marker_set.h"
#include "core/io/trc.h"
#include "core/joints/catalogue.h"
#include "core/joints/segment.h"
#include "core/tracking/carrier.h"

namespace romscope {

inline constexpr int kCalibrationVersion = 1;

struct SegmentCalibration {
  Segment segment = Segment::Pelvis;
  std::optional<Side> side;
  std::string carrier;              // the marker set's carrier name
  CarrierDefinition layout;         // markers in the carrier's own frame (carrierFrame = identity)
  std::vector<std::string> labels;  // the data files' labels of the carrier's markers, in order
  LandmarkPositions landmarks;      // every landmark used, in this carrier's frame
  RigidFrame anatomical;            // the anatomical frame in this carrier's frame
  std::string method;               // how the anatomical frame was built
  double misalignment_deg = 0;      // angle between the carrier's axes and the anatomical axes
  RigidFrame static_pose;           // the carrier\'s mean pose in the static trial (tracker coords)
};

// How a joint centre or axis was obtained, with its quality figure (printed and stored).
struct MethodRecord {
  std::string item;     // "HJC_R", "knee right axis"
  std::string method;   // "harrington2007", "score", "sara", "landmark"
  std::string quality;  // "gap RMS 0.41 mm, motion 62°", …
  std::string source;   // the trial it came from
};

struct SourceFile {
  std::string role;  // "static" or "functional JOINT_SIDE"
  std::string file;  // as given
  std::string sha256;
};

struct Calibration {
  int version = kCalibrationVersion;
  std::string software;     // "romscope 0.1.0"
  std::string created_utc;  // ISO 8601
  MarkerSet marker_set;
  std::vector<SourceFile> sources;
  std::vector<SegmentCalibration> segments;
  std::vector<MethodRecord> methods;
  double static_residual_mm = 0;  // RMS carrier-fit residual over the static trial's still part
  double static_seconds = 0;      // length of that still part
  double gate_residual_mm = 0;    // frames whose carrier residual exceeds this are invalid
  double gate_distance_mm = 0;    // … or whose inter-marker distance error exceeds this

  const SegmentCalibration* find(Segment segment, std::optional<Side> side) const;
};

struct FunctionalTrial {
  Joint joint = Joint::Hip;  // hip/shoulder: SCoRE centre; knee/elbow: SARA axis
  Side side = Side::Right;
  TrcData data;
  std::string source;
};

struct CalibrationInput {
  MarkerSet marker_set;
  TrcData static_trial;
  std::string static_source;
  std::vector<FunctionalTrial> functional;
};

struct CalibrationOptions {
  double still_tolerance_mm = 5.0;  // a still frame: every marker within this of its median
  double min_still_s = 0.5;         // the longest still run must last this long
};

// The poses of a joint's two carriers over a functional movement.
struct FunctionalPoses {
  Joint joint = Joint::Hip;
  Side side = Side::Right;
  std::vector<PoseSample> proximal, distal;
  std::string source;  // the trial, for messages and the record
};

// The second half of every calibration (static trial or pointer): given segments whose layout
// and landmarks (in their carrier's frame) are known, the joint centres (given, SCoRE, Harrington)
// and hinge axes (SARA), then each segment's anatomical frame and misalignment; methods recorded.
void completeCalibration(Calibration& calibration, const std::vector<FunctionalPoses>& functional);
// A layout in its own carrier frame: marker 1 at the origin, marker 2 on +X, marker 3 in XY.
CarrierDefinition carrierInOwnFrame(const CarrierDefinition& layout);

// Throws CalibrationError (with the segment, landmark or trial it concerns) and InputError (a
// label missing from a file); returns only a complete calibration of every carrier that names
// a segment.
Calibration calibrate(const CalibrationInput& input, const CalibrationOptions& options = {});

// The segments a joint preset reads, proximal then distal (a midline segment has no side).
std::pair<Segment, Segment> jointSegments(Joint joint);
std::optional<Side> segmentSide(Segment segment, Side joint_side);

}  // namespace romscope
