// Tests core/calibration/calibration_file.cpp: CAL.json written and read back field for field, and
// the files it refuses.
#include "core/calibration/calibration_file.h"

#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <sys/resource.h>

#include <Eigen/Geometry>
#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "core/io/input_error.h"
#include "core/io/input_error_capture.h"

using namespace romscope;
using nlohmann::json;

namespace {

using romscope::test::errorOf;

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

Eigen::Matrix3d rotation(double angle, Eigen::Vector3d axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

// A calibration with every field set to something that is not a default, with values that need
// all 17 digits to round trip.
Calibration sample() {
  Calibration c;
  c.software = "romscope 0.1.0";
  c.created_utc = "2024-06-11T09:30:00Z";
  c.static_residual_mm = 0.123456789012345;
  c.static_seconds = 2.35;
  c.gate_residual_mm = 1.7000000000000002;
  c.gate_distance_mm = 3.4;
  MarkerSetCarrier pelvis;
  pelvis.def.name = "pelvis_p";
  pelvis.segment = Segment::Pelvis;
  pelvis.labels = {"P.1", "P.2", "P.3"};
  MarkerSetCarrier thigh;
  thigh.def.name = "thigh \"r\"";
  thigh.segment = Segment::Femur;
  thigh.side = Side::Right;
  thigh.def.markers_mm = {{0, 0, 0}, {95.5, 0, 0}, {30, 75, 0.25}, {60, 25, 30}};
  c.marker_set.carriers = {pelvis, thigh};
  c.marker_set.landmarks = {{"ASIS_R", "R.ASIS"}, {"LE_R", "R.Knee.Lat"}, {"HJC_R", "R.HJC"}};
  c.sources = {{"static", "trials/static.trc", std::string(64, 'a')},
               {"functional hip_right", "hip.trc", std::string(64, 'b')}};
  c.methods = {{"HJC_R", "score", "gap RMS 0.41 mm (max 0.90), motion 62°, 480 frames", "hip.trc"},
               {"right knee axis", "sara", "s6/(s4+s5) 0.0123", "knee.trc"}};
  SegmentCalibration p;
  p.segment = Segment::Pelvis;
  p.carrier = "pelvis_p";
  p.layout = {"pelvis_p", {{0, 0, 0}, {80.1, 0, 0}, {10.3, 60.7, 0}}};
  p.labels = {"P.1", "P.2", "P.3"};
  p.landmarks = {{"ASIS_R", {1.0 / 3, -2.5, 100}}, {"ASIS_L", {0.1, 0.2, -140.7}}};
  p.anatomical = {rotation(0.7, {1, -2, 0.5}), {12.5, -0.1, 1e-3}};
  p.method = "ISB pelvis (ASIS_R, ASIS_L, SACRUM)";
  p.misalignment_deg = 40.107;
  p.static_pose = {rotation(2.9, {0.3, 1, -0.2}), {100, -200, -1400.0000001}};
  SegmentCalibration f;
  f.segment = Segment::Femur;
  f.side = Side::Right;
  f.carrier = "thigh \"r\"";
  f.layout = {"thigh \"r\"", {{0, 0, 0}, {95.5, 0, 0}, {30, 75, 0.25}, {60, 25, 30}}};
  f.labels = {"thigh \"r\"_1", "thigh \"r\"_2", "thigh \"r\"_3", "thigh \"r\"_4"};
  f.landmarks = {{"HJC_R", {-30.123, 80, 5}}, {"LE_R", {0, -420, 45}}, {"ME_R", {0, -421, -44}}};
  f.anatomical = {rotation(-1.2, {0, 0, 1}), {-30.123, 80, 5}};
  f.method = "ISB femur (HJC_R, LE_R, ME_R); medio-lateral axis and distal centre from SARA";
  f.misalignment_deg = 68.75493541569878;
  f.static_pose = {rotation(0.01, {1, 1, 1}), {1, 2, 3}};
  c.segments = {p, f};
  return c;
}

void checkFrame(const RigidFrame& a, const RigidFrame& b) {
  CHECK(a.R == b.R);
  CHECK(a.o_mm == b.o_mm);
}

void checkSame(const Calibration& a, const Calibration& b) {
  CHECK(a.version == b.version);
  CHECK(a.software == b.software);
  CHECK(a.created_utc == b.created_utc);
  CHECK(a.static_residual_mm == b.static_residual_mm);
  CHECK(a.static_seconds == b.static_seconds);
  CHECK(a.gate_residual_mm == b.gate_residual_mm);
  CHECK(a.gate_distance_mm == b.gate_distance_mm);
  REQUIRE(a.sources.size() == b.sources.size());
  for (std::size_t i = 0; i < a.sources.size(); ++i) {
    CHECK(a.sources[i].role == b.sources[i].role);
    CHECK(a.sources[i].file == b.sources[i].file);
    CHECK(a.sources[i].sha256 == b.sources[i].sha256);
  }
  REQUIRE(a.methods.size() == b.methods.size());
  for (std::size_t i = 0; i < a.methods.size(); ++i) {
    CHECK(a.methods[i].item == b.methods[i].item);
    CHECK(a.methods[i].method == b.methods[i].method);
    CHECK(a.methods[i].quality == b.methods[i].quality);
    CHECK(a.methods[i].source == b.methods[i].source);
  }
  REQUIRE(a.marker_set.carriers.size() == b.marker_set.carriers.size());
  for (std::size_t i = 0; i < a.marker_set.carriers.size(); ++i) {
    const auto& x = a.marker_set.carriers[i];
    const auto& y = b.marker_set.carriers[i];
    CHECK(x.def.name == y.def.name);
    CHECK(x.def.markers_mm == y.def.markers_mm);
    CHECK(x.labels == y.labels);
    CHECK(x.segment == y.segment);
    CHECK(x.side == y.side);
  }
  CHECK(a.marker_set.landmarks == b.marker_set.landmarks);
  REQUIRE(a.segments.size() == b.segments.size());
  for (std::size_t i = 0; i < a.segments.size(); ++i) {
    const SegmentCalibration& x = a.segments[i];
    const SegmentCalibration& y = b.segments[i];
    CAPTURE(i);
    CHECK(x.segment == y.segment);
    CHECK(x.side == y.side);
    CHECK(x.carrier == y.carrier);
    CHECK(x.layout.name == y.layout.name);
    CHECK(x.layout.markers_mm == y.layout.markers_mm);
    CHECK(x.labels == y.labels);
    REQUIRE(x.landmarks.size() == y.landmarks.size());
    for (const auto& [k, p] : x.landmarks) {
      REQUIRE(y.landmarks.count(k));
      CHECK(y.landmarks.at(k) == p);
    }
    checkFrame(x.anatomical, y.anatomical);
    checkFrame(x.static_pose, y.static_pose);
    CHECK(x.method == y.method);
    CHECK(x.misalignment_deg == y.misalignment_deg);
  }
}

const std::string kSource = "CAL.json";

json sampleJson() {
  return json::parse(formatCalibrationJson(sample()));
}

std::string parseError(const json& j) {
  return errorOf([&] { parseCalibrationJson(j.dump(2), kSource); });
}

std::filesystem::path scratchDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("romscope_calfile_" + name + "_" + std::to_string(std::random_device{}()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace

TEST_CASE("CAL.json round trip keeps every field exactly") {
  const Calibration in = sample();
  const std::string text = formatCalibrationJson(in);
  const Calibration out = parseCalibrationJson(text, kSource);
  checkSame(in, out);
  CHECK(formatCalibrationJson(out) == text);  // and writes the same text again
  const json j = json::parse(text);
  CHECK(j.at("format") == "romscope-calibration");
  CHECK(j.at("version") == kCalibrationVersion);
  CHECK_FALSE(j.at("segments")[0].contains("side"));  // a midline segment has none
  CHECK(j.at("segments")[1].at("side") == "right");
}

TEST_CASE("writeCalibration and loadCalibration round trip through a file, no temporary left") {
  const auto dir = scratchDir("ok");
  const auto path = dir / "CAL.json";
  writeCalibration(path, sample());
  checkSame(sample(), loadCalibration(path));
  writeCalibration(path, sample());  // overwrites
  CHECK(std::distance(std::filesystem::directory_iterator(dir),
                      std::filesystem::directory_iterator()) == 1);
  std::filesystem::remove_all(dir);
}

TEST_CASE("refused: not JSON, with the line") {
  const std::string e = errorOf(
      [] { parseCalibrationJson("{\n  \"format\": \"romscope-calibration\",\n  ]", kSource); });
  CHECK(contains(e, "CAL.json:3:"));
  CHECK(contains(e, "not valid JSON"));
}

TEST_CASE("refused: the wrong format tag, or none") {
  json j = sampleJson();
  j["format"] = "romscope-carriers";
  CHECK(contains(parseError(j), "CAL.json: is not a romscope calibration"));
  j.erase("format");
  CHECK(contains(parseError(j), "is not a romscope calibration"));
  CHECK(contains(parseError(json::array()), "is not a romscope calibration"));
}

TEST_CASE("refused with an InputError, not a JSON library error: fields of the wrong type") {
  json j = sampleJson();
  j["format"] = 1;
  CHECK(contains(parseError(j), "CAL.json: "));
  j = sampleJson();
  j["software"] = 2;
  CHECK(contains(parseError(j), "CAL.json: "));
  j = sampleJson();
  j["sources"] = {5};
  CHECK(contains(parseError(j), "CAL.json: "));
  j = sampleJson();
  j["methods"][0]["quality"] = 0.5;
  CHECK(contains(parseError(j), "CAL.json: "));
  j = sampleJson();
  j["segments"][0]["labels"] = {"P.1", 2, "P.3"};
  CHECK(contains(parseError(j), "segment 1: labels must be strings"));
}

TEST_CASE("refused: a newer version (and a version below 1)") {
  json j = sampleJson();
  j["version"] = kCalibrationVersion + 1;
  const std::string e = parseError(j);
  CHECK(contains(e, "is calibration version " + std::to_string(kCalibrationVersion + 1)));
  CHECK(contains(e, "reads versions 1 to " + std::to_string(kCalibrationVersion)));
  j["version"] = 0;
  CHECK(contains(parseError(j), "is calibration version 0"));
  j["version"] = "1";
  CHECK(contains(parseError(j), "\"version\" must be a finite number"));
}

TEST_CASE("refused: a version too large for an int (found by fuzz_calibration: UB in the cast)") {
  json j = sampleJson();
  j["version"] = 1e10;
  CHECK(contains(parseError(j), "is calibration version 10000000000.0;"));
  j["version"] = -3e9;
  CHECK(contains(parseError(j), "is calibration version -3000000000.0;"));
  j["version"] = 1.5;  // as before: read as version 1
  CHECK(parseCalibrationJson(j.dump(), "CAL.json").version == 1);
}

TEST_CASE("refused: missing fields, each named with where it was expected") {
  const auto without = [](const std::function<void(json&)>& edit) {
    json j = sampleJson();
    edit(j);
    return parseError(j);
  };
  CHECK(contains(without([](json& j) { j.erase("version"); }), "the file has no \"version\""));
  CHECK(contains(without([](json& j) { j.erase("gate"); }), "the file has no \"gate\""));
  CHECK(contains(without([](json& j) { j.erase("static"); }), "the file has no \"static\""));
  CHECK(contains(without([](json& j) { j.erase("segments"); }), "the file has no \"segments\""));
  CHECK(
      contains(without([](json& j) { j.erase("marker_set"); }), "the file has no \"marker_set\""));
  CHECK(contains(without([](json& j) { j["gate"].erase("max_distance_error_mm"); }),
                 "\"gate\" has no \"max_distance_error_mm\""));
  CHECK(contains(without([](json& j) { j["static"].erase("still_seconds"); }),
                 "\"static\" has no \"still_seconds\""));
  for (const char* field : {"segment", "carrier", "method", "misalignment_deg", "markers_mm",
                            "labels", "anatomical_frame", "static_pose"}) {
    CAPTURE(field);
    CHECK(contains(without([&](json& j) { j["segments"][1].erase(field); }),
                   std::string("segment 2 has no \"") + field + "\""));
  }
  CHECK(contains(without([](json& j) { j["segments"][0]["static_pose"].erase("origin_mm"); }),
                 "segment 1 static_pose has no \"origin_mm\""));
  CHECK(contains(without([](json& j) { j["segments"] = json::array(); }),
                 "\"segments\" must be a non-empty array"));
  // a bilateral segment without its side, a midline one with a side
  CHECK(contains(without([](json& j) { j["segments"][1].erase("side"); }),
                 "segment 2: side does not fit the segment"));
  CHECK(contains(without([](json& j) { j["segments"][0]["side"] = "left"; }),
                 "segment 1: side does not fit the segment"));
  CHECK(contains(without([](json& j) { j["segments"][0]["segment"] = "knee"; }),
                 "segment 1: unknown segment"));
  // the embedded marker set is checked like a marker-set file
  CHECK(contains(without([](json& j) { j["marker_set"]["landmarks"]["KNEE"] = "x"; }),
                 "landmark \"KNEE\""));
  CHECK(contains(without([](json& j) {
                   j["segments"][1]["landmarks_mm"]["LE_R"] = {1, 2};
                 }),
                 "segment 2 landmark LE_R"));
}

TEST_CASE("refused: a rotation that is not orthonormal, or mirrored") {
  json j = sampleJson();
  j["segments"][1]["anatomical_frame"]["rotation"][0][0] =
      j["segments"][1]["anatomical_frame"]["rotation"][0][0].get<double>() * 1.01;
  std::string e = parseError(j);
  CHECK(contains(e, "segment 2 anatomical_frame"));
  CHECK(contains(e, "not a rotation"));
  j = sampleJson();
  for (int r = 0; r < 3; ++r)  // negate a column: orthonormal, determinant −1
    j["segments"][0]["static_pose"]["rotation"][r][2] =
        -j["segments"][0]["static_pose"]["rotation"][r][2].get<double>();
  e = parseError(j);
  CHECK(contains(e, "segment 1 static_pose"));
  CHECK(contains(e, "mirrored"));
  j = sampleJson();
  j["segments"][0]["anatomical_frame"]["rotation"] = {{1, 0, 0}, {0, 1, 0}};
  CHECK(contains(parseError(j), "3 rows of 3 numbers"));
  // rounding in the 7th decimal is accepted
  j = sampleJson();
  j["segments"][0]["anatomical_frame"]["rotation"] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1.0000001}};
  CHECK_NOTHROW(parseCalibrationJson(j.dump(), kSource));
}

TEST_CASE("refused: a collinear layout, or markers and labels that do not match") {
  json j = sampleJson();
  j["segments"][0]["markers_mm"] = {{0, 0, 0}, {10, 0, 0}, {20, 0, 0}};
  std::string e = parseError(j);
  CHECK(contains(e, "segment 1"));
  CHECK(contains(e, "collinear"));
  j = sampleJson();
  j["segments"][1]["labels"].erase(0);
  CHECK(contains(parseError(j), "segment 2: \"markers_mm\" and \"labels\" must list the same"));
  j = sampleJson();
  j["segments"][1]["markers_mm"][2] = {30, "75", 0};
  CHECK(contains(parseError(j), "segment 2, marker 3: expected [x, y, z]"));
}

TEST_CASE("writeCalibration to an unwritable path throws and leaves no file behind") {
  const auto dir = scratchDir("bad");
  {  // a folder that does not exist
    const auto path = dir / "missing" / "CAL.json";
    const std::string e = errorOf([&] { writeCalibration(path, sample()); });
    CHECK(contains(e, path.string()));
    CHECK(contains(e, "cannot be written"));
    CHECK_FALSE(std::filesystem::exists(dir / "missing"));
  }
  {  // the path is a folder: the rename fails after the temporary file was written
    const auto path = dir / "CAL.json";
    std::filesystem::create_directories(path / "keep");
    const std::string e = errorOf([&] { writeCalibration(path, sample()); });
    CHECK(contains(e, path.string()));
    CHECK(std::filesystem::is_directory(path / "keep"));
    CHECK_FALSE(std::filesystem::exists(path.string() + ".tmp"));
  }
  {  // an existing file is not touched by a failed write (the file size limit stops it)
    const auto path = dir / "old.json";
    { std::ofstream(path) << "previous"; }
    rlimit old_limit{};
    REQUIRE(::getrlimit(RLIMIT_FSIZE, &old_limit) == 0);
    const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);  // EFBIG instead of the signal
    rlimit small = old_limit;
    small.rlim_cur = 64;
    REQUIRE(::setrlimit(RLIMIT_FSIZE, &small) == 0);
    const std::string e = errorOf([&] { writeCalibration(path, sample()); });
    ::setrlimit(RLIMIT_FSIZE, &old_limit);
    std::signal(SIGXFSZ, old_handler);
    CHECK(contains(e, "write failed"));
    std::ifstream in(path);
    std::string text;
    std::getline(in, text);
    CHECK(text == "previous");
    std::size_t left = 0;  // nor is the temporary left beside it
    for (const auto& entry : std::filesystem::directory_iterator(dir))
      left += entry.path().filename().string().rfind(".old.json.tmp", 0) == 0 ? 1 : 0;
    CHECK(left == 0);
  }
  std::filesystem::remove_all(dir);
}
