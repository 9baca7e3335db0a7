// Tests core/io/marker_set.cpp: marker-set JSON (labels, segment, side, landmarks), the old
// carriers files it must keep reading, every refusal in marker_set.h, and carrierColumns.
#include "core/io/marker_set.h"

#include <filesystem>
#include <string>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "core/io/carrier_json.h"
#include "core/io/input_error.h"
#include "input_error_capture.h"

using namespace romscope;
using romscope::test::errorOf;

namespace {

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

std::string parseError(const std::string& text) {
  return errorOf([&] { parseMarkerSetJson(text, "set.json"); });
}

// {"carriers": [<carriers>], <extra>}
std::string setText(const std::string& carriers, const std::string& extra = "") {
  return "{\"carriers\": [" + carriers + "]" + (extra.empty() ? "" : ", " + extra) + "}";
}

const std::string kTriangle = "[[0,0,0],[40,0,0],[0,30,0]]";

std::string carrier(const std::string& name, const std::string& fields) {
  return "{\"name\": \"" + name + "\"" + (fields.empty() ? "" : ", " + fields) + "}";
}

TrcData trcWith(const std::vector<std::string>& labels) {
  TrcData t;
  t.labels = labels;
  t.times_s = {0.0};
  t.frame_numbers = {1};
  t.coords_mm.assign(labels.size() * 3, 1.0);
  return t;
}

}  // namespace

TEST_CASE("every shipped carriers file is a marker set: layouts, no labels, no placement") {
  for (const auto& path : {std::filesystem::path(ROMSCOPE_ASSETS_DIR "/carriers/default.json"),
                           std::filesystem::path(ROMSCOPE_TEST_DATA_DIR "/io/carriers.json")}) {
    CAPTURE(path.string());
    const MarkerSet set = loadMarkerSet(path);
    REQUIRE(set.carriers.size() == 2);
    CHECK(set.landmarks.empty());
    for (const auto& c : set.carriers) {
      CHECK(c.hasLayout());
      CHECK(c.labels.empty());
      CHECK_FALSE(c.segment);
      CHECK_FALSE(c.side);
      CHECK(c.label(0) == c.def.name + "_1");
    }
    const auto old = loadCarriersJson(path);  // and the carriers reader agrees with it
    REQUIRE(old.size() == set.carriers.size());
    for (std::size_t i = 0; i < old.size(); ++i) {
      CHECK(old[i].name == set.carriers[i].def.name);
      CHECK(old[i].markers_mm == set.carriers[i].def.markers_mm);
    }
  }
  const MarkerSet def = loadMarkerSet(ROMSCOPE_ASSETS_DIR "/carriers/default.json");
  CHECK(def.carriers[0].def.name == "proximal");
  CHECK(def.carriers[0].def.markers_mm[1].y() == 28.59);
  CHECK(def.carriers[1].def.markers_mm[3].z() == 135.0);
}

