#include "core/grading/grade.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include "core/grading/cn2016_tables.h"
#include "core/grading/table_rom.h"

namespace romscope {
namespace {

using cn2016::DirectionTable;
using cn2016::JointTable;
using cn2016::kElbowNote2;

struct Lookup {
  int band = 0;  // 1 = best; 0: note (2)
  double loss_pct = 0;
  std::string_view uncertain;
};

// The loss at a whole-degree ROM: its band, or note (2) below the table's zero.
Lookup lookup(const DirectionTable& t, bool note2, int rom_deg, int muscle) {
  if (note2 && rom_deg < 0) return {0, 100, {}};
  const int k = cn2016::bandIndex(t, rom_deg);
  const cn2016::Band& band = t.bands[static_cast<std::size_t>(k)];
  return {
      k + 1,
      static_cast<double>(band.loss_pct[static_cast<std::size_t>(cn2016::muscleColumn(muscle))]),
      band.uncertain};
}

// Every whole degree of rom ± 2 SD is looked up; an edge is where the band changes.
std::optional<Borderline> borderline(const DirectionTable& t, const grading::TableRom& rom,
                                     double sd_deg, int muscle) {
  if (!(sd_deg > 0)) return std::nullopt;
  Borderline b;
  b.low_deg = rom.rom_deg - 2 * sd_deg;
  b.high_deg = rom.rom_deg + 2 * sd_deg;
  const int lo = grading::roundedDeg(b.low_deg), hi = grading::roundedDeg(b.high_deg);
  Lookup below = lookup(t, rom.note2, lo, muscle);
  b.loss_min_pct = b.loss_max_pct = below.loss_pct;
  double nearest = std::numeric_limits<double>::infinity();
  for (int v = lo; v < hi; ++v) {
    const Lookup above = lookup(t, rom.note2, v + 1, muscle);
    b.loss_min_pct = std::min(b.loss_min_pct, above.loss_pct);
    b.loss_max_pct = std::max(b.loss_max_pct, above.loss_pct);
    const double edge = v + 0.5;
    if (above.band != below.band && std::abs(edge - rom.rom_deg) < nearest) {
      nearest = std::abs(edge - rom.rom_deg);
      b.edge_deg = edge;
      b.loss_below_pct = below.loss_pct;
      b.loss_above_pct = above.loss_pct;
    }
    below = above;
  }
  if (!std::isfinite(nearest)) return std::nullopt;
  return b;
}

std::string directionList(const JointTable& jt) {
  std::string out;
  for (const DirectionTable& d : jt.directions)
    out += (out.empty() ? "" : ", ") + std::string(d.direction);
  return out;
}

// Every key names a direction of the joint; every direction has a reading.
template <typename Map>
void checkKeys(const JointTable& jt, const Map& values, const std::string& what) {
  for (const auto& entry : values)
    if (!cn2016::directionTable(jt, entry.first))
      throw GradeError(what + ": the " + std::string(jointName(jt.joint)) + " has no direction \"" +
                       entry.first + "\" (" + directionList(jt) + ")");
}

void checkSide(const JointTable& jt, const SideReadings& side, const std::string& what) {
  checkKeys(jt, side.rom_deg, what);
  checkKeys(jt, side.muscle, what + " muscle");
  checkKeys(jt, side.sd_deg, what + " SD");
  checkKeys(jt, side.uncertain_reading, what + " uncertain reading");
  std::string missing;
  for (const DirectionTable& d : jt.directions)
    if (!side.rom_deg.count(std::string(d.direction)))
      missing += (missing.empty() ? "" : ", ") + std::string(d.direction);
  if (!missing.empty())
    throw GradeError(what + ": the " + std::string(jointName(jt.joint)) +
                     " is graded over all its directions; missing " + missing);
  for (const auto& [direction, deg] : side.rom_deg)
    if (!std::isfinite(deg)) throw GradeError(what + ": " + direction + " is not a number");
  for (const auto& [direction, grade] : side.muscle)
    if (grade < 0 || grade > 5)
      throw GradeError(what + ": muscle grade of " + direction + " is not M0–M5");
  for (const auto& [direction, sd] : side.sd_deg)
    if (!(sd >= 0) || !std::isfinite(sd))
      throw GradeError(what + ": SD of " + direction + " is not a number ≥ 0");
}

DirectionGrade gradeDirection(const JointTable& jt, const DirectionTable& t,
                              const SideReadings& side) {
  const std::string slug(t.direction);
  DirectionGrade g;
  g.direction = slug;
  g.reading_deg = side.rom_deg.at(slug);
  const grading::TableRom rom = grading::tableRom(jt, t, side.rom_deg);
  g.rom_deg = rom.rom_deg;
  const auto muscle = side.muscle.find(slug);
  g.muscle = muscle != side.muscle.end() ? muscle->second : 5;
  const Lookup l = lookup(t, rom.note2, grading::roundedDeg(rom.rom_deg), g.muscle);
  g.band = l.band;
  g.confined = l.band == 0;
  g.band_range = g.confined ? "note (2)" : cn2016::bandRange(t, l.band - 1);
  g.loss_pct = l.loss_pct;
  g.uncertain = std::string(l.uncertain);
  if (const auto u = side.uncertain_reading.find(slug); u != side.uncertain_reading.end())
    g.uncertain_reading = u->second;
  const auto sd = side.sd_deg.find(slug);
  if (sd != side.sd_deg.end()) {
    g.sd_deg = sd->second;
    g.borderline = borderline(t, rom, sd->second, g.muscle);
  }
  return g;
}

SideGrade gradeSide(const JointTable& jt, const SideReadings& side, const std::string& what) {
  checkSide(jt, side, what);
  SideGrade out;
  double sum = 0;
  for (const DirectionTable& t : jt.directions) {
    out.directions.push_back(gradeDirection(jt, t, side));
    sum += out.directions.back().loss_pct;
  }
  out.joint_loss_pct =
      jt.sum_capped ? std::min(sum, 100.0) : sum / static_cast<double>(jt.directions.size());
  return out;
}

void addNotes(const JointTable& jt, const SideGrade& side, std::vector<std::string>* notes) {
  for (const DirectionGrade& d : side.directions) {
    std::string_view note = d.uncertain;
    if (d.confined && jt.frame == cn2016::TableFrame::ElbowNinety) note = kElbowNote2;
    for (std::string_view n : {note, std::string_view(d.uncertain_reading)})
      if (!n.empty() && std::find(notes->begin(), notes->end(), n) == notes->end())
        notes->emplace_back(n);
  }
}

}  // namespace

std::optional<Standard> parseStandard(std::string_view text) {
  std::string t(text);
  for (char& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (t == "cn2016" || t == "cn-2016") return Standard::Cn2016;
  if (t == "aaos") return Standard::Aaos;
  return std::nullopt;
}

std::string_view standardName(Standard standard) {
  return standard == Standard::Cn2016 ? "cn2016" : "aaos";
}

std::vector<std::string> gradedDirections(Joint joint) {
  std::vector<std::string> out;
  if (const JointTable* jt = cn2016::jointTable(joint))
    for (const DirectionTable& d : jt->directions) out.emplace_back(d.direction);
  return out;
}

GradeResult gradeCn2016(const GradeRequest& request) {
  const JointTable* jt = cn2016::jointTable(request.joint);
  if (!jt)
    throw GradeError(
        "CN-2016 C.7 grades the large limb joints (shoulder, elbow, wrist, hip, "
        "knee, ankle), not the " +
        std::string(jointName(request.joint)));
  GradeResult r;
  r.request = request;
  r.injured = gradeSide(*jt, request.injured, "injured side");
  addNotes(*jt, r.injured, &r.notes);
  r.net_loss_pct = r.injured.joint_loss_pct;
  if (request.contralateral) {
    r.contralateral = gradeSide(*jt, *request.contralateral, "contralateral side");
    addNotes(*jt, *r.contralateral, &r.notes);
    r.net_loss_pct = std::max(0.0, r.injured.joint_loss_pct - r.contralateral->joint_loss_pct);
  }
  r.clauses = cn2016Clauses(request.joint, r.net_loss_pct);
  return r;
}

// CN-2016 chapter 5 thresholds on one joint's loss (docs/clinical-rom.md §1); "以上" includes the
// number (CN-2016 clause 6.12). Clauses that need several joints, ankylosis or an arthroplasty are
// left to the assessor.
std::vector<Clause> cn2016Clauses(Joint joint, double loss_pct) {
  static const std::vector<Clause> non_ankle = {
      {"5.8.6-8", 8, 75, "one large limb joint other than the ankle: function loss ≥ 75 %",
       "除踝关节外的一个肢体大关节：功能丧失 ≥ 75 %"},
      {"5.9.6-9", 9, 50, "one large limb joint other than the ankle: function loss ≥ 50 %",
       "除踝关节外的一个肢体大关节：功能丧失 ≥ 50 %"},
      {"5.10.6-11", 10, 25, "one large limb joint other than the ankle: function loss ≥ 25 %",
       "除踝关节外的一个肢体大关节：功能丧失 ≥ 25 %"}};
  static const std::vector<Clause> ankle = {
      {"5.9.6-10", 9, 75, "one ankle: function loss ≥ 75 %", "一踝关节：功能丧失 ≥ 75 %"},
      {"5.10.6-12", 10, 50, "one ankle: function loss ≥ 50 %", "一踝关节：功能丧失 ≥ 50 %"}};
  if (!cn2016::jointTable(joint)) return {};
  std::vector<Clause> out;
  for (const Clause& c : joint == Joint::Ankle ? ankle : non_ankle)
    if (loss_pct + 1e-9 >= c.threshold_pct) out.push_back(c);
  return out;
}

std::string_view noteInChinese(std::string_view note) {
  if (note == cn2016::kHipExtensionChoice)
    return "髋关节后伸 6–10° 与 1–5°：采用转录本的数值（M5 为 20 % 与 50 %）；CALC 为 40 % 与 "
           "60 %；未与官方 PDF 核对（docs/clinical-rom.md §1.4）";
  if (note == cn2016::kElbowNote2)
    return "肘关节：注(2)以表中 90° 为零位应用（活动始终未越过 90° 时，另一方向计 100 %）；"
           "标准本身的示例为腕关节";
  return note;
}

}  // namespace romscope
