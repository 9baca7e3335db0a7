// The report as a Chinese-reading assessor gets it (issue 18, items 10 and 11): no English label
// left in `report --lang zh` (codes only beside a Chinese label), one examiner everywhere (the
// settings' where given), a calibrated exam's carriers and zero stated in the method, a joint's
// trace plots on one y-scale, and no heading left alone at the foot of a page.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "core/exam/trial_trace.h"
#include "core/records/store.h"
#include "run_romscope.h"
#include "support/measurements.h"

namespace fs = std::filesystem;
using namespace romscope;
using romscope::test::Result;
using romscope::test::scratchDir;
using romscope::test::slurp;
using romscope::test::spit;

namespace {

const fs::path& dir() {
  static const fs::path path = [] {
    const fs::path p = scratchDir() / "report_language";
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
  }();
  return path;
}

std::string dbArg() {
  return " --db " + (dir() / "store.db").string();
}

std::string tool(const std::string& command) {
  const fs::path out = dir() / "tool.txt";
  const int status = std::system((command + " >" + out.string() + " 2>&1").c_str());
  REQUIRE_MESSAGE(status == 0, command << " failed: " << slurp(out));
  return slurp(out);
}

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

// A CAL.json as romscope calibrate writes it, reduced to what the report reads.
std::string calibrationJson(Side side) {
  const std::string s = side == Side::Right ? "right" : "left";
  return R"json({"version": 1, "segments": [
    {"segment": "femur", "side": ")json" +
         s + R"json(", "carrier": "thigh", "labels": ["T1", "T2", "T3", "T4"],
     "method": "ISB femur (HJC, LE, ME); medio-lateral axis and distal centre from the SARA hinge axis",
     "misalignment_deg": 31.5},
    {"segment": "tibia", "side": ")json" +
         s + R"json(", "carrier": "shank", "labels": ["S1", "S2", "S3", "S4"],
     "method": "ISB tibia (LM, MM, LC, MC)", "misalignment_deg": 18.2}]})json";
}

// one passive trial (tests/support/measurements.h)
Measurement trial(Side side, const char* direction, double min_deg, double max_deg,
                  double rom_deg) {
  return romscope::test::passiveTrial(side, direction, min_deg, max_deg, rom_deg);
}

// A calibrated bilateral knee measured by "root"; the injured side reaches 95°, the other 140°.
// carriers_json: as measure keeps it now (the calibration's carriers and the zero), or empty as
// exams measured before kept none.
ExamRecord calibratedKnee(const std::string& carriers_json) {
  ExamRecord e;
  e.subject = "L-001";
  e.started_at = "2026-12-15T10:00:00Z";
  e.ended_at = "2026-12-15T10:20:00Z";
  e.examiner = "root";
  e.joint = Joint::Knee;
  e.side = Side::Left;
  e.protocol = Protocol::Bilateral;
  e.device = {"Polaris Spectra", "P6-01234", "Polaris Spectra Rev 007.000"};
  e.software_version = "0.1.0";
  e.calibration = calibrationUsed(calibrationJson(Side::Left));
  e.other_side_calibration = calibrationUsed(calibrationJson(Side::Right));
  e.carriers_json = carriers_json;
  for (const auto& [side, flex] : {std::pair{Side::Left, 95.0}, std::pair{Side::Right, 140.0}}) {
    e.measurements.push_back(trial(side, "flexion", 2, flex, flex));
    e.measurements.push_back(trial(side, "extension", 2, flex, 0));  // confined: note (2)
    e.measurements.back().confined = true;
    TraceBuilder trace;
    trace.reset(side, ExamMode::Passive, "2026-12-15T10:00:00Z");
    for (int i = 0; i <= 600; ++i) {
      const double s = (1 - std::cos(2 * M_PI * i / 600.0)) / 2;
      trace.add(i / 60.0, {2 + (flex - 2) * s, 4 * s, -3 * s}, true);
    }
    e.traces.push_back(trace.trace());
  }
  return e;
}

struct Reports {
  fs::path zh, en, zh_old;
};

