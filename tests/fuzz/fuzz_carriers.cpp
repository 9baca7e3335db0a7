// libFuzzer target: arbitrary text through the carriers and marker-set JSON readers
// (core/io/carrier_json.cpp, marker_set.cpp, json_text.cpp).
// Properties beyond "no crash, no UB, no out-of-bounds read" (ASan/UBSan):
// - a file either parses or throws InputError naming the source, as a marker set and as a
//   plain carriers file; every carriers file is a marker set;
// - what parses keeps the documented limits (3–8 markers and labels, a carrier frame);
// - a marker set written as JSON (markerSetToJson) and a carriers file written by
//   formatCarriersJson read back to the same carriers, labels, placements and landmarks.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/carrier_json.h"
#include "core/io/input_error.h"
#include "core/io/marker_set.h"

using namespace romscope;

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

bool rejects(const InputError& e, std::string_view source) {
  const std::string_view what = e.what();
  return what.substr(0, source.size()) == source && what.size() > source.size() &&
         what[source.size()] == ':';
}

bool sameCarrier(const CarrierDefinition& a, const CarrierDefinition& b) {
  return a.name == b.name && a.markers_mm == b.markers_mm;
}

void checkMarkerSet(const MarkerSet& set) {
  for (const MarkerSetCarrier& c : set.carriers) {
    check(!c.def.name.empty());
    check(c.def.markers_mm.empty() ||
          (c.def.markers_mm.size() >= 3 && c.def.markers_mm.size() <= kMaxCarrierMarkers));
    check(c.labels.empty() || (c.labels.size() >= 3 && c.labels.size() <= kMaxCarrierMarkers));
    check(!c.hasLayout() || c.labels.empty() || c.labels.size() == c.def.markers_mm.size());
    check(!c.hasLayout() || carrierFrame(c.def.markers_mm).has_value());
    check(set.find(c.def.name) == &c);
    if (c.segment) check(set.forSegment(*c.segment, c.side) == &c);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);

  MarkerSet set;
  bool is_set = true;
  try {
    set = parseMarkerSetJson(text, "fuzz.json");
  } catch (const InputError& e) {
    check(rejects(e, "fuzz.json"));
    is_set = false;
  }
  std::vector<CarrierDefinition> carriers;
  bool is_carriers = true;
  try {
    carriers = parseCarriersJson(text, "fuzz.json");
  } catch (const InputError& e) {
    check(rejects(e, "fuzz.json"));
    is_carriers = false;
  }
  check(is_set || !is_carriers);
  if (!is_set) return 0;

  checkMarkerSet(set);
  const MarkerSet back = parseMarkerSetJson(markerSetToJson(set).dump(), "back.json");
  check(back.carriers.size() == set.carriers.size());
  for (std::size_t c = 0; c < set.carriers.size(); ++c) {
    check(sameCarrier(back.carriers[c].def, set.carriers[c].def));
    check(back.carriers[c].labels == set.carriers[c].labels);
    check(back.carriers[c].segment == set.carriers[c].segment);
    check(back.carriers[c].side == set.carriers[c].side);
  }
  check(back.landmarks == set.landmarks);

  if (!is_carriers) return 0;
  check(carriers.size() == set.carriers.size());
  const std::vector<CarrierDefinition> again =
      parseCarriersJson(formatCarriersJson(carriers), "again.json");
  check(again.size() == carriers.size());
  for (std::size_t c = 0; c < carriers.size(); ++c) check(sameCarrier(again[c], carriers[c]));
  return 0;
}
