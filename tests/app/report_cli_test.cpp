// The report as an assessor uses it: two stored bilateral exams of one subject (elbow, knee) →
// `romscope report` in English and Chinese → the PDF read back with poppler (pdftotext,
// pdffonts, pdfinfo, pdftoppm) → `romscope verify`, which must catch an edited recording and an
// edited exam. Bad input gets a message and the documented exit code.
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "core/exam/direction.h"
#include "core/exam/trial_trace.h"
#include "core/grading/exam_grading.h"
#include "core/io/sha256.h"
#include "core/records/store.h"
#include "run_romscope.h"
#include "support/measurements.h"
#include "support/negative_zero.h"

namespace fs = std::filesystem;
using namespace romscope;
using romscope::test::Result;
using romscope::test::scratchDir;
using romscope::test::showsNegativeZero;
using romscope::test::slurp;
using romscope::test::spit;

namespace {

const fs::path& dir() {
  static const fs::path path = [] {
    const fs::path p = scratchDir() / "report";
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
  }();
  return path;
}

fs::path db() {
  return dir() / "report.db";
}

Result run(const std::string& args) {
  return romscope::test::runRomscope(args + " --db " + db().string());
}

// A shell command's standard output (poppler's tools).
std::string tool(const std::string& command) {
  const fs::path out = dir() / "tool.txt";
  const int status = std::system((command + " >" + out.string() + " 2>&1").c_str());
  REQUIRE_MESSAGE(status == 0, command << " failed (poppler-utils is installed by "
                                          "install-debian-packages.sh --test): "
                                       << slurp(out));
  return slurp(out);
}

// one passive trial (tests/support/measurements.h)
Measurement trial(Side side, const char* direction, double min_deg, double max_deg,
                  double rom_deg) {
  return romscope::test::passiveTrial(side, direction, min_deg, max_deg, rom_deg);
}

ExamRecord bilateral(Joint joint, Side injured, double flexion, double contra_flexion,
                     const fs::path& recording) {
  ExamRecord e;
  e.subject = "R-001";
  e.started_at = "2026-12-15T10:00:00Z";
  e.ended_at = "2026-12-15T10:20:00Z";
  e.examiner = "Dr. Zhou";
  e.joint = joint;
  e.side = injured;
  e.protocol = Protocol::Bilateral;
  e.device = {"Polaris Spectra", "P6-01234", "Polaris Spectra Rev 007.000"};
  e.software_version = "0.1.0";
  e.carriers_json = R"({"carriers": [{"name": "thigh", "markers_mm": [[0,0,0],[80,0,0],[0,60,0]]},
                                     {"name": "shank", "markers_mm": [[0,0,0],[70,0,0],[0,50,0]]}]})";
  const Side other = otherSide(injured);
  for (const auto& [side, flex] : {std::pair{injured, flexion}, std::pair{other, contra_flexion}}) {
    Measurement f = trial(side, "flexion", -3, flex, flex);
    if (side == injured) f.muscle = 4;
    e.measurements.push_back(f);
    e.measurements.push_back(trial(side, "extension", -3, flex, 3));
    TraceBuilder trace;  // the trial's angle–time trace: flexion up to its peak and back
    trace.reset(side, ExamMode::Passive, "2026-12-15T10:00:00Z");
    for (int i = 0; i <= 600; ++i) {
      const double s = (1 - std::cos(2 * M_PI * i / 600.0)) / 2;
      trace.add(i / 60.0, {-3 + (flex + 3) * s, 5 * s, -2 * s}, true);
    }
    e.traces.push_back(trace.trace());
  }
  spit(recording, "romscope recording of " + recording.filename().string());
  e.recordings.push_back({recording.string(), sha256File(recording), 600});
  return e;
}

struct Exams {
  std::int64_t elbow = 0, knee = 0, other_subject = 0, ungraded = 0;
  fs::path elbow_recording;
};

