// romscope measure: live joint angles from a tracker (or the emulator, or a recording):
// connect, track, label the strays to the carriers, take the neutral pose from the first still
// window (core/exam's one stillness rule), write one CSV row per tracker frame, show a live
// status line, stop cleanly on Ctrl-C or at the end, flushing everything; with --subject the
// trial's ROM per direction is kept in the store. With --calibration (CAL.json) the
// carriers and segments come from the calibration for --joint/--side and the angles are those
// between the anatomical frames: zero = the anatomical zero (no neutral capture, rows from the
// first frame) or, with --zero static, the calibration's static pose.
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <unistd.h>

#include "app/angle_choice.h"
#include "app/calibrated_setup.h"
#include "app/commands.h"
#include "app/device_source.h"
#include "app/measure_exam.h"
#include "app/measure_stream.h"
#include "core/acquisition/recording_source.h"
#include "core/calibration/calibration_error.h"
#include "core/exam/exam_run.h"
#include "core/exam/plausibility.h"
#include "core/io/carrier_json.h"
#include "core/io/input_error.h"
#include "core/io/recording.h"
#include "core/io/sha256.h"
#include "core/io/utc_time.h"
#include "core/measure/angle_csv.h"
#include "core/measure/frame_observer.h"
#include "core/measure/pipeline.h"
#include "core/ndi/rom_file.h"

namespace romscope::app {
namespace {

// Set from the signal handler; the only process-wide state, as a handler can reach no object.
volatile std::sig_atomic_t g_stop_requested = 0;
extern "C" void onSignal(int) {
  g_stop_requested = 1;
}

struct SignalGuard {
  using Handler = void (*)(int);
  Handler old_int, old_term;
  SignalGuard() : old_int(std::signal(SIGINT, onSignal)), old_term(std::signal(SIGTERM, onSignal)) {
    g_stop_requested = 0;
  }
  ~SignalGuard() {
    std::signal(SIGINT, old_int);
    std::signal(SIGTERM, old_term);
  }
};

const CarrierDefinition& findCarrier(const std::vector<CarrierDefinition>& defs,
                                     const std::string& name, const std::string& source) {
  for (const auto& d : defs)
    if (d.name == name) return d;
  std::string names;
  for (const auto& d : defs) names += (names.empty() ? "" : ", ") + d.name;
  throw InputError(source, "no carrier named \"" + name + "\" (carriers: " + names + ")");
}

class LiveStatus {
 public:
  explicit LiveStatus(bool tty) : tty_(tty) {}
  void show(const std::string& line) {
    if (tty_) {
      std::fprintf(stderr, "\r\033[K%s", line.c_str());
    } else {
      std::fprintf(stderr, "%s\n", line.c_str());
    }
    std::fflush(stderr);
    shown_ = true;
  }
  void message(const std::string& text) {
    if (tty_ && shown_) std::fprintf(stderr, "\r\033[K");
    std::fprintf(stderr, "romscope measure: %s\n", text.c_str());
    shown_ = false;
  }
  void end() {
    if (tty_ && shown_) std::fprintf(stderr, "\n");
  }

