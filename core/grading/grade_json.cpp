#include "core/grading/grade_json.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "core/exam/exam_record.h"

namespace romscope {
namespace {

using nlohmann::ordered_json;

// Degrees and percentages to 0.01: the tables are in whole degrees and whole percent.
double rounded(double v) {
  return std::isfinite(v) ? std::round(v * 100.0) / 100.0 : 0.0;
}

ordered_json optionalNumber(const std::optional<double>& v) {
  return v ? ordered_json(rounded(*v)) : ordered_json(nullptr);
}

ordered_json directionJson(const DirectionGrade& d) {
  ordered_json j;
  j["direction"] = d.direction;
  j["reading_deg"] = rounded(d.reading_deg);
  j["rom_deg"] = rounded(d.rom_deg);
  j["band"] = d.confined ? ordered_json(nullptr) : ordered_json(d.band);
  j["band_range"] = d.band_range;
  j["muscle"] = muscleGradeName(d.muscle);
  j["loss_pct"] = rounded(d.loss_pct);
  j["confined"] = d.confined;
  j["sd_deg"] = optionalNumber(d.sd_deg);
  j["borderline"] = d.borderline.has_value();
  j["reading_uncertain"] = !d.uncertain_reading.empty();
  if (const auto& b = d.borderline) {
    j["borderline_edge_deg"] = rounded(b->edge_deg);
    j["borderline_loss_pct"] = {rounded(b->loss_below_pct), rounded(b->loss_above_pct)};
    j["borderline_interval_deg"] = {rounded(b->low_deg), rounded(b->high_deg)};
    j["borderline_loss_range_pct"] = {rounded(b->loss_min_pct), rounded(b->loss_max_pct)};
  }
  j["uncertain"] = d.uncertain.empty() ? ordered_json(nullptr) : ordered_json(d.uncertain);
  return j;
}

ordered_json directionsJson(const SideGrade& side) {
  ordered_json out = ordered_json::array();
  for (const DirectionGrade& d : side.directions) out.push_back(directionJson(d));
  return out;
}

// "standard", "joint" and, from a stored exam, "exam" and "side".
ordered_json header(const GradeRequest& r) {
  ordered_json j;
  j["standard"] = std::string(standardName(r.standard));
  j["joint"] = std::string(jointName(r.joint));
  if (r.exam_id != 0) j["exam"] = r.exam_id;
  if (r.injured_side) j["side"] = std::string(sideName(*r.injured_side));
  return j;
}

}  // namespace

std::string gradeToJson(const GradeResult& r, int indent) {
  ordered_json j = header(r.request);
  j["directions"] = directionsJson(r.injured);
  j["joint_loss_pct"] = rounded(r.injured.joint_loss_pct);
  j["contralateral"] = nullptr;
  j["contralateral_loss_pct"] = nullptr;
  if (r.contralateral) {
    ordered_json c;
    if (r.request.contralateral_side)
      c["side"] = std::string(sideName(*r.request.contralateral_side));
    c["directions"] = directionsJson(*r.contralateral);
    c["joint_loss_pct"] = rounded(r.contralateral->joint_loss_pct);
    j["contralateral"] = c;
    j["contralateral_loss_pct"] = rounded(r.contralateral->joint_loss_pct);
  }
  j["net_loss_pct"] = rounded(r.net_loss_pct);
  j["clauses"] = ordered_json::array();
  for (const Clause& c : r.clauses)
    j["clauses"].push_back({{"clause", c.id},
                            {"grade", c.grade},
                            {"threshold_pct", rounded(c.threshold_pct)},
                            {"text", c.text}});
  j["notes"] = r.notes;
  return j.dump(indent) + "\n";
}

std::string aaosToJson(const AaosResult& r, int indent) {
  ordered_json j = header(r.request);
  if (r.request.contralateral_side)
    j["contralateral_side"] = std::string(sideName(*r.request.contralateral_side));
  j["directions"] = ordered_json::array();
  for (const AaosDirection& d : r.directions) {
    ordered_json e;
    e["direction"] = d.direction;
    e["reading_deg"] = rounded(d.reading_deg);
    e["rom_deg"] = rounded(d.rom_deg);
    e["normal_deg"] = rounded(d.normal_deg);
    e["percent_of_normal"] = optionalNumber(d.percent_of_normal);
    e["deficit_deg"] = optionalNumber(d.deficit_deg);
    e["contralateral_rom_deg"] = optionalNumber(d.contralateral_rom_deg);
    e["percent_of_contralateral"] = optionalNumber(d.percent_of_contralateral);
    e["source"] = d.source;
    e["reading_uncertain"] = !d.uncertain_reading.empty();
    j["directions"].push_back(e);
  }
  j["notes"] = r.notes;
  return j.dump(indent) + "\n";
}

}  // namespace romscope