const Exams& exams() {
  static const Exams ids = [] {
    Exams out;
    auto store = Store::open(StoreLocation{StoreLocation::Kind::Sqlite, db().string()});
    SubjectRecord s;
    s.id = "R-001";
    s.name = "王五";
    s.sex = 'M';
    s.birth_year = 1975;
    store->addSubject(s);
    s.id = "R-002";
    s.name.reset();
    store->addSubject(s);
    out.elbow_recording = dir() / "elbow.rsrec";
    out.elbow =
        store->saveExam(bilateral(Joint::Elbow, Side::Right, 121, 146, out.elbow_recording));
    out.knee = store->saveExam(bilateral(Joint::Knee, Side::Left, 95, 140, dir() / "knee.rsrec"));
    ExamRecord other = bilateral(Joint::Elbow, Side::Left, 140, 140, dir() / "other.rsrec");
    other.subject = "R-002";
    other.traces.clear();  // as an exam saved before traces were kept
    out.other_subject = store->saveExam(other);
    ExamRecord active = bilateral(Joint::Elbow, Side::Left, 140, 140, dir() / "active.rsrec");
    for (Measurement& m : active.measurements) m.mode = ExamMode::Active;
    out.ungraded = store->saveExam(active);
    return out;
  }();
  return ids;
}

std::string pct(double v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.0f %%", v);
  return buf;
}

// The fraction of dark pixels of page 1 rendered in grey (a PGM from pdftoppm).
double inkOfPageOne(const fs::path& pdf) {
  const fs::path stem = dir() / "page";
  tool("pdftoppm -r 30 -gray -f 1 -l 1 -singlefile " + pdf.string() + " " + stem.string());
  std::ifstream in(stem.string() + ".pgm", std::ios::binary);
  std::string magic;
  int w = 0, h = 0, max = 0;
  in >> magic >> w >> h >> max;
  in.get();
  REQUIRE(magic == "P5");
  std::vector<unsigned char> px(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  in.read(reinterpret_cast<char*>(px.data()), static_cast<std::streamsize>(px.size()));
  std::size_t dark = 0;
  for (unsigned char p : px) dark += p < 160 ? 1 : 0;
  return static_cast<double>(dark) / static_cast<double>(px.size());
}

}  // namespace

