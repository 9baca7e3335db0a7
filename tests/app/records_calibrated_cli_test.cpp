// A bilateral exam measured with anatomical calibrations from the command line: each side's
// CAL.json (a calibration holds one side's segments) is kept with its trials, shown by `exam show`
// and the report's method, and a run that would mix two calibrations on one side is refused
// before the device is touched.
#include <cstdlib>
#include <filesystem>
#include <string>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "core/io/sha256.h"
#include "run_romscope.h"

namespace fs = std::filesystem;
using romscope::test::Result;
using romscope::test::scratchDir;
using romscope::test::slurp;

namespace {

const fs::path& folder() {
  static const fs::path path = [] {
    const fs::path p = scratchDir() / "records_calibrated";
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
  }();
  return path;
}

Result run(const std::string& args) {
  return romscope::test::runRomscope(args + " --db " + (folder() / "romscope.db").string());
}

// The emulator subject's static trial of one elbow, calibrated: the CAL.json's path.
std::string calibrateElbow(const std::string& side, int seed) {
  const fs::path dir = folder() / (side + std::to_string(seed));
  REQUIRE(romscope::test::runRomscope("sim --joint elbow --side " + side + " --seed " +
                                      std::to_string(seed) + " --write-static " + dir.string())
              .code == 0);
  const std::string cal = (dir / "cal.json").string();
  const Result r =
      romscope::test::runRomscope("calibrate " + (dir / "static.trc").string() + " --markerset " +
                                  (dir / "markerset.json").string() + " --output " + cal);
  REQUIRE_MESSAGE(r.code == 0, r.err);
  return cal;
}

Result measure(const std::string& side, int seed, const std::string& extra) {
  return run("measure --device sim --joint elbow --side " + side + " --seed " +
             std::to_string(seed) + " --seconds 3 --output - --subject P-CAL " + extra);
}

}  // namespace

TEST_CASE("a bilateral exam keeps each side's calibration; one side never mixes two") {
  const std::string right = calibrateElbow("right", 3), left = calibrateElbow("left", 4);
  const std::string right_sha = romscope::sha256Hex(slurp(right));
  const std::string left_sha = romscope::sha256Hex(slurp(left));
  REQUIRE(right_sha != left_sha);
  REQUIRE(run("subject add P-CAL").code == 0);

  Result r = measure("right", 3, "--calibration " + right);
  REQUIRE_MESSAGE(r.code == 0, r.err);
  r = measure("left", 4, "--calibration " + left + " --exam 1 --passive");
  REQUIRE_MESSAGE(r.code == 0, r.err);

  r = run("exam export 1 --json");
  REQUIRE(r.code == 0);
  const auto exam = nlohmann::json::parse(r.out);
  CHECK(exam["protocol"] == "bilateral");
  CHECK(exam["side"] == "right");
  CHECK(exam["calibration"]["sha256"] == right_sha);
  CHECK(exam["other_side_calibration"]["sha256"] == left_sha);
  for (const auto& s : exam["other_side_calibration"]["content"]["segments"])
    CHECK(s["side"] == "left");

  r = run("exam show 1");
  CHECK(r.out.find("right: anatomical (ISB), calibration sha256 " + right_sha.substr(0, 16)) !=
        std::string::npos);
  CHECK(r.out.find("left: anatomical (ISB), calibration sha256 " + left_sha.substr(0, 16)) !=
        std::string::npos);

  // the report's method names each side's calibration (poppler-utils: install --test)
  const fs::path pdf = folder() / "exam-1.pdf";
  REQUIRE(run("report 1 --output " + pdf.string()).code == 0);
  const fs::path text = folder() / "exam-1.txt";
  REQUIRE(std::system(("pdftotext -layout " + pdf.string() + " " + text.string()).c_str()) == 0);
  const std::string method = slurp(text);
  CHECK(method.find("Injured side (right): Anatomical calibration (CAST, ISB frames), SHA-256 " +
                    right_sha.substr(0, 16)) != std::string::npos);
  CHECK(method.find("Other side (left): Anatomical calibration (CAST, ISB frames), SHA-256 " +
                    left_sha.substr(0, 16)) != std::string::npos);

  // the left side again with another CAL.json of it (strapped on anew), or the right one without
  // a calibration: refused with the reason, nothing written
  const std::string left_again = calibrateElbow("left", 5);
  const std::string before = run("exam export 1 --json").out;
  r = measure("left", 5, "--calibration " + left_again + " --exam 1");
  CHECK(r.code == 2);
  CHECK(r.err.find("the left side's trials so far were measured with calibration " +
                   left_sha.substr(0, 16)) != std::string::npos);
  r = measure("right", 3, "--neutral-seconds 0.5 --exam 1");
  CHECK(r.code == 2);
  CHECK(r.err.find("this one with no calibration") != std::string::npos);
  CHECK(run("exam export 1 --json").out == before);

  // a third trial of the left side with its own calibration joins it
  r = measure("left", 4, "--calibration " + left + " --exam 1 --passive");
  CHECK_MESSAGE(r.code == 0, r.err);
  const auto again = nlohmann::json::parse(run("exam show 1 --json").out);
  CHECK(again["other_side_calibration"]["sha256"] == left_sha);
  CHECK(again["measurements"].size() > exam["measurements"].size());
  CHECK(run("db verify").code == 0);
}
