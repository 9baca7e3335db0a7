#pragma once
// The visualiser's OpenIGTLink stream (Device panel, Streaming): the core/stream server started and
// stopped from the panel, fed by the frame loop with the session's latest results. One frame per
// displayed frame: each drain's newest tracker frame, stamped when it was drained.
#include <memory>
#include <string>

#include "app/session/exam_session.h"
#include "core/stream/igtl_frame.h"
#include "core/stream/igtl_server.h"

namespace romscope::app {

class StreamControl {
 public:
  // "[HOST:]PORT" (loopback unless a host is given); false with message() saying why.
  bool start(const std::string& address, double rate_hz);
  void stop();
  bool running() const { return server_ != nullptr; }
  // The frame loop, after the drain: the session's newest frame, once (nothing when idle).
  void publish(const ExamSession& session);
  IgtlServerStats stats() const { return server_ ? server_->stats() : IgtlServerStats{}; }
  std::string address() const { return server_ ? server_->address() : std::string(); }
  const std::string& message() const { return message_; }

 private:
  std::unique_ptr<IgtlServer> server_;
  std::unique_ptr<IgtlFrameBuilder> builder_;
  std::string names_key_;  // the carriers and preset the builder's names are for
  std::uint64_t last_frames_ = 0;
  std::string message_;
};

}  // namespace romscope::app
