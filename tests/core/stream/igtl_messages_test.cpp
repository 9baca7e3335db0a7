// Device names, the raw header, and one frame's packed messages: sizes, CRCs, values.
#include "core/stream/igtl_messages.h"

#include <set>

#include <doctest/doctest.h>

#include "core/joints/catalogue.h"
#include "core/stream/igtl_names.h"
#include "core/stream/igtl_wire.h"

using namespace romscope;

namespace {

IgtlFrame sampleFrame() {
  IgtlFrame f;
  f.device_frame = 7;
  f.timestamp_ns = 1'700'000'000'250'000'000ull;
  IgtlPose distal{"DistalToTracker", Eigen::Matrix3d::Identity(), {10, 20, 30}, true};
  IgtlPose proximal{"ProximalToTracker", Eigen::Matrix3d::Identity(), {-1, -2, -3}, true};
  f.carriers = {distal, proximal};
  f.joint = {"DistalToProximal", Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), true};
  f.angles = {{"RKneeVarus", 1.5}, {"RKneeIntRotation", -2.25}, {"RKneeFlexion", 45.126}};
  f.valid = true;
  return f;
}

float floatAt(std::span<const std::uint8_t> b, std::size_t i) {
  const std::uint32_t v = (std::uint32_t{b[i]} << 24) | (std::uint32_t{b[i + 1]} << 16) |
                          (std::uint32_t{b[i + 2]} << 8) | b[i + 3];
  float f;
  std::memcpy(&f, &v, 4);
  return f;
}

}  // namespace

TEST_CASE("device names follow PLUS and fit the 20-character field") {
  CHECK(igtlCarrierTransformName("distal") == "DistalToTracker");
  CHECK(igtlCarrierTransformName("left thigh_2") == "LeftThigh2ToTracker");
  CHECK(igtlCarrierTransformName("a very long carrier name").size() == kIgtlNameMax);
  // two carriers whose names agree in their first 11 characters still feed two nodes
  const auto two = igtlCarrierTransformNames({"left thigh cluster A", "left thigh cluster B"});
  REQUIRE(two.size() == 2);
  CHECK(two[0] == "LeftThighClToTracker");
  CHECK(two[1] == "LeftThighC2ToTracker");
  CHECK(igtlCarrierTransformNames({"distal", "proximal"}) ==
        std::vector<std::string>{"DistalToTracker", "ProximalToTracker"});
  const auto same = igtlCarrierTransformNames({"x", "x", "x2"});  // "X2" is taken by then
  CHECK(same == std::vector<std::string>{"XToTracker", "X2ToTracker", "X23ToTracker"});
  CHECK(igtlJointTransformName("distal", "proximal") == "DistalToProximal");
  CHECK(igtlJointTransformName("shank", "") == "ShankToNeutral");
  CHECK(igtlJointTransformName("forearm_carrier", "upper_arm_carrier").size() <= kIgtlNameMax);
  const JointPreset knee = jointPreset(Joint::Knee, Side::Right);
  const std::set<std::string> knee_names = {igtlAngleName(&knee, 0), igtlAngleName(&knee, 1),
                                            igtlAngleName(&knee, 2)};
  CHECK(knee_names == std::set<std::string>{"RKneeFlexion", "RKneeVarus", "RKneeIntRotation"});
  const JointPreset hip = jointPreset(Joint::Hip, Side::Left);
  CHECK(igtlAngleName(&hip, 0).rfind("LHip", 0) == 0);
  CHECK(igtlAngleName(nullptr, 0) == "JointAngle1");
  const JointPreset shoulder = jointPreset(Joint::Shoulder, Side::Right);
  CHECK(igtlAngleName(&shoulder, 0) == "RShoulderPlaneOfElev");
  const JointPreset neck = jointPreset(Joint::Neck, Side::Right);
  CHECK(igtlAngleName(&neck, 1) == "NeckRightLatFlexion");
  // every preset: three distinct names that fit
  for (const Joint j : allJoints())
    for (const Side s : {Side::Right, Side::Left}) {
      const JointPreset p = jointPreset(j, s);
      std::set<std::string> names;
      for (int k = 0; k < 3; ++k) {
        const std::string n = igtlAngleName(&p, k);
        CHECK_MESSAGE(n.size() <= kIgtlNameMax, n);
        names.insert(n);
      }
      CHECK(names.size() == 3);
    }
}

