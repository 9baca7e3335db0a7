#include "core/exam/exam_record.h"

#include <cctype>

#include "core/io/sha256.h"

namespace romscope {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

std::string_view examModeName(ExamMode mode) {
  return mode == ExamMode::Active ? "active" : "passive";
}

std::optional<ExamMode> parseExamMode(std::string_view text) {
  const std::string t = lower(text);
  if (t == "active") return ExamMode::Active;
  if (t == "passive") return ExamMode::Passive;
  return std::nullopt;
}

std::optional<int> parseMuscleGrade(std::string_view text) {
  std::string t = lower(text);
  if (t.size() == 2 && t[0] == 'm') t.erase(0, 1);
  if (t.size() != 1 || t[0] < '0' || t[0] > '5') return std::nullopt;
  return t[0] - '0';
}

std::string muscleGradeName(int grade) {
  return "M" + std::to_string(grade);
}

std::string_view protocolName(Protocol protocol) {
  return protocol == Protocol::Unilateral ? "unilateral" : "bilateral";
}

std::optional<Protocol> parseProtocol(std::string_view text) {
  const std::string t = lower(text);
  if (t == "unilateral") return Protocol::Unilateral;
  if (t == "bilateral") return Protocol::Bilateral;
  return std::nullopt;
}

CalibrationUsed calibrationUsed(std::string json) {
  CalibrationUsed c;
  if (json.empty()) return c;
  c.sha256 = sha256Hex(json);
  c.json = std::move(json);
  return c;
}

std::string describeCalibration(const CalibrationUsed& c) {
  return c.empty() ? "no calibration (carrier-relative angles)"
                   : "calibration " + c.sha256.substr(0, 16) + "…";
}

std::string calibrationMismatch(Side side, const CalibrationUsed& before,
                                const CalibrationUsed& now) {
  if (before.sha256 == now.sha256 && before.empty() == now.empty()) return "";
  return "the " + std::string(sideName(side)) + " side's trials so far were measured with " +
         describeCalibration(before) + ", this one with " + describeCalibration(now);
}

const CalibrationUsed& calibrationOf(const ExamRecord& exam, Side side) {
  return side == exam.side ? exam.calibration : exam.other_side_calibration;
}

CalibrationUsed& calibrationOf(ExamRecord& exam, Side side) {
  return side == exam.side ? exam.calibration : exam.other_side_calibration;
}

}  // namespace romscope
