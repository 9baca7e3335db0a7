#include "core/exam/exam_record.h"

#include <cctype>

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

}  // namespace romscope
