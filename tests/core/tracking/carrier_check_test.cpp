// checkCarrierDefinition: warnings for carrier definitions that cannot be labeled reliably.
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "core/tracking/labeling.h"

namespace {

using romscope::CarrierDefinition;
using romscope::checkCarrierDefinition;

bool anyContains(const std::vector<std::string>& warnings, const std::string& text) {
  for (const auto& w : warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

std::string joined(const std::vector<std::string>& warnings) {
  std::string s;
  for (const auto& w : warnings) s += w + "\n";
  return s;
}

}  // namespace

TEST_CASE("carrier check: sound asymmetric definitions give no warnings") {
  const CarrierDefinition a{"distal", {{0, 0, 0}, {110, 0, 0}, {-10, 65, 0}, {-35, 75, 30}}};
  const CarrierDefinition b{"proximal", {{0, 0, 0}, {55, 0, 0}, {115, 105, 0}}};
  const CarrierDefinition planar{"planar", {{0, 0, 0}, {90, 0, 0}, {-35, 105, 0}, {-25, 65, 0}}};
  for (const auto* c : {&a, &b, &planar}) {
    const auto w = checkCarrierDefinition(*c);
    INFO(joined(w));
    CHECK(w.empty());
  }
}

TEST_CASE("carrier check: an equilateral triangle is symmetric") {
  const CarrierDefinition tri{"tri", {{0, 0, 0}, {60, 0, 0}, {30, 51.9615242, 0}}};
  const auto w = checkCarrierDefinition(tri);
  INFO(joined(w));
  REQUIRE_FALSE(w.empty());
  CHECK(anyContains(w, "carrier \"tri\""));
  CHECK(anyContains(w, "preserves every pairwise distance"));
  CHECK(anyContains(w, "5 such relabelings"));  // 2 rotations + 3 flips
  CHECK(anyContains(w, "markers 1, 2 and 3 can be confused"));
  // the near-equal distance warnings too (all three are equal)
  CHECK(anyContains(w, "differ by less than 2×tolerance"));
}

TEST_CASE("carrier check: a square and a mirror-symmetric kite are symmetric") {
  const CarrierDefinition square{"square", {{0, 0, 0}, {50, 0, 0}, {50, 50, 0}, {0, 50, 0}}};
  auto w = checkCarrierDefinition(square);
  INFO(joined(w));
  CHECK(anyContains(w, "7 such relabelings"));  // dihedral group of order 8

  // kite: marker 1 on the axis, 2 and 4 mirror images, 3 on the axis; all distances otherwise
  // well apart
  const CarrierDefinition kite{"kite", {{0, 0, 0}, {40, 35, 0}, {120, 0, 0}, {40, -35, 0}}};
  w = checkCarrierDefinition(kite);
  INFO(joined(w));
  CHECK(anyContains(w, "relabeling 2→4, 4→2 preserves every pairwise distance"));
  CHECK(anyContains(w, "markers 2 and 4 can be confused"));

  // non-planar with a mirror plane: a relabeling that only a reflection achieves
  const CarrierDefinition tent{"tent", {{0, 0, 0}, {100, 0, 0}, {50, 70, 0}, {50, 25, 45}}};
  w = checkCarrierDefinition(tent);
  INFO(joined(w));
  CHECK(anyContains(w, "mirror symmetry"));
  CHECK(anyContains(w, "relabeling 1→2, 2→1"));
}

TEST_CASE("carrier check: near-equal distances name the carrier and the markers") {
  // 1–2 is 50.0 mm, 1–3 is 50.4 mm; the rest far apart
  const CarrierDefinition c{"distal", {{0, 0, 0}, {50, 0, 0}, {-20.0, 46.24, 0}, {30, 80, 40}}};
  const auto w = checkCarrierDefinition(c);
  INFO(joined(w));
  CHECK(anyContains(w,
                    "carrier \"distal\": distances 1–2 (50.0 mm) and 1–3 (50.4 mm) differ by "
                    "less than 2×tolerance; markers 2 and 3 can be confused"));
  // a tighter tolerance makes the same definition acceptable on that count
  const auto tight = checkCarrierDefinition(c, 0.1);
  INFO(joined(tight));
  CHECK_FALSE(anyContains(tight, "differ by less than"));
}

TEST_CASE("carrier check: disjoint pairs with near-equal distances") {
  const CarrierDefinition c{"p", {{0, 0, 0}, {70, 0, 0}, {-10, 95, 0}, {40, 135, 30}}};
  const auto w = checkCarrierDefinition(c);
  INFO(joined(w));
  // 1–2 = 70.0 and 3–4 = 70.7
  CHECK(anyContains(w, "pairs 1–2 and 3–4 can be confused"));
}

TEST_CASE("carrier check: collinear first three markers") {
  const CarrierDefinition c{"line", {{0, 0, 0}, {50, 0, 0}, {130, 0.2, 0}, {20, 90, 35}}};
  const auto w = checkCarrierDefinition(c);
  INFO(joined(w));
  CHECK(anyContains(w, "carrier \"line\" has markers 1, 2 and 3 collinear"));
}

TEST_CASE("carrier check: markers closer than 10 mm") {
  const CarrierDefinition c{"close", {{0, 0, 0}, {110, 0, 0}, {-10, 65, 0}, {-4, 70, 3}}};
  const auto w = checkCarrierDefinition(c);
  INFO(joined(w));
  CHECK(anyContains(w, "carrier \"close\": markers 3 and 4 are 8.4 mm apart"));
}

TEST_CASE("carrier check: too few markers") {
  const CarrierDefinition c{"two", {{0, 0, 0}, {50, 0, 0}}};
  const auto w = checkCarrierDefinition(c);
  REQUIRE(w.size() == 1);
  CHECK(anyContains(w, "at least 3"));
}
