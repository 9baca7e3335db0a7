#pragma once
// LiveSession: the one live loop every door drives (measure, record, pivot, the visualiser's
// terminal fallback). It owns the acquisition thread reading the device, the frame observer
// (tracker frame → carrier observations), the exam run, the recording and the signal guard.
//
// The loop waits on the acquisition queue with a deadline (no sleeping), hands every event and
// every frame to the caller's hooks in order, and ends in one way whatever asked it to: a stop
// request (requestStop(), from a hook or another thread), SIGINT/SIGTERM, the end of a replayed
// recording, --seconds of tracker time, or a device that never delivered a frame. Ending, it
// stops the thread, hands the frames still queued to the hooks too (so nothing that arrived before
// the stop is lost), then flushes and closes the recording. What the caller holds (an exam, a
// pivot) is the caller's to save once run() returns. See docs/live-session.md.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/session/device_source.h"
#include "app/session/signal_guard.h"
#include "core/acquisition/acquisition.h"
#include "core/exam/exam_run.h"
#include "core/io/recording.h"
#include "core/measure/frame_observer.h"

namespace romscope::app {

enum class StopReason {
  Requested,    // requestStop()
  Signal,       // SIGINT or SIGTERM
  EndOfSource,  // a replayed recording (or another finite source) has no more frames
  Seconds,      // the first frame past LiveSessionOptions::seconds
  NoDevice,     // an error before any frame came: a wrong path, a device that is not there
};
const char* stopReasonName(StopReason reason);

struct LiveSessionOptions {
  double seconds = 0;       // > 0: frames later than this after the first one end the session
  std::string record_path;  // non-empty: every frame handed to the hooks is recorded there
  bool overwrite = false;   // an existing recording is replaced (atomically, at close)
  // the frame observer (none without carriers): these carriers, observed in this order; tool_of
  // as FrameObserver takes it
  std::vector<CarrierDefinition> observed;
  std::vector<int> tool_of;
  std::optional<PipelineConfig> exam;  // an exam run on this pipeline, with this stillness rule
  StillnessRule stillness;
  bool handle_signals = true;  // false: a caller with its own SignalGuard (the visualiser)
  std::chrono::milliseconds tick_period{500};   // how often the tick hook runs at most
  std::chrono::milliseconds wait_deadline{10};  // the longest wait for a frame: a stop's latency
};

// What the loop tells its driver. Every hook may be empty; each runs on the caller's thread.
struct LiveSessionHooks {
  std::function<void(const AcquisitionEvent&)> event;
  std::function<void(const TrackerFrame&)> first_frame;  // once, before frame() sees it
  std::function<void(const TrackerFrame&)> frame;        // each frame, in order, recorded already
  std::function<void()> tick;  // every tick_period while running (a status line, a flush)
};

class LiveSession {
 public:
  LiveSession(DeviceSource device, LiveSessionOptions options);
  ~LiveSession();
  LiveSession(const LiveSession&) = delete;
  LiveSession& operator=(const LiveSession&) = delete;

  // Runs until a stop (see above) and returns why. Throws what the recording throws (InputError
  // naming the file); the signal handlers are restored on every way out.
  StopReason run(const LiveSessionHooks& hooks);
  void requestStop() { stop_requested_.store(true, std::memory_order_release); }

  const std::string& description() const { return device_.description; }
  bool replay() const { return device_.replay; }
  const AcquisitionThread& acquisition() const { return acquisition_; }
  FrameObserver* observer() { return observer_ ? &*observer_ : nullptr; }  // with carriers
  ExamRun* exam() { return exam_ ? &*exam_ : nullptr; }
  const ExamRun* exam() const { return exam_ ? &*exam_ : nullptr; }

  bool tracked() const { return first_ns_.has_value(); }        // a frame has come
  const SourceIdentity& identity() const { return identity_; }  // from the Connected event
  double timeOf(const TrackerFrame& frame) const;               // seconds since the first frame
  std::uint64_t framesDelivered() const { return delivered_; }
  // the recording's frames; its path is options.record_path, closed once run() has returned
  std::uint64_t recordedFrames() const { return recorded_; }
  bool recording() const { return recorder_ != nullptr; }

 private:
  void takeEvents(const LiveSessionHooks& hooks, std::optional<StopReason>* reason);
  // false when the frame lies past options.seconds: it ends the session and is not delivered
  bool deliver(const TrackerFrame& frame, const LiveSessionHooks& hooks);
  std::optional<StopReason> stopAsked(const std::optional<SignalGuard>& signals) const;
  void finish(const LiveSessionHooks& hooks, bool within_seconds);

  DeviceSource device_;  // first: its emulator outlives the thread reading it
  LiveSessionOptions options_;
  AcquisitionThread acquisition_;
  std::optional<FrameObserver> observer_;
  std::optional<ExamRun> exam_;
  std::unique_ptr<RecordingWriter> recorder_;
  std::atomic<bool> stop_requested_{false};
  std::optional<std::int64_t> first_ns_;
  SourceIdentity identity_;
  std::uint64_t delivered_ = 0, recorded_ = 0;
};

}  // namespace romscope::app
