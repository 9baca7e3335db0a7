#include "core/io/carrier_json.h"

#include <functional>
#include <random>
#include <string>

#include <doctest/doctest.h>

#include "core/io/input_error.h"
#include "input_error_capture.h"

using romscope::CarrierDefinition;
using romscope::InputError;
using romscope::parseCarriersJson;

namespace {

using romscope::test::errorOf;

std::string parseError(const std::string& text) {
  return errorOf([&] { parseCarriersJson(text, "rig.json"); });
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

const std::string kTriangle = "[[0,0,0],[40,0,0],[0,30,0]]";

std::string oneCarrier(const std::string& markers, const std::string& name = "\"distal\"") {
  return "{\"carriers\": [{\"name\": " + name + ", \"markers_mm\": " + markers + "}]}";
}

}  // namespace

TEST_CASE("parseCarriersJson reads names and markers in order") {
  const auto carriers = parseCarriersJson(
      R"({"carriers": [
            {"name": "distal", "markers_mm": [[0, 0, 0], [40.5, 0, 0], [0, 30, 0], [1, 2, 3]]},
            {"name": "proximal", "markers_mm": [[0, 0, 0], [0, 50, 0], [0, 0, 25]]}
          ]})",
      "rig.json");
  REQUIRE(carriers.size() == 2);
  CHECK(carriers[0].name == "distal");
  REQUIRE(carriers[0].markers_mm.size() == 4);
  CHECK(carriers[0].markers_mm[1].x() == 40.5);
  CHECK(carriers[0].markers_mm[3].z() == 3.0);
  CHECK(carriers[1].name == "proximal");
  CHECK(carriers[1].markers_mm[2].z() == 25.0);
}

TEST_CASE("loadCarriersJson reads the fixture and names a missing file") {
  const auto carriers = romscope::loadCarriersJson(ROMSCOPE_TEST_DATA_DIR "/io/carriers.json");
  REQUIRE(carriers.size() == 2);
  CHECK(carriers[0].name == "proximal");
  CHECK(carriers[0].markers_mm.size() == 4);
  CHECK(carriers[1].name == "distal");
  CHECK(carriers[1].markers_mm[1].x() == 35.5);

  const std::string e = errorOf([] { romscope::loadCarriersJson("/nonexistent/rig.json"); });
  CHECK(contains(e, "/nonexistent/rig.json"));
  CHECK(contains(e, "cannot be opened"));
}

TEST_CASE("formatCarriersJson round trips exactly") {
  std::vector<CarrierDefinition> in(2);
  in[0].name = "distal \"forearm\"";
  in[0].markers_mm = {{0, 0, 0}, {40.123456789012345, 0.1, -0.3}, {0.7, 30.000000001, 1e-9}};
  in[1].name = "proximal";
  for (int i = 0; i < 8; ++i) {
    in[1].markers_mm.emplace_back(i * 10.0 + 0.1, (i % 3) * 7.0 + i * i, (i % 2) * -5.5);
  }
  const std::string text = romscope::formatCarriersJson(in);
  const auto out = parseCarriersJson(text, "formatted");
  REQUIRE(out.size() == in.size());
  for (std::size_t c = 0; c < in.size(); ++c) {
    CHECK(out[c].name == in[c].name);
    REQUIRE(out[c].markers_mm.size() == in[c].markers_mm.size());
    for (std::size_t m = 0; m < in[c].markers_mm.size(); ++m) {
      CHECK(out[c].markers_mm[m] == in[c].markers_mm[m]);
    }
  }
  CHECK(romscope::formatCarriersJson(out) == text);
  CHECK(parseCarriersJson(romscope::formatCarriersJson({}), "empty").empty());
}