TEST_CASE("a TRANSFORM's bytes match 1.11's golden bytes (docs/openigtlink.md §1.2)") {
  IgtlFrame f;
  f.timestamp_ns = 1'000'000'000ull;  // 1 s
  f.carriers = {{"StylusToTracker", Eigen::Matrix3d::Identity(), {1, 0, 0}, true}};
  const IgtlPacked p = packIgtlFrame(f);
  REQUIRE(!p.segments.empty());
  const IgtlSegment& s = p.segments[0];
  CHECK(s.size == 106);
  const auto bytes = std::span<const std::uint8_t>(p.bytes).subspan(s.offset, s.size);
  const IgtlHeader h = parseIgtlHeader(bytes.first<kIgtlHeaderSize>());
  CHECK(h.version == 1);
  CHECK(h.type == "TRANSFORM");
  CHECK(h.name == "StylusToTracker");
  CHECK(h.timestamp == (1ull << 32));
  CHECK(h.body_size == 48);
  CHECK(h.crc == 0x78ea374632458618ull);
  CHECK(igtlCrc64(bytes.subspan(kIgtlHeaderSize)) == h.crc);
}

TEST_CASE("CRC-64 is ECMA-182 and the time stamp is 32.32 fixed point") {
  const std::string check = "123456789";
  CHECK(igtlCrc64(std::span(reinterpret_cast<const std::uint8_t*>(check.data()), 9)) ==
        0x6c40df5f0b497347ull);
  const std::uint64_t ns = 1'700'000'000'123'456'789ull;
  CHECK((igtlTimestampFromNs(ns) >> 32) == 1'700'000'000ull);
  CHECK(static_cast<std::int64_t>(igtlTimestampToNs(igtlTimestampFromNs(ns)) - ns) <= 1);
  CHECK(static_cast<std::int64_t>(ns - igtlTimestampToNs(igtlTimestampFromNs(ns))) <= 1);
}

TEST_CASE("a valid frame: carriers, joint, angles as STRING, TDATA; every CRC right") {
  const IgtlFrame f = sampleFrame();
  const IgtlPacked p = packIgtlFrame(f);
  std::vector<std::pair<std::string, std::string>> seen;
  std::size_t end = 0;
  for (const auto& s : p.segments) {
    CHECK(s.offset == end);  // back to back
    end = s.offset + s.size;
    const auto bytes = std::span<const std::uint8_t>(p.bytes).subspan(s.offset, s.size);
    const IgtlHeader h = parseIgtlHeader(bytes.first<kIgtlHeaderSize>());
    CHECK(h.body_size == s.size - kIgtlHeaderSize);
    CHECK(h.crc == igtlCrc64(bytes.subspan(kIgtlHeaderSize)));
    CHECK(h.type == igtlTypeName(s.type));
    CHECK(igtlTimestampToNs(h.timestamp) / 1000 == f.timestamp_ns / 1000);
    seen.emplace_back(h.type, h.name);
    if (h.name == "DistalToTracker") {  // column-major rotation, then translation
      CHECK(floatAt(bytes, 58) == 1.0f);
      CHECK(floatAt(bytes, 58 + 36) == 10.0f);
      CHECK(floatAt(bytes, 58 + 44) == 30.0f);
    }
    if (h.name == "RKneeFlexion") {
      const std::string text(bytes.begin() + 62, bytes.end());
      CHECK(text == "45.13");  // degrees, two decimals
    }
  }
  CHECK(end == p.bytes.size());
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"TRANSFORM", "DistalToTracker"},
      {"TRANSFORM", "ProximalToTracker"},
      {"TRANSFORM", "DistalToProximal"},
      {"STRING", "RKneeVarus"},
      {"STRING", "RKneeIntRotation"},
      {"STRING", "RKneeFlexion"},
      {"TDATA", "Tracker"}};
  CHECK(seen == expected);
}

TEST_CASE("an invalid frame: the visible carrier, a STATUS, no joint and no angles") {
  IgtlFrame f = sampleFrame();
  f.carriers[1].valid = false;
  f.joint.valid = false;
  f.angles.clear();
  f.valid = false;
  f.send_status = true;
  f.status_reason = "occluded";
  f.status_text = "proximal carrier: 2 markers visible";
  const IgtlPacked p = packIgtlFrame(f);
  std::vector<std::string> names;
  for (const auto& s : p.segments) names.push_back(s.name);
  CHECK(names == std::vector<std::string>{"DistalToTracker", "DistalToProximal", "Tracker"});
  const IgtlSegment& status = p.segments[1];
  CHECK(status.type == kIgtlStatus);
  const auto body = std::span<const std::uint8_t>(p.bytes).subspan(status.offset + 58);
  CHECK(((body[0] << 8) | body[1]) == 16);  // STATUS_NOT_PRESENT
  CHECK(std::string(body.begin() + 10, body.begin() + 18) == "occluded");
}
