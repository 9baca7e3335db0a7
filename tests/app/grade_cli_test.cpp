// romscope grade from the command line, as an assessor uses it: readings typed in (the standard's
// own wrist example, a contralateral side, muscle grades, predicted SDs), the same as JSON and as
// % of normal; a stored bilateral exam graded by its ID; bad input named, exit 2; a missing exam
// exit 1.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "core/calibration/pointer_file.h"
#include "core/io/recording.h"
#include "core/records/store.h"
#include "core/sim/exam_model.h"
#include "run_romscope.h"
#include "support/measurements.h"

namespace fs = std::filesystem;
using romscope::test::Result;
using romscope::test::runRomscope;
using romscope::test::scratchDir;

namespace {

const std::string kWrist =
    "grade --standard cn2016 --joint wrist "
    "--rom flexion=50,extension=-10,radial_deviation=25,ulnar_deviation=45";

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// one passive trial (tests/support/measurements.h), every frame valid, frames and duration unset
romscope::Measurement passive(romscope::Side side, const std::string& direction, double min_deg,
                              double max_deg, double rom_deg, bool confined) {
  romscope::Measurement m =
      romscope::test::passiveTrial(side, direction, min_deg, max_deg, rom_deg);
  m.confined = confined;
  m.valid_fraction = 1;
  m.frames = 0;
  m.duration_s = 0;
  return m;
}

// A throwaway store with one bilateral right-wrist exam: the right held between 10° and 50° of
// flexion, the left full; and a unilateral exam without passive trials.
fs::path storeWithExams() {
  using namespace romscope;
  const fs::path path = scratchDir() / "grade" / "romscope.db";
  fs::remove_all(path.parent_path());
  fs::create_directories(path.parent_path());
  auto store = Store::open({StoreLocation::Kind::Sqlite, path.string()});
  SubjectRecord s;
  s.id = "G-001";
  store->addSubject(s);
  ExamRecord e;
  e.subject = "G-001";
  e.started_at = "2026-12-15T10:00:00Z";
  e.ended_at = "2026-12-15T10:30:00Z";
  e.joint = Joint::Wrist;
  e.side = Side::Right;
  e.protocol = Protocol::Bilateral;
  e.measurements = {
      passive(Side::Right, "flexion", 10, 50, 40, false),
      passive(Side::Right, "extension", 10, 50, 0, true),
      passive(Side::Right, "ulnar_deviation", -25, 45, 45, false),
      passive(Side::Right, "radial_deviation", -25, 45, 25, false),
      passive(Side::Left, "flexion", -70, 75, 75, false),
      passive(Side::Left, "extension", -70, 75, 70, false),
      passive(Side::Left, "ulnar_deviation", -25, 45, 45, false),
      passive(Side::Left, "radial_deviation", -25, 45, 25, false),
  };
  e.measurements[0].muscle = 4;
  store->saveExam(e);
  e.protocol = Protocol::Unilateral;
  e.measurements.resize(1);
  e.measurements[0].mode = ExamMode::Active;
  store->saveExam(e);
  return path;
}

// Both elbows of a new subject measured passively on the emulator (6 s each): the right first,
// the injured side, with right_extra, the left added to exam 1; then `grade --exam 1 --json`.
nlohmann::json gradeBothElbows(const std::string& name, const std::string& right_extra) {
  const fs::path db = scratchDir() / name / "romscope.db";
  fs::remove_all(db.parent_path());
  auto run = [&](const std::string& args) { return runRomscope(args + " --db " + db.string()); };
  REQUIRE(run("subject add " + name).code == 0);
  const std::string measure =
      "measure --device sim --joint elbow --neutral-seconds 1 --seconds 6 --passive --subject " +
      name + " --output " + (scratchDir() / (name + ".csv")).string();
  Result r = run(measure + " --side right " + right_extra);
  REQUIRE_MESSAGE(r.code == 0, r.err);
  r = run(measure + " --side left --exam 1");
  REQUIRE_MESSAGE(r.code == 0, r.err);
  r = run("grade --exam 1 --json");
  REQUIRE_MESSAGE(r.code == 0, r.err);
  return nlohmann::json::parse(r.out);
}

}  // namespace

