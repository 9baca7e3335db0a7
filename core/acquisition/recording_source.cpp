#include "core/acquisition/recording_source.h"

namespace romscope {

RecordingSource::RecordingSource(std::filesystem::path path, double speed)
    : path_(std::move(path)), speed_(speed) {}

void RecordingSource::open() {
  if (!player_) player_.emplace(readRecording(path_));
  player_->seek(0, 0);  // a reopened link replays from the start
  player_->takeJump();
  start_ = std::chrono::steady_clock::now();
}

bool RecordingSource::poll(TrackerFrame* frame) {
  if (!player_) return false;
  if (speed_ > 0)
    player_->advanceTo(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count() * speed_);
  else
    player_->advanceTo(player_->duration());  // as fast as the consumer takes them
  return player_->nextDue(frame);
}

RecordingHeader recordingHeaderFor(const std::string& description, const SourceIdentity& id) {
  RecordingHeader h;
  h.device = description;
  if (!id.model.empty()) h.device += " (" + id.model;
  if (!id.serial.empty()) h.device += (id.model.empty() ? " (S/N " : ", S/N ") + id.serial;
  if (!id.model.empty() || !id.serial.empty()) h.device += ")";
  h.firmware = id.firmware;
  h.rate_hz = id.rate_hz > 0 ? id.rate_hz : 60;
  return h;
}

SourceIdentity recordingIdentity(const RecordingHeader& header) {
  return {"recording of " + header.device, "", header.firmware, header.rate_hz};
}

SourceIdentity RecordingSource::identity() const {
  return player_ ? recordingIdentity(player_->recording().header) : SourceIdentity{};
}

void RecordingSource::sourceCounters(std::uint64_t* crc, std::uint64_t* timeouts,
                                     std::uint64_t* resyncs) const {
  *crc = player_ ? player_->recording().corrupt : 0;
  *timeouts = 0;
  *resyncs = 0;
}

}  // namespace romscope
