#pragma once
// A synthetic subject for anatomical calibration: a skeleton of ISB segments whose landmarks
// define each segment's anatomical frame exactly (docs/anatomical-frames.md §2), carriers strapped
// on with a random misalignment (rotation and offset), and trials written as labeled markers:
// a static trial (all joints at the anatomical zero, the body swaying) and a motion trial of one
// joint with the true joint angles. The ground truth for calibration and the accuracy checks.
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/calibration/anatomical_frame.h"
#include "core/io/marker_set.h"
#include "core/io/trc.h"
#include "core/joints/catalogue.h"
#include "core/tracking/marker_noise.h"

namespace romscope {

struct AnatomicalSubjectConfig {
  Joint joint = Joint::Knee;
  Side side = Side::Right;
  double misalign_min_deg = 20.0;  // each carrier is turned off its segment's axes by an angle
  double misalign_max_deg = 60.0;  // drawn uniformly in this range, about a random axis
  // the markers' noise as a 3D RMS (the one model, core/tracking/marker_noise.h), drawn as
  // isotropic Gaussian noise of SD noise.perAxisSdMm() per coordinate; none by default
  MarkerNoiseSpec noise{0.0};
  double rate_hz = 60.0;
  std::uint32_t seed = 1;
  bool landmark_joint_centres = true;  // write HJC/GH as static-trial landmarks
  bool layouts_in_marker_set = false;  // give the carriers' markers_mm (else from the static trial)
};

// The skeleton at the anatomical zero as seen from the proximal segment of a joint, in that
// segment's anatomical frame (left: mirrored where bilateral): every landmark of the skeleton (the
// joint centres HJC and GH too when joint_centres), the joint's centre of rotation, and the distal
// segment's frame origin (its axes equal the proximal's at zero). The emulator's subject
// (exam_model.h) is built on it, so its static trial holds the same landmarks as synth's.
struct JointSkeleton {
  LandmarkPositions landmarks;
  Eigen::Vector3d centre_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d distal_origin_mm = Eigen::Vector3d::Zero();
};
JointSkeleton jointSkeleton(Joint joint, Side side, bool joint_centres = true);

struct SubjectTrial {
  TrcData data;
  std::vector<Eigen::Vector3d> truth_raw_deg;  // per frame: the preset's raw angles (a1, a2, a3)
};

class AnatomicalSubject {
 public:
  explicit AnatomicalSubject(const AnatomicalSubjectConfig& config);

  // The marker set: two carriers (proximal, distal) with labels, segments and sides; every
  // landmark the two anatomical frames need.
  const MarkerSet& markerSet() const { return marker_set_; }
  // Static trial: joints at zero, the whole body at a fixed pose with a few mm of sway.
  TrcData staticTrial(double seconds) const;
  // The joint moves through raw angles raw_deg(t) (the preset's sequence, right-side sense) while
  // the proximal segment moves too.
  SubjectTrial motionTrial(double seconds,
                           const std::function<Eigen::Vector3d(double)>& raw_deg) const;
  // A functional trial (SCoRE: circles about two axes; SARA: flexion with a small wobble).
  SubjectTrial functionalTrial(double seconds, double range_deg) const;

  // The carriers' true misalignment (angle between carrier and anatomical axes), proximal/distal.
  double misalignmentDeg(int which) const;
  // The true joint centre of a ball joint (hip/shoulder) in the distal anatomical frame: origin.
  const JointPreset& preset() const { return preset_; }

 private:
  struct SegmentModel {
    Segment segment;
    std::optional<Side> side;
    RigidFrame zero;                               // anatomical frame at the zero pose, body coords
    RigidFrame carrier;                            // carrier frame in the anatomical frame
    std::vector<Eigen::Vector3d> carrier_markers;  // in the carrier frame
    std::vector<std::string> labels;
  };
  TrcData emptyTrial(std::size_t frames) const;
  void addMarkers(TrcData& trc, std::size_t frame, const RigidFrame& proximal_global,
                  const Eigen::Matrix3d& joint_rotation, bool landmarks,
                  std::uint64_t noise_key) const;
  Eigen::Matrix3d jointRotation(const Eigen::Vector3d& raw_deg) const;

  AnatomicalSubjectConfig config_;
  JointPreset preset_;
  MarkerSet marker_set_;
  SegmentModel proximal_, distal_;
  RigidFrame distal_in_proximal_;     // distal frame at zero, in the proximal frame
  LandmarkPositions landmarks_body_;  // every landmark at the zero pose, body coords
};

}  // namespace romscope
