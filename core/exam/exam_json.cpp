#include "core/exam/exam_json.h"

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "core/exam/direction.h"

namespace romscope {
namespace {

using nlohmann::ordered_json;

// Degrees to 0.001° in files: far below what the tracker resolves, and stable to read back.
double rounded(double v, double scale = 1000.0) {
  return std::isfinite(v) ? std::round(v * scale) / scale : 0.0;
}

// rom_deg and confined are the direction's one reading (docs/readings.md), also for exams saved
// before the stored value was that reading.
ordered_json measurementJson(Joint joint, const Measurement& m) {
  const DirectionReading reading = measurementReading(joint, m);
  ordered_json j;
  j["side"] = std::string(sideName(m.side));
  j["direction"] = m.direction;
  j["mode"] = std::string(examModeName(m.mode));
  j["trial"] = m.trial;
  j["min_deg"] = rounded(m.min_deg);
  j["max_deg"] = rounded(m.max_deg);
  j["rom_deg"] = rounded(reading.deg);
  j["confined"] = reading.confined;
  j["sd_deg"] = rounded(m.sd_deg);
  j["muscle"] = m.muscle ? ordered_json(muscleGradeName(*m.muscle)) : ordered_json(nullptr);
  j["valid_fraction"] = rounded(m.valid_fraction, 10000.0);
  j["frames"] = m.frames;
  j["started_at"] = m.started_at;
  j["duration_s"] = rounded(m.duration_s);
  return j;
}

// A trace: its summary; with full, every bucket as [t_s, lo1, lo2, lo3, hi1, hi2, hi3] in
// seconds and degrees, null where the bucket had no valid frame of that angle.
ordered_json traceJson(const TrialTrace& t, bool full) {
  ordered_json j;
  j["side"] = std::string(sideName(t.side));
  j["mode"] = std::string(examModeName(t.mode));
  j["started_at"] = t.started_at;
  j["bucket_s"] = t.bucket_ms / 1000.0;
  j["bucket_count"] = t.buckets.size();
  if (!full) return j;
  j["buckets"] = ordered_json::array();
  const auto deg = [](std::int32_t v) {
    return v == TraceBucket::kNone ? ordered_json(nullptr) : ordered_json(v / 100.0);
  };
  for (const TraceBucket& b : t.buckets) {
    ordered_json row = ordered_json::array({b.t_ms / 1000.0});
    for (std::int32_t v : b.lo_cdeg) row.push_back(deg(v));
    for (std::int32_t v : b.hi_cdeg) row.push_back(deg(v));
    j["buckets"].push_back(std::move(row));
  }
  return j;
}

// A text field that holds JSON, as JSON again (null when empty, the text when it does not parse).
ordered_json embedded(const std::string& text) {
  if (text.empty()) return nullptr;
  ordered_json j = ordered_json::parse(text, nullptr, false);
  return j.is_discarded() ? ordered_json(text) : j;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// {"sha256"} (with "content" embedded when full), or null: carrier-relative angles.
ordered_json calibrationJson(const CalibrationUsed& c, bool full) {
  if (c.empty()) return nullptr;
  ordered_json j = {{"sha256", c.sha256}};
  if (full) j["content"] = embedded(c.json);
  return j;
}

}  // namespace

std::string examToJson(const ExamRecord& e, int indent, bool full) {
  ordered_json j;
  j["id"] = e.id;
  j["subject"] = e.subject;
  j["started_at"] = e.started_at;
  j["ended_at"] = e.ended_at;
  j["examiner"] = e.examiner;
  j["joint"] = std::string(jointName(e.joint));
  j["side"] = std::string(sideName(e.side));
  j["protocol"] = std::string(protocolName(e.protocol));
  j["device"] = {
      {"model", e.device.model}, {"serial", e.device.serial}, {"firmware", e.device.firmware}};
  j["software_version"] = e.software_version;
  j["calibration"] = calibrationJson(e.calibration, full);
  j["other_side_calibration"] = calibrationJson(e.other_side_calibration, full);
  if (full) j["carriers"] = embedded(e.carriers_json);
  j["notes"] = e.notes;
  j["measurements"] = ordered_json::array();
  for (const auto& m : e.measurements) j["measurements"].push_back(measurementJson(e.joint, m));
  j["recordings"] = ordered_json::array();
  for (const auto& r : e.recordings)
    j["recordings"].push_back({{"path", r.path}, {"sha256", r.sha256}, {"frames", r.frames}});
  j["traces"] = ordered_json::array();
  for (const auto& t : e.traces) j["traces"].push_back(traceJson(t, full));
  return j.dump(indent) + "\n";
}

std::string examToCsv(const ExamRecord& e) {
  std::string out =
      "exam,subject,started_at,joint,side,direction,mode,trial,min_deg,max_deg,rom_deg,confined,"
      "sd_deg,muscle,valid_fraction,frames\n";
  for (const auto& m : e.measurements) {
    const DirectionReading reading = measurementReading(e.joint, m);
    char numbers[192];
    std::snprintf(numbers, sizeof numbers, "%d,%.3f,%.3f,%.3f,%d,%.3f,", m.trial, m.min_deg,
                  m.max_deg, reading.deg, reading.confined ? 1 : 0, m.sd_deg);
    char tail[64];
    std::snprintf(tail, sizeof tail, ",%.4f,%ld\n", m.valid_fraction, m.frames);
    out += std::to_string(e.id) + "," + csvField(e.subject) + "," + e.started_at + "," +
           std::string(jointName(e.joint)) + "," + std::string(sideName(m.side)) + "," +
           csvField(m.direction) + "," + std::string(examModeName(m.mode)) + "," + numbers +
           (m.muscle ? muscleGradeName(*m.muscle) : std::string()) + tail;
  }
  return out;
}

}  // namespace romscope