TEST_CASE("report: two bilateral joints in English and Chinese, the numbers, fonts embedded, A4") {
  const Exams& ids = exams();
  const std::string both = std::to_string(ids.elbow) + " " + std::to_string(ids.knee);
  const fs::path en = dir() / "en.pdf", zh = dir() / "zh.pdf", settings = dir() / "settings.json";
  spit(settings,
       R"({"institution": "华东司法鉴定中心", "examiner": "周医生", "reviewer": "Dr. Wang"})");
  Result r =
      run("report " + both + " --output " + en.string() + " --settings " + settings.string());
  REQUIRE_MESSAGE(r.code == 0, r.err);
  r = run("report " + both + " --lang zh --output " + zh.string() + " --settings " +
          settings.string());
  REQUIRE_MESSAGE(r.code == 0, r.err);

  // what the grading gives is what the page says
  auto store = Store::open(StoreLocation{StoreLocation::Kind::Sqlite, db().string()});
  const GradeResult elbow =
      gradeCn2016(gradeRequestFromExam(*store->exam(ids.elbow), Standard::Cn2016));
  const GradeResult knee =
      gradeCn2016(gradeRequestFromExam(*store->exam(ids.knee), Standard::Cn2016));
  REQUIRE(elbow.net_loss_pct > 0);

  const std::string text = tool("pdftotext -layout " + en.string() + " -");
  for (const std::string& s : {std::string("Joint range-of-motion examination report"),
                               std::string("R-001"),
                               std::string("王五"),
                               std::string("121.0"),
                               std::string("146.0"),
                               std::string("95.0"),
                               std::string("elbow"),
                               std::string("knee"),
                               std::string("Net loss"),
                               std::string("P6-01234"),
                               pct(elbow.net_loss_pct),
                               pct(knee.injured.joint_loss_pct),
                               std::string("周医生"),
                               std::string("Dr. Wang"),
                               std::string("华东司法鉴定中心"),
                               std::string("Data SHA-256"),
                               sha256File(ids.elbow_recording),
                               std::string("Angle–time plot of each trial"),
                               std::string("Right · Passive · trial 1 · 10.0 s"),
                               std::string("flexion 121.0°"),
                               std::string("flexion 146.0°"),
                               std::string("extension 3.0°")})
    CHECK_MESSAGE(text.find(s) != std::string::npos, "missing: " << s);
  const std::string zh_text = tool("pdftotext -layout " + zh.string() + " -");
  for (const char* s : {"关节活动度检查报告", "王五", "肘关节", "膝关节", "屈曲", "伸展",
                        "关节功能丧失", "净丧失", "伤侧", "健侧", "签名", "121.0",
                        "各次测量的角度–时间曲线", "右 · 被动 · 第1次 · 10.0 秒", "屈曲 121.0°"})
    CHECK_MESSAGE(zh_text.find(s) != std::string::npos, "missing: " << s);

  for (const fs::path& pdf : {en, zh}) {
    CAPTURE(pdf.string());
    std::istringstream fonts(tool("pdffonts " + pdf.string()));
    std::string line;
    int rows = 0;
    for (int n = 0; std::getline(fonts, line); ++n) {
      if (n < 2 || line.empty()) continue;  // the header and its rule
      std::istringstream words(line);
      std::vector<std::string> w;
      for (std::string t; words >> t;) w.push_back(t);
      REQUIRE(w.size() >= 6);
      CHECK_MESSAGE(w[w.size() - 5] == "yes", "not embedded: " << line);  // emb
      CHECK_MESSAGE(w[w.size() - 4] == "yes", "not a subset: " << line);  // sub
      CHECK_MESSAGE(w[w.size() - 3] == "yes", "no ToUnicode: " << line);  // uni
      ++rows;
    }
    CHECK(rows >= 2);
    const std::string info = tool("pdfinfo " + pdf.string());
    CHECK(info.find("595.276 x 841.89 pts (A4)") != std::string::npos);
    CHECK(info.find("romscope-report exam=" + std::to_string(ids.elbow) + "," +
                    std::to_string(ids.knee)) != std::string::npos);
    CHECK(fs::file_size(pdf) < 1024 * 1024);
    const double ink = inkOfPageOne(pdf);
    CHECK(ink > 0.02);  // text, tables and the chart are on the page
    CHECK(ink < 0.5);
  }
  CHECK(zh_text.find("Dr. Wang") != std::string::npos);
  // the clauses reached, each in the report's language
  REQUIRE_FALSE(knee.clauses.empty());
  CHECK(zh_text.find("除踝关节外的一个肢体大关节") != std::string::npos);
  CHECK(zh_text.find("one large limb joint") == std::string::npos);
  CHECK(text.find("one large limb joint other than the ankle") != std::string::npos);
}

TEST_CASE("verify: a report matches until a recording or the exam is edited") {
  const Exams& ids = exams();
  const fs::path pdf = dir() / "verify.pdf";
  REQUIRE(run("report " + std::to_string(ids.elbow) + " --output " + pdf.string()).code == 0);
  Result r = run("verify " + pdf.string());
  CHECK_MESSAGE(r.code == 0, r.out);
  CHECK(r.out.find("VERIFIED") != std::string::npos);

  const std::string original = slurp(ids.elbow_recording);
  spit(ids.elbow_recording, original + "x");
  r = run("verify " + pdf.string());
  CHECK(r.code == 1);
  CHECK(r.out.find("CHANGED (SHA-256 now") != std::string::npos);
  CHECK(r.out.find("DOES NOT MATCH") != std::string::npos);
  spit(ids.elbow_recording, original);
  CHECK(run("verify " + pdf.string()).code == 0);

  {  // a measurement changed through the store (audited, but no longer what was reported)
    auto store = Store::open(StoreLocation{StoreLocation::Kind::Sqlite, db().string()});
    ExamRecord e = *store->exam(ids.elbow);
    e.measurements.front().rom_deg += 5;
    store->updateExam(e);
  }
  r = run("verify " + pdf.string());
  CHECK(r.code == 1);
  CHECK(r.out.find("CHANGED since the report was made") != std::string::npos);
}

