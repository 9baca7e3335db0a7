// romscope measure: live joint angles from a tracker (or the emulator, or a recording):
// connect, track, label the strays to the carriers, take the neutral pose from the first still
// window (core/exam's one stillness rule), write one CSV row per tracker frame, show a live
// status line, stop cleanly on Ctrl-C or at the end, flushing everything; with --subject the
// trial's ROM per direction is kept in the store. With --calibration (CAL.json) the
// carriers and segments come from the calibration for --joint/--side and the angles are those
// between the anatomical frames: zero = the anatomical zero (no neutral capture, rows from the
// first frame) or, with --zero static, the calibration's static pose.
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <unistd.h>

#include "app/angle_choice.h"
#include "app/calibrated_setup.h"
#include "app/commands.h"
#include "app/measure_exam.h"
#include "app/measure_live.h"
#include "app/measure_stream.h"
#include "app/session/device_source.h"
#include "core/acquisition/recording_source.h"
#include "core/calibration/calibration_error.h"
#include "core/exam/exam_run.h"
#include "core/exam/plausibility.h"
#include "core/io/angle_text.h"
#include "core/io/carrier_json.h"
#include "core/io/input_error.h"
#include "core/io/output_file.h"
#include "core/io/recording.h"
#include "core/io/sha256.h"
#include "core/io/utc_time.h"
#include "core/measure/angle_csv.h"
#include "core/measure/frame_observer.h"
#include "core/measure/pipeline.h"
#include "core/ndi/rom_file.h"
#include "core/tracking/marker_noise.h"

