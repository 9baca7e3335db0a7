#include "core/grading/exam_grading.h"

#include <cmath>
#include <string>

#include "core/exam/direction.h"
#include "core/exam/plausibility.h"

namespace romscope {
namespace {

struct Best {
  const Measurement* trial = nullptr;
  double reading = 0;
  std::optional<int> muscle;  // the best trial's, else any passive trial's in the direction
};

// The passive trials of one side, best per direction; nullopt when the side has none.
std::optional<SideReadings> sideReadings(const ExamRecord& exam, Standard standard, Side side,
                                         std::vector<std::string>* missing) {
  const std::vector<MisalignmentFinding> findings = examAlignment(exam);
  bool any = false;
  SideReadings out;
  for (const std::string& direction :
       standard == Standard::Cn2016 ? gradedDirections(exam.joint) : aaosDirections(exam.joint)) {
    Best best;
    for (const Measurement& m : exam.measurements) {
      if (m.side != side || m.mode != ExamMode::Passive || m.direction != direction) continue;
      const double reading = measurementReading(exam.joint, m).deg;
      if (!best.trial || reading > best.reading)
        best = {&m, reading, m.muscle ? m.muscle : best.muscle};
      if (!best.muscle) best.muscle = m.muscle;
    }
    if (!best.trial) {
      missing->push_back(direction);
      continue;
    }
    any = true;
    out.rom_deg[direction] = best.reading;
    if (best.muscle) out.muscle[direction] = *best.muscle;
    if (best.trial->sd_deg > 0) out.sd_deg[direction] = best.trial->sd_deg;
    if (const MisalignmentFinding* f = findingOf(findings, *best.trial))
      out.uncertain_reading[direction] = std::string(sideName(side)) + " " +
                                         examModeName(f->mode).data() + " trial of " +
                                         f->started_at + ": " + misalignmentText(*f);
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

GradeRequest gradeRequestFromExam(const ExamRecord& exam, Standard standard) {
  if (standard == Standard::Cn2016 && gradedDirections(exam.joint).empty())
    throw GradeError("exam " + std::to_string(exam.id) + " is of the " +
                     std::string(jointName(exam.joint)) +
                     ", which grade does not cover (shoulder, elbow, wrist, hip, knee, ankle)");
  GradeRequest r;
  r.standard = standard;
  r.joint = exam.joint;
  r.exam_id = exam.id;
  r.injured_side = exam.side;
  std::vector<std::string> missing;
  const auto injured = sideReadings(exam, standard, exam.side, &missing);
  const std::string hint = " (romscope measure --exam " + std::to_string(exam.id) + " --passive)";
  if (!injured || (standard == Standard::Cn2016 && !missing.empty()))
    throw GradeError("exam " + std::to_string(exam.id) + ": the " + sideJoint(exam, exam.side) +
                     " has no passive trial of " + joined(missing) + hint);
  r.injured = *injured;
  if (exam.protocol != Protocol::Bilateral) return r;
  const Side other = otherSide(exam.side);
  missing.clear();
  const auto contralateral = sideReadings(exam, standard, other, &missing);
  if (!contralateral) return r;
  if (standard == Standard::Cn2016 && !missing.empty())
    throw GradeError("exam " + std::to_string(exam.id) + ": the contralateral " +
                     sideJoint(exam, other) + " has no passive trial of " + joined(missing) + hint);
  r.contralateral = *contralateral;
  r.contralateral_side = other;
  return r;
}

}  // namespace romscope