TEST_CASE("labels, segment, side and landmarks are read") {
  const MarkerSet set = parseMarkerSetJson(
      R"({"carriers": [
            {"name": "thigh_r", "segment": "femur", "side": "right",
             "labels": ["R.Thigh.1", "R.Thigh.2", "R.Thigh.3", "R.Thigh.4"]},
            {"name": "pelvis", "segment": "Pelvis", "markers_mm": [[0,0,0],[50,0,0],[0,40,0]],
             "labels": ["P1", "P2", "P3"]},
            {"name": "shank_l", "segment": "TIBIA", "side": "l", "markers_mm": [[0,0,0],[50,0,0],[0,40,0]]},
            {"name": "loose", "labels": ["a", "b", "c"]}
          ],
          "landmarks": {"LE_R": "R.Knee.Lat", "IJ": "Sternum.Top", "HJC_L": "L.Hip"}})",
      "set.json");
  REQUIRE(set.carriers.size() == 4);
  const MarkerSetCarrier& thigh = set.carriers[0];
  CHECK(thigh.def.name == "thigh_r");
  CHECK(thigh.segment == Segment::Femur);
  CHECK(thigh.side == Side::Right);
  CHECK_FALSE(thigh.hasLayout());
  CHECK(thigh.labels ==
        std::vector<std::string>{"R.Thigh.1", "R.Thigh.2", "R.Thigh.3", "R.Thigh.4"});
  CHECK(thigh.label(2) == "R.Thigh.3");
  CHECK(set.carriers[1].segment == Segment::Pelvis);
  CHECK_FALSE(set.carriers[1].side);
  CHECK(set.carriers[1].def.markers_mm[1].x() == 50.0);
  CHECK(set.carriers[2].segment == Segment::Tibia);
  CHECK(set.carriers[2].side == Side::Left);
  CHECK(set.carriers[2].label(1) == "shank_l_2");
  CHECK_FALSE(set.carriers[3].segment);
  CHECK(set.landmarks.size() == 3);
  CHECK(set.landmarks.at("LE_R") == "R.Knee.Lat");
  CHECK(set.landmarks.at("IJ") == "Sternum.Top");
  CHECK(set.landmarks.at("HJC_L") == "L.Hip");
  CHECK(set.find("pelvis") == &set.carriers[1]);
  CHECK(set.find("nope") == nullptr);
  CHECK(set.forSegment(Segment::Femur, Side::Right) == &set.carriers[0]);
  CHECK(set.forSegment(Segment::Femur, Side::Left) == nullptr);
  CHECK(set.forSegment(Segment::Pelvis, std::nullopt) == &set.carriers[1]);
  CHECK(set.forSegment(Segment::Tibia, Side::Left) == &set.carriers[2]);
  // by a preset's segment name on the joint's side; a midline segment ignores the side
  CHECK(set.forJointSegment("femur", Side::Right) == &set.carriers[0]);
  CHECK(set.forJointSegment("femur", Side::Left) == nullptr);
  CHECK(set.forJointSegment("pelvis", Side::Left) == &set.carriers[1]);
  CHECK(set.forJointSegment("tibia", Side::Left) == &set.carriers[2]);
  CHECK(set.forJointSegment("wing", Side::Left) == nullptr);
  // the carriers reader refuses a carrier without a layout, by name
  const std::string e = errorOf([] {
    parseCarriersJson(R"({"carriers": [{"name": "thigh_r", "labels": ["a", "b", "c"]}]})",
                      "c.json");
  });
  CHECK(contains(e, "carrier 1 ('thigh_r') has no \"markers_mm\""));
}

TEST_CASE("refused: labels that are not 3 to 8 distinct non-empty strings") {
  CHECK(contains(parseError(setText(carrier("thigh", R"("labels": ["a", "b"])"))),
                 "carrier 1 ('thigh') has 2 labels; a carrier needs 3 to 8"));
  CHECK(contains(
      parseError(setText(carrier("thigh", R"("labels": ["1","2","3","4","5","6","7","8","9"])"))),
      "carrier 1 ('thigh') has 9 labels"));
  CHECK_NOTHROW(parseMarkerSetJson(
      setText(carrier("thigh", R"("labels": ["1","2","3","4","5","6","7","8"])")), "s"));
  CHECK(contains(parseError(setText(carrier("thigh", R"("labels": ["a", "", "c"])"))),
                 "carrier 1 ('thigh'), label 2: expected a non-empty string, got \"\""));
  CHECK(contains(parseError(setText(carrier("thigh", R"("labels": ["a", "b", 7])"))),
                 "carrier 1 ('thigh'), label 3: expected a non-empty string, got 7"));
  CHECK(contains(parseError(setText(carrier("thigh", R"("labels": "a,b,c")"))),
                 "carrier 1 ('thigh'): \"labels\" must be an array of strings"));
  CHECK(contains(parseError(setText(carrier("thigh", R"("labels": ["a", "b", "a"])"))),
                 "carrier 1 ('thigh'): the marker label 'a' is used twice"));
}

TEST_CASE("refused: labels and markers_mm of different lengths") {
  const std::string e = parseError(
      setText(carrier("thigh", R"("labels": ["a","b","c","d"], "markers_mm": )" + kTriangle)));
  CHECK(contains(e, "set.json: carrier 1 ('thigh') has 4 labels but 3 markers_mm"));
}

TEST_CASE("refused: a label used by two carriers, names the second carrier") {
  const std::string e = parseError(setText(carrier("thigh", R"("labels": ["a", "b", "c"])") + "," +
                                           carrier("shank", R"("labels": ["d", "b", "e"])")));
  CHECK(contains(e, "carrier 2 ('shank')"));
  CHECK(contains(e, "'b' is used twice"));
}

TEST_CASE("refused: an unknown segment or side") {
  std::string e = parseError(setText(carrier("k", R"("segment": "knee", "side": "right")")));
  CHECK(contains(e, "carrier 1 ('k'): unknown segment \"knee\""));
  CHECK(contains(e, "femur"));  // lists the segments it knows
  e = parseError(setText(carrier("k", R"("segment": 3)")));
  CHECK(contains(e, "carrier 1 ('k'): unknown segment 3"));
  e = parseError(setText(carrier("k", R"("segment": "femur", "side": "up")")));
  CHECK(contains(e, "carrier 1 ('k'): unknown side \"up\" (right, left)"));
}

