#include "core/acquisition/recording_source.h"

namespace romscope {

RecordingSource::RecordingSource(std::filesystem::path path, double speed)
    : path_(std::move(path)), speed_(speed) {}

void RecordingSource::open() {
  if (!opened_) recording_ = readRecording(path_);
  opened_ = true;
  next_ = 0;
  start_ = std::chrono::steady_clock::now();
}

bool RecordingSource::poll(TrackerFrame* frame) {
  if (next_ >= recording_.frames.size()) return false;
  const TrackerFrame& f = recording_.frames[next_];
  if (speed_ > 0) {
    const double due_s =
        static_cast<double>(f.host_time_ns - recording_.frames.front().host_time_ns) * 1e-9 /
        speed_;
    if (std::chrono::steady_clock::now() - start_ < std::chrono::duration<double>(due_s))
      return false;
  }
  *frame = f;
  ++next_;
  return true;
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

SourceIdentity RecordingSource::identity() const {
  return {"recording of " + recording_.header.device, "", recording_.header.firmware,
          recording_.header.rate_hz};
}

void RecordingSource::sourceCounters(std::uint64_t* crc, std::uint64_t* timeouts,
                                     std::uint64_t* resyncs) const {
  *crc = recording_.corrupt;
  *timeouts = 0;
  *resyncs = 0;
}

}  // namespace romscope