namespace romscope::app {
namespace {

const CarrierDefinition& findCarrier(const std::vector<CarrierDefinition>& defs,
                                     const std::string& name, const std::string& source) {
  for (const auto& d : defs)
    if (d.name == name) return d;
  std::string names;
  for (const auto& d : defs) names += (names.empty() ? "" : ", ") + d.name;
  throw InputError(source, "no carrier named \"" + name + "\" (carriers: " + names + ")");
}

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
  config.marker_sigma_mm = MarkerNoiseSpec{o.noise_mm}.perAxisSdMm();  // --noise: 3D RMS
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

void printSummary(const ExamRun& run, const std::optional<JointPreset>& preset,
                  const std::vector<Measurement>& measurements) {
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& e = run.trialExtents()[k].extent;
    const std::string name = preset ? preset->angles[k].name : "angle" + std::to_string(k + 1);
    if (!e.empty())
      std::fprintf(stderr, "  %-28s min %s° (frame %ld)   max %s° (frame %ld)\n", name.c_str(),
                   numberText(e.min_deg, 2, 8).c_str(), e.min_frame,
                   numberText(e.max_deg, 2, 8).c_str(), e.max_frame);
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

void checkMeasureOptions(const MeasureOptions& o, const AngleChoice& angles) {
  if (o.neutral_seconds <= 0) throw UsageError("--neutral-seconds must be positive");
  if (o.seconds < 0) throw UsageError("--seconds must be ≥ 0");
  if (o.proximal && *o.proximal == o.distal)
    throw UsageError("--proximal and --distal name the same carrier");
  if (o.max_residual_mm && !(*o.max_residual_mm > 0))
    throw UsageError("--max-residual-mm must be positive");
  if (!o.subject.empty() && !angles.preset)
    throw UsageError("--subject needs --joint and --side (the exam is of one joint)");
  if (!o.directions.empty() && !angles.preset) throw UsageError("--directions needs --joint");
}

// The angle CSV. A file is written beside its target and renamed into place when measure ends
// (AtomicOutputFile, as analyze's): a killed measure leaves an older CSV as it was, and its rows
// so far in the temporary ".NAME.tmpXXXXXX" (flushed twice a second). "-" is standard output,
// "" nothing kept (the live view only); a FIFO or a device is written in place, as it streams.
class CsvOutput {
 public:
  explicit CsvOutput(const std::string& output) {
    std::error_code ec;
    const auto type = std::filesystem::status(output, ec).type();
    if (output == "-") {
      stream_ = stdout;
    } else if (!output.empty() && (type == std::filesystem::file_type::not_found ||
                                   type == std::filesystem::file_type::regular)) {
      file_.emplace(output);
      // the loop writes through a FILE of its own on the same open file: commit() closes the
      // temporary's, and the loop's writer still flushes (nothing) when it is destroyed later
      const int fd = ::dup(::fileno(file_->stream()));
      direct_ = fd >= 0 ? ::fdopen(fd, "wb") : nullptr;
      if (!direct_) {
        const int err = errno;
        if (fd >= 0) ::close(fd);
        throw InputError(output, std::string("cannot open for writing: ") + std::strerror(err));
      }
      stream_ = direct_;
    } else {
      direct_ = std::fopen(output.empty() ? "/dev/null" : output.c_str(), "wb");
      if (!direct_)
        throw InputError(output, std::string("cannot open for writing: ") + std::strerror(errno));
      stream_ = direct_;
    }
  }
  ~CsvOutput() {
    if (direct_) std::fclose(direct_);
  }
  CsvOutput(const CsvOutput&) = delete;
  CsvOutput& operator=(const CsvOutput&) = delete;

  std::FILE* stream() const { return stream_; }
  // The whole CSV renamed onto its target; false (and said why) when that failed: the exam is
  // still saved, the exit is 1.
  bool commit() {
    if (!file_) return true;
    if (std::fflush(direct_) != 0) {
      std::fprintf(stderr, "romscope measure: %s: write failed: %s\n", file_->target().c_str(),
                   std::strerror(errno));
      return false;
    }
    try {
      file_->commit();
      return true;
    } catch (const Error& e) {
      std::fprintf(stderr, "romscope measure: %s\n", e.what());
      return false;
    }
  }

 private:
  std::optional<AtomicOutputFile> file_;  // a regular file, renamed into place by commit()
  std::FILE* direct_ = nullptr;  // what the loop writes: file_'s, a FIFO, a device or /dev/null
  std::FILE* stream_ = nullptr;
};

// Everything measure holds before the device is touched: checked options, the pipeline, the
// stream, the tools, the store.
struct MeasureSetup {
  AngleChoice angles;
  std::optional<CalibratedCarriers> calibrated;
  std::string carriers_json;
  PipelineConfig config;
  std::unique_ptr<MeasureStream> stream;  // --igtl
  std::vector<std::string> tools;
  std::optional<ExamKeeper> keeper;
  TrialSpec trial;
  std::string record_path;
  std::unique_ptr<CsvOutput> csv;
};

void setUp(const MeasureOptions& o, MeasureSetup* s) {
  s->angles = chooseAngles(o.sequence, o.joint, o.side, o.mode);
  checkMeasureOptions(o, s->angles);
  s->config = measureConfig(o, s->angles, &s->calibrated, &s->carriers_json);
  s->stream = openMeasureStream(o, s->config);
  s->tools = splitList(o.tools);
  // the store, the subject and the trial are checked before the device is touched
  if (!o.subject.empty()) s->keeper.emplace(o, *s->angles.preset);
  if (s->angles.preset) s->trial = measureTrialSpec(o, *s->angles.preset);
  s->record_path = s->keeper ? s->keeper->recordingPath() : o.record;
  s->csv = std::make_unique<CsvOutput>(o.output);
}

// observations in the order distal, proximal; --tools binds tools to them in that order
LiveSessionOptions sessionOptions(const MeasureOptions& o, const MeasureSetup& s) {
  LiveSessionOptions options;
  options.seconds = o.seconds;
  options.record_path = s.record_path;
  options.overwrite = o.overwrite;
  options.observed = {s.config.distal};
  if (s.config.proximal) options.observed.push_back(*s.config.proximal);
  options.tool_of = bindTools(s.tools, options.observed);
  options.exam = s.config;
  options.stillness = StillnessRule{o.neutral_seconds, o.stillness_deg};
  return options;
}

void announce(const MeasureOptions& o, const MeasureSetup& s, const LiveSession& session,
              LiveStatus& status) {
  status.message("connecting to " + session.description());
  if (s.stream) status.message("OpenIGTLink server on " + s.stream->address());
  if (s.calibrated) status.message(s.calibrated->description);
  if (s.keeper)
    status.message("the exam will be kept for subject " + o.subject + " in " +
                   s.keeper->storeDescription());
}

// The trial's measurements kept in the store (--subject); the exit code.
int keepExam(const MeasureOptions& o, MeasureSetup& s, const LiveSession& session,
             const std::string& started_at, const std::vector<Measurement>& trial, int code) {
  if (trial.empty()) {
    std::fprintf(stderr, "romscope measure: nothing measured, no exam saved\n");
    return code == kExitOk ? kExitData : code;
  }
  std::optional<RecordingRef> recording;
  if (session.recording())  // an absolute path: verify and replay find it from anywhere
    recording =
        RecordingRef{std::filesystem::absolute(s.record_path).lexically_normal().string(),
                     sha256File(s.record_path), static_cast<long>(session.recordedFrames())};
  const std::int64_t id =
      s.keeper->save(trial, session.exam()->trialTrace(), session.identity(), o.device == "sim",
                     started_at, utcNowIso8601(), recording, s.carriers_json);
  std::fprintf(stderr, "romscope measure: exam %lld saved for subject %s (%zu directions)\n",
               static_cast<long long>(id), o.subject.c_str(), trial.size());
  return code;
}

// After the session: the summary, the exam saved; the exit code.
int finishMeasure(const MeasureOptions& o, MeasureSetup& s, LiveSession& session, MeasureLoop& loop,
                  StopReason reason) {
  // the CSV is whole before the exam is saved: a store that fails cannot take the rows with it
  const bool csv_ok = loop.finish() && s.csv->commit();
  const int code = reason == StopReason::NoDevice ? kExitData : kExitOk;
  if (code == kExitOk && !session.tracked()) {
    std::fprintf(stderr, "romscope measure: no frame was received from %s\n",
                 session.description().c_str());
    return kExitData;
  }
  ExamRun& run = *session.exam();
  if (session.tracked() && run.phase() == ExamPhase::CapturingNeutral)
    std::fprintf(stderr,
                 "romscope measure: no neutral pose: the joint was never held within %.1f° for "
                 "%.1f s with every carrier visible (its %zu frames written as invalid; "
                 "--stillness-deg allows more motion)\n",
                 o.stillness_deg, o.neutral_seconds, loop.neutralFramesHeld());
  const std::vector<Measurement> trial =
      run.trialRunning() ? run.stopTrial() : std::vector<Measurement>{};
  printSummary(run, s.angles.preset, trial);
  const int saved = s.keeper ? keepExam(o, s, session, loop.startedAt(), trial, code) : code;
  return csv_ok ? saved : kExitData;
}

int measure(const MeasureOptions& o) {
  MeasureSetup s;
  setUp(o, &s);
  LiveSessionOptions options = sessionOptions(o, s);
  LiveSession session(openDevice(measureDevice(o, s.config, s.angles.preset, s.tools)),
                      std::move(options));
  const bool static_zero = s.calibrated && s.calibrated->static_neutral;
  if (static_zero)  // the neutral is the calibration's static pose
    session.exam()->setNeutral(s.calibrated->static_neutral->first,
                               &s.calibrated->static_neutral->second);
  MeasureLoopSetup loop_setup;
  loop_setup.options = &o;
  loop_setup.out = s.csv->stream();
  loop_setup.stream = s.stream.get();
  loop_setup.trial = s.trial;
  loop_setup.zero_text =
      static_zero ? "zero = the calibration's static pose" : "zero = the anatomical zero";
  if (s.calibrated && s.config.gate && s.config.proximal)
    loop_setup.calibration_fit.emplace(
        s.config.gate->max_residual_mm,
        static_cast<int>(s.config.proximal->markers_mm.size() + s.config.distal.markers_mm.size()));
  MeasureLoop loop(session, std::move(loop_setup));
  announce(o, s, session, loop.status());
  const StopReason reason = session.run(loop.hooks());
  return finishMeasure(o, s, session, loop, reason);
}

}  // namespace

// Errors end the command in the one guard main() runs every command through (runGuarded:
// a usage error 2, any other failure 1); the command itself does not catch them.
int runMeasure(const MeasureOptions& options) {
  return measure(options);
}

}  // namespace romscope::app
