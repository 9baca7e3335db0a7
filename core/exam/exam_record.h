#pragma once
// The exam as a record: what was measured on whom, when, with what — the one model that the
// store (core/records), the command line, the visualiser and the report share.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <climits>

#include "core/joints/catalogue.h"

namespace romscope {

// Active: the subject moves (voluntary). Passive: the examiner moves the relaxed limb (CN-2016
// C.7 note 4 grades passive ROM).
enum class ExamMode { Active, Passive };
std::string_view examModeName(ExamMode mode);  // "active", "passive"
std::optional<ExamMode> parseExamMode(std::string_view text);

// Muscle strength on the MRC scale, M0–M5 (CN-2016 B.7); "M4" or "4".
std::optional<int> parseMuscleGrade(std::string_view text);
std::string muscleGradeName(int grade);  // "M4"

struct DeviceIdentity {
  std::string model;  // "Polaris Vega", "romscope emulator", "recording"
  std::string serial;
  std::string firmware;
};

// One trial in one direction.
struct Measurement {
  Side side = Side::Right;
  std::string direction;  // slug of the preset's motion: "flexion", "internal_rotation"
  ExamMode mode = ExamMode::Active;
  int trial = 1;                    // 1, 2, … within (side, direction, mode); all trials are kept
  double min_deg = 0, max_deg = 0;  // extent of the direction's clinical angle over the trial
  double rom_deg = 0;         // the reading in this direction (directionReading, docs/readings.md)
  bool confined = false;      // CN-2016 C.7 note (2) applies to it (directionReading)
  double sd_deg = 0;          // predicted SD of rom_deg
  std::optional<int> muscle;  // M0–M5 of the muscles driving this direction
  double valid_fraction = 0;  // valid frames / frames of the trial
  long frames = 0;
  std::string started_at;  // ISO 8601 UTC
  double duration_s = 0;
};

// The angle–time trace of one trial, kept with the exam so that a report can plot every trial
// and a reader can see how each ROM was reached. The three clinical angles are kept as min/max
// buckets: each bucket holds the least and the greatest value of each angle over its time span,
// so a plot of the buckets reaches exactly the extremes the measurements were read from, however
// coarse the buckets. Values are whole centidegrees and milliseconds, so a trace stored and read
// back is bit-identical to the one measured (the audit digest depends on it).
struct TraceBucket {
  static constexpr std::int32_t kNone = INT32_MIN;  // no valid frame of this angle in the bucket
  std::int32_t t_ms = 0;                            // start of the bucket, from the trial's start
  std::array<std::int32_t, 3> lo_cdeg{kNone, kNone, kNone};
  std::array<std::int32_t, 3> hi_cdeg{kNone, kNone, kNone};
  bool operator==(const TraceBucket&) const = default;
};
static_assert(sizeof(TraceBucket) == 28);

struct TrialTrace {
  Side side = Side::Right;
  ExamMode mode = ExamMode::Active;
  std::string started_at;  // the trial's, as its measurements carry it
  std::int32_t bucket_ms = 50;
  std::vector<TraceBucket> buckets;  // in time order, t_ms a multiple of bucket_ms
  bool operator==(const TrialTrace&) const = default;
};

struct RecordingRef {
  std::string path;
  std::string sha256;
  long frames = 0;
};

// The anatomical calibration a side's trials were measured with: the CAL.json verbatim and its
// SHA-256. Empty: carrier-relative angles (no calibration).
struct CalibrationUsed {
  std::string json;
  std::string sha256;
  bool empty() const { return json.empty(); }
  bool operator==(const CalibrationUsed&) const = default;
};
CalibrationUsed calibrationUsed(std::string json);  // with its SHA-256
// "calibration 1a2b3c4d5e6f7a8b…" or "no calibration (carrier-relative angles)".
std::string describeCalibration(const CalibrationUsed& c);
// Why a trial of `side` measured with `now` cannot join the side's trials measured with
// `before`: one side's ROM would mix two frames. Empty: the same calibration (or none twice).
std::string calibrationMismatch(Side side, const CalibrationUsed& before,
                                const CalibrationUsed& now);

// "unilateral": one side. "bilateral": the injured side (ExamRecord::side) and the other one.
enum class Protocol { Unilateral, Bilateral };
std::string_view protocolName(Protocol protocol);
std::optional<Protocol> parseProtocol(std::string_view text);

struct ExamRecord {
  std::int64_t id = 0;               // assigned by the store
  std::string subject;               // the subject's pseudonymous ID
  std::string started_at, ended_at;  // ISO 8601 UTC
  std::string examiner;
  Joint joint = Joint::Elbow;
  Side side = Side::Right;  // the side examined, or the injured side of a bilateral exam
  Protocol protocol = Protocol::Unilateral;
  DeviceIdentity device;
  std::string software_version;
  CalibrationUsed calibration;  // of `side`'s trials
  // of the other side's trials in a bilateral exam (a CAL.json may hold one side's segments, so
  // each side keeps its own); empty in exams saved before schema version 4
  CalibrationUsed other_side_calibration;
  std::string carriers_json;  // the carrier definitions / marker set used
  std::string notes;
  std::vector<Measurement> measurements;
  std::vector<RecordingRef> recordings;
  std::vector<TrialTrace> traces;  // one per trial, in the order the trials ran
};

// The calibration of one side's trials: `calibration` or `other_side_calibration`.
const CalibrationUsed& calibrationOf(const ExamRecord& exam, Side side);
CalibrationUsed& calibrationOf(ExamRecord& exam, Side side);

}  // namespace romscope
