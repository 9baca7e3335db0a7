#include "app/exam_text.h"

#include <cstdio>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "core/exam/direction.h"
#include "core/exam/protocol.h"
#include "core/io/angle_text.h"

namespace romscope::app {
namespace {

// Pads to a width in characters (code points), as printf's %-Ns counts bytes and "°" is two.
std::string pad(const std::string& s, std::size_t width) {
  std::size_t chars = 0;
  for (unsigned char c : s) chars += (c & 0xC0) != 0x80;
  return chars >= width ? s + " " : s + std::string(width - chars, ' ');
}

std::string format(const char* fmt, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, a);
  return buf;
}

// "135.2° ±0.3 ×3 M5" for the best of the trials, "—" when none; the reading of
// core/exam/direction.h, as the grading takes it.
std::string bestCell(const ExamRecord& e, Side side, const std::string& slug, ExamMode mode) {
  const std::vector<Measurement>& all = e.measurements;
  const auto best = bestTrial(all, side, slug, mode);
  if (!best) return "-";
  int trials = 0;
  for (const auto& m : all) trials += m.side == side && m.direction == slug && m.mode == mode;
  const DirectionReading reading = measurementReading(e.joint, *best);
  std::string cell = numberText(reading.deg, 1) + "°" + format(" ±%.1f", best->sd_deg) + " x" +
                     std::to_string(trials);
  if (reading.confined) cell += " confined";
  if (best->muscle) cell += " " + muscleGradeName(*best->muscle);
  return cell;
}

std::string header(const ExamRecord& e) {
  std::string t =
      "exam " + std::to_string(e.id) + "  subject " + e.subject + "  " +
      std::string(sideName(e.side)) + " " + std::string(jointName(e.joint)) + "  (" +
      std::string(protocolName(e.protocol)) +
      (e.protocol == Protocol::Bilateral ? ", injured side " + std::string(sideName(e.side))
                                         : std::string()) +
      ")\n";
  t += "  time       " + e.started_at + " to " + e.ended_at + "\n";
  t += "  examiner   " + (e.examiner.empty() ? std::string("-") : e.examiner) + "\n";
  t += "  device     " + e.device.model +
       (e.device.serial.empty() ? "" : ", S/N " + e.device.serial) +
       (e.device.firmware.empty() ? "" : ", " + e.device.firmware) + "\n";
  t += "  software   romscope " + e.software_version + "\n";
  const bool both = e.protocol == Protocol::Bilateral;
  for (const Side side : {e.side, otherSide(e.side)}) {
    if (side != e.side && !both) break;
    const CalibrationUsed& c = calibrationOf(e, side);
    t += std::string("  angles     ") + (both ? std::string(sideName(side)) + ": " : "") +
         (c.empty() ? "carrier-relative (no anatomical calibration)"
                    : "anatomical (ISB), calibration sha256 " + c.sha256.substr(0, 16)) +
         "\n";
  }
  for (const auto& r : e.recordings)
    t += "  recording  " + r.path + " (" + std::to_string(r.frames) + " frames)\n";
  if (!e.notes.empty()) t += "  notes      " + e.notes + "\n";
  return t;
}

}  // namespace

std::string examText(const ExamRecord& e) {
  std::string t = header(e);
  const Side first = e.side, second = otherSide(e.side);
  const bool both = e.protocol == Protocol::Bilateral;
  t += "\n  " + pad("direction", 22) + pad("mode", 9) +
       pad(std::string(sideName(first)) + (both ? " (injured)" : ""), 27) +
       (both ? pad(std::string(sideName(second)), 27) + "difference" : std::string()) + "\n";
  const auto directions = jointDirections(jointPreset(e.joint, first));
  for (const auto& d : directions)
    for (ExamMode mode : {ExamMode::Active, ExamMode::Passive}) {
      const auto a = bestTrial(e.measurements, first, d.slug, mode);
      const auto b = bestTrial(e.measurements, second, d.slug, mode);
      if (!a && !(both && b)) continue;
      const std::string diff =
          a && b ? signedNumberText(storedReadingDeg(*a) - storedReadingDeg(*b), 1) + "°" : "-";
      t += "  " + pad(d.name, 22) + pad(std::string(examModeName(mode)), 9) +
           pad(bestCell(e, first, d.slug, mode), 27) +
           (both ? pad(bestCell(e, second, d.slug, mode), 27) + diff : std::string()) + "\n";
    }
  ProtocolSpec spec;
  spec.joint = e.joint;
  spec.side = e.side;
  spec.protocol = e.protocol;
  const auto missing = protocolMissing(spec, e.measurements);
  if (missing.empty()) {
    t += "\n  protocol complete (" + std::to_string(spec.trials) +
         " trials per side, direction and mode)\n";
  } else {
    t += "\n  still missing (" + std::to_string(spec.trials) + " trials each):";
    for (std::size_t k = 0; k < missing.size(); ++k) {
      const auto& m = missing[k];
      if (k % 3 == 0) t += "\n   ";
      t += " " + std::string(sideName(m.side)) + " " + m.direction.name + " " +
           std::string(examModeName(m.mode)) + " " + std::to_string(m.done) + "/" +
           std::to_string(m.required) + (k + 1 < missing.size() ? "," : "");
    }
    t += "\n";
  }
  return t;
}

