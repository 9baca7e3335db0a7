#include "app/measure_exam.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <pwd.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "app/angle_choice.h"
#include "app/session/device_source.h"
#include "core/exam/direction.h"
#include "core/io/carrier_json.h"
#include "core/io/json_text.h"
#include "core/io/recording.h"
#include "core/io/utc_time.h"

namespace romscope::app {
namespace {

std::string loginName() {
  if (const char* u = std::getenv("USER"); u && *u) return u;
  if (const passwd* p = getpwuid(getuid())) return p->pw_name;
  return "";
}

std::string directionList(const JointPreset& preset) {
  std::string names;
  for (const auto& d : jointDirections(preset)) names += (names.empty() ? "" : ", ") + d.slug;
  return names;
}

Direction directionOf(const JointPreset& preset, const std::string& text) {
  const auto d = findDirection(preset, text);
  if (!d)
    throw UsageError("the " + preset.name + " has no direction \"" + text +
                     "\" (directions: " + directionList(preset) + ")");
  return *d;
}

// Recordings of the default SQLite store sit beside it; otherwise in the data folder.
std::filesystem::path recordingFolder(const StoreLocation& location) {
  if (location.kind == StoreLocation::Kind::Sqlite)
    return std::filesystem::path(location.path_or_dsn).parent_path() / "recordings";
  const char* xdg = std::getenv("XDG_DATA_HOME");
  const char* home = std::getenv("HOME");
  const std::filesystem::path base =
      xdg && *xdg ? std::filesystem::path(xdg)
                  : std::filesystem::path(home ? home : ".") / ".local/share";
  return base / "romscope" / "recordings";
}

bool isRecordingFile(const std::string& path) {
  // only regular files: opening a serial device (or a pty) to peek would disturb it
  std::error_code ec;
  if (path == "sim" || !std::filesystem::is_regular_file(path, ec)) return false;
  std::ifstream in(path, std::ios::binary);
  char magic[8] = {};
  return in.read(magic, 8) && std::string(magic, 8) == "RSREC001";
}

}  // namespace

std::string recordingStartedAt(const std::string& device) {
  if (!isRecordingFile(device)) return "";
  return readRecordingHeader(device).started_utc;
}

std::string runStartedAt(const std::string& device) {
  const std::string recorded = recordingStartedAt(device);
  return recorded.empty() ? utcNowIso8601() : recorded;
}

std::string isoPlusSeconds(const std::string& iso, double seconds) {
  std::tm tm{};
  int consumed = 0;
  if (std::sscanf(iso.c_str(), "%4d-%2d-%2dT%2d:%2d:%2dZ%n", &tm.tm_year, &tm.tm_mon, &tm.tm_mday,
                  &tm.tm_hour, &tm.tm_min, &tm.tm_sec, &consumed) != 6 ||
      consumed != static_cast<int>(iso.size()) || !std::isfinite(seconds))
    return iso;
  tm.tm_year -= 1900;
  tm.tm_mon -= 1;
  const std::time_t t = timegm(&tm) + static_cast<std::time_t>(std::lround(seconds));
  std::tm out{};
  gmtime_r(&t, &out);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &out);
  return buf;
}

std::string calibratedCarriersJson(const PipelineConfig& config, const std::string& zero) {
  std::vector<CarrierDefinition> carriers;
  if (config.proximal) carriers.push_back(*config.proximal);
  carriers.push_back(config.distal);
  nlohmann::json j = nlohmann::json::parse(formatCarriersJson(carriers));
  j["zero"] = zero;
  return j.dump(2) + "\n";
}

TrialSpec measureTrialSpec(const MeasureOptions& o, const JointPreset& preset) {
  TrialSpec spec;
  spec.side = preset.side;
  spec.mode = o.passive ? ExamMode::Passive : ExamMode::Active;
  for (const auto& name : splitList(o.directions))
    spec.directions.push_back(directionOf(preset, name));
  for (const auto& item : splitList(o.muscle)) {
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw UsageError("--muscle wants DIRECTION=GRADE, e.g. flexion=M4 (got \"" + item + "\")");
    const Direction d = directionOf(preset, item.substr(0, eq));
    const auto grade = parseMuscleGrade(item.substr(eq + 1));
    if (!grade) throw UsageError("--muscle " + item + ": the grade is M0 to M5");
    spec.muscle[d.slug] = *grade;
  }
  return spec;
}

