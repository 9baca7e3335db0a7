#pragma once
// A recording replayed as a frame source: at real time (the recorded host times) or as fast as
// the consumer takes it. Enters the acquisition thread like a tracker does.
#include <chrono>
#include <filesystem>

#include "core/acquisition/acquisition.h"
#include "core/io/recording.h"

namespace romscope {

// A recording's header for frames from a source: the device as VER named it (model, serial
// number), its firmware and the rate the tracker was set to (60 where unknown).
RecordingHeader recordingHeaderFor(const std::string& description, const SourceIdentity& id);

class RecordingSource : public FrameSource {
 public:
  RecordingSource(std::filesystem::path path, double speed);  // speed 1 = real time, 0 = fast
  void open() override;                                       // throws InputError
  bool poll(TrackerFrame* frame) override;
  bool finished() const override { return opened_ && next_ >= recording_.frames.size(); }
  void close() override {}
  std::string describe() const override { return path_.string(); }
  // "recording of <device>", the recorded serial and freeze tag
  SourceIdentity identity() const override;
  void sourceCounters(std::uint64_t* crc, std::uint64_t* timeouts,
                      std::uint64_t* resyncs) const override;
  const Recording& recording() const { return recording_; }

 private:
  std::filesystem::path path_;
  double speed_;
  Recording recording_;
  std::size_t next_ = 0;
  bool opened_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace romscope
