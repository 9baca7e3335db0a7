#include "app/session/stream_control.h"

#include <array>

namespace romscope::app {
namespace {

// What the device names depend on: rebuilt when the exam's carriers or preset change.
std::string namesKey(const PipelineConfig& c) {
  std::string key = c.distal.name + "|" + (c.proximal ? c.proximal->name : std::string());
  if (c.preset) key += "|" + c.preset->name + std::to_string(static_cast<int>(c.preset->mode));
  return key;
}

CarrierPose poseOf(const ExamSession& session, const std::string& name) {
  CarrierPose pose;
  for (const auto& d : session.carriers())
    if (d.name == name) {
      pose.frame = d.frame;
      pose.origin_mm = d.origin_mm;
      pose.visible = d.visible;
      pose.valid = d.valid;
    }
  return pose;
}

}  // namespace

bool StreamControl::start(const std::string& address, double rate_hz) {
  stop();
  try {
    IgtlServerOptions options;
    options.endpoint = parseIgtlEndpoint(address.empty() ? "18944" : address);
    options.rate_hz = rate_hz > 0 ? rate_hz : 0;
    server_ = std::make_unique<IgtlServer>(options);
    message_.clear();
    return true;
  } catch (const IgtlError& e) {
    message_ = e.what();
    return false;
  }
}

void StreamControl::stop() {
  server_.reset();
  builder_.reset();
  names_key_.clear();
}

void StreamControl::publish(const ExamSession& session) {
  if (!server_ || !session.hasFrame() || session.frames() == last_frames_) return;
  last_frames_ = session.frames();
  if (!server_->hasClients()) return;
  const PipelineConfig& config = session.run().pipeline().config();
  if (const std::string key = namesKey(config); !builder_ || key != names_key_) {
    builder_ = std::make_unique<IgtlFrameBuilder>(config);
    names_key_ = key;
  }
  std::array<CarrierPose, 2> poses = {poseOf(session, config.distal.name), CarrierPose{}};
  const std::size_t count = config.proximal ? 2 : 1;
  if (config.proximal) poses[1] = poseOf(session, config.proximal->name);
  server_->publish(builder_->build(session.deviceFrame(), steadyNowNs(),
                                   std::span<const CarrierPose>(poses.data(), count),
                                   session.jointRotation(), session.last()));
}

}  // namespace romscope::app
