#include "app/grade_text.h"

#include <cstdio>

#include "core/exam/exam_record.h"

namespace romscope::app {
namespace {

// Pads to a width in characters, not bytes ("≥171" is 4 characters, 6 bytes).
std::string pad(const std::string& s, std::size_t width, bool right = false) {
  std::size_t chars = 0;
  for (unsigned char c : s) chars += (c & 0xC0) != 0x80;
  const std::string fill(chars < width ? width - chars : 0, ' ');
  return right ? fill + s : s + fill;
}

std::string number(double v, const char* format = "%.1f") {
  char buf[32];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string subject(const GradeRequest& r, const std::optional<Side>& side) {
  std::string joint(jointName(r.joint));
  return side ? std::string(sideName(*side)) + " " + joint : joint;
}

std::string borderlineCell(const DirectionGrade& d) {
  if (!d.uncertain_reading.empty()) return "reading uncertain (see the notes)";
  if (!d.borderline) return d.sd_deg ? "no" : "-";
  const Borderline& b = *d.borderline;
  return "yes: " + number(b.loss_below_pct, "%.0f") + " % | " + number(b.loss_above_pct, "%.0f") +
         " % across " + number(b.edge_deg) + "° (" + number(b.low_deg) + "–" + number(b.high_deg) +
         "°)";
}

std::string sideTable(const SideGrade& side) {
  std::string out = pad("direction", 19) + pad("reading", 9, true) + pad("table ROM", 11, true) +
                    "  " + pad("band", 16) + pad("muscle", 8) + pad("loss %", 7, true) +
                    "  borderline (±2 SD)\n";
  for (const DirectionGrade& d : side.directions) {
    const std::string band =
        d.confined ? d.band_range : std::to_string(d.band) + " (" + d.band_range + ")";
    out += pad(d.direction, 19) + pad(number(d.reading_deg), 9, true) +
           pad(number(d.rom_deg), 11, true) + "  " + pad(band, 16) +
           pad(muscleGradeName(d.muscle), 8) + pad(number(d.loss_pct, "%.0f"), 7, true) + "  " +
           borderlineCell(d) + (d.uncertain.empty() ? "" : "  (uncertain table value)") + "\n";
  }
  return out;
}

std::string percent(const std::optional<double>& v) {
  return v ? number(*v) : std::string("-");
}

}  // namespace

std::string gradeText(const GradeResult& r) {
  const GradeRequest& q = r.request;
  std::string out = "CN-2016 C.7: " + subject(q, q.injured_side);
  if (q.exam_id != 0) out += ", exam " + std::to_string(q.exam_id) + " (passive trials)";
  out += "\n" + sideTable(r.injured) + "joint loss " + number(r.injured.joint_loss_pct) + " %\n";
  if (r.contralateral) {
    out += "\ncontralateral " + subject(q, q.contralateral_side) + "\n" +
           sideTable(*r.contralateral) + "contralateral loss " +
           number(r.contralateral->joint_loss_pct) + " %\n";
  } else {
    out += "contralateral: not given (nothing subtracted)\n";
  }
  out += "net loss " + number(r.net_loss_pct) + " %\n";
  if (r.clauses.empty()) out += "clauses reached: none of the single-joint clauses\n";
  for (const Clause& c : r.clauses)
    out += "clause " + c.id + " (grade " + std::to_string(c.grade) + "): " + c.text + "\n";
  for (const std::string& note : r.notes) out += "note: " + note + "\n";
  return out;
}

std::string aaosText(const AaosResult& r) {
  const GradeRequest& q = r.request;
  std::string out =
      "% of normal (AAOS, the joint catalogue's ranges): " + subject(q, q.injured_side);
  if (q.exam_id != 0) out += ", exam " + std::to_string(q.exam_id) + " (passive trials)";
  out += "\n" + pad("direction", 19) + pad("reading", 9, true) + pad("ROM", 8, true) +
         pad("normal", 8, true) + pad("% normal", 10, true) + pad("deficit", 9, true) +
         pad("contra", 8, true) + pad("% contra", 10, true) + "\n";
  for (const AaosDirection& d : r.directions)
    out += pad(d.direction, 19) + pad(number(d.reading_deg), 9, true) +
           pad(number(d.rom_deg), 8, true) + pad(number(d.normal_deg), 8, true) +
           pad(percent(d.percent_of_normal), 10, true) + pad(percent(d.deficit_deg), 9, true) +
           pad(percent(d.contralateral_rom_deg), 8, true) +
           pad(percent(d.percent_of_contralateral), 10, true) +
           (d.uncertain_reading.empty() ? "" : "  reading uncertain (see the notes)") + "\n";
  for (const std::string& note : r.notes) out += "note: " + note + "\n";
  return out;
}

}  // namespace romscope::app