TEST_CASE("report and verify: bad input gets a message and the exit code") {
  const Exams& ids = exams();
  const std::string elbow = std::to_string(ids.elbow);
  const fs::path out = dir() / "bad.pdf";
  Result r = run("report 999 --output " + out.string());
  CHECK(r.code == 1);
  CHECK(r.err.find("no exam 999") != std::string::npos);
  r = run("report " + elbow + " --lang fr --output " + out.string());
  CHECK(r.code == 2);
  CHECK(r.err.find("--lang") != std::string::npos);
  CHECK(run("report " + elbow + " --standard ama --output " + out.string()).code == 2);
  r = run("report " + elbow + " " + std::to_string(ids.other_subject) + " --output " +
          out.string());
  CHECK(r.code == 2);
  CHECK(r.err.find("one subject") != std::string::npos);
  CHECK(run("report " + elbow + " " + elbow + " --output " + out.string()).code == 2);
  r = run("report " + elbow + " --output " + (dir() / "missing" / "x.pdf").string());
  CHECK(r.code == 1);
  CHECK(r.err.find("cannot be written") != std::string::npos);
  const fs::path settings = dir() / "bad_settings.json";
  spit(settings, R"({"institution": "X", "signature": "Y"})");
  r = run("report " + elbow + " --settings " + settings.string() + " --output " + out.string());
  CHECK(r.code == 1);
  CHECK(r.err.find("unknown field \"signature\"") != std::string::npos);
  spit(settings, R"({"institution": 3})");
  CHECK(run("report " + elbow + " --settings " + settings.string() + " --output " + out.string())
            .code == 1);

  // active trials only: no passive ROM to grade; the report is still made and says why
  r = run("report " + std::to_string(ids.ungraded) + " --output " + out.string());
  CHECK(r.code == 0);
  CHECK(r.err.find("not graded") != std::string::npos);
  CHECK(tool("pdftotext " + out.string() + " -").find("Not graded") != std::string::npos);

  // an exam without traces (saved before they were kept) says so where the plots would be
  r = run("report " + std::to_string(ids.other_subject) + " --output " + out.string());
  CHECK(r.code == 0);
  const std::string untraced = tool("pdftotext " + out.string() + " -");
  CHECK(untraced.find("No angle–time trace was kept") != std::string::npos);
  CHECK(untraced.find("trial 1 ·") == std::string::npos);

  const fs::path not_pdf = dir() / "not.pdf", plain = dir() / "plain.pdf";
  spit(not_pdf, "hello");
  r = run("verify " + not_pdf.string());
  CHECK(r.code == 1);
  CHECK(r.err.find("is not a PDF") != std::string::npos);
  spit(plain, "%PDF-1.4\n%%EOF\n");
  r = run("verify " + plain.string());
  CHECK(r.code == 1);
  CHECK(r.err.find("no romscope report stamp") != std::string::npos);
  CHECK(run("verify " + (dir() / "absent.pdf").string()).code == 1);
}

namespace {

// A right elbow measured without a calibration, its carriers 25° off: the carrying angle swings
// 16° while the elbow flexes to 130°; forearm rotation measured too.
std::int64_t misalignedElbow() {
  ExamRecord e = bilateral(Joint::Elbow, Side::Right, 130, 140, dir() / "misaligned.rsrec");
  e.protocol = Protocol::Unilateral;
  std::erase_if(e.measurements, [](const Measurement& m) { return m.side == Side::Left; });
  e.measurements.push_back(trial(Side::Right, "pronation", -40, 60, 60));
  e.measurements.push_back(trial(Side::Right, "supination", -40, 60, 40));
  const JointPreset p = jointPreset(Joint::Elbow, Side::Right, AngleMode::Isb);
  TraceBuilder trace;
  trace.reset(Side::Right, ExamMode::Passive, "2026-12-15T10:00:00Z");
  for (int i = 0; i <= 600; ++i) {
    const double s = i / 600.0;
    std::array<double, 3> deg{};
    for (std::size_t k = 0; k < 3; ++k) {
      if (p.angles[k].name == "flexion/extension") deg[k] = -3 + 133 * s;
      if (p.angles[k].name == "carrying angle") deg[k] = 17 + 16 * s;
      if (p.angles[k].name == "pronation/supination") deg[k] = -40 + 100 * s;
    }
    trace.add(i / 60.0, deg, true);
  }
  e.traces = {trace.trace()};
  auto store = Store::open(StoreLocation{StoreLocation::Kind::Sqlite, db().string()});
  return store->saveExam(e);
}

}  // namespace

