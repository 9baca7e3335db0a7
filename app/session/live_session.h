#pragma once
// LiveSession: the one live loop every door drives (measure, record, pivot, the visualiser). It
// owns the acquisition thread reading the device (or, for the visualiser's scrubbable replay, a
// recording played on the caller's clock), the frame observer (tracker frame → carrier
// observations), the exam run, the recording (written off the caller's thread by
// RecordingWriterThread) and the signal guard.
//
// Two ways to drive it, one loop body. run() (the commands) waits on the acquisition queue with
// a deadline (no sleeping) until a stop. start() / poll() / stop() (the visualiser's frame loop)
// never wait: poll() hands on what is queued and returns at once. Either way every event and
// every frame goes to the caller's hooks in order, and the session ends in one way whatever
// asked it to: a stop request, SIGINT/SIGTERM (run() only), the end of a replayed recording,
// --seconds of tracker time, or a device that never delivered a frame. Ending, it stops the
// thread, hands the frames still queued to the hooks too (so nothing that arrived before the stop
// is lost), then flushes and closes the recording. What the caller holds (an exam, a pivot) is
// the caller's to save once it has ended. See docs/live-session.md.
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
#include "core/acquisition/recording_player.h"
#include "core/acquisition/recording_writer_thread.h"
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
  // a command loses no frame (the writer's queue grows); the visualiser's UI thread never
  // allocates (CountLost: a frame that finds the queue full is counted in recordingLost())
  WhenQueueFull recording_when_full = WhenQueueFull::Grow;
  // the frame observer (none without carriers): these carriers, observed in this order; tool_of
  // as FrameObserver takes it
  std::vector<CarrierDefinition> observed;
  std::vector<int> tool_of;
  std::optional<PipelineConfig> exam;  // an exam run on this pipeline, with this stillness rule
  StillnessRule stillness;
  bool handle_signals = true;  // false: a caller with its own SignalGuard (the visualiser)
  // an error before any frame ends the session (NoDevice); false: the thread keeps retrying
  // (the visualiser waits for a tracker plugged in later)
  bool end_without_device = true;
  std::chrono::milliseconds tick_period{500};   // how often the tick hook runs at most
  std::chrono::milliseconds wait_deadline{10};  // the longest wait for a frame: a stop's latency
};

// What the loop tells its driver. Every hook may be empty; each runs on the caller's thread.
struct LiveSessionHooks {
  std::function<void(const AcquisitionEvent&)> event;
  std::function<void(const TrackerFrame&)> first_frame;  // once, before frame() sees it
  std::function<void(const TrackerFrame&)> frame;        // each frame, in order, recorded already
  std::function<void()> tick;  // every tick_period while running (a status line, a flush)
  // The recording failed (a full disk): the text says why and how many frames reached the file.
  // Empty: run() and poll() throw it (an InputError kind), as a command wants; the visualiser
  // shows it and goes on without recording.
  std::function<void(const std::string&)> recording_failed;
  // A replay jumped (a seek): the frames that follow do not continue the ones before.
  std::function<void()> discontinuity;
};

// What one poll() did.
struct PollResult {
  int frames = 0;                     // handed to the hooks
  std::int64_t oldest_queued_ns = 0;  // when the first of them was queued (0: none)
  std::optional<StopReason> ended;    // the session ended in this poll (it is stopped now)
};

// How the recording ended: every frame pushed is either written or lost.
struct RecordingSummary {
  std::string path;
  std::uint64_t written = 0, lost = 0;
  std::string error;  // empty unless writing failed
};

class LiveSession {
 public:
  LiveSession(DeviceSource device, LiveSessionOptions options);
  // A recording played on the caller's clock (poll's dt_s) with pause, speed and seek: the
  // visualiser's replay. No acquisition thread; poll() only.
  LiveSession(Recording replayed, std::string replay_description, LiveSessionOptions options);
  ~LiveSession();
  LiveSession(const LiveSession&) = delete;
  LiveSession& operator=(const LiveSession&) = delete;

