// Tests core/grading/grade_json.cpp: the contract's shape for cn2016 and aaos — keys, nulls,
// the borderline fields, the contralateral block and the clauses.
#include "core/grading/grade_json.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

using namespace romscope;

namespace {

GradeRequest wrist() {
  GradeRequest r;
  r.joint = Joint::Wrist;
  r.injured.rom_deg = {
      {"flexion", 50}, {"extension", -10}, {"radial_deviation", 25}, {"ulnar_deviation", 45}};
  r.injured.sd_deg["radial_deviation"] = 3;  // 19–31 crosses 20.5
  r.injured.muscle["ulnar_deviation"] = 4;
  return r;
}

}  // namespace

TEST_CASE("cn2016 JSON: the contract's keys, in order, with note (2) and a borderline") {
  const auto j = nlohmann::json::parse(gradeToJson(gradeCn2016(wrist())));
  CHECK(j["standard"] == "cn2016");
  CHECK(j["joint"] == "wrist");
  CHECK_FALSE(j.contains("exam"));
  REQUIRE(j["directions"].size() == 4);
  const auto& flexion = j["directions"][0];
  CHECK(flexion["direction"] == "flexion");
  CHECK(flexion["reading_deg"] == 50);
  CHECK(flexion["rom_deg"] == 40);
  CHECK(flexion["band"] == 4);
  CHECK(flexion["band_range"] == "31–40");
  CHECK(flexion["loss_pct"] == 30);
  CHECK(flexion["muscle"] == "M5");
  CHECK(flexion["borderline"] == false);
  CHECK_FALSE(flexion.contains("borderline_edge_deg"));
  CHECK(flexion["sd_deg"].is_null());
  CHECK(flexion["uncertain"].is_null());
  const auto& extension = j["directions"][1];
  CHECK(extension["band"].is_null());
  CHECK(extension["confined"] == true);
  CHECK(extension["loss_pct"] == 100);
  const auto& radial = j["directions"][2];
  CHECK(radial["sd_deg"] == 3);
  CHECK(radial["borderline"] == true);
  CHECK(radial["borderline_edge_deg"] == 20.5);
  CHECK(radial["borderline_loss_pct"] == nlohmann::json::array({20, 0}));
  CHECK(radial["borderline_interval_deg"] == nlohmann::json::array({19, 31}));
  CHECK(j["directions"][3]["muscle"] == "M4");
  CHECK(j["directions"][3]["loss_pct"] == 25);
  CHECK(j["joint_loss_pct"] == 38.75);  // (30 + 100 + 0 + 25) / 4
  CHECK(j["contralateral"].is_null());
  CHECK(j["contralateral_loss_pct"].is_null());
  CHECK(j["net_loss_pct"] == 38.75);
  REQUIRE(j["clauses"].size() == 1);
  CHECK(j["clauses"][0]["clause"] == "5.10.6-11");
  CHECK(j["clauses"][0]["grade"] == 10);
  CHECK(j["clauses"][0]["threshold_pct"] == 25);
  CHECK(j["notes"].is_array());
  std::vector<std::string> keys;
  const auto ordered = nlohmann::ordered_json::parse(gradeToJson(gradeCn2016(wrist())));
  for (const auto& item : ordered.items()) keys.push_back(item.key());
  CHECK(keys == std::vector<std::string>{"standard", "joint", "directions", "joint_loss_pct",
                                         "contralateral", "contralateral_loss_pct", "net_loss_pct",
                                         "clauses", "notes"});
}

TEST_CASE("cn2016 JSON: a stored exam's sides and the contralateral block") {
  GradeRequest r = wrist();
  r.exam_id = 12;
  r.injured_side = Side::Left;
  r.contralateral_side = Side::Right;
  r.contralateral = wrist().injured;
  r.contralateral->rom_deg["extension"] = 70;
  const auto j = nlohmann::json::parse(gradeToJson(gradeCn2016(r), -1));
  CHECK(j["exam"] == 12);
  CHECK(j["side"] == "left");
  CHECK(j["contralateral"]["side"] == "right");
  CHECK(j["contralateral"]["directions"].size() == 4);
  CHECK(j["contralateral_loss_pct"] == 11.25);  // (20 + 0 + 0 + 25) / 4: flexion 50 → 41–50
  CHECK(j["net_loss_pct"] == 27.5);
}

TEST_CASE("aaos JSON: % of normal, deficits, the contralateral side") {
  GradeRequest r;
  r.standard = Standard::Aaos;
  r.joint = Joint::Elbow;
  r.injured.rom_deg = {{"flexion", 120}, {"extension", -20}};  // 20° short of straight
  r.contralateral = SideReadings{};
  r.contralateral->rom_deg = {{"flexion", 150}, {"extension", 0}};
  const auto j = nlohmann::json::parse(aaosToJson(gradeAaos(r)));
  CHECK(j["standard"] == "aaos");
  REQUIRE(j["directions"].size() == 2);
  CHECK(j["directions"][0]["normal_deg"] == 150);
  CHECK(j["directions"][0]["percent_of_normal"] == 80);
  CHECK(j["directions"][0]["percent_of_contralateral"] == 80);
  CHECK(j["directions"][0]["deficit_deg"].is_null());
  CHECK(j["directions"][1]["percent_of_normal"].is_null());
  CHECK(j["directions"][1]["deficit_deg"] == 20);
  CHECK_FALSE(j["directions"][0]["source"].get<std::string>().empty());
}
