#include "core/measure/angle_csv.h"

#include <charconv>
#include <cmath>

#include "core/io/fixed_text.h"

namespace romscope {

AngleCsvWriter::AngleCsvWriter(std::FILE* out, const JointPreset* preset, bool two_carrier)
    : out_(out), preset_(preset), two_carrier_(two_carrier) {
  buffer_.reserve(1 << 20);
}

AngleCsvWriter::~AngleCsvWriter() {
  flush();
}

std::vector<std::string> AngleCsvWriter::columns() const {
  std::vector<std::string> c = {"frame",      "time_s",     "angle1_deg",
                                "angle2_deg", "angle3_deg", "valid"};
  if (preset_)
    for (const auto& a : preset_->angles) c.push_back(a.column);
  for (const char* s : {"gimbal_lock", "gimbal_margin_deg", "sd1_deg", "sd2_deg", "sd3_deg"})
    c.push_back(s);
  if (preset_)
    for (const auto& a : preset_->angles)
      c.push_back(a.column.substr(0, a.column.size() - 4) + "_sd_deg");
  c.push_back("residual_distal_mm");
  c.push_back("visible_distal");
  if (two_carrier_) {
    c.push_back("residual_proximal_mm");
    c.push_back("visible_proximal");
  }
  c.push_back("invalid_reason");
  return c;
}

void AngleCsvWriter::writeHeader() {
  const auto cols = columns();
  for (std::size_t i = 0; i < cols.size(); ++i) {
    if (i) buffer_ += ',';
    buffer_ += cols[i];
  }
  buffer_ += '\n';
}

namespace {

// One row's cells: at most 24 numbers of kMaxFixedChars, the reason's name and commas.
constexpr std::size_t kMaxRowChars = 24 * (kMaxFixedChars + 1) + 64;

// Writes v with `decimals`, or nothing for NaN (an empty cell).
char* writeNumber(char* p, double v, int decimals) {
  if (std::isnan(v)) return p;
  return writeFixed(p, v, decimals);
}

char* writeInteger(char* p, long v) {
  return std::to_chars(p, p + 24, v).ptr;
}

}  // namespace

void appendAngleCsvRow(std::string& out, const JointPreset* preset, bool two_carrier, long frame,
                       double time_s, const AngleFrame& a) {
  char row[kMaxRowChars];
  char* p = writeInteger(row, frame);
  *p++ = ',';
  p = std::to_chars(p, p + kMaxFixedChars, time_s).ptr;  // shortest exact form
  const auto cell = [&](double v, int decimals) {
    *p++ = ',';
    p = writeNumber(p, v, decimals);
  };
  const auto blank = [&] { *p++ = ','; };
  for (int k = 0; k < 3; ++k) a.valid ? cell(a.raw_deg[k], 4) : blank();
  *p++ = ',';
  *p++ = a.valid ? '1' : '0';
  if (preset)
    for (int k = 0; k < 3; ++k) a.valid ? cell(a.clinical_deg[k], 4) : blank();
  *p++ = ',';
  if (a.valid) *p++ = a.gimbal_lock ? '1' : '0';
  a.valid ? cell(a.gimbal_margin_deg, 3) : blank();
  for (int k = 0; k < 3; ++k) a.valid ? cell(a.raw_sd_deg[k], 4) : blank();
  if (preset)
    for (int k = 0; k < 3; ++k) a.valid ? cell(a.sd_deg[k], 4) : blank();
  a.visible_distal >= 3 ? cell(a.residual_distal_mm, 4) : blank();
  *p++ = ',';
  p = writeInteger(p, a.visible_distal);
  if (two_carrier) {
    a.visible_proximal >= 3 ? cell(a.residual_proximal_mm, 4) : blank();
    *p++ = ',';
    p = writeInteger(p, a.visible_proximal);
  }
  *p++ = ',';
  out.append(row, p);
  out += invalidReasonName(a.reason);
  out += '\n';
}

void AngleCsvWriter::writeRow(long frame, double time_s, const AngleFrame& a) {
  appendAngleCsvRow(buffer_, preset_, two_carrier_, frame, time_s, a);
  if (buffer_.size() > (1 << 20) - 4096) flush();
}

void AngleCsvWriter::writeRows(std::string_view rows) {
  flush();
  if (out_ && !rows.empty() && std::fwrite(rows.data(), 1, rows.size(), out_) != rows.size())
    failed_ = true;
}

bool AngleCsvWriter::flush() {
  if (!buffer_.empty() && out_) {
    if (std::fwrite(buffer_.data(), 1, buffer_.size(), out_) != buffer_.size()) failed_ = true;
    buffer_.clear();
  }
  if (out_ && std::fflush(out_) != 0) failed_ = true;
  return !failed_;
}

}  // namespace romscope