TEST_CASE("grade: the standard's wrist example as a table and as JSON") {
  Result r = runRomscope(kWrist);
  REQUIRE_MESSAGE(r.code == 0, r.err);
  CHECK(has(r.out, "CN-2016 C.7: wrist"));
  CHECK(has(r.out, "4 (31–40)"));
  CHECK(has(r.out, "note (2)"));
  CHECK(has(r.out, "joint loss 32.5 %"));
  CHECK(has(r.out, "net loss 32.5 %"));
  CHECK(has(r.out, "clause 5.10.6-11 (grade 10)"));

  r = runRomscope(kWrist + " --json");
  REQUIRE_MESSAGE(r.code == 0, r.err);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["standard"] == "cn2016");
  CHECK(j["joint"] == "wrist");
  REQUIRE(j["directions"].size() == 4);
  CHECK(j["directions"][0]["rom_deg"] == 40);
  CHECK(j["directions"][0]["loss_pct"] == 30);
  CHECK(j["directions"][1]["loss_pct"] == 100);
  CHECK(j["joint_loss_pct"] == 32.5);
  CHECK(j["contralateral_loss_pct"].is_null());
  CHECK(j["net_loss_pct"] == 32.5);
  REQUIRE(j["clauses"].size() == 1);
  CHECK(j["clauses"][0]["clause"] == "5.10.6-11");
}

TEST_CASE("grade: muscle grades, the contralateral side and a borderline reading") {
  Result r = runRomscope(
      "grade --joint ankle --rom dorsiflexion=15.6,plantarflexion=25 --muscle plantarflexion=M4 "
      "--contralateral dorsiflexion=20,plantarflexion=35 --sd dorsiflexion=0.5 --json");
  REQUIRE_MESSAGE(r.code == 0, r.err);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["directions"][0]["loss_pct"] == 0);
  CHECK(j["directions"][0]["borderline"] == true);
  CHECK(j["directions"][0]["borderline_loss_pct"] == nlohmann::json::array({20, 0}));
  CHECK(j["directions"][1]["muscle"] == "M4");
  CHECK(j["directions"][1]["loss_pct"] == 55);  // 21–30 at M4
  CHECK(j["joint_loss_pct"] == 27.5);
  CHECK(j["contralateral_loss_pct"] == 10);
  CHECK(j["net_loss_pct"] == 17.5);
  CHECK(j["clauses"].empty());
  r = runRomscope(
      "grade --joint ankle --rom dorsiflexion=15.6,plantarflexion=25 --sd dorsiflexion=0.5");
  CHECK(has(r.out, "yes: 20 % | 0 % across 15.5°"));
  CHECK(has(r.out, "contralateral: not given"));
  // the elbow from ordinary clinical readings, names and case as typed
  r = runRomscope("grade --joint Elbow --rom Flexion=130,EXTENSION=-20 --json");
  REQUIRE_MESSAGE(r.code == 0, r.err);
  CHECK(nlohmann::json::parse(r.out)["joint_loss_pct"] == 15);
  // the knee's sum
  r = runRomscope("grade --joint knee --rom flexion=100 --rom extension=-15 --json");
  REQUIRE_MESSAGE(r.code == 0, r.err);
  CHECK(nlohmann::json::parse(r.out)["joint_loss_pct"] == 50);
}

TEST_CASE("grade --standard aaos: % of normal per direction") {
  Result r = runRomscope(
      "grade --standard aaos --joint shoulder --rom flexion=90,external_rotation=45 --json");
  REQUIRE_MESSAGE(r.code == 0, r.err);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["standard"] == "aaos");
  REQUIRE(j["directions"].size() == 2);
  CHECK(j["directions"][0]["percent_of_normal"] == 50);
  CHECK(j["directions"][1]["percent_of_normal"] == 50);
  r = runRomscope("grade --standard aaos --joint elbow --rom flexion=120,extension=-15");
  REQUIRE_MESSAGE(r.code == 0, r.err);
  CHECK(has(r.out, "% of normal"));
  CHECK(has(r.out, "80.0"));
}

