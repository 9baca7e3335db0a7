#include "core/grading/exam_grading.h"

#include <cmath>
#include <string>

namespace romscope {
namespace {

struct Best {
  const Measurement* trial = nullptr;
  double reading = 0;
  std::optional<int> muscle;  // the best trial's, else any passive trial's in the direction
};

// The passive trials of one side, best per direction; nullopt when the side has none.
std::optional<SideReadings> sideReadings(const ExamRecord& exam, Side side,
                                         std::vector<std::string>* missing) {
  bool any = false;
  SideReadings out;
  for (const std::string& direction : gradedDirections(exam.joint)) {
    Best best;
    for (const Measurement& m : exam.measurements) {
      if (m.side != side || m.mode != ExamMode::Passive || m.direction != direction) continue;
      const double reading = measurementReading(m);
      if (!best.trial || reading > best.reading)
        best = {&m, reading, m.muscle ? m.muscle : best.muscle};
      if (!best.muscle) best.muscle = m.muscle;
    }
    if (!best.trial) {
      missing->push_back(direction);
      continue;
    }
    any = true;
    const bool elbow_extension = exam.joint == Joint::Elbow && direction == "extension";
    out.rom_deg[direction] = elbow_extension ? -best.reading : best.reading;
    if (best.muscle) out.muscle[direction] = *best.muscle;
    if (best.trial->sd_deg > 0) out.sd_deg[direction] = best.trial->sd_deg;
  }
  if (!any) return std::nullopt;
  return out;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::string sideJoint(const ExamRecord& exam, Side side) {
  return std::string(sideName(side)) + " " + std::string(jointName(exam.joint));
}

}  // namespace

double measurementReading(const Measurement& m) {
  const double near = std::min(std::abs(m.min_deg), std::abs(m.max_deg));
  if (m.confined) return -near;
  // a trial that stayed on this direction's side of neutral started that far from it
  const bool one_side = m.min_deg * m.max_deg >= 0;
  return m.rom_deg + (one_side ? near : 0.0);
}

GradeRequest gradeRequestFromExam(const ExamRecord& exam, Standard standard) {
  if (gradedDirections(exam.joint).empty())
    throw GradeError("exam " + std::to_string(exam.id) + " is of the " +
                     std::string(jointName(exam.joint)) +
                     ", which grade does not cover (shoulder, elbow, wrist, hip, knee, ankle)");
  GradeRequest r;
  r.standard = standard;
  r.joint = exam.joint;
  r.exam_id = exam.id;
  r.injured_side = exam.side;
  std::vector<std::string> missing;
  const auto injured = sideReadings(exam, exam.side, &missing);
  const std::string hint = " (romscope measure --exam " + std::to_string(exam.id) + " --passive)";
  if (!injured || (standard == Standard::Cn2016 && !missing.empty()))
    throw GradeError("exam " + std::to_string(exam.id) + ": the " + sideJoint(exam, exam.side) +
                     " has no passive trial of " + joined(missing) + hint);
  r.injured = *injured;
  if (exam.protocol != Protocol::Bilateral) return r;
  const Side other = otherSide(exam.side);
  missing.clear();
  const auto contralateral = sideReadings(exam, other, &missing);
  if (!contralateral) return r;
  if (standard == Standard::Cn2016 && !missing.empty())
    throw GradeError("exam " + std::to_string(exam.id) + ": the contralateral " +
                     sideJoint(exam, other) + " has no passive trial of " + joined(missing) + hint);
  r.contralateral = *contralateral;
  r.contralateral_side = other;
  return r;
}

}  // namespace romscope