const Reports& reports() {
  static const Reports r = [] {
    Reports out;
    auto store =
        Store::open(StoreLocation{StoreLocation::Kind::Sqlite, (dir() / "store.db").string()});
    SubjectRecord s;
    s.id = "L-001";
    s.sex = 'F';
    s.birth_year = 1980;
    store->addSubject(s);
    const std::string kept = R"({"carriers": [{"name": "thigh", "labels": ["T1", "T2", "T3", "T4"]},
                                 {"name": "shank", "labels": ["S1", "S2", "S3", "S4"]}],
                                 "zero": "static"})";
    const auto now = store->saveExam(calibratedKnee(kept));
    const auto before = store->saveExam(calibratedKnee(""));
    const fs::path settings = dir() / "settings.json";
    spit(settings, R"({"institution": "华东司法鉴定中心", "examiner": "周医生"})");
    out.zh = dir() / "zh.pdf", out.en = dir() / "en.pdf", out.zh_old = dir() / "zh_old.pdf";
    const std::string common = " --settings " + settings.string() + dbArg();
    for (const auto& [pdf, args] : {std::pair{out.zh, std::to_string(now) + " --lang zh"},
                                    std::pair{out.en, std::to_string(now)},
                                    std::pair{out.zh_old, std::to_string(before) + " --lang zh"}}) {
      const Result res =
          romscope::test::runRomscope("report " + args + " --output " + pdf.string() + common);
      REQUIRE_MESSAGE(res.code == 0, res.err);
    }
    return out;
  }();
  return r;
}

std::string text(const fs::path& pdf) {
  return tool("pdftotext -layout " + pdf.string() + " -");
}

}  // namespace

TEST_CASE("report --lang zh: no English label is left, codes only beside a Chinese label") {
  const std::string zh = text(reports().zh) + text(reports().zh_old);
  for (const char* english : {"S/N", "Firmware", "note (2)", "predicted SD", "(cn2016)", " F\n",
                              "femur", "tibia", "medio-lateral", "hinge axis", "Carriers", "Zero",
                              "Examiner", "calibration", "carrier ", "off the anatomical"})
    CHECK_MESSAGE(zh.find(english) == std::string::npos, "English left: " << english);
  for (const char* chinese : {"序列号", "固件版本", "性别", "女", "注 2", "预测标准差", "股骨",
                              "胫骨", "内外侧轴", "SARA 功能铰链轴", "人体损伤致残程度分级"})
    CHECK_MESSAGE(zh.find(chinese) != std::string::npos, "missing: " << chinese);
  // every Latin word left is a code, a name or data from the store (device, carriers, hashes)
  const std::set<std::string> allowed = {
      "romscope", "SHA", "ISB",    "CAST",  "SARA", "HJC",  "LE",      "ME",      "LM",
      "MM",       "LC",  "MC",     "UTC",   "SD",   "C",    "L",       "Polaris", "Spectra",
      "Rev",      "P",   "thigh",  "shank", "YXZ",  "ZXY",  "XYZ",     "ZYX",     "verify",
      "FILE",     "pdf", "pdfsig", "M",     "adbe", "pkcs", "detached"};
  const std::regex word("[A-Za-z]+");
  std::set<std::string> unknown;
  for (auto it = std::sregex_iterator(zh.begin(), zh.end(), word); it != std::sregex_iterator();
       ++it)
    if (!allowed.count(it->str()) && it->str().size() > 1) unknown.insert(it->str());
  std::string listed;
  for (const std::string& w : unknown) listed += w + " ";
  MESSAGE("Latin words in the Chinese report: " << listed);
}

TEST_CASE("report: one examiner, the settings' where given, in every place that names one") {
  for (const fs::path& pdf : {reports().zh, reports().en}) {
    const std::string t = text(pdf);
    CAPTURE(pdf.string());
    CHECK(t.find("root") == std::string::npos);
    CHECK(count(t, "周医生") >= 3);  // the identity block, the exam's section, the signature
  }
}

TEST_CASE("report: the method states the carriers and the zero that were used") {
  const std::string en = text(reports().en);
  CHECK(en.find("Carriers: thigh (4 markers), shank (4 markers)") != std::string::npos);
  CHECK(en.find("Zero: the calibration's static pose") != std::string::npos);
  CHECK(en.find("not recorded") == std::string::npos);
  CHECK(en.find("Zero: the anatomical zero or the") == std::string::npos);
  const std::string old = text(reports().zh_old);
  // an exam that kept no carriers: those of its calibrations, and the zero said not recorded
  CHECK(old.find("标记架（取自标定文件）：thigh（4 个标记球），股骨") != std::string::npos);
  CHECK(old.find("零位：未记录") != std::string::npos);
}

TEST_CASE("report: a joint's right and left trace plots share one y-scale") {
  // the left knee reaches 95° (alone: an axis to 120°), the right 140° (to 150°): one scale
  // to 150° means the tick label is drawn on both plots of the page
  const std::string t = tool("pdftotext -layout " + reports().en.string() + " -");
  const auto plots = t.find("Angle–time plot of each trial");
  REQUIRE(plots != std::string::npos);
  CHECK(count(t.substr(plots), "150°") == 2);
  CHECK(count(t.substr(plots), "120°") == 2);
}

