// --standard aaos: % of normal per direction, against the normal ranges of the joint catalogue
// (core/joints/catalogue.cpp: AAOS via Norkin & White where confirmed, with each range's source):
// every direction with a normal, forearm rotation and the neck and waist included.
#include <algorithm>
#include <cmath>
#include <string>

#include "core/exam/direction.h"
#include "core/grading/grade.h"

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

// ROM from the neutral zero (the end position: AAOS has no note (2)), and the extension deficit
// of the elbow and the knee.
void romFromZero(Joint joint, const std::string& direction, double reading, double* rom_deg,
                 std::optional<double>* deficit_deg) {
  const bool extension = direction == "extension";
  if ((joint == Joint::Elbow || joint == Joint::Knee) && extension) {
    *rom_deg = std::max(reading, 0.0);  // reading < 0: short of full extension
    *deficit_deg = std::max(-reading, 0.0);
  } else {
    *rom_deg = std::max(reading, 0.0);
  }
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace

std::vector<std::string> aaosDirections(Joint joint) {
  std::vector<std::string> out;
  for (const Direction& d : jointDirections(jointPreset(joint, Side::Right, AngleMode::Isb)))
    out.push_back(d.slug);
  return out;
}

AaosResult gradeAaos(const GradeRequest& request) {
  const std::vector<std::string> directions = aaosDirections(request.joint);
  const JointPreset preset = jointPreset(request.joint, Side::Right, AngleMode::Paper);
  const DegreesByDirection none;
  const DegreesByDirection& other = request.contralateral ? request.contralateral->rom_deg : none;
  for (const auto* readings : {&request.injured.rom_deg, &other})
    for (const auto& entry : *readings) {
      if (std::find(directions.begin(), directions.end(), entry.first) == directions.end())
        throw GradeError("the " + std::string(jointName(request.joint)) + " has no direction \"" +
                         entry.first + "\" with a normal range (" + joined(directions) + ")");
      if (!std::isfinite(entry.second)) throw GradeError(entry.first + " is not a number");
    }
  AaosResult out;
  out.request = request;
  for (const std::string& direction : directions) {
    if (!request.injured.rom_deg.count(direction)) continue;
    AaosDirection d;
    d.direction = direction;
    d.reading_deg = request.injured.rom_deg.at(direction);
    romFromZero(request.joint, direction, d.reading_deg, &d.rom_deg, &d.deficit_deg);
    if (const NormalRange* normal = normalRange(preset, direction, &d.normal_deg))
      d.source = normal->source;
    if (d.normal_deg > 0) d.percent_of_normal = 100.0 * d.rom_deg / d.normal_deg;
    if (const auto u = request.injured.uncertain_reading.find(direction);
        u != request.injured.uncertain_reading.end()) {
      d.uncertain_reading = u->second;
      if (std::find(out.notes.begin(), out.notes.end(), u->second) == out.notes.end())
        out.notes.push_back(u->second);
    }
    if (other.count(direction)) {
      double rom = 0;
      std::optional<double> deficit;
      romFromZero(request.joint, direction, other.at(direction), &rom, &deficit);
      d.contralateral_rom_deg = rom;
      if (rom > 0 && !d.deficit_deg) d.percent_of_contralateral = 100.0 * d.rom_deg / rom;
    }
    out.directions.push_back(d);
  }
  return out;
}

}  // namespace romscope
