#pragma once
// A tracker session as the acquisition thread's frame source, paced by the tracker's frame
// counter: after a new frame it sleeps until just before the next one is due, then polls.
#include <chrono>

#include "core/acquisition/acquisition.h"
#include "core/ndi/session.h"

namespace romscope {

class SessionSource : public FrameSource {
 public:
  SessionSource(ndi::SessionConfig config, ndi::Session::TransportFactory factory = {});
  void open() override;
  bool poll(TrackerFrame* frame) override;
  void close() override;
  std::string describe() const override;
  SourceIdentity identity() const override;
  void sourceCounters(std::uint64_t* crc_errors, std::uint64_t* timeouts,
                      std::uint64_t* resyncs) const override;
  std::uint64_t missedFrames() const override { return session_.counters().missed_frames; }
  std::uint32_t frameStep() const override { return session_.frameStep(); }
  std::uint64_t txFallbacks() const override { return session_.counters().tx_fallbacks; }
  bool takeNotice(std::string* text) override { return session_.takeNotice(text); }
  const ndi::Session& session() const { return session_; }

 private:
  ndi::Session session_;
  double period_s_;
  std::chrono::steady_clock::time_point next_due_{};
};

}  // namespace romscope
