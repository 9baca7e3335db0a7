#include "core/stream/igtl_frame.h"

#include <chrono>

#include "core/stream/igtl_names.h"

namespace romscope {
namespace {

std::int64_t nowNs(auto clock_now) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(clock_now.time_since_epoch()).count();
}

}  // namespace

IgtlClock::IgtlClock()
    : offset_ns_(nowNs(std::chrono::system_clock::now()) -
                 nowNs(std::chrono::steady_clock::now())) {}

std::uint64_t IgtlClock::unixNs(std::int64_t steady_ns) const {
  const std::int64_t t = steady_ns + offset_ns_;
  return t > 0 ? static_cast<std::uint64_t>(t) : 0;
}

IgtlFrameBuilder::IgtlFrameBuilder(const PipelineConfig& config) {
  carrier_labels_.push_back(config.distal.name);
  if (config.proximal) carrier_labels_.push_back(config.proximal->name);
  carrier_names_ = igtlCarrierTransformNames(carrier_labels_);
  joint_name_ =
      igtlJointTransformName(config.distal.name, config.proximal ? config.proximal->name : "");
  const JointPreset* preset = config.preset ? &*config.preset : nullptr;
  for (int k = 0; k < 3; ++k) angle_names_.push_back(igtlAngleName(preset, k));
}

IgtlFrame IgtlFrameBuilder::build(std::uint32_t device_frame, std::int64_t host_time_ns,
                                  std::span<const CarrierPose> poses,
                                  const std::optional<Eigen::Matrix3d>& joint_rotation,
                                  const AngleFrame& angles) {
  IgtlFrame f;
  f.device_frame = device_frame;
  f.timestamp_ns = clock_.unixNs(host_time_ns);
  std::string missing;
  for (std::size_t i = 0; i < carrier_names_.size(); ++i) {
    IgtlPose p;
    p.name = carrier_names_[i];
    if (i < poses.size()) {
      p.rotation = poses[i].frame;
      p.translation_mm = poses[i].origin_mm;
      p.valid = poses[i].valid;
    }
    if (!p.valid && missing.empty())
      missing = carrier_labels_[i] +
                " carrier: " + std::to_string(i < poses.size() ? poses[i].visible : 0) +
                " markers visible";
    f.carriers.push_back(std::move(p));
  }
  f.valid = angles.valid && joint_rotation.has_value();
  f.joint.name = joint_name_;
  if (f.valid) {
    f.joint.rotation = *joint_rotation;
    f.joint.valid = true;
    for (int k = 0; k < 3; ++k)
      f.angles.push_back({angle_names_[static_cast<std::size_t>(k)], angles.clinical_deg[k]});
  }
  f.send_status = !f.valid || !last_valid_;
  last_valid_ = f.valid;
  if (!f.valid) {
    f.status_reason =
        angles.reason == InvalidReason::None ? "invalid" : invalidReasonName(angles.reason);
    f.status_text = missing.empty() ? "frame invalid: " + f.status_reason : missing;
  } else if (f.send_status) {
    f.status_text = "tracking";
  }
  return f;
}

}  // namespace romscope
