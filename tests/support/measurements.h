#pragma once
// passiveTrial(...): one passive trial of an exam as the exam keeps it (core/exam Measurement):
// its side, direction and extents, with the figures an exam of 10 s at 60 Hz leaves (SD 0.3°,
// 98 % of its 600 frames valid, started 2026-12-15 10:00 UTC). The grading, report and live
// grading tests build their exams from it; a test that needs another figure sets it after.
#include <string>

#include "core/exam/exam_record.h"

namespace romscope::test {

inline Measurement passiveTrial(Side side, const std::string& direction, double min_deg,
                                double max_deg, double rom_deg) {
  Measurement m;
  m.side = side;
  m.direction = direction;
  m.mode = ExamMode::Passive;
  m.min_deg = min_deg;
  m.max_deg = max_deg;
  m.rom_deg = rom_deg;
  m.sd_deg = 0.3;
  m.valid_fraction = 0.98;
  m.frames = 600;
  m.started_at = "2026-12-15T10:00:00Z";
  m.duration_s = 10;
  return m;
}

}  // namespace romscope::test
