#pragma once
// Angle output as CSV (docs/architecture.md §5.6): the first six columns are exactly
// frame,time_s,angle1_deg,angle2_deg,angle3_deg,valid; with a joint preset the clinical angles
// follow under their names, then diagnostics. Invalid frames leave the angle cells empty.
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "core/measure/pipeline.h"

namespace romscope {

// One row as writeRow writes it, appended to out (so that rows can be formatted on any thread).
void appendAngleCsvRow(std::string& out, const JointPreset* preset, bool two_carrier, long frame,
                       double time_s, const AngleFrame& angles);

class AngleCsvWriter {
 public:
  // out stays owned by the caller; preset may be null (sequence mode).
  AngleCsvWriter(std::FILE* out, const JointPreset* preset, bool two_carrier);
  ~AngleCsvWriter();
  AngleCsvWriter(const AngleCsvWriter&) = delete;
  AngleCsvWriter& operator=(const AngleCsvWriter&) = delete;

  std::vector<std::string> columns() const;
  void writeHeader();
  void writeRow(long frame, double time_s, const AngleFrame& angles);
  // Rows formatted by appendAngleCsvRow (the batch path), written after those buffered.
  void writeRows(std::string_view rows);
  bool flush();  // false on a write error (disk full, closed pipe)

 private:
  std::FILE* out_;
  const JointPreset* preset_;
  bool two_carrier_;
  std::string buffer_;
  bool failed_ = false;
};

}  // namespace romscope
