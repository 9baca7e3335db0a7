// The one rule for carrier definitions (carrierDefinitionProblem, core/tracking/carrier.h): the
// readers, the labeler and checkCarrierDefinition all refuse the same definitions.
#include <limits>
#include <string>

#include <doctest/doctest.h>

#include "core/error/error.h"
#include "core/tracking/carrier.h"
#include "core/tracking/labeling.h"

using romscope::CarrierDefinition;

namespace {

const CarrierDefinition kSound{"forearm", {{0, 0, 0}, {80, 0, 0}, {20, 60, 0}, {50, 20, 35}}};

std::string problemOf(const CarrierDefinition& c) {
  return romscope::carrierDefinitionProblem(c).value_or("");
}

}  // namespace

TEST_CASE("carrier rule: a sound definition has no problem") {
  CHECK_FALSE(romscope::carrierDefinitionProblem(kSound));
  CHECK_NOTHROW(romscope::requireTrackableCarrier(kSound, "carriers.json"));
  CHECK_NOTHROW(romscope::StrayLabeler({kSound}));
}

TEST_CASE("carrier rule: count, finite coordinates and a carrier frame") {
  CarrierDefinition two = kSound;
  two.markers_mm.resize(2);
  CHECK(problemOf(two) == "has 2 markers; a carrier needs at least 3 and at most 8");
  CarrierDefinition nine = kSound;
  for (int k = 0; k < 5; ++k) nine.markers_mm.emplace_back(10.0 * k, 90, 7.0 * k);
  CHECK(problemOf(nine).find("has 9 markers") == 0);
  CarrierDefinition nan = kSound;
  nan.markers_mm[2].y() = std::numeric_limits<double>::quiet_NaN();
  CHECK(problemOf(nan) == "has a non-finite coordinate in marker 3");
  const CarrierDefinition line{"line", {{0, 0, 0}, {50, 0, 0}, {100, 0, 0}, {0, 40, 10}}};
  CHECK(problemOf(line).find("has markers 1, 2 and 3 collinear") == 0);
}

TEST_CASE("carrier rule: an input error naming the source and the carrier, for every user") {
  CarrierDefinition two = kSound;
  two.markers_mm.resize(2);
  try {
    romscope::requireTrackableCarrier(two, "carriers.json");
    FAIL("not refused");
  } catch (const romscope::Error& e) {
    CHECK(e.kind() == romscope::ErrorKind::Input);
    CHECK(std::string(e.what()) ==
          "carriers.json: carrier \"forearm\" has 2 markers; a carrier needs at least 3 and at "
          "most 8");
  }
  // the labeler refuses it the same way (it threw std::invalid_argument before)
  CHECK_THROWS_AS(romscope::StrayLabeler({kSound, two}), romscope::Error);
  // and checkCarrierDefinition warns with the same words
  const auto warnings = romscope::checkCarrierDefinition(two);
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0] == "carrier \"forearm\" " + problemOf(two));
}
