// The whole anatomical workflow on the emulator, as a user runs it: `romscope sim --write-static`
// (the subject's static trial with landmark markers, its carriers strapped on 25° off), then
// `romscope calibrate`, then `romscope measure --device sim --calibration` on the same subject.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "run_romscope.h"
#include "support/reported_number.h"

namespace fs = std::filesystem;
using romscope::test::reportedNumber;
using romscope::test::Result;
using romscope::test::scratchDir;
using romscope::test::slurp;

namespace {

Result run(const std::string& args) {
  return romscope::test::runRomscope(args);
}

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    REQUIRE(it != header.end());
    return static_cast<std::size_t>(it - header.begin());
  }
};

Table table(const std::string& csv) {
  Table t;
  std::stringstream ss(csv);
  std::string line;
  bool first = true;
  while (std::getline(ss, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string c;
    while (std::getline(ls, c, ',')) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    if (first)
      t.header = cells;
    else
      t.rows.push_back(cells);
    first = false;
  }
  return t;
}

// Elbow: the largest |carrying angle| and |pronation| while flexed past 60°, the largest
// |angle| in the first second (the neutral hold), the largest flexion.
struct Figures {
  double cross_talk = 0, at_rest = 0, max_flexion = -1e9;
  long rows = 0, valid = 0;
};

Figures figures(const Table& t) {
  const std::size_t flex = t.column("flexion_extension_deg"), valid = t.column("valid");
  const std::size_t time = t.column("time_s");
  Figures f;
  f.rows = static_cast<long>(t.rows.size());
  for (const auto& r : t.rows) {
    if (r.size() <= flex + 2 || r[valid] != "1") continue;
    ++f.valid;
    const double a[3] = {std::stod(r[flex]), std::stod(r[flex + 1]), std::stod(r[flex + 2])};
    f.max_flexion = std::max(f.max_flexion, a[0]);
    if (std::stod(r[time]) < 1.0)
      for (double v : a) f.at_rest = std::max(f.at_rest, std::abs(v));
    if (a[0] > 60) f.cross_talk = std::max({f.cross_talk, std::abs(a[1]), std::abs(a[2])});
  }
  return f;
}

}  // namespace

TEST_CASE("sim --write-static, calibrate, measure --device sim --calibration: anatomical angles") {
  const fs::path dir = scratchDir() / "measure_calibrated";
  const std::string cal = (dir / "cal.json").string();
  Result r = run("sim --joint elbow --side right --seed 3 --write-static " + dir.string());
  REQUIRE(r.code == 0);
  CHECK(r.err.find("off the anatomy") != std::string::npos);
  REQUIRE(fs::exists(dir / "static.trc"));
  r = run("calibrate " + (dir / "static.trc").string() + " --markerset " +
          (dir / "markerset.json").string() + " --output " + cal);
  REQUIRE(r.code == 0);

  const std::string csv = (dir / "calibrated.csv").string();
  r = run("measure --device sim --seed 3 --calibration " + cal +
          " --joint elbow --side right --seconds 5 --output " + csv);
  CHECK(r.code == 0);
  CHECK(r.err.find("anatomical zero: no neutral capture, reading at once") != std::string::npos);
  const Table t = table(slurp(csv));
  CHECK(t.column("invalid_reason") > 0);
  const Figures f = figures(t);
  MESSAGE("calibrated: at rest " << f.at_rest << "°, cross-talk " << f.cross_talk
                                 << "°, max flexion " << f.max_flexion << "°");
  // every frame a row (how many 5 s hold is the machine's pace), nearly all of them valid
  CHECK(f.rows == reportedNumber(r.err, " frames written, "));
  CHECK(f.valid == reportedNumber(r.err, " valid;"));
  CHECK(f.valid > 0);
  CHECK(f.valid >= f.rows - 5);
  CHECK(f.at_rest < 4.0);     // the subject starts at the anatomical zero
  CHECK(f.max_flexion > 90);  // on its way to 135°
  CHECK(f.cross_talk < 8.0);  // pure flexion stays nearly pure (2 mm palpation error)

  // the same subject measured the old way: neutral zeroing leaves the mounting's cross-talk
  const std::string raw = (dir / "neutral.csv").string();
  r = run("measure --device sim --seed 3 --carriers " + std::string(ROMSCOPE_ASSETS_DIR) +
          "/carriers/default.json --distal distal --proximal proximal --joint elbow --side right "
          "--neutral-seconds 1 --seconds 5 --output " +
          raw);
  CHECK(r.code == 0);
  const Figures g = figures(table(slurp(raw)));
  MESSAGE("neutral-zeroed, 25° misalignment: cross-talk " << g.cross_talk << "°");
  CHECK(g.cross_talk > f.cross_talk + 5);

  // --zero static: the neutral is the calibration's static pose (here also the anatomical zero)
  r = run("measure --device sim --seed 3 --calibration " + cal +
          " --zero static --joint elbow --side right --seconds 1.5 --output " + csv);
  CHECK(r.code == 0);
  CHECK(r.err.find("static pose: no neutral capture") != std::string::npos);
  CHECK(figures(table(slurp(csv))).at_rest < 4.0);
}

TEST_CASE("measure --calibration and --markerset: usage and data errors") {
  const fs::path dir = scratchDir() / "measure_calibrated_errors";
  const std::string cal = (dir / "cal.json").string();
  REQUIRE(run("sim --write-static " + dir.string()).code == 0);
  REQUIRE(run("calibrate " + (dir / "static.trc").string() + " --markerset " +
              (dir / "markerset.json").string() + " --output " + cal)
              .code == 0);
  Result r = run("measure --device sim --calibration " + cal +
                 " --joint elbow --side right --distal distal --output -");
  CHECK(r.code == 2);
  CHECK(r.err.find("leave out --distal") != std::string::npos);
  r = run("measure --device sim --calibration " + cal + " --sequence ZXY --output -");
  CHECK(r.code == 2);
  r = run("measure --device sim --zero static --distal distal --sequence ZXY --output -");
  CHECK(r.code == 2);
  CHECK(r.err.find("--zero static needs --calibration") != std::string::npos);
  r = run("measure --device sim --carriers " + std::string(ROMSCOPE_ASSETS_DIR) +
          "/carriers/default.json --joint elbow --side right --output -");
  CHECK(r.code == 2);
  CHECK(r.err.find("--distal is required") != std::string::npos);
  r = run("measure --device sim --calibration " + cal + " --joint knee --side right --output -");
  CHECK(r.code == 1);
  CHECK(r.err.find("the calibration has no") != std::string::npos);
  r =
      run("measure --device sim --calibration /nonexistent/cal.json --joint elbow --side right "
          "--output -");
  CHECK(r.code == 1);
  CHECK(r.err.find("/nonexistent/cal.json") != std::string::npos);
  // --markerset is --carriers
  r = run("measure --device sim --markerset " + (dir / "markerset.json").string() +
          " --distal distal --proximal proximal --joint elbow --side right --neutral-seconds 0.5 "
          "--seconds 1 --output -");
  CHECK(r.code == 0);
  CHECK(r.err.find("neutral pose from") != std::string::npos);
}