TEST_CASE("refused: a side on a midline segment, none on a bilateral one") {
  for (const char* midline : {"pelvis", "thorax", "head"}) {
    CAPTURE(midline);
    const std::string e = parseError(
        setText(carrier("c", std::string("\"segment\": \"") + midline + "\", \"side\": \"left\"")));
    CHECK(contains(e, "carrier 1 ('c'): the " + std::string(midline) +
                          " is a midline segment and takes no \"side\""));
  }
  for (const char* bilateral : {"humerus", "forearm", "hand", "femur", "tibia", "foot"}) {
    CAPTURE(bilateral);
    const std::string e =
        parseError(setText(carrier("c", std::string("\"segment\": \"") + bilateral + "\"")));
    CHECK(contains(e, "carrier 1 ('c'): segment " + std::string(bilateral) +
                          " needs a \"side\" (right or left)"));
  }
  // a side without a segment is allowed (it places nothing)
  CHECK_NOTHROW(parseMarkerSetJson(setText(carrier("c", R"("side": "left")")), "s"));
}

TEST_CASE("refused: two carriers on the same segment and side; the other side is fine") {
  const std::string a = carrier("a", R"("segment": "femur", "side": "right")");
  const std::string b = carrier("b", R"("segment": "femur", "side": "left")");
  const std::string c = carrier("c", R"("segment": "femur", "side": "r")");
  CHECK_NOTHROW(parseMarkerSetJson(setText(a + "," + b), "s"));
  CHECK(contains(parseError(setText(a + "," + b + "," + c)),
                 "carrier 3 ('c'): another carrier is already on the right femur"));
  CHECK(contains(parseError(setText(carrier("p", R"("segment": "pelvis")") + "," +
                                    carrier("q", R"("segment": "pelvis")"))),
                 "carrier 2 ('q'): another carrier is already on the pelvis"));
  CHECK(contains(parseError(setText(carrier("a", "") + "," + carrier("a", ""))),
                 "carrier 2 ('a'): the name 'a' is used by another carrier"));
}

TEST_CASE("refused: landmark keys that are not ISB keys, values that are not labels") {
  for (const char* bad : {"KNEE", "LE", "IJ_R", "le_r", "LE_X", "HJC_"}) {
    CAPTURE(bad);
    const std::string e = parseError(
        setText(carrier("a", ""), "\"landmarks\": {\"" + std::string(bad) + "\": \"x\"}"));
    CHECK(contains(e, "landmark \"" + std::string(bad) + "\" is not an ISB landmark key"));
  }
  CHECK(contains(parseError(setText(carrier("a", ""), R"("landmarks": {"LE_R": ""})")),
                 "landmark \"LE_R\": expected a marker label, got \"\""));
  CHECK(contains(parseError(setText(carrier("a", ""), R"("landmarks": {"ME_L": 12})")),
                 "landmark \"ME_L\": expected a marker label, got 12"));
  CHECK(contains(parseError(setText(carrier("a", ""), R"("landmarks": ["LE_R"])")),
                 "\"landmarks\" must be an object"));
  CHECK_NOTHROW(parseMarkerSetJson(
      setText(carrier("a", ""), R"("landmarks": {"SACRUM": "S", "C7": "c7", "MCP2_L": "m"})"),
      "s"));
}

TEST_CASE("carrierColumns: a carrier's labels in its order, wherever they are in the file") {
  const TrcData trc = trcWith({"x", "T.3", "T.1", "y", "T.2"});
  MarkerSetCarrier c;
  c.def.name = "thigh";
  c.labels = {"T.1", "T.2", "T.3"};
  CHECK(carrierColumns(trc, c, "a.trc") == std::vector<std::size_t>{2, 4, 1});
  c.labels = {"T.1", "T.4", "T.3"};
  const std::string e = errorOf([&] { carrierColumns(trc, c, "a.trc"); });
  CHECK(contains(e,
                 "a.trc: has no marker labeled T.4 (carrier \"thigh\"; labels in the file: "
                 "x, T.3, T.1, y, T.2)"));
  // in code, a carrier with two labels (a file could not say so)
  c.labels = {"T.1", "T.2"};
  const std::string two = errorOf([&] { carrierColumns(trc, c, "a.trc"); });
  CHECK(contains(two, "carrier \"thigh\""));
  CHECK(contains(two, "at least 3"));
}