TEST_CASE("grade: bad input names the argument and exits 2") {
  auto refused = [](const std::string& args, const std::string& named) {
    const Result r = runRomscope("grade " + args);
    CAPTURE(args);
    CAPTURE(r.err);
    CHECK(r.code == 2);
    CHECK(has(r.err, named));
    CHECK(r.out.empty());
  };
  const std::string full = "flexion=50,extension=60,radial_deviation=20,ulnar_deviation=30";
  refused("--joint elbw --rom flexion=100", "--joint");
  refused("--joint wrist --rom " + full + ",pronation=80", "pronation");
  refused("--joint wrist --rom flexion=abc,extension=60,radial_deviation=20,ulnar_deviation=30",
          "flexion=abc");
  refused("--joint wrist --rom " + full + " --muscle flexion=M7", "--muscle");
  refused("--joint wrist --rom " + full + ",flexion=40", "given twice");
  refused("--joint wrist --rom flexion=50", "missing extension");
  refused("--joint wrist --rom " + full + " --sd flexion=-1", "--sd");
  refused("--joint wrist --rom " + full + " --contralateral flexion=50", "contralateral");
  refused("--joint neck --rom flexion=40", "neck");
  refused("--joint wrist --rom flexion", "DIRECTION=VALUE");
  refused("--joint wrist", "--rom");
  refused("--standard ama --joint wrist --rom " + full, "--standard");
  refused("--exam 1 --joint wrist", "--joint");
}

TEST_CASE("grade --exam: a stored bilateral exam, both sides, passive trials") {
  const fs::path db = storeWithExams();
  Result r = runRomscope("grade --exam 1 --db " + db.string() + " --json");
  REQUIRE_MESSAGE(r.code == 0, r.err);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["exam"] == 1);
  CHECK(j["side"] == "right");
  CHECK(j["joint"] == "wrist");
  CHECK(j["directions"][0]["reading_deg"] == 50);
  CHECK(j["directions"][0]["rom_deg"] == 40);
  CHECK(j["directions"][0]["muscle"] == "M4");
  CHECK(j["directions"][0]["loss_pct"] == 47);  // 31–40 at M4
  CHECK(j["directions"][1]["loss_pct"] == 100);
  CHECK(j["joint_loss_pct"] == 36.75);
  CHECK(j["contralateral"]["side"] == "left");
  CHECK(j["contralateral_loss_pct"] == 0);
  CHECK(j["net_loss_pct"] == 36.75);
  r = runRomscope("grade --exam 1 --db " + db.string());
  REQUIRE_MESSAGE(r.code == 0, r.err);
  CHECK(has(r.out, "right wrist, exam 1"));
  CHECK(has(r.out, "contralateral left wrist"));
  r = runRomscope("grade --exam 1 --standard aaos --db " + db.string() + " --json");
  REQUIRE_MESSAGE(r.code == 0, r.err);
  // AAOS reads the end position from neutral (50° of flexion; no note (2) arc) against the
  // contralateral's 75°
  CHECK(nlohmann::json::parse(r.out)["directions"][0]["percent_of_contralateral"] ==
        doctest::Approx(66.67));
  // no such exam; an exam without passive trials
  r = runRomscope("grade --exam 99 --db " + db.string());
  CHECK(r.code == 1);
  CHECK(has(r.err, "no exam 99"));
  r = runRomscope("grade --exam 2 --db " + db.string());
  CHECK(r.code == 1);
  CHECK(has(r.err, "no passive trial"));
}