  // Runs until a stop (see above) and returns why. Throws what the recording throws (InputError
  // naming the file); the signal handlers are restored on every way out.
  StopReason run(const LiveSessionHooks& hooks);
  void requestStop() { stop_requested_.store(true, std::memory_order_release); }

  // The frame loop's door. start() opens the device (its thread reconnects by itself); poll()
  // hands on every event and frame queued since the last poll and never waits (dt_s: real time
  // since the last poll, which moves a replay's play head); stop() ends the session as run()
  // does. After an end (PollResult::ended) poll() does nothing. Signals are the caller's here.
  void start();
  PollResult poll(const LiveSessionHooks& hooks, double dt_s = 0);
  void stop(const LiveSessionHooks& hooks);
  bool running() const { return started_ && !ended_; }

  // Recording at any time while running (the visualiser's Record button); record_path starts
  // one with the first frame. Throws InputError naming the file when it cannot be created.
  void startRecording(const std::string& path, bool overwrite = false);
  RecordingSummary stopRecording();  // flushed and closed; {} when none was running

  const std::string& description() const { return device_.description; }
  bool replay() const { return device_.replay; }
  const AcquisitionThread& acquisition() const { return acquisition_; }  // idle for a player
  RecordingPlayer* player() { return player_ ? &*player_ : nullptr; }    // a frame-loop replay
  const RecordingPlayer* player() const { return player_ ? &*player_ : nullptr; }
  FrameObserver* observer() { return observer_ ? &*observer_ : nullptr; }  // with carriers
  ExamRun* exam() { return exam_ ? &*exam_ : nullptr; }
  const ExamRun* exam() const { return exam_ ? &*exam_ : nullptr; }

  bool tracked() const { return first_ns_.has_value(); }        // a frame has come
  const SourceIdentity& identity() const { return identity_; }  // from the Connected event
  double timeOf(const TrackerFrame& frame) const;               // seconds since the first frame
  std::uint64_t framesDelivered() const { return delivered_; }
  // the recording's frames on disk (flushed at least every 0.5 s; all of them once it has
  // closed), and those that did not reach it
  std::uint64_t recordedFrames() const;
  std::uint64_t recordingLost() const;
  // a recording is being written now (the visualiser's Record button)
  bool recordingNow() const { return recorder_ != nullptr; }
  // this session wrote a recording (measure --subject keeps a reference to it with the exam)
  bool recording() const { return recorder_ != nullptr || !last_recording_.path.empty(); }
  const std::string& recordingPath() const { return recording_path_; }

 private:
  void takeEvents(const LiveSessionHooks& hooks, std::optional<StopReason>* reason);
  // false when the frame lies past options.seconds: it ends the session and is not delivered
  bool deliver(const TrackerFrame& frame, const LiveSessionHooks& hooks);
  // the frames already queued (the thread's, or a replay's up to its play head)
  void deliverQueued(const LiveSessionHooks& hooks, PollResult* result,
                     std::optional<StopReason>* reason);
  void playReplay(const LiveSessionHooks& hooks, double dt_s, PollResult* result,
                  std::optional<StopReason>* reason);
  std::optional<StopReason> stopAsked(const std::optional<SignalGuard>& signals) const;
  void checkRecorder(const LiveSessionHooks& hooks);
  void finish(const LiveSessionHooks& hooks, bool within_seconds);

  DeviceSource device_;  // first: its emulator outlives the thread reading it
  LiveSessionOptions options_;
  AcquisitionThread acquisition_;
  std::optional<RecordingPlayer> player_;
  std::optional<FrameObserver> observer_;
  std::optional<ExamRun> exam_;
  std::unique_ptr<RecordingWriterThread> recorder_;
  std::string recording_path_;
  RecordingSummary last_recording_;  // of the recording closed last
  std::atomic<bool> stop_requested_{false};
  bool started_ = false, ended_ = false;
  std::optional<std::int64_t> first_ns_;
  SourceIdentity identity_;
  std::uint64_t delivered_ = 0;
};

}  // namespace romscope::app