TEST_CASE("carrierColumns: NAME_1, NAME_2, … by default, with counts checked") {
  MarkerSetCarrier c;
  c.def.name = "distal";
  CHECK(carrierColumns(trcWith({"distal_2", "distal_1", "proximal_1", "distal_3"}), c, "a.trc") ==
        std::vector<std::size_t>{1, 0, 3});
  // the numbering stops at the first gap
  CHECK(carrierColumns(trcWith({"distal_1", "distal_2", "distal_3", "distal_5"}), c, "a.trc")
            .size() == 3);
  std::string e = errorOf([&] { carrierColumns(trcWith({"proximal_1", "x"}), c, "a.trc"); });
  CHECK(contains(e,
                 "a.trc: no markers labeled distal_1, distal_2, … (labels in the file: "
                 "proximal_1, x)"));
  e = errorOf([&] { carrierColumns(trcWith({"distal_1", "distal_2"}), c, "a.trc"); });
  CHECK(contains(e,
                 "carrier \"distal\" has 2 marker(s) (distal_1…distal_2); a carrier needs at "
                 "least 3"));
  std::vector<std::string> nine;
  for (int k = 1; k <= 9; ++k) nine.push_back("distal_" + std::to_string(k));
  e = errorOf([&] { carrierColumns(trcWith(nine), c, "a.trc"); });
  CHECK(contains(e, "carrier \"distal\" has more than 8 markers"));
  c.def.markers_mm = {{0, 0, 0}, {40, 0, 0}, {0, 30, 0}, {10, 10, 10}};
  e = errorOf([&] { carrierColumns(trcWith({"distal_1", "distal_2", "distal_3"}), c, "a.trc"); });
  CHECK(contains(e, "carrier \"distal\" has 4 markers in its definition but 3 in the file"));
  // many labels: the message lists the first 12 and an ellipsis
  std::vector<std::string> many;
  for (int k = 0; k < 20; ++k) many.push_back("m" + std::to_string(k));
  e = errorOf([&] { carrierColumns(trcWith(many), c, "a.trc"); });
  CHECK(contains(e, "m11, …)"));
  CHECK_FALSE(contains(e, "m12"));
}

TEST_CASE("markerSetToJson round trips through parseMarkerSetJson") {
  MarkerSet in;
  MarkerSetCarrier a;
  a.def.name = "thigh \"right\"";
  a.segment = Segment::Femur;
  a.side = Side::Right;
  a.labels = {"T.1", "T.2", "T.3", "T.4"};
  a.def.markers_mm = {{0, 0, 0}, {95.123456789012345, 0, 0}, {30, 75, 1e-9}, {60, -25, 30}};
  MarkerSetCarrier b;
  b.def.name = "pelvis";
  b.segment = Segment::Pelvis;
  b.labels = {"P.1", "P.2", "P.3"};
  MarkerSetCarrier c;
  c.def.name = "loose";
  c.def.markers_mm = {{0, 0, 0}, {40, 0, 0}, {0, 30, 0}};
  in.carriers = {a, b, c};
  in.landmarks = {{"LE_R", "R.Knee"}, {"SACRUM", "S"}, {"GH_L", "L.Shoulder"}};
  const nlohmann::json j = markerSetToJson(in);
  const MarkerSet out = parseMarkerSetJson(j.dump(), "round");
  REQUIRE(out.carriers.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    CAPTURE(i);
    CHECK(out.carriers[i].def.name == in.carriers[i].def.name);
    CHECK(out.carriers[i].def.markers_mm == in.carriers[i].def.markers_mm);
    CHECK(out.carriers[i].labels == in.carriers[i].labels);
    CHECK(out.carriers[i].segment == in.carriers[i].segment);
    CHECK(out.carriers[i].side == in.carriers[i].side);
  }
  CHECK(out.landmarks == in.landmarks);
  // optional fields are left out, not written empty
  CHECK_FALSE(j["carriers"][1].contains("markers_mm"));
  CHECK_FALSE(j["carriers"][1].contains("side"));
  CHECK_FALSE(j["carriers"][2].contains("labels"));
  CHECK_FALSE(j["carriers"][2].contains("segment"));
  CHECK_FALSE(markerSetToJson(MarkerSet{}).contains("landmarks"));
  CHECK(parseMarkerSetJson(markerSetToJson(MarkerSet{}).dump(), "empty").carriers.empty());
}
