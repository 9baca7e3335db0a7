// Pointer definitions as JSON (core/calibration/pointer_file.h).
#include "core/calibration/pointer_file.h"

#include <filesystem>
#include <string>

#include <doctest/doctest.h>

#include "core/io/input_error.h"
#include "support/error_of.h"

using namespace romscope;

namespace {

std::string errorOf(const std::string& text) {
  return test::errorOf<InputError>([&] { (void)parsePointerJson(text, "probe.json"); });
}

}  // namespace

TEST_CASE("pointer JSON: markers, an optional tip and pivot record, written and read back") {
  const PointerDefinition p = parsePointerJson(
      R"({"markers_mm": [[0, 0, 50], [0, 60, 90], [0, -50, 110], [0, 10, 150]]})", "probe.json");
  CHECK(p.carrier.name == "pointer");
  REQUIRE(p.carrier.markers_mm.size() == 4);
  CHECK(p.carrier.markers_mm[1].y() == 60);
  CHECK_FALSE(p.tip_mm);
  CHECK_FALSE(p.pivot);

  PointerDefinition q = p;
  q.carrier.name = "stylus";
  q.tip_mm = Eigen::Vector3d(0.125, -2.5, 1e-3);
  q.pivot = PivotRecord{0.21, 0.7, 42.5, 880, "2025-01-01T00:00:00Z", "romscope test"};
  const PointerDefinition r = parsePointerJson(formatPointerJson(q), "round trip");
  CHECK(r.carrier.name == "stylus");
  REQUIRE(r.tip_mm);
  CHECK((*r.tip_mm - *q.tip_mm).norm() == 0);
  REQUIRE(r.pivot);
  CHECK(r.pivot->frames == 880);
  CHECK(r.pivot->rms_mm == 0.21);
  CHECK(r.pivot->software == "romscope test");

  const auto path = std::filesystem::temp_directory_path() / "romscope_pointer_test.json";
  writePointer(path, q);
  CHECK(loadPointer(path).tip_mm->y() == -2.5);
  std::filesystem::remove(path);
}

TEST_CASE("pointer JSON errors name the file and what is wrong") {
  CHECK(errorOf("{").find("probe.json") == 0);
  CHECK(errorOf("[1, 2]").find("JSON object") != std::string::npos);
  CHECK(errorOf(R"({"name": "p"})").find("markers_mm") != std::string::npos);
  CHECK(errorOf(R"({"markers_mm": [[0,0,0],[1,0,0]]})").find("3–8") != std::string::npos);
  CHECK(errorOf(R"({"markers_mm": [[0,0,0],[1,0,0],[2,0,0]]})").find("collinear") !=
        std::string::npos);
  CHECK(errorOf(R"({"markers_mm": [[0,0,0],[1,0,0],[0,1,"x"]]})").find("marker 3") !=
        std::string::npos);
  CHECK(
      errorOf(R"({"markers_mm": [[0,0,0],[10,0,0],[0,10,0]], "tip_mm": [1, 2]})").find("tip_mm") !=
      std::string::npos);
  CHECK(errorOf(R"({"markers_mm": [[0,0,0],[10,0,0],[0,10,0]], "pivot": {"rms_mm": 1}})")
            .find("max_mm") != std::string::npos);
  CHECK(errorOf(R"({"name": 3, "markers_mm": [[0,0,0],[10,0,0],[0,10,0]]})").find("name") !=
        std::string::npos);
  try {
    loadPointer("/nonexistent/probe.json");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("/nonexistent/probe.json") != std::string::npos);
  }
}

TEST_CASE(
    "pointer JSON: a pivot frame count that is no int is refused (found by fuzz_calibration)") {
  const std::string head =
      R"({"markers_mm": [[0,0,0],[50,0,0],[0,40,0]], "pivot": {"rms_mm": 0.1, "max_mm": 0.2,
          "rotation_deg": 40, "frames": )";
  CHECK(errorOf(head + "1e10}}").find("\"frames\" must be a frame count") != std::string::npos);
  CHECK(errorOf(head + "-1}}").find("\"frames\" must be a frame count") != std::string::npos);
  CHECK(parsePointerJson(head + "2147483647}}", "probe.json").pivot->frames == 2147483647);
}