TEST_CASE("report --standard aaos: AAOS's method and columns, forearm rotation graded") {
  exams();  // the store and its subjects
  const std::string id = std::to_string(misalignedElbow());
  const fs::path out = dir() / "aaos.pdf";
  Result r = run("report " + id + " --standard aaos --output " + out.string());
  REQUIRE_MESSAGE(r.code == 0, r.err);
  const std::string text = tool("pdftotext -layout " + out.string() + " -");
  CHECK(text.find("Grading: AAOS") != std::string::npos);
  CHECK(text.find("CN-2016 Appendix C.7: passive ROM") == std::string::npos);
  CHECK(text.find("AAOS normal") != std::string::npos);
  CHECK(text.find("Deficit") != std::string::npos);
  CHECK(text.find("Band") == std::string::npos);  // no CN-2016 columns of dashes
  CHECK(text.find("Loss %") == std::string::npos);
  // pronation 60° of 80°, supination 40° of 80°: graded, not refused
  CHECK(text.find("75") != std::string::npos);
  CHECK(r.err.find("not graded") == std::string::npos);
  r = run("grade --exam " + id + " --standard aaos");
  REQUIRE_MESSAGE(r.code == 0, r.err);
  CHECK(r.out.find("pronation") != std::string::npos);
  CHECK(r.out.find("supination") != std::string::npos);
}

TEST_CASE("report and grade: an uncalibrated exam whose carrying angle swung is flagged") {
  exams();
  const std::string id = std::to_string(misalignedElbow());
  const fs::path out = dir() / "misaligned.pdf";
  Result r = run("report " + id + " --output " + out.string());
  REQUIRE_MESSAGE(r.code == 0, r.err);
  const std::string text = tool("pdftotext -layout " + out.string() + " -");
  CHECK(text.find("probably misaligned") != std::string::npos);
  CHECK(text.find("uncertain") != std::string::npos);  // the direction's mark (it may wrap)
  r = run("report " + id + " --lang zh --output " + out.string());
  REQUIRE_MESSAGE(r.code == 0, r.err);
  const std::string zh = tool("pdftotext -layout " + out.string() + " -");
  CHECK(zh.find("解剖标定可消除") != std::string::npos);
  CHECK(zh.find("读数不确定") != std::string::npos);
  r = run("grade --exam " + id);
  REQUIRE_MESSAGE(r.code == 0, r.err);
  CHECK(r.out.find("reading uncertain") != std::string::npos);
  CHECK(r.out.find("probably misaligned with the anatomy") != std::string::npos);
  r = run("grade --exam " + id + " --json");
  REQUIRE_MESSAGE(r.code == 0, r.err);
  CHECK(nlohmann::json::parse(r.out)["directions"][0]["reading_uncertain"] == true);
}

TEST_CASE("report: a reading of -0.02° is written 0.0, never -0.0, in the tables and the trials") {
  CHECK(showsNegativeZero("min -0.0 max"));  // the check itself
  CHECK(
      showsNegativeZero("ROM \xE2\x88\x92"
                        "0\xC2\xB0"));
  CHECK_FALSE(showsNegativeZero("2026-05-01 -0.02 -10 0.0"));
  exams();
  // the extension never reached neutral by 0.02° (a confined reading of -0.02°); the flexion
  // trials start 0.02° below neutral
  ExamRecord e = bilateral(Joint::Elbow, Side::Right, 121, 146, dir() / "near_zero.rsrec");
  for (Measurement& m : e.measurements) {
    m.min_deg = -0.02;
    if (m.direction != "extension") continue;
    m.min_deg = 0.02;
    m.rom_deg = 0;
    m.confined = true;
  }
  REQUIRE(storedReadingDeg(e.measurements[1]) == doctest::Approx(-0.02));
  const std::string id = std::to_string(
      Store::open(StoreLocation{StoreLocation::Kind::Sqlite, db().string()})->saveExam(e));
  for (const char* args : {"", " --standard aaos", " --lang zh"}) {
    const std::string options = args;
    CAPTURE(options);
    const fs::path out = dir() / "near_zero.pdf";
    const Result r = run("report " + id + args + " --output " + out.string());
    REQUIRE_MESSAGE(r.code == 0, r.err);
    const std::string text = tool("pdftotext -layout " + out.string() + " -");
    CHECK(text.find("121.0") != std::string::npos);  // the tables are there
    CHECK_FALSE(showsNegativeZero(text));
  }
}