TEST_CASE("grade --exam: both elbows measured passively on the emulator, then graded") {
  const auto j = gradeBothElbows("grade_sim", "--protocol bilateral --muscle flexion=M4");
  CHECK(j["side"] == "right");
  const auto& flexion = j["directions"][0];
  CHECK(flexion["direction"] == "flexion");
  CHECK(flexion["reading_deg"].get<double>() > 90);  // the emulator flexes past 120° by 6 s
  CHECK(flexion["rom_deg"].get<double>() ==
        doctest::Approx(flexion["reading_deg"].get<double>() - 90).epsilon(0.001));
  CHECK(flexion["muscle"] == "M4");
  CHECK(flexion["sd_deg"].get<double>() > 0);
  CHECK(j["directions"][1]["reading_deg"].get<double>() < 10);  // it extends fully
  CHECK(j["contralateral"]["side"] == "left");
  const double net = j["joint_loss_pct"].get<double>() - j["contralateral_loss_pct"].get<double>();
  CHECK(j["net_loss_pct"].get<double>() == doctest::Approx(std::max(0.0, net)));
}

TEST_CASE(
    "grade --exam: an injured right elbow (the emulator at half its reach) against the left") {
  const auto j = gradeBothElbows("grade_injured", "--reach-percent 50");
  // half the normal 150° (read on carriers strapped on 25° off, without a calibration: a few
  // degrees less), against the left's 90 % of it
  const double injured = j["directions"][0]["reading_deg"].get<double>();
  const double healthy = j["contralateral"]["directions"][0]["reading_deg"].get<double>();
  CHECK(injured > 60);
  CHECK(injured < 80);
  CHECK(healthy - injured > 40);
  CHECK(j["joint_loss_pct"].get<double>() > j["contralateral_loss_pct"].get<double>());
  CHECK(j["net_loss_pct"].get<double>() >= 25);  // a clause of the standard is reached
  CHECK(runRomscope("measure --device sim --joint elbow --reach-percent 101 --output -").code ==
        2);  // out of range
}

TEST_CASE("grade --rom: a reading past half a turn, or not finite, is refused with the range") {
  auto refused = [](const std::string& args, const std::string& item) {
    const Result r = runRomscope("grade --joint elbow " + args);
    CAPTURE(args);
    CAPTURE(r.err);
    CHECK(r.code == 2);
    CHECK(has(r.err, item));
    CHECK(has(r.err, "from -180 to 180°"));
    CHECK(r.out.empty());
  };
  refused("--rom flexion=1e300,extension=0", "--rom: flexion=1e300");
  refused("--rom flexion=nan,extension=0", "flexion=nan");
  refused("--rom flexion=120,extension=-181", "extension=-181");
  refused(
      "--rom flexion=120,extension=0 --contralateral "
      "flexion=inf,extension=0",
      "--contralateral: flexion=inf");
  const Result sd = runRomscope(
      "grade --joint elbow --rom flexion=120,extension=0 --sd "
      "flexion=1e9");
  CHECK(sd.code == 2);
  CHECK(has(sd.err, "--sd: flexion=1e9"));
  CHECK(has(sd.err, "from 0 to 90°"));
  const Result ok = runRomscope("grade --joint elbow --rom flexion=180,extension=0");
  CAPTURE(ok.err);
  CHECK(ok.code == 0);
}