std::string examListText(const std::vector<ExamSummary>& exams) {
  std::string t;
  char line[256];
  std::snprintf(line, sizeof line, "%-8s %-16s %-21s %-8s %-6s %-11s %s\n", "exam", "subject",
                "started", "joint", "side", "protocol", "trials");
  t += line;
  for (const auto& e : exams) {
    std::snprintf(line, sizeof line, "%-8lld %-16s %-21s %-8s %-6s %-11s %d\n",
                  static_cast<long long>(e.id), e.subject.c_str(), e.started_at.c_str(),
                  jointName(e.joint).data(), sideName(e.side).data(),
                  protocolName(e.protocol).data(), e.measurements);
    t += line;
  }
  return t;
}

std::string subjectListText(const std::vector<SubjectRecord>& subjects) {
  std::string t;
  char line[512];
  std::snprintf(line, sizeof line, "%-16s %-24s %-3s %-5s %s\n", "subject", "name", "sex", "born",
                "created");
  t += line;
  for (const auto& s : subjects) {
    const std::string born = s.birth_year ? std::to_string(*s.birth_year) : "-";
    std::snprintf(line, sizeof line, "%-16s %-24s %-3s %-5s %s%s\n", s.id.c_str(),
                  s.name ? s.name->c_str() : "-", s.sex ? std::string(1, *s.sex).c_str() : "-",
                  born.c_str(), s.created_at.c_str(), s.deleted ? "  (personal data deleted)" : "");
    t += line;
  }
  return t;
}

std::string historyText(const std::string& subject, Joint joint, Side side,
                        const std::vector<HistoryPoint>& points) {
  // one column per (direction, mode) seen, one row per exam
  std::vector<std::pair<std::string, ExamMode>> columns;
  std::set<std::pair<std::string, int>> seen;
  std::map<std::int64_t, std::map<std::pair<std::string, int>, const HistoryPoint*>> rows;
  std::vector<std::pair<std::int64_t, std::string>> order;
  for (const auto& p : points) {
    const auto key = std::make_pair(p.direction, static_cast<int>(p.mode));
    if (seen.insert(key).second) columns.emplace_back(p.direction, p.mode);
    if (!rows.count(p.exam)) order.emplace_back(p.exam, p.started_at);
    rows[p.exam][key] = &p;
  }
  std::string t = subject + ", " + std::string(sideName(side)) + " " +
                  std::string(jointName(joint)) + ": best ROM per direction and session (°)\n";
  if (points.empty()) return t + "  no exams of this joint and side\n";
  char cell[64];
  t += "  exam    date      ";
  for (const auto& [dir, mode] : columns) {
    std::snprintf(cell, sizeof cell, " %14.14s",
                  (dir + (mode == ExamMode::Passive ? " P" : " A")).c_str());
    t += cell;
  }
  t += "\n";
  for (const auto& [exam, started] : order) {
    std::snprintf(cell, sizeof cell, "  %-7lld %-10.10s", static_cast<long long>(exam),
                  started.c_str());
    t += cell;
    for (const auto& [dir, mode] : columns) {
      const auto it = rows[exam].find({dir, static_cast<int>(mode)});
      t += it == rows[exam].end() ? std::string(14, ' ') + "-"
                                  : " " + numberText(it->second->rom_deg, 1, 14);
    }
    t += "\n";
  }
  return t + "  (A active, P passive; the best of each session's trials)\n";
}

std::string historyJson(const std::string& subject, Joint joint, Side side,
                        const std::vector<HistoryPoint>& points) {
  nlohmann::ordered_json j;
  j["subject"] = subject;
  j["joint"] = std::string(jointName(joint));
  j["side"] = std::string(sideName(side));
  j["points"] = nlohmann::ordered_json::array();
  for (const auto& p : points)
    j["points"].push_back({{"exam", p.exam},
                           {"started_at", p.started_at},
                           {"direction", p.direction},
                           {"mode", std::string(examModeName(p.mode))},
                           {"rom_deg", p.rom_deg},
                           {"sd_deg", p.sd_deg},
                           {"trials", p.trials}});
  return j.dump(2) + "\n";
}

std::string subjectListJson(const std::vector<SubjectRecord>& subjects) {
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  for (const auto& s : subjects) {
    nlohmann::ordered_json o;
    o["id"] = s.id;
    o["name"] = s.name ? nlohmann::ordered_json(*s.name) : nlohmann::ordered_json(nullptr);
    o["sex"] = s.sex ? nlohmann::ordered_json(std::string(1, *s.sex)) : nlohmann::ordered_json();
    o["birth_year"] =
        s.birth_year ? nlohmann::ordered_json(*s.birth_year) : nlohmann::ordered_json();
    o["notes"] = s.notes;
    o["created_at"] = s.created_at;
    o["deleted"] = s.deleted;
    j.push_back(o);
  }
  return j.dump(2) + "\n";
}

std::string examListJson(const std::vector<ExamSummary>& exams) {
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  for (const auto& e : exams)
    j.push_back({{"id", e.id},
                 {"subject", e.subject},
                 {"started_at", e.started_at},
                 {"joint", std::string(jointName(e.joint))},
                 {"side", std::string(sideName(e.side))},
                 {"protocol", std::string(protocolName(e.protocol))},
                 {"measurements", e.measurements}});
  return j.dump(2) + "\n";
}

}  // namespace romscope::app