 private:
  bool tty_;
  bool shown_ = false;
};

// The pipeline's configuration from the options: carriers from a calibration or a carriers file.
PipelineConfig measureConfig(const MeasureOptions& o, const AngleChoice& angles,
                             std::optional<CalibratedCarriers>* calibrated,
                             std::string* carriers_json) {
  PipelineConfig config;
  if (o.calibration_path) {
    if (!angles.preset) throw UsageError("--calibration needs --joint and --side");
    if (!o.distal.empty() || o.proximal)
      throw UsageError(
          "with --calibration the carriers come from the calibration for --joint; "
          "leave out --distal and --proximal");
    if (!o.carriers_path.empty())
      throw UsageError("--calibration carries its own marker set: leave out --carriers");
    *calibrated =
        loadCalibratedCarriers(*o.calibration_path, *angles.preset, o.zero, o.max_residual_mm);
    config = (*calibrated)->config;
    *carriers_json = calibratedCarriersJson(config, o.zero);  // which zero, kept with the exam
  } else {
    if (o.zero != "anatomical") throw UsageError("--zero static needs --calibration");
    if (o.distal.empty() && !o.carriers_path.empty())
      throw UsageError("--distal is required with --carriers (or --calibration CAL.json)");
    // no file: the built-in emulator's carriers, "proximal" and "distal" (assets/carriers)
    const bool built_in = o.carriers_path.empty();
    const auto defs = built_in
                          ? std::vector<CarrierDefinition>{ExamConfig::defaultProximalCarrier(),
                                                           ExamConfig::defaultDistalCarrier()}
                          : loadCarriersJson(o.carriers_path);
    *carriers_json = formatCarriersJson(defs);
    config.sequence = angles.sequence;
    config.preset = angles.preset;
    const bool defaults = built_in && o.distal.empty();
    config.distal = findCarrier(defs, defaults ? defs[1].name : o.distal, o.carriers_path);
    if (o.proximal || defaults)
      config.proximal = findCarrier(defs, defaults ? defs[0].name : *o.proximal, o.carriers_path);
    if (o.max_residual_mm) config.gate = FrameGate{*o.max_residual_mm, 2.0 * *o.max_residual_mm};
  }
  config.marker_sigma_mm = o.noise_mm / std::sqrt(3.0);
  for (const auto& d : {&config.distal, config.proximal ? &*config.proximal : nullptr})
    if (d)
      for (const auto& w : checkCarrierDefinition(*d))
        std::fprintf(stderr, "romscope measure: warning: %s\n", w.c_str());
  return config;
}

// The device to open: --device, the tools bound to the observed carriers, the emulator's subject.
DeviceSpec measureDevice(const MeasureOptions& o, const PipelineConfig& config,
                         const std::optional<JointPreset>& preset,
                         const std::vector<std::string>& tools) {
  DeviceSpec spec;
  spec.device = o.device;
  spec.tool_roms = tools;
  spec.seed = o.seed;
  spec.noise_mm = o.noise_mm;
  spec.replay_speed = o.replay_speed;
  spec.misalign_deg = o.misalign_deg;
  spec.reach_fraction = o.reach_percent / 100.0;
  if (preset) {
    spec.joint = preset->joint;
    spec.side = preset->side;
  }
  // the emulator's subject wears the carriers being measured
  spec.sim_distal = config.distal;
  spec.sim_distal.name = "distal";
  if (config.proximal) {
    spec.sim_proximal = *config.proximal;
    spec.sim_proximal.name = "proximal";
  }
  return spec;
}

std::vector<int> bindTools(const std::vector<std::string>& tools,
                           const std::vector<CarrierDefinition>& observed) {
  std::vector<int> tool_of(observed.size(), -1);
  for (std::size_t k = 0; k < tools.size() && k < observed.size(); ++k) {
    const CarrierDefinition rom = ndi::loadRom(tools[k]);
    if (rom.markers_mm.size() != observed[k].markers_mm.size())
      throw InputError(tools[k], "has " + std::to_string(rom.markers_mm.size()) +
                                     " markers but carrier \"" + observed[k].name + "\" has " +
                                     std::to_string(observed[k].markers_mm.size()));
    tool_of[k] = static_cast<int>(k);
  }
  return tool_of;
}

std::string statusLine(const AcquisitionThread& acquisition, double rate, int markers,
                       const ExamRun& run) {
  const AcquisitionCounters c = acquisition.counters();
  std::string angles_text;
  if (run.phase() == ExamPhase::NeedsNeutral || run.phase() == ExamPhase::CapturingNeutral) {
    char a[96];
    std::snprintf(a, sizeof a, "neutral: hold still… %3.0f%% (motion %.1f°)",
                  100 * run.neutralProgress(), run.neutralMotionDeg());
    angles_text = a;
  } else if (run.last().valid) {
    for (int k = 0; k < 3; ++k) {
      const auto& ext = run.trialExtents()[static_cast<std::size_t>(k)].extent;
      char a[96];
      std::snprintf(a, sizeof a, " %+7.1f° [%+.0f, %+.0f]", run.last().clinical_deg[k],
                    ext.empty() ? 0.0 : ext.min_deg, ext.empty() ? 0.0 : ext.max_deg);
      angles_text += a;
    }
  } else {
    angles_text = "carrier not visible";
  }
  char line[512];
  std::snprintf(
      line, sizeof line, "%s %4.1f Hz  markers %2d  %s | crc %llu to %llu drop %llu rc %llu",
      stateName(acquisition.state()), rate, markers, angles_text.c_str(),
      static_cast<unsigned long long>(c.crc_errors), static_cast<unsigned long long>(c.timeouts),
      static_cast<unsigned long long>(c.dropped), static_cast<unsigned long long>(c.reconnects));
  return line;
}

void printSummary(const ExamRun& run, const std::optional<JointPreset>& preset,
                  const std::vector<Measurement>& measurements) {
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& e = run.trialExtents()[k].extent;
    const std::string name = preset ? preset->angles[k].name : "angle" + std::to_string(k + 1);
    if (!e.empty())
      std::fprintf(stderr, "  %-28s min %8.2f° (frame %ld)   max %8.2f° (frame %ld)\n",
                   name.c_str(), e.min_deg, e.min_frame, e.max_deg, e.max_frame);
  }
  for (const auto& m : measurements)
    std::fprintf(stderr, "  %-24s %s ROM %6.1f° ±%.1f%s\n", m.direction.c_str(),
                 examModeName(m.mode).data(), m.rom_deg, m.sd_deg,
                 m.confined ? "  (confined: never reached this side of neutral)" : "");
  if (!preset) return;
  if (const auto f = checkRunAlignment(run, *preset))
    std::fprintf(stderr, "romscope measure: warning: %s (the readings are uncertain)\n",
                 misalignmentText(*f).c_str());
}

int measure(const MeasureOptions& o) {
  const AngleChoice angles = chooseAngles(o.sequence, o.joint, o.side, o.mode);
  if (o.neutral_seconds <= 0) throw UsageError("--neutral-seconds must be positive");
  if (o.seconds < 0) throw UsageError("--seconds must be ≥ 0");
  if (o.proximal && *o.proximal == o.distal)
    throw UsageError("--proximal and --distal name the same carrier");
  if (o.max_residual_mm && !(*o.max_residual_mm > 0))
    throw UsageError("--max-residual-mm must be positive");
  if (!o.subject.empty() && !angles.preset)
    throw UsageError("--subject needs --joint and --side (the exam is of one joint)");
  if (!o.directions.empty() && !angles.preset) throw UsageError("--directions needs --joint");

  std::optional<CalibratedCarriers> calibrated;
  std::string carriers_json;
  const PipelineConfig config = measureConfig(o, angles, &calibrated, &carriers_json);
  const std::unique_ptr<MeasureStream> stream = openMeasureStream(o, config);  // --igtl
  // observations in the order distal, proximal; --tools binds tools to them in that order
  std::vector<CarrierDefinition> observed = {config.distal};
  if (config.proximal) observed.push_back(*config.proximal);
  const std::vector<std::string> tools = splitList(o.tools);
  const std::vector<int> tool_of = bindTools(tools, observed);
  // the store, the subject and the trial are checked before the device is touched
  std::optional<ExamKeeper> keeper;
  if (!o.subject.empty()) keeper.emplace(o, *angles.preset);
  const TrialSpec trial_spec = angles.preset ? measureTrialSpec(o, *angles.preset) : TrialSpec{};
  const std::string record_path = keeper ? keeper->recordingPath() : o.record;

  std::FILE* out = stdout;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(nullptr, &std::fclose);
  if (o.output != "-") {  // "" (internal): the live view only, no CSV
    file.reset(std::fopen(o.output.empty() ? "/dev/null" : o.output.c_str(), "wb"));
    if (!file)
      throw InputError(o.output, std::string("cannot open for writing: ") + std::strerror(errno));
    out = file.get();
  }

  DeviceSource device = openDevice(measureDevice(o, config, angles.preset, tools));
  std::unique_ptr<RecordingWriter> recorder;
  long recorded = 0;
  ExamRun run(config, StillnessRule{o.neutral_seconds, o.stillness_deg});
  FrameObserver observer(observed, tool_of);
  AngleCsvWriter csv(out, angles.preset ? &*angles.preset : nullptr, config.proximal.has_value());
  csv.writeHeader();
  AcquisitionThread acquisition(device.factory);
  LiveStatus status(isatty(STDERR_FILENO) != 0);
  bool csv_ok = true;  // false after a write error: the exam is still saved, the exit is 1
  const SignalGuard signals;
  status.message("connecting to " + device.description);
  if (stream) status.message("OpenIGTLink server on " + stream->address());
  if (calibrated) status.message(calibrated->description);
  if (keeper)
    status.message("the exam will be kept for subject " + o.subject + " in " +
                   keeper->storeDescription());
  if (calibrated && calibrated->static_neutral)  // the neutral is the calibration's static pose
    run.setNeutral(calibrated->static_neutral->first, &calibrated->static_neutral->second);
  acquisition.start();

  std::vector<CarrierObservation> obs;
  std::vector<TrackerFrame> neutral_frames;  // written once the neutral exists
  bool tracked = false, ended = false;
  SourceIdentity identity;
  std::string started_at;
  std::int64_t t0 = 0;
  long rows = 0, valid = 0;
  int last_markers = 0;
  double rate = 0;
  std::int64_t rate_t = 0, last_host_ns = 0;
  long rate_n = 0;
  auto next_status = std::chrono::steady_clock::now();
  int exit_code = kExitOk;

  const auto timeOf = [&](const TrackerFrame& f) {
    return static_cast<double>(f.host_time_ns - t0) * 1e-9;
  };
  const auto process = [&](const TrackerFrame& f) {
    observer.observe(f, &obs);
    const AngleFrame& a =
        run.process(obs[0], config.proximal ? &obs[1] : nullptr, f.device_frame, timeOf(f));
    if (stream) stream->frame(f, run.pipeline(), obs, a);
    csv.writeRow(f.device_frame, timeOf(f), a);
    ++rows;
    valid += a.valid ? 1 : 0;
  };
  // the neutral is ready: the trial starts and the frames held back are written
  const auto beginTrial = [&] {
    TrialSpec spec = trial_spec;
    spec.started_at = started_at;
    run.startTrial(spec);
    observer.reset();
    for (const auto& nf : neutral_frames) process(nf);
    neutral_frames.clear();
  };
  const auto takeFrame = [&](const TrackerFrame& f) {
    if (recorder) {
      recorder->append(f);
      ++recorded;
    }
    if (run.phase() == ExamPhase::CapturingNeutral) {
      observer.observe(f, &obs);
      const AngleFrame& a =
          run.process(obs[0], config.proximal ? &obs[1] : nullptr, f.device_frame, timeOf(f));
      if (stream) stream->frame(f, run.pipeline(), obs, a);  // no angles yet: a STATUS
      neutral_frames.push_back(f);
      if (run.phase() == ExamPhase::Ready) {
        status.message("neutral pose from " + std::to_string(run.pipeline().neutralFrames()) +
                       " still frames, stillness " +
                       std::to_string(run.pipeline().neutralDistal().stillness_deg).substr(0, 5) +
                       "°");
        beginTrial();
      }
      return;
    }
    process(f);
  };

  while (!ended) {
    // woken by a frame (or after 5 ms, for the status line and Ctrl-C); the events that came
    // before it (Connected: the device identity the recording's header takes) are read first
    TrackerFrame f;
    bool have = acquisition.waitPop(&f, 5000);
    AcquisitionEvent event;
    while (acquisition.pollEvent(&event)) {
      switch (event.kind) {
        case AcquisitionEvent::Kind::Connected:
          status.message("tracking: " + event.text);
          identity = event.identity;
          break;
        case AcquisitionEvent::Kind::Lost:
          status.message("link lost (" + event.text + "); reconnecting");
          break;
        case AcquisitionEvent::Kind::Error:
          status.message(event.text);
          if (!tracked) {  // never connected: a wrong path or a device that is not there
            exit_code = kExitData;
            ended = true;
          }
          break;
        case AcquisitionEvent::Kind::Finished:
          ended = acquisition.queued() == 0;
          break;
      }
    }
    for (; have; have = acquisition.tryPop(&f)) {
      if (!tracked) {
        tracked = true;
        t0 = f.host_time_ns;
        rate_t = t0;
        started_at = runStartedAt(o.device);  // a replay: the recording's own date
        if (!record_path.empty())
          recorder = std::make_unique<RecordingWriter>(
              record_path, recordingHeaderFor(device.description, identity), o.overwrite);
        if (run.phase() == ExamPhase::NeedsNeutral) {
          run.captureNeutral();
        } else {
          status.message(std::string(calibrated && calibrated->static_neutral
                                         ? "zero = the calibration's static pose"
                                         : "zero = the anatomical zero") +
                         ": no neutral capture, reading at once");
          beginTrial();
        }
      }
      last_markers = f.stray_count;
      last_host_ns = f.host_time_ns;
      ++rate_n;
      if (o.seconds > 0 && timeOf(f) > o.seconds) {
        ended = true;
        break;
      }
      takeFrame(f);
    }
    if (g_stop_requested) ended = true;
    if (device.replay && acquisition.state() == AcquisitionState::Finished &&
        acquisition.queued() == 0)
      ended = true;

    const auto now = std::chrono::steady_clock::now();
    if (now >= next_status) {
      next_status = now + std::chrono::milliseconds(500);
      // the rows reach the file twice a second: a crash or SIGKILL loses at most that much
      if (csv_ok && !csv.flush()) {
        csv_ok = false;
        status.message("cannot write " + o.output + ": " + std::strerror(errno) +
                       "; the exam goes on");
      }
      if (rate_n > 1 && tracked) {
        const double span = static_cast<double>(last_host_ns - rate_t) * 1e-9;
        if (span > 0.5) {
          rate = static_cast<double>(rate_n - 1) / span;
          rate_t = last_host_ns;
          rate_n = 1;
        }
      }
      status.show(statusLine(acquisition, rate, last_markers, run) +
                  (stream ? stream->statusText() : ""));
    }
  }
  acquisition.stop();
  // whatever arrived before the stop is written too
  TrackerFrame f;
  while (tracked && acquisition.tryPop(&f)) {
    if (o.seconds > 0 && timeOf(f) > o.seconds) break;
    takeFrame(f);
  }
  // no neutral ever came: the frames held back are still rows (invalid, reason no_neutral)
  if (run.phase() == ExamPhase::CapturingNeutral) {
    observer.reset();
    for (const auto& nf : neutral_frames) {
      observer.observe(nf, &obs);
      const AngleFrame a = run.pipeline().process(obs[0], config.proximal ? &obs[1] : nullptr,
                                                  nf.device_frame, timeOf(nf));
      csv.writeRow(nf.device_frame, timeOf(nf), a);
      ++rows;
    }
  }
  status.end();
  // closed (and, replacing one, renamed into place) before it is hashed
  if (recorder) recorder->close();
  if (!csv.flush() || !csv_ok) {  // the exam below is still saved
    std::fprintf(stderr, "romscope measure: %s: write failed: %s\n", o.output.c_str(),
                 std::strerror(errno));
    csv_ok = false;
  }
  const AcquisitionCounters c = acquisition.counters();
  std::fprintf(
      stderr,
      "romscope measure: %ld frames written, %ld valid; %llu received, %llu dropped, %llu CRC "
      "errors, %llu timeouts, %llu reconnects\n",
      rows, valid, static_cast<unsigned long long>(c.frames),
      static_cast<unsigned long long>(c.dropped), static_cast<unsigned long long>(c.crc_errors),
      static_cast<unsigned long long>(c.timeouts), static_cast<unsigned long long>(c.reconnects));
  if (stream) std::fprintf(stderr, "romscope measure: %s\n", stream->summary().c_str());
  if (exit_code == kExitOk && !tracked) {
    std::fprintf(stderr, "romscope measure: no frame was received from %s\n",
                 device.description.c_str());
    return kExitData;
  }
  if (tracked && run.phase() == ExamPhase::CapturingNeutral)
    std::fprintf(stderr,
                 "romscope measure: no neutral pose: the joint was never held within %.1f° for "
                 "%.1f s with every carrier visible (its %zu frames written as invalid; "
                 "--stillness-deg allows more motion)\n",
                 o.stillness_deg, o.neutral_seconds, neutral_frames.size());
  const std::vector<Measurement> trial =
      run.trialRunning() ? run.stopTrial() : std::vector<Measurement>{};
  printSummary(run, angles.preset, trial);
  if (keeper) {
    if (trial.empty()) {
      std::fprintf(stderr, "romscope measure: nothing measured, no exam saved\n");
      return exit_code == kExitOk ? kExitData : exit_code;
    }
    std::optional<RecordingRef> recording;
    if (recorder)  // an absolute path: verify and replay find it from anywhere
      recording = RecordingRef{std::filesystem::absolute(record_path).lexically_normal().string(),
                               sha256File(record_path), recorded};
    const std::int64_t id = keeper->save(trial, run.trialTrace(), identity, o.device == "sim",
                                         started_at, utcNowIso8601(), recording, carriers_json);
    std::fprintf(stderr, "romscope measure: exam %lld saved for subject %s (%zu directions)\n",
                 static_cast<long long>(id), o.subject.c_str(), trial.size());
  }
  return csv_ok ? exit_code : kExitData;
}

}  // namespace

int runMeasure(const MeasureOptions& options) {
  try {
    return measure(options);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "romscope measure: %s\n", e.what());
    return kExitUsage;
  } catch (const StoreError& e) {
    std::fprintf(stderr, "romscope measure: %s\n", e.what());
    return kExitData;
  } catch (const CalibrationError& e) {
    std::fprintf(stderr, "romscope measure: %s\n", e.what());
    return kExitData;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "romscope measure: %s\n", e.what());
    return kExitData;
  }
}

}  // namespace romscope::app
