#pragma once
// What `measure --subject` keeps: checked before the device is touched (the store opens, the
// subject exists, --exam fits, --muscle and --directions name this joint's directions), saved in
// one transaction when the measurement ends, Ctrl-C included.
#include <memory>
#include <optional>
#include <string>

#include "app/commands.h"
#include "core/acquisition/acquisition.h"
#include "core/exam/exam_run.h"
#include "core/records/store.h"

namespace romscope::app {

// The trial a measure run performs: its side and mode, the directions it covers, muscle grades.
// Throws UsageError for a direction the joint does not have or a bad grade.
TrialSpec measureTrialSpec(const MeasureOptions& options, const JointPreset& preset);

// When a run's exam happened: a replayed recording's own start (its header's started_utc), else
// now (ISO 8601 UTC). A replay today of last week's recording is last week's exam.
std::string runStartedAt(const std::string& device);
// The recording's start when `device` is a romscope recording with one in its header, else empty.
std::string recordingStartedAt(const std::string& device);
// "2026-12-15T17:40:00Z" + 12.6 s → "2026-12-15T17:40:12Z"; `iso` unchanged when it does not parse.
std::string isoPlusSeconds(const std::string& iso, double seconds);

// The carriers a calibrated exam used (the calibration's, for the joint) with the zero its angles
// were read from ("anatomical" or "static"), as the exam's carriers JSON: the record keeps which
// zero was used without a schema change ({"carriers": [...], "zero": "static"}).
std::string calibratedCarriersJson(const PipelineConfig& config, const std::string& zero);

class ExamKeeper {
 public:
  // Throws UsageError / StoreError (exit 2 / 1) before anything is written.
  ExamKeeper(const MeasureOptions& options, const JointPreset& preset);
  // Where the raw frames go when --record is not given: next to the store, one file per run.
  std::string recordingPath() const { return recording_path_; }
  // Saves (a new exam, or this side added to --exam); returns the exam ID.
  std::int64_t save(std::vector<Measurement> trial, const TrialTrace& trace,
                    const SourceIdentity& device, bool emulator, const std::string& started_at,
                    const std::string& ended_at, const std::optional<RecordingRef>& recording,
                    const std::string& carriers_json);
  const std::string& storeDescription() const { return description_; }

 private:
  void refuseMixedCalibration(const ExamRecord& exam, Side side) const;

  const MeasureOptions& options_;
  JointPreset preset_;
  std::unique_ptr<Store> store_;
  std::optional<ExamRecord> existing_;
  CalibrationUsed calibration_;  // this run's (--calibration), empty without one
  std::string recording_path_;
  std::string description_;
};

}  // namespace romscope::app
