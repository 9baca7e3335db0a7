#include "core/exam/plausibility.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/exam/direction.h"
#include "core/exam/trial_trace.h"
#include "core/io/carrier_json.h"

namespace romscope {
namespace {

bool undriven(const JointPreset& preset, int k) {
  const ClinicalAngle& a = preset.angles[static_cast<std::size_t>(k)];
  if (a.normal.positive_deg > 0 || a.normal.negative_deg > 0) return false;
  for (const Direction& d : jointDirections(preset))
    if (d.plane_angle == k) return false;
  return true;
}

double range(const AngleSweep& s) {
  return s.valid ? s.max_deg - s.min_deg : 0.0;
}

// A trace's extent of each angle (centidegrees to degrees).
std::array<AngleSweep, 3> traceSweeps(const TrialTrace& t, double sd_deg) {
  std::array<AngleSweep, 3> out;
  for (const TraceBucket& b : t.buckets)
    for (std::size_t k = 0; k < 3; ++k) {
      if (b.lo_cdeg[k] == TraceBucket::kNone) continue;
      const double lo = b.lo_cdeg[k] / 100.0, hi = b.hi_cdeg[k] / 100.0;
      AngleSweep& s = out[k];
      s.min_deg = s.valid ? std::min(s.min_deg, lo) : lo;
      s.max_deg = s.valid ? std::max(s.max_deg, hi) : hi;
      s.valid = true;
      s.sd_deg = sd_deg;
    }
  return out;
}

bool twoCarriers(const ExamRecord& exam) {
  try {
    return parseCarriersJson(exam.carriers_json, "the exam's carriers").size() >= 2;
  } catch (const std::exception&) {
    return true;  // none recorded: the two-carrier exam every front end makes by default
  }
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

}  // namespace

std::optional<MisalignmentFinding> checkAlignment(const JointPreset& preset,
                                                  const std::array<AngleSweep, 3>& sweeps) {
  int driven = -1;
  for (int k = 0; k < 3; ++k)
    if (!undriven(preset, k) && (driven < 0 || range(sweeps[static_cast<std::size_t>(k)]) >
                                                   range(sweeps[static_cast<std::size_t>(driven)])))
      driven = k;
  if (driven < 0) return std::nullopt;
  const double sweep = range(sweeps[static_cast<std::size_t>(driven)]);
  if (!(sweep > kDrivenSweepDeg)) return std::nullopt;
  std::optional<MisalignmentFinding> worst;
  for (int k = 0; k < 3; ++k) {
    const AngleSweep& s = sweeps[static_cast<std::size_t>(k)];
    if (!undriven(preset, k) || !s.valid) continue;
    const double limit = std::max(kUndrivenFloorDeg, kUndrivenSdFactor * s.sd_deg);
    const double r = range(s);
    if (!(r > limit) || (worst && r - limit <= worst->range_deg - worst->limit_deg)) continue;
    MisalignmentFinding f;
    f.angle = preset.angles[static_cast<std::size_t>(k)].name;
    f.driven = preset.angles[static_cast<std::size_t>(driven)].name;
    f.range_deg = r;
    f.limit_deg = limit;
    f.driven_deg = sweep;
    worst = f;
  }
  return worst;
}

std::vector<MisalignmentFinding> examAlignment(const ExamRecord& exam) {
  std::vector<MisalignmentFinding> out;
  const AngleMode mode = twoCarriers(exam) ? AngleMode::Isb : AngleMode::Paper;
  for (const TrialTrace& t : exam.traces) {
    if (!calibrationOf(exam, t.side).empty()) continue;
    double sd = 0;
    for (const Measurement& m : exam.measurements)
      if (traceCovers(t, m)) sd = std::max(sd, m.sd_deg);
    auto f = checkAlignment(jointPreset(exam.joint, t.side, mode), traceSweeps(t, sd));
    if (!f) continue;
    f->side = t.side;
    f->mode = t.mode;
    f->started_at = t.started_at;
    out.push_back(*f);
  }
  return out;
}

const MisalignmentFinding* findingOf(const std::vector<MisalignmentFinding>& findings,
                                     const Measurement& m) {
  for (const MisalignmentFinding& f : findings)
    if (f.side == m.side && f.mode == m.mode && f.started_at == m.started_at) return &f;
  return nullptr;
}

std::string misalignmentText(const MisalignmentFinding& f) {
  return f.angle + " swung " + number(f.range_deg) + "° (limit " + number(f.limit_deg) +
         "°) while " + f.driven + " swept " + number(f.driven_deg) +
         "°: the carriers are probably misaligned with the anatomy; an anatomical calibration "
         "removes it";
}

std::optional<MisalignmentFinding> checkRunAlignment(const ExamRun& run,
                                                     const JointPreset& preset) {
  // carrier-relative angles only: a calibration reads the anatomy's
  if (!run.pipeline().twoCarrier() || run.pipeline().config().anatomy) return std::nullopt;
  std::array<AngleSweep, 3> sweeps;
  for (std::size_t k = 0; k < 3; ++k) {
    const TrialExtent& t = run.trialExtents()[k];
    if (!t.extent.empty())
      sweeps[k] = {true, t.extent.min_deg, t.extent.max_deg,
                   std::max(t.sd_at_min_deg, t.sd_at_max_deg)};
  }
  return checkAlignment(preset, sweeps);
}

}  // namespace romscope