namespace {

// The calibration session of `romscope sim --joint knee --side right --seed 5
// --calibration-session` (the pointer-session workflow, docs/cli.md §2.8.2), recorded straight from
// the simulator as a Polaris records it (the strays only), then calibrated with the emulator's
// pointer (its tip known): the CAL.json's path.
std::string calibrateSeed5Knee(const fs::path& dir) {
  romscope::ExamConfig cfg;
  cfg.joint = romscope::Joint::Knee;
  cfg.side = romscope::Side::Right;
  cfg.calibration_session = true;
  cfg.misalign_deg = 25;
  cfg.misalign_seed = cfg.landmark_seed = cfg.seed = 5;
  romscope::ExamSimulator sim(cfg);
  const double exam_start_s = sim.schedule().exam.start_s;
  const fs::path session = dir / "session.rsrec";
  {
    romscope::RecordingWriter w(session, {"test emulator", "", 60, ""});
    romscope::SimFrame s;
    while (sim.next(&s) && s.time_s < exam_start_s) {
      romscope::TrackerFrame f;
      f.device_frame = static_cast<std::uint32_t>(s.frame);
      f.host_time_ns = static_cast<std::int64_t>(s.time_s * 1e9);
      f.stray_count = static_cast<std::uint8_t>(s.stray_count);
      for (int i = 0; i < s.stray_count; ++i) {
        const auto& p = s.strays[static_cast<std::size_t>(i)];
        auto& m = f.strays[static_cast<std::size_t>(i)];
        m.x_mm = static_cast<float>(p.x()), m.y_mm = static_cast<float>(p.y());
        m.z_mm = static_cast<float>(p.z());
      }
      w.append(f);
    }
    w.flush();
  }
  romscope::PointerDefinition pointer;
  pointer.carrier = romscope::ExamConfig::defaultPointer();
  pointer.tip_mm = Eigen::Vector3d::Zero();
  romscope::writePointer(dir / "pointer.json", pointer);
  REQUIRE(
      runRomscope("sim --joint knee --side right --seed 5 --write-static " + dir.string()).code ==
      0);
  const std::string cal = (dir / "cal.json").string();
  const Result r =
      runRomscope("calibrate " + session.string() + " --markerset " +
                  (dir / "markerset.json").string() + " --pointer " +
                  (dir / "pointer.json").string() + " --joint knee --side right --output " + cal);
  REQUIRE_MESSAGE(r.code == 0, r.err);
  return cal;
}

std::string oneDecimal(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

}  // namespace

TEST_CASE("the calibrated seed-5 knee reads one flexion and one extension everywhere") {
  const fs::path dir = scratchDir() / "grade_seed5_knee";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string cal = calibrateSeed5Knee(dir);
  const std::string db = " --db " + (dir / "romscope.db").string();
  REQUIRE(runRomscope("subject add K5" + db).code == 0);
  Result r = runRomscope("measure --device sim --seed 5 --calibration " + cal +
                         " --joint knee --side right --seconds 9 --passive --subject K5 --output " +
                         (dir / "knee.csv").string() + db);
  REQUIRE_MESSAGE(r.code == 0, r.err);
  // the grading's readings
  r = runRomscope("grade --exam 1 --json" + db);
  REQUIRE_MESSAGE(r.code == 0, r.err);
  const auto grade = nlohmann::json::parse(r.out);
  REQUIRE(grade["directions"].size() == 2);
  const double flexion = grade["directions"][0]["reading_deg"].get<double>();
  const double extension = grade["directions"][1]["reading_deg"].get<double>();
  MESSAGE("flexion " << flexion << ", extension " << extension);
  CHECK(flexion > 110);
  CHECK(extension < -0.5);  // this knee never quite straightens: an extension deficit
  CHECK_FALSE(grade["directions"][1]["confined"].get<bool>());  // the knee has no note (2)
  // exam show: the same numbers, no confinement
  r = runRomscope("exam show 1" + db);
  REQUIRE_MESSAGE(r.code == 0, r.err);
  CHECK(has(r.out, oneDecimal(flexion) + "°"));
  CHECK(has(r.out, oneDecimal(extension) + "°"));
  CHECK_FALSE(has(r.out, "confined"));
  // the stored reading (exam show --json, exam export)
  r = runRomscope("exam show 1 --json" + db);
  REQUIRE_MESSAGE(r.code == 0, r.err);
  const nlohmann::json shown = nlohmann::json::parse(r.out);  // kept: the loop reads into it
  for (const auto& m : shown["measurements"]) {
    const double want = m["direction"] == "flexion" ? flexion : extension;
    CHECK(m["rom_deg"].get<double>() == doctest::Approx(want).epsilon(0.001));
    CHECK_FALSE(m["confined"].get<bool>());
  }
  // history
  r = runRomscope("history --subject K5 --joint knee --side right --json" + db);
  REQUIRE_MESSAGE(r.code == 0, r.err);
  const nlohmann::json history = nlohmann::json::parse(r.out);
  for (const auto& p : history["points"]) {
    const double want = p["direction"] == "flexion" ? flexion : extension;
    CHECK(p["rom_deg"].get<double>() == doctest::Approx(want).epsilon(0.001));
  }
}
