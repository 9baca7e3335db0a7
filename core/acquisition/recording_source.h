#pragma once
// A recording replayed as a frame source: at real time (the recorded host times) or as fast as
// the consumer takes it. Enters the acquisition thread like a tracker does; plays through the
// same RecordingPlayer as the visualiser's timeline, its play head moved by the wall clock.
#include <chrono>
#include <filesystem>
#include <optional>

#include "core/acquisition/acquisition.h"
#include "core/acquisition/recording_player.h"
#include "core/io/recording.h"

namespace romscope {

// A recording's header for frames from a source: the device as VER named it (model, serial
// number), its firmware and the rate the tracker was set to (60 where unknown).
RecordingHeader recordingHeaderFor(const std::string& description, const SourceIdentity& id);
// The device a replay stands for: "recording of <device>", its firmware and rate.
SourceIdentity recordingIdentity(const RecordingHeader& header);

class RecordingSource : public FrameSource {
 public:
  RecordingSource(std::filesystem::path path, double speed);  // speed 1 = real time, 0 = fast
  void open() override;                                       // throws InputError
  bool poll(TrackerFrame* frame) override;
  bool finished() const override { return player_ && player_->finished(); }
  void close() override {}
  std::string describe() const override { return path_.string(); }
  // "recording of <device>", the recorded serial and freeze tag
  SourceIdentity identity() const override;
  void sourceCounters(std::uint64_t* crc, std::uint64_t* timeouts,
                      std::uint64_t* resyncs) const override;

 private:
  std::filesystem::path path_;
  double speed_;
  std::optional<RecordingPlayer> player_;  // read at the first open
  std::chrono::steady_clock::time_point start_;
};

}  // namespace romscope
