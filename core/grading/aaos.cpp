// --standard aaos: % of normal per direction, against the normal ranges of the joint catalogue
// (core/joints/catalogue.cpp: AAOS via Norkin & White where confirmed, with each range's source).
#include <algorithm>
#include <cmath>
#include <string>

#include "core/grading/cn2016_tables.h"
#include "core/grading/grade.h"
#include "core/grading/table_rom.h"

namespace romscope {
namespace {

std::string slug(const std::string& motion) {
  std::string out = motion;
  std::replace(out.begin(), out.end(), ' ', '_');
  return out;
}

// The catalogue's per-axis motions (the paper-mode preset names flexion, abduction, rotation for
// every joint, the shoulder included).
const NormalRange* normalRange(const JointPreset& preset, const std::string& direction,
                               double* normal_deg) {
  for (const ClinicalAngle& a : preset.angles) {
    if (slug(a.positive) == direction)
      *normal_deg = a.normal.positive_deg;
    else if (slug(a.negative) == direction)
      *normal_deg = a.normal.negative_deg;
    else
      continue;
    return &a.normal;
  }
  return nullptr;
}

// ROM from the neutral zero, and the extension deficit of the elbow and the knee.
void romFromZero(const cn2016::JointTable& jt, const cn2016::DirectionTable& t,
                 const DegreesByDirection& readings, double* rom_deg,
                 std::optional<double>* deficit_deg) {
  const double reading = readings.at(std::string(t.direction));
  const bool extension = t.direction == "extension";
  if (jt.frame == cn2016::TableFrame::ElbowNinety && extension) {
    *rom_deg = std::max(-reading, 0.0);  // reading: the least flexion reached
    *deficit_deg = std::max(reading, 0.0);
  } else if (jt.frame == cn2016::TableFrame::KneeDeficit && extension) {
    *rom_deg = std::max(reading, 0.0);  // reading: ≤ 0, short of full extension
    *deficit_deg = std::max(-reading, 0.0);
  } else if (jt.frame != cn2016::TableFrame::Neutral) {
    *rom_deg = reading;  // elbow and knee flexion: the greatest flexion
  } else {
    *rom_deg = std::max(grading::tableRom(jt, t, readings).rom_deg, 0.0);
  }
}

}  // namespace

AaosResult gradeAaos(const GradeRequest& request) {
  const cn2016::JointTable* jt = cn2016::jointTable(request.joint);
  if (!jt)
    throw GradeError(
        "grade covers the large limb joints (shoulder, elbow, wrist, hip, knee, "
        "ankle), not the " +
        std::string(jointName(request.joint)));
  const JointPreset preset = jointPreset(request.joint, Side::Right, AngleMode::Paper);
  const DegreesByDirection none;
  const DegreesByDirection& other = request.contralateral ? request.contralateral->rom_deg : none;
  for (const auto* readings : {&request.injured.rom_deg, &other})
    for (const auto& entry : *readings) {
      if (!cn2016::directionTable(*jt, entry.first))
        throw GradeError("the " + std::string(jointName(request.joint)) + " has no direction \"" +
                         entry.first + "\"");
      if (!std::isfinite(entry.second)) throw GradeError(entry.first + " is not a number");
    }
  AaosResult out;
  out.request = request;
  for (const cn2016::DirectionTable& t : jt->directions) {
    const std::string direction(t.direction);
    if (!request.injured.rom_deg.count(direction)) continue;
    AaosDirection d;
    d.direction = direction;
    d.reading_deg = request.injured.rom_deg.at(direction);
    romFromZero(*jt, t, request.injured.rom_deg, &d.rom_deg, &d.deficit_deg);
    if (const NormalRange* normal = normalRange(preset, direction, &d.normal_deg))
      d.source = normal->source;
    if (d.normal_deg > 0) d.percent_of_normal = 100.0 * d.rom_deg / d.normal_deg;
    if (other.count(direction)) {
      double rom = 0;
      std::optional<double> deficit;
      romFromZero(*jt, t, other, &rom, &deficit);
      d.contralateral_rom_deg = rom;
      if (rom > 0 && !d.deficit_deg) d.percent_of_contralateral = 100.0 * d.rom_deg / rom;
    }
    out.directions.push_back(d);
  }
  return out;
}

}  // namespace romscope