// Each page's text lines, the footer left out.
std::vector<std::vector<std::string>> pageLines(const fs::path& pdf) {
  const std::string info = tool("pdfinfo " + pdf.string());
  const auto at = info.find("Pages:");
  REQUIRE(at != std::string::npos);
  const int pages = std::stoi(info.substr(at + 6));
  std::vector<std::vector<std::string>> out;
  for (int p = 1; p <= pages; ++p) {
    std::istringstream lines(tool("pdftotext -layout -f " + std::to_string(p) + " -l " +
                                  std::to_string(p) + " " + pdf.string() + " -"));
    std::vector<std::string> kept;
    for (std::string line; std::getline(lines, line);)
      if (line.find_first_not_of(" \f") != std::string::npos) kept.push_back(line);
    REQUIRE(!kept.empty());
    kept.pop_back();
    out.push_back(kept);
  }
  return out;
}

TEST_CASE("report: no heading is left alone at the foot of a page") {
  // exams whose notes push everything below them down a line at a time, so that every heading
  // comes to the foot of a page in one of them
  reports();  // the store and its subject
  auto store =
      Store::open(StoreLocation{StoreLocation::Kind::Sqlite, (dir() / "store.db").string()});
  // each heading and the lines of its first block: the plots' heading has its legend, then a
  // plot's title and its axis labels
  const std::vector<std::pair<std::string, std::size_t>> headings = {
      {"Method", 1}, {"Range of motion per direction", 2}, {"Grading", 1},
      {"Audit", 1},  {"Angle–time plot of each trial", 4}, {"Signatures", 1}};
  std::string notes;
  for (int k = 0; k < 48; ++k) {
    ExamRecord e = calibratedKnee("");
    if (k % 2) {  // one side, no calibration: a shorter method and table
      e.protocol = Protocol::Unilateral;
      e.calibration = e.other_side_calibration = {};
      std::erase_if(e.measurements, [](const Measurement& m) { return m.side != Side::Left; });
      std::erase_if(e.traces, [](const TrialTrace& t) { return t.side != Side::Left; });
    }
    e.notes = notes;
    if (k % 2) notes += "line " + std::to_string(k + 1) + "\n";
    const auto id = store->saveExam(e);
    const fs::path pdf = dir() / ("notes" + std::to_string(k) + ".pdf");
    const Result res = romscope::test::runRomscope("report " + std::to_string(id) + " --output " +
                                                   pdf.string() + dbArg());
    REQUIRE_MESSAGE(res.code == 0, res.err);
    for (const auto& lines : pageLines(pdf))
      for (std::size_t i = 0; i < lines.size(); ++i)
        for (const auto& [h, block_lines] : headings)
          if (lines[i].find(h) != std::string::npos) {
            CAPTURE(k);
            CAPTURE(lines[i]);
            CHECK(lines.size() - 1 - i >= block_lines);  // what it heads is on its page
          }
  }
}

TEST_CASE("report --lang zh: why an exam is not graded, and the emulator, in Chinese") {
  reports();  // the store and its subject
  auto store =
      Store::open(StoreLocation{StoreLocation::Kind::Sqlite, (dir() / "store.db").string()});
  ExamRecord e = calibratedKnee("");
  e.device.model = "romscope emulator (Polaris Vega)";
  for (Measurement& m : e.measurements) m.mode = ExamMode::Active;  // no passive trial: ungraded
  for (TrialTrace& t : e.traces) t.mode = ExamMode::Active;
  const auto id = store->saveExam(e);
  const fs::path pdf = dir() / "ungraded.pdf";
  const Result res = romscope::test::runRomscope("report " + std::to_string(id) + " --lang zh" +
                                                 " --output " + pdf.string() + dbArg());
  REQUIRE_MESSAGE(res.code == 0, res.err);
  const std::string zh = text(pdf);
  for (const char* english : {"emulator", "passive trial", "has no", "the left knee"})
    CHECK_MESSAGE(zh.find(english) == std::string::npos, "English left: " << english);
  CHECK(zh.find("romscope 仿真器（Polaris Vega）") != std::string::npos);
  CHECK(zh.find("左膝关节缺少被动测量：屈曲、伸展") != std::string::npos);
  CHECK(zh.find("右膝关节缺少被动测量：屈曲、伸展") != std::string::npos);
}
