#include "core/acquisition/session_source.h"

#include <thread>

namespace romscope {

SessionSource::SessionSource(ndi::SessionConfig config, ndi::Session::TransportFactory factory)
    : session_(config, std::move(factory)), period_s_(1.0 / std::max(1, config.rate_hz)) {}

void SessionSource::open() {
  session_.open();
  next_due_ = std::chrono::steady_clock::now();
}

bool SessionSource::poll(TrackerFrame* frame) {
  // wake at 92 % of the frame period: early enough for the next frame, late enough not to spin
  std::this_thread::sleep_until(next_due_);
  if (!session_.poll(frame)) return false;
  next_due_ = std::chrono::steady_clock::now() +
              std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                  std::chrono::duration<double>(0.92 * period_s_));
  return true;
}

void SessionSource::close() {
  session_.close();
}

std::string SessionSource::describe() const {
  return session_.describe();
}

SourceIdentity SessionSource::identity() const {
  const ndi::VersionInfo& v = session_.version();
  return {v.firmware, v.serial, v.freeze_tag, 1.0 / period_s_};
}

void SessionSource::sourceCounters(std::uint64_t* crc, std::uint64_t* timeouts,
                                   std::uint64_t* resyncs) const {
  *crc = session_.counters().crc_errors;
  *timeouts = session_.counters().timeouts;
  *resyncs = session_.counters().resyncs;
}

}  // namespace romscope
