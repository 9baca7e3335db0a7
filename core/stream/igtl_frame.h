#pragma once
// What one tracker frame streams, as plain values: the carriers' poses in tracker space, the joint
// rotation, the clinical angles and the frame's validity. Built on the frame loop from what the
// pipeline computed; packed into OpenIGTLink messages by igtl_messages.h.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/measure/pipeline.h"
#include "core/tracking/carrier.h"

namespace romscope {

struct IgtlPose {
  std::string name;  // device name, e.g. "DistalToTracker"
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation_mm = Eigen::Vector3d::Zero();
  bool valid = false;  // false: not sent as a TRANSFORM, a STATUS says why
};

struct IgtlAngle {
  std::string name;  // device name, e.g. "RKneeFlexion"
  double deg = 0;
};

struct IgtlFrame {
  std::uint32_t device_frame = 0;
  std::uint64_t timestamp_ns = 0;  // Unix epoch: the tracker frame's reception time
  std::int64_t made_ns = 0;        // steady clock when it was handed to the server (latency)
  std::vector<IgtlPose> carriers;  // distal, then proximal
  IgtlPose joint;                  // valid only on a valid frame
  std::vector<IgtlAngle> angles;   // empty on an invalid frame
  bool valid = false;
  // a STATUS goes with an invalid frame, and once (code OK) with the first valid one after it
  bool send_status = false;
  std::string status_reason;  // "occluded", "no_neutral", … ("" when OK)
  std::string status_text;    // "distal carrier: 2 of 4 markers visible"
};

// Steady clock (TrackerFrame::host_time_ns) → Unix time, fixed when made so the stream's time
// stamps advance exactly as the tracker's do.
class IgtlClock {
 public:
  IgtlClock();
  std::uint64_t unixNs(std::int64_t steady_ns) const;

 private:
  std::int64_t offset_ns_ = 0;
};

class IgtlFrameBuilder {
 public:
  // Names from the pipeline's configuration: carriers, joint, the preset's clinical angles.
  explicit IgtlFrameBuilder(const PipelineConfig& config);

  // poses: distal, then proximal (two-carrier mode), as the pipeline solved them.
  IgtlFrame build(std::uint32_t device_frame, std::int64_t host_time_ns,
                  std::span<const CarrierPose> poses,
                  const std::optional<Eigen::Matrix3d>& joint_rotation, const AngleFrame& angles);

  const std::vector<std::string>& carrierNames() const { return carrier_names_; }
  const std::string& jointName() const { return joint_name_; }
  const std::vector<std::string>& angleNames() const { return angle_names_; }

 private:
  std::vector<std::string> carrier_names_;   // device names
  std::vector<std::string> carrier_labels_;  // the carriers' own names, for status text
  std::string joint_name_;
  std::vector<std::string> angle_names_;
  IgtlClock clock_;
  bool last_valid_ = true;  // the first frame reports its status only when invalid
};

}  // namespace romscope
