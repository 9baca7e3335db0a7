// Tests core/measure/angle_csv.cpp: the contract's first six columns and empty invalid cells.
#include "core/measure/angle_csv.h"

#include <cstdio>
#include <string>

#include <doctest/doctest.h>

using namespace romscope;

namespace {
std::string render(const JointPreset* preset, bool two, const AngleFrame& a) {
  std::FILE* f = std::tmpfile();
  {
    AngleCsvWriter w(f, preset, two);
    w.writeHeader();
    w.writeRow(12, 0.2, a);
    REQUIRE(w.flush());
  }
  std::rewind(f);
  std::string s;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, f)) s += buf;
  std::fclose(f);
  return s;
}
}  // namespace

TEST_CASE("header starts with the contract's six columns; clinical names follow with a preset") {
  AngleFrame a;
  a.valid = true;
  a.raw_deg = {10.5, -2.25, 3};
  a.clinical_deg = {10.5, -2.25, 3};
  a.visible_distal = 4;
  const std::string plain = render(nullptr, false, a);
  CHECK(plain.rfind("frame,time_s,angle1_deg,angle2_deg,angle3_deg,valid,gimbal_lock,", 0) == 0);
  CHECK(plain.find("\n12,0.2,10.5000,-2.2500,3.0000,1,0,") != std::string::npos);
  const JointPreset knee = jointPreset(Joint::Knee, Side::Left);
  const std::string named = render(&knee, true, a);
  CHECK(named.rfind("frame,time_s,angle1_deg,angle2_deg,angle3_deg,valid,flexion_extension_deg,"
                    "varus_valgus_deg,internal_rotation_external_rotation_deg,",
                    0) == 0);
  CHECK(named.find("residual_proximal_mm,visible_proximal") != std::string::npos);
}

TEST_CASE("invalid frames leave the angle cells empty and valid = 0") {
  AngleFrame a;
  a.visible_distal = 2;
  const std::string s = render(nullptr, false, a);
  CHECK(s.find("\n12,0.2,,,,0,") != std::string::npos);
}