TEST_CASE("bad carrier files are errors naming the source") {
  SUBCASE("syntax error: line and nlohmann's position") {
    const std::string e = parseError("{\n  \"carriers\": [\n    {\"name\": \"a\",,}\n  ]\n}");
    CHECK(contains(e, "rig.json:3:"));
    CHECK(contains(e, "not valid JSON"));
    CHECK(contains(e, "byte"));
    CHECK(contains(e, "line 3"));
  }
  SUBCASE("empty text") {
    const std::string e = parseError("");
    CHECK(contains(e, "rig.json"));
    CHECK(contains(e, "not valid JSON"));
  }
  SUBCASE("top level not an object") {
    CHECK(contains(parseError("[1, 2]"), "rig.json"));
  }
  SUBCASE("missing carriers") {
    const std::string e = parseError(R"({"carrier": []})");
    CHECK(contains(e, "rig.json"));
    CHECK(contains(e, "carriers"));
  }
  SUBCASE("carriers not an array") {
    const std::string e = parseError(R"({"carriers": {"name": "a"}})");
    CHECK(contains(e, "rig.json"));
    CHECK(contains(e, "array"));
  }
  SUBCASE("carrier not an object") {
    CHECK(contains(parseError(R"({"carriers": [3]})"), "carrier 1"));
  }
  SUBCASE("no name") {
    const std::string e =
        parseError(R"({"carriers": [{"markers_mm": [[0,0,0],[1,0,0],[0,1,0]]}]})");
    CHECK(contains(e, "rig.json"));
    CHECK(contains(e, "no name"));
  }
  SUBCASE("name not a string / empty") {
    CHECK(contains(parseError(oneCarrier(kTriangle, "7")), "no name"));
    CHECK(contains(parseError(oneCarrier(kTriangle, "\"\"")), "no name"));
  }
  SUBCASE("duplicate names") {
    const std::string e = parseError(R"({"carriers": [{"name": "a", "markers_mm": )" + kTriangle +
                                     R"(}, {"name": "a", "markers_mm": )" + kTriangle + "}]}");
    CHECK(contains(e, "rig.json"));
    CHECK(contains(e, "carrier 2"));
    CHECK(contains(e, "'a'"));
  }
  SUBCASE("missing markers_mm") {
    CHECK(contains(parseError(R"({"carriers": [{"name": "a"}]})"), "markers_mm"));
  }
  SUBCASE("too few markers") {
    const std::string e = parseError(oneCarrier("[[0,0,0],[1,0,0]]"));
    CHECK(contains(e, "rig.json"));
    CHECK(contains(e, "has 2 markers"));
  }
  SUBCASE("too many markers") {
    std::string markers = "[[0,0,0],[1,0,0],[0,1,0]";
    for (int i = 0; i < 6; ++i) markers += ",[" + std::to_string(i) + ",5,5]";
    markers += "]";
    const std::string e = parseError(oneCarrier(markers));
    CHECK(contains(e, "has 9 markers"));
  }
  SUBCASE("marker not three numbers") {
    CHECK(contains(parseError(oneCarrier("[[0,0,0],[1,0],[0,1,0]]")), "marker 2"));
    CHECK(contains(parseError(oneCarrier("[[0,0,0],[1,0,0],[0,\"1\",0]]")), "marker 3"));
    CHECK(contains(parseError(oneCarrier("[[0,0,0],[1,0,0],[0,1,0,4]]")), "marker 3"));
    CHECK(contains(parseError(oneCarrier("[[0,0,0],[1,0,0],[0,1,null]]")), "marker 3"));
    CHECK(contains(parseError(oneCarrier("[[0,0,0],[1,0,0],7]")), "marker 3"));
  }
  SUBCASE("non-finite number") {
    const std::string e = parseError(oneCarrier("[[0,0,0],[1e999,0,0],[0,1,0]]"));
    CHECK(contains(e, "rig.json"));
    CHECK(contains(e, "1e999"));
  }
  SUBCASE("collinear first three markers") {
    const std::string e = parseError(oneCarrier("[[0,0,0],[10,0,0],[20,0.001,0],[0,10,0]]"));
    CHECK(contains(e, "rig.json"));
    CHECK(contains(e, "collinear"));
    CHECK(contains(parseError(oneCarrier("[[0,0,0],[0,0,0],[0,10,0]]")), "collinear"));
  }
}

TEST_CASE("random corruption of a valid definition gives InputError or a parse, never a crash") {
  const std::string good =
      R"({"carriers": [{"name": "distal", "markers_mm": [[0, 0, 0], [80, 0, 0], [20, 60, 0]]}]})";
  std::mt19937 rng(5);
  const std::string alphabet = "{}[],:\"0123456789.-e namrkscid_";
  for (int trial = 0; trial < 3000; ++trial) {
    std::string s = good;
    for (int e = 0; e < 1 + static_cast<int>(rng() % 3); ++e) {
      const std::size_t at = rng() % s.size();
      if (rng() % 2)
        s[at] = alphabet[rng() % alphabet.size()];
      else
        s.erase(at, 1 + rng() % 4);
      if (s.empty()) break;
    }
    const std::string err = errorOf([&] { parseCarriersJson(s, "rig.json"); });
    if (err != "<no exception>") CHECK(err.rfind("rig.json", 0) == 0);
  }
}
