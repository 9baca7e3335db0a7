#pragma once
// Plausibility of an uncalibrated exam (docs/readings.md): carriers strapped on off the anatomy
// turn part of the driven motion into the angles nobody drives (the elbow's carrying angle swings
// with flexion). When, over one trial, the driven angle sweeps more than kDrivenSweepDeg and an
// undriven angle's range exceeds max(kUndrivenFloorDeg, kUndrivenSdFactor × its predicted SD),
// the carriers are probably misaligned with the anatomy, and the trial's readings are uncertain;
// an anatomical calibration removes it.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/exam/exam_record.h"
#include "core/exam/exam_run.h"
#include "core/joints/catalogue.h"

namespace romscope {

inline constexpr double kDrivenSweepDeg = 30;
inline constexpr double kUndrivenFloorDeg = 10;
inline constexpr double kUndrivenSdFactor = 5;

// One clinical angle over a trial; valid = false: no frame of it.
struct AngleSweep {
  bool valid = false;
  double min_deg = 0, max_deg = 0;
  double sd_deg = 0;  // its predicted SD (the larger at its extremes)
};

struct MisalignmentFinding {
  Side side = Side::Right;
  ExamMode mode = ExamMode::Active;
  std::string started_at;  // of the trial
  std::string angle;       // the undriven angle, "carrying angle"
  std::string driven;      // the driven angle, "flexion/extension"
  double range_deg = 0;    // the undriven angle's range over the trial
  double limit_deg = 0;    // max(kUndrivenFloorDeg, kUndrivenSdFactor × SD)
  double driven_deg = 0;   // the driven angle's range over the trial
};

// The undriven angles of a preset: those without a clinical norm that no direction is read in
// (the ISB shoulder's plane of elevation is one). The driven one: the widest of the others.
std::optional<MisalignmentFinding> checkAlignment(const JointPreset& preset,
                                                  const std::array<AngleSweep, 3>& sweeps);

// The running (or last) trial of a live exam, read the same way by `measure` and the visualiser;
// nullopt for a calibrated or single-carrier run, or one that looks aligned.
std::optional<MisalignmentFinding> checkRunAlignment(const ExamRun& run, const JointPreset& preset);

// Every trial of the sides of `exam` measured without a calibration, from its trace (all three
// angles' extents); the SD is the largest predicted SD of the trial's measurements. The preset is
// the two-carrier (ISB) one when the exam's carriers name two or more, else the single carrier's.
std::vector<MisalignmentFinding> examAlignment(const ExamRecord& exam);
// The finding of the trial a measurement comes from, if any.
const MisalignmentFinding* findingOf(const std::vector<MisalignmentFinding>& findings,
                                     const Measurement& m);

// "carrying angle swung 16.0° (limit 10.0°) while flexion/extension swept 120.0°: the carriers
// are probably misaligned with the anatomy; an anatomical calibration removes it"
std::string misalignmentText(const MisalignmentFinding& f);

}  // namespace romscope
