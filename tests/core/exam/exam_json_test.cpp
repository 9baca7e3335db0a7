// The exam record as JSON and CSV: the fields of docs/cli.md §2.2, muscle grades as "M4" or null,
// the calibration and carriers embedded only in the full export, CSV quoting.
#include "core/exam/exam_json.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

using namespace romscope;

namespace {

ExamRecord sample() {
  ExamRecord e;
  e.id = 7;
  e.subject = "P,1";
  e.started_at = "2026-12-15T10:00:00Z";
  e.ended_at = "2026-12-15T10:20:00Z";
  e.joint = Joint::Wrist;
  e.side = Side::Left;
  e.protocol = Protocol::Bilateral;
  e.device = {"Polaris Vega", "P9-1", "007"};
  e.calibration.json = R"({"version": 1})";
  e.calibration.sha256 = "ab";
  e.carriers_json = R"({"carriers": []})";
  Measurement m;
  m.side = Side::Left;
  m.direction = "flexion";
  m.mode = ExamMode::Passive;
  m.trial = 2;
  m.min_deg = 10.00049;
  m.max_deg = 50;
  m.rom_deg = 50;  // the reading: the end position from the zero
  m.sd_deg = 0.31;
  m.muscle = 4;
  m.valid_fraction = 0.98765;
  m.frames = 600;
  e.measurements.push_back(m);
  m.direction = "extension";
  m.rom_deg = -10.00049;  // never reached neutral: note (2)
  m.confined = true;
  m.muscle.reset();
  e.measurements.push_back(m);
  e.recordings.push_back({"/data/a.rsrec", "cd", 600});
  return e;
}

}  // namespace

TEST_CASE("exam JSON carries the contract's fields") {
  const auto j = nlohmann::json::parse(examToJson(sample()));
  CHECK(j["id"] == 7);
  CHECK(j["subject"] == "P,1");
  CHECK(j["joint"] == "wrist");
  CHECK(j["side"] == "left");
  CHECK(j["protocol"] == "bilateral");
  CHECK(j["device"]["serial"] == "P9-1");
  CHECK(j["calibration"]["sha256"] == "ab");
  CHECK_FALSE(j["calibration"].contains("content"));
  CHECK_FALSE(j.contains("carriers"));
  REQUIRE(j["measurements"].size() == 2);
  const auto& m = j["measurements"][0];
  CHECK(m["direction"] == "flexion");
  CHECK(m["mode"] == "passive");
  CHECK(m["trial"] == 2);
  CHECK(m["min_deg"].get<double>() == doctest::Approx(10.0));  // 0.001° in files
  CHECK(m["rom_deg"].get<double>() == 50);
  CHECK(m["muscle"] == "M4");
  CHECK(j["measurements"][1]["muscle"].is_null());
  CHECK(j["measurements"][1]["confined"] == true);
  CHECK(j["recordings"][0]["frames"] == 600);
}

TEST_CASE("the full export embeds the calibration and the carriers") {
  const auto j = nlohmann::json::parse(examToJson(sample(), 2, true));
  CHECK(j["calibration"]["content"]["version"] == 1);
  CHECK(j["carriers"].contains("carriers"));
  ExamRecord none = sample();
  none.calibration.json.clear();
  CHECK(nlohmann::json::parse(examToJson(none))["calibration"].is_null());
  CHECK(j["other_side_calibration"].is_null());  // the other side measured without one
}

TEST_CASE("a bilateral exam's other side shows its own calibration") {
  ExamRecord e = sample();
  e.other_side_calibration = calibrationUsed(R"({"version": 1, "side": "right"})");
  const auto j = nlohmann::json::parse(examToJson(e, 2, true));
  CHECK(j["calibration"]["sha256"] == "ab");
  CHECK(j["other_side_calibration"]["sha256"] == e.other_side_calibration.sha256);
  CHECK(j["other_side_calibration"]["content"]["side"] == "right");
  CHECK(&calibrationOf(e, Side::Left) == &e.calibration);
  CHECK(&calibrationOf(e, Side::Right) == &e.other_side_calibration);
  CHECK(
      calibrationMismatch(Side::Right, e.other_side_calibration, e.other_side_calibration).empty());
  CHECK(calibrationMismatch(Side::Right, {}, {}).empty());
  CHECK(calibrationMismatch(Side::Right, e.other_side_calibration, {}) ==
        "the right side's trials so far were measured with calibration " +
            e.other_side_calibration.sha256.substr(0, 16) +
            "…, this one with no calibration (carrier-relative angles)");
}

TEST_CASE("exam CSV: one row per measurement, quoted where needed") {
  const std::string csv = examToCsv(sample());
  CHECK(csv.rfind("exam,subject,started_at,joint,side,direction,mode,trial,min_deg,max_deg,"
                  "rom_deg,confined,sd_deg,muscle,valid_fraction,frames\n",
                  0) == 0);
  CHECK(csv.find("7,\"P,1\",2026-12-15T10:00:00Z,wrist,left,flexion,passive,2,10.000,50.000,"
                 "50.000,0,0.310,M4,0.9877,600\n") != std::string::npos);
  CHECK(csv.find(",extension,passive,2,10.000,50.000,-10.000,1,0.310,,0.9877,600\n") !=
        std::string::npos);
}

TEST_CASE("exam JSON and CSV of an exam saved before the reading was the end position") {
  ExamRecord e = sample();  // rom_deg then held the arc, and 0 where note (2) confined it
  e.measurements[0].min_deg = e.measurements[1].min_deg = 10;
  e.measurements[0].rom_deg = 40;
  e.measurements[1].rom_deg = 0;
  const auto j = nlohmann::json::parse(examToJson(e));
  CHECK(j["measurements"][0]["rom_deg"].get<double>() == 50);
  CHECK(j["measurements"][1]["rom_deg"].get<double>() == -10);
  CHECK(j["measurements"][1]["confined"] == true);
  const std::string csv = examToCsv(e);
  CHECK(csv.find(",flexion,passive,2,10.000,50.000,50.000,0,") != std::string::npos);
  CHECK(csv.find(",extension,passive,2,10.000,50.000,-10.000,1,") != std::string::npos);
}