ExamKeeper::ExamKeeper(const MeasureOptions& o, const JointPreset& preset)
    : options_(o), preset_(preset) {
  measureTrialSpec(o, preset);  // usage errors first
  const StoreLocation location = resolveStoreLocation(o.db);
  store_ = Store::open(location, o.examiner.empty() ? loginName() : o.examiner);
  description_ = store_->description();
  if (!store_->subject(o.subject))
    throw StoreError("no subject \"" + o.subject + "\" in " + description_ +
                     " (add it with `romscope subject add " + o.subject + "`)");
  if (o.exam_id) {
    existing_ = store_->exam(*o.exam_id);
    if (!existing_)
      throw StoreError("no exam " + std::to_string(*o.exam_id) + " in " + description_);
    if (existing_->subject != o.subject)
      throw UsageError("exam " + std::to_string(*o.exam_id) + " is of subject \"" +
                       existing_->subject + "\", not \"" + o.subject + "\"");
    if (existing_->joint != preset.joint)
      throw UsageError("exam " + std::to_string(*o.exam_id) + " is of the " +
                       std::string(jointName(existing_->joint)) + ", not the " +
                       std::string(jointName(preset.joint)));
  }
  if (o.calibration_path)
    calibration_ = calibrationUsed(json_text::readFile(*o.calibration_path, "calibration"));
  if (existing_) refuseMixedCalibration(*existing_, preset.side);
  if (o.record.empty()) {
    const auto folder = recordingFolder(location);
    std::filesystem::create_directories(folder);
    std::string stamp = utcNowIso8601();
    for (char& c : stamp)
      if (c == ':') c = '-';
    recording_path_ = (folder / (o.subject + "-" + std::string(jointName(preset.joint)) + "-" +
                                 std::string(sideName(preset.side)) + "-" + stamp + ".rsrec"))
                          .string();
  } else {
    recording_path_ = o.record;
  }
}

// One side's trials are all measured with one calibration (or all without): a run with another
// CAL.json is refused before the device is touched.
void ExamKeeper::refuseMixedCalibration(const ExamRecord& exam, Side side) const {
  const bool measured = std::any_of(exam.measurements.begin(), exam.measurements.end(),
                                    [side](const Measurement& m) { return m.side == side; });
  if (!measured) return;
  const std::string why = calibrationMismatch(side, calibrationOf(exam, side), calibration_);
  if (!why.empty())
    throw UsageError("exam " + std::to_string(exam.id) + ": " + why +
                     "; measure this side with the same --calibration, or start a new exam");
}

std::int64_t ExamKeeper::save(std::vector<Measurement> trial, const TrialTrace& trace,
                              const SourceIdentity& device, bool emulator,
                              const std::string& started_at, const std::string& ended_at,
                              const std::optional<RecordingRef>& recording,
                              const std::string& carriers_json) {
  ExamRecord exam;
  if (existing_) {
    exam = *existing_;
    if (preset_.side != exam.side) exam.protocol = Protocol::Bilateral;
  } else {
    exam.subject = options_.subject;
    exam.started_at = started_at;
    exam.examiner = options_.examiner.empty() ? loginName() : options_.examiner;
    exam.joint = preset_.joint;
    exam.side = preset_.side;
    exam.protocol = *parseProtocol(options_.protocol);
    exam.device = {emulator ? "romscope emulator (" + device.model + ")" : device.model,
                   device.serial, device.firmware};
    exam.software_version = ROMSCOPE_VERSION_STRING;
    exam.carriers_json = carriers_json;
  }
  calibrationOf(exam, preset_.side) = calibration_;  // each side keeps its own
  // a replay ends where the recording's trial ended, not at the replay's wall-clock end
  double trial_s = 0;
  for (const Measurement& m : trial) trial_s = std::max(trial_s, m.duration_s);
  exam.ended_at =
      recordingStartedAt(options_.device).empty() ? ended_at : isoPlusSeconds(started_at, trial_s);
  appendTrial(&exam.measurements, &exam.traces, std::move(trial), trace);
  if (recording) exam.recordings.push_back(*recording);
  if (existing_) {
    store_->updateExam(exam);
    return exam.id;
  }
  return store_->saveExam(exam);
}

}  // namespace romscope::app
