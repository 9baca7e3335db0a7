#pragma once
// The exam as a record: what was measured on whom, when, with what — the one model that the
// store (core/records), the command line, the visualiser and the report share.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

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
  std::string model;     // "Polaris Vega", "romscope emulator", "recording"
  std::string serial;
  std::string firmware;
};

// One trial in one direction.
struct Measurement {
  Side side = Side::Right;
  std::string direction;  // slug of the preset's motion: "flexion", "internal_rotation"
  ExamMode mode = ExamMode::Active;
  int trial = 1;  // 1, 2, … within (side, direction, mode); all trials are kept
  double min_deg = 0, max_deg = 0;  // extent of the direction's clinical angle over the trial
  double rom_deg = 0;               // ROM in this direction (directionRom, CN-2016 C.7 note 2)
  bool confined = false;  // the motion never reached this direction's side of neutral
  double sd_deg = 0;      // predicted SD of rom_deg
  std::optional<int> muscle;  // M0–M5 of the muscles driving this direction
  double valid_fraction = 0;  // valid frames / frames of the trial
  long frames = 0;
  std::string started_at;  // ISO 8601 UTC
  double duration_s = 0;
};

struct RecordingRef {
  std::string path;
  std::string sha256;
  long frames = 0;
};

// "unilateral": one side. "bilateral": the injured side (ExamRecord::side) and the other one.
enum class Protocol { Unilateral, Bilateral };
std::string_view protocolName(Protocol protocol);
std::optional<Protocol> parseProtocol(std::string_view text);

struct ExamRecord {
  std::int64_t id = 0;  // assigned by the store
  std::string subject;  // the subject's pseudonymous ID
  std::string started_at, ended_at;  // ISO 8601 UTC
  std::string examiner;
  Joint joint = Joint::Elbow;
  Side side = Side::Right;  // the side examined, or the injured side of a bilateral exam
  Protocol protocol = Protocol::Unilateral;
  DeviceIdentity device;
  std::string software_version;
  std::string calibration_json;    // the CAL.json used, verbatim; empty: carrier-relative angles
  std::string calibration_sha256;  // of calibration_json's file
  std::string carriers_json;       // the carrier definitions / marker set used
  std::string notes;
  std::vector<Measurement> measurements;
  std::vector<RecordingRef> recordings;
};

}  // namespace romscope
