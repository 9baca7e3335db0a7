// Tests core/calibration/anatomical_frame.cpp: the ISB frames of every segment from hand-placed
// landmarks. Each expected axis is written out from anatomy (X anterior, Y superior, Z right on
// both sides), not from the construction; the landmarks are placed in a body frame whose axes are
// those anatomical directions, with the left side the mirror image (z → −z).
#include "core/calibration/anatomical_frame.h"

#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <doctest/doctest.h>

#include "core/calibration/calibration_error.h"
#include "core/geometry/rotation.h"
#include "core/geometry/test_points.h"
#include "support/error_of.h"

using namespace romscope;

namespace {

using V = Eigen::Vector3d;
const V kX(1, 0, 0), kY(0, 1, 0), kZ(0, 0, 1);

std::string errorOf(const std::function<void()>& f) {
  return test::errorOf<CalibrationError>(f);
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// The body-frame position of a landmark on `side`: the right side's coordinates, mirrored for the
// left (the skeleton is symmetric about the sagittal plane z = 0).
V onSide(V p, Side side) {
  if (side == Side::Left) p.z() = -p.z();
  return p;
}

std::string key(const char* abbr, Side side) {
  return std::string(abbr) + (side == Side::Right ? "_R" : "_L");
}

void checkAxes(const RigidFrame& f, const V& x, const V& y, const V& z, double tol = 1e-9) {
  CHECK((f.R.col(0) - x).norm() < tol);
  CHECK((f.R.col(1) - y).norm() < tol);
  CHECK((f.R.col(2) - z).norm() < tol);
  CHECK((f.R.transpose() * f.R - Eigen::Matrix3d::Identity()).norm() < 1e-12);
  CHECK(f.R.determinant() == doctest::Approx(1.0));
}

// One segment's landmarks in the anatomical pose (right-side coordinates, body frame, mm), with
// the origin that anatomy gives for its frame. Each set is placed so that the frame is the body
// frame: X anterior, Y superior, Z right.
struct Case {
  Segment segment;
  bool bilateral;
  std::vector<std::pair<const char*, V>> landmarks;  // abbreviations; midline keys in full
  V origin;
};

// A body offset so that no origin sits at 0.
const V kAt(120, 950, 40);

std::vector<Case> anatomicalPose() {
  return {
      // the ASIS line points right; the PSIS lie behind (−X) the ASIS, at the same height
      {Segment::Pelvis,
       false,
       {{"ASIS_R", {0, 0, 120}},
        {"ASIS_L", {0, 0, -120}},
        {"PSIS_R", {-150, 0, 45}},
        {"PSIS_L", {-150, 0, -45}}},
       {0, 0, 0}},
      // the hip centre above the epicondyles, the lateral one on the outside (+Z on the right)
      {Segment::Femur,
       true,
       {{"HJC", {0, 0, 0}}, {"LE", {0, -420, 45}}, {"ME", {0, -420, -45}}},
       {0, 0, 0}},
      // malleoli at the bottom, condyles above, lateral outside; origin the malleoli's midpoint
      {Segment::Tibia,
       true,
       {{"LM", {0, -800, 35}},
        {"MM", {0, -800, -35}},
        {"LC", {0, -410, 40}},
        {"MC", {0, -410, -40}}},
       {0, -800, 0}},
      // heel behind the metatarsal heads (toes point anterior), the fifth lateral
      {Segment::Foot,
       true,
       {{"CAL", {-50, -850, 0}}, {"MH1", {130, -850, -40}}, {"MH5", {130, -850, 40}}},
       {-50, -850, 0}},
      // IJ in front of C7 (C7 a little higher), PX below IJ, T8 below C7
      {Segment::Thorax,
       false,
       {{"IJ", {0, 0, 0}}, {"C7", {-120, 30, 0}}, {"PX", {20, -180, 0}}, {"T8", {-140, -180, 0}}},
       {0, 0, 0}},
      {Segment::Humerus,
       true,
       {{"GH", {0, 0, 0}}, {"EL", {0, -300, 30}}, {"EM", {0, -300, -30}}},
       {0, 0, 0}},
      // forearm supinated: the radial styloid lateral to the ulnar one
      {Segment::Forearm,
       true,
       {{"US", {0, -250, 0}}, {"RS", {0, -250, 50}}, {"EL", {0, 0, 30}}, {"EM", {0, 0, -30}}},
       {0, -250, 0}},
      // palm forward: the second metacarpal head lateral (thumb side), the styloids above
      {Segment::Hand,
       true,
       {{"MCP2", {0, -90, 40}}, {"MCP5", {0, -90, -40}}, {"RS", {0, 0, 25}}, {"US", {0, 0, -25}}},
       {0, -90, 0}},
      // tragi either side, infraorbital points in front at the same height
      {Segment::Head,
       false,
       {{"TRAG_R", {0, 0, 70}},
        {"TRAG_L", {0, 0, -70}},
        {"IO_R", {80, 0, 35}},
        {"IO_L", {80, 0, -35}}},
       {0, 0, 0}},
  };
}

LandmarkPositions place(const Case& c, Side side) {
  LandmarkPositions lm;
  for (const auto& [abbr, p] : c.landmarks)
    lm[c.bilateral ? key(abbr, side) : std::string(abbr)] =
        (c.bilateral ? onSide(p, side) : p) + kAt;  // midline segments: one, not mirrored
  return lm;
}

std::optional<Side> sideOf(const Case& c, Side side) {
  return c.bilateral ? std::optional<Side>(side) : std::nullopt;
}

std::string title(Segment segment, std::optional<Side> side) {
  return (side ? std::string(side == Side::Right ? "right " : "left ") : std::string()) +
         std::string(segmentName(segment));
}

}  // namespace

TEST_CASE("every segment, both sides: X anterior, Y superior, Z right, origin from anatomy") {
  for (const Case& c : anatomicalPose())
    for (Side side : {Side::Right, Side::Left}) {
      CAPTURE(segmentName(c.segment));
      CAPTURE(sideName(side));
      const AnatomicalFrame af = buildAnatomicalFrame(c.segment, sideOf(c, side), place(c, side));
      checkAxes(af.frame, kX, kY, kZ);  // the same axes on the left: Z still points right
      const V origin = c.bilateral ? onSide(c.origin, side) : c.origin;
      CHECK((af.frame.o_mm - (origin + kAt)).norm() < 1e-9);
      CHECK_FALSE(af.method.empty());
    }
}

TEST_CASE("a global rigid motion of the landmarks moves the frame with them") {
  std::mt19937 rng(20240611);
  for (const Case& c : anatomicalPose())
    for (Side side : {Side::Right, Side::Left})
      for (int trial = 0; trial < 3; ++trial) {
        CAPTURE(segmentName(c.segment));
        CAPTURE(sideName(side));
        const Eigen::Matrix3d Q = test::randomRotation(rng);
        const V t(std::uniform_real_distribution<double>(-2000, 2000)(rng), 300.0 * trial, -1500);
        const LandmarkPositions lm = place(c, side);
        LandmarkPositions moved;
        for (const auto& [k, p] : lm) moved[k] = Q * p + t;
        const RigidFrame a = buildAnatomicalFrame(c.segment, sideOf(c, side), lm).frame;
        const RigidFrame b = buildAnatomicalFrame(c.segment, sideOf(c, side), moved).frame;
        CHECK((b.R - Q * a.R).norm() < 1e-9);
        CHECK((b.o_mm - (Q * a.o_mm + t)).norm() < 1e-8);
      }
}

TEST_CASE("oblique landmarks: the ISB projections, worked by hand") {
  SUBCASE("pelvis tilted forward: the PSIS higher than the ASIS") {
    // v = mid(ASIS) − mid(PSIS) = (150, −30, 0): X along it (already ⊥ Z), Y = Z × X
    const LandmarkPositions lm = {{"ASIS_R", {0, 0, 120}},
                                  {"ASIS_L", {0, 0, -120}},
                                  {"PSIS_R", {-150, 30, 45}},
                                  {"PSIS_L", {-150, 30, -35}}};  // asymmetric z: projected out
    const double n = std::sqrt(150.0 * 150 + 30 * 30);
    checkAxes(buildAnatomicalFrame(Segment::Pelvis, std::nullopt, lm).frame, V(150, -30, 0) / n,
              V(30, 150, 0) / n, kZ);
  }
  SUBCASE("femur with its epicondyles turned: Z in the plane of HJC and the epicondyles") {
    // y = (0, 1, 0); LE − ME = (20, 0, 90): x = y × (LE − ME) ∝ (90, 0, −20), z = x × y
    const LandmarkPositions lm = {
        {"HJC_R", {0, 0, 0}}, {"LE_R", {10, -420, 45}}, {"ME_R", {-10, -420, -45}}};
    const double n = std::sqrt(90.0 * 90 + 20 * 20);
    checkAxes(buildAnatomicalFrame(Segment::Femur, Side::Right, lm).frame, V(90, 0, -20) / n, kY,
              V(20, 0, 90) / n);
  }
  SUBCASE("tibia: Y is not the condyles-to-malleoli line but ⊥ the malleoli in that plane") {
    // Z = LM − MM; IC − IM = (30, 400, 0): X = (IC − IM) × Z ∝ (400, −30, 0); Y = Z × X
    const LandmarkPositions lm = {{"LM_R", {0, 0, 35}},
                                  {"MM_R", {0, 0, -35}},
                                  {"LC_R", {30, 400, 40}},
                                  {"MC_R", {30, 400, -40}}};
    const double n = std::sqrt(400.0 * 400 + 30 * 30);
    const RigidFrame f = buildAnatomicalFrame(Segment::Tibia, Side::Right, lm).frame;
    checkAxes(f, V(400, -30, 0) / n, V(30, 400, 0) / n, kZ);
    CHECK((f.o_mm - V::Zero()).norm() < 1e-12);
  }
}

TEST_CASE("pelvis: the PSIS pair, or SACRUM when the pair is incomplete") {
  LandmarkPositions lm = {{"ASIS_R", {0, 0, 120}}, {"ASIS_L", {0, 0, -120}}};
  lm["SACRUM"] = {-150, 30, 0};  // higher than the ASIS: X tilts down to the front
  const double n = std::sqrt(150.0 * 150 + 30 * 30);
  AnatomicalFrame af = buildAnatomicalFrame(Segment::Pelvis, std::nullopt, lm);
  checkAxes(af.frame, V(150, -30, 0) / n, V(30, 150, 0) / n, kZ);
  CHECK(contains(af.method, "SACRUM"));
  lm["PSIS_R"] = {-150, 0, 45};  // one PSIS alone is not a pair: still SACRUM
  af = buildAnatomicalFrame(Segment::Pelvis, std::nullopt, lm);
  checkAxes(af.frame, V(150, -30, 0) / n, V(30, 150, 0) / n, kZ);
  lm["PSIS_L"] = {-150, 0, -45};  // the pair is preferred over SACRUM
  af = buildAnatomicalFrame(Segment::Pelvis, std::nullopt, lm);
  checkAxes(af.frame, kX, kY, kZ);
  CHECK(contains(af.method, "PSIS_R, PSIS_L"));
  CHECK_FALSE(contains(af.method, "SACRUM"));
}

TEST_CASE("tibia: LC/MC for the condyles, else the femoral epicondyles LE/ME") {
  for (Side side : {Side::Right, Side::Left}) {
    CAPTURE(sideName(side));
    LandmarkPositions lm = {{key("LM", side), onSide({0, 0, 35}, side)},
                            {key("MM", side), onSide({0, 0, -35}, side)},
                            {key("LE", side), onSide({20, 400, 45}, side)},  // anterior of IM
                            {key("ME", side), onSide({20, 400, -45}, side)}};
    // fallback: IC = mid(LE, ME) = (20, 400, 0): X ∝ (400, −20, 0), Y ∝ (20, 400, 0)
    const double n = std::sqrt(400.0 * 400 + 20 * 20);
    AnatomicalFrame af = buildAnatomicalFrame(Segment::Tibia, side, lm);
    checkAxes(af.frame, V(400, -20, 0) / n, V(20, 400, 0) / n, kZ);
    CHECK(contains(af.method, key("LE", side) + ", " + key("ME", side)));
    lm[key("LC", side)] = onSide({0, 390, 40}, side);
    af = buildAnatomicalFrame(Segment::Tibia, side, lm);  // LC without MC: still the fallback
    checkAxes(af.frame, V(400, -20, 0) / n, V(20, 400, 0) / n, kZ);
    lm[key("MC", side)] = onSide({0, 390, -40}, side);
    af = buildAnatomicalFrame(Segment::Tibia, side, lm);  // the condyles win
    checkAxes(af.frame, kX, kY, kZ);
    CHECK(contains(af.method, key("LC", side) + ", " + key("MC", side)));
  }
}

TEST_CASE("foot: CAL/MH1/MH5 when given, else the ISB calcaneus from the tibia's landmarks") {
  for (Side side : {Side::Right, Side::Left}) {
    CAPTURE(sideName(side));
    // ISB calcaneus: y = IC − IM (tibial long axis), x ⊥ the frontal plane IM-MC-LC, origin IM.
    // The tibia is leaning forward here: IC is 40 mm in front of IM.
    LandmarkPositions lm = {{key("LM", side), onSide({0, -800, 35}, side)},
                            {key("MM", side), onSide({0, -800, -35}, side)},
                            {key("LC", side), onSide({40, -400, 40}, side)},
                            {key("MC", side), onSide({40, -400, -40}, side)}};
    const double n = std::sqrt(400.0 * 400 + 40 * 40);
    AnatomicalFrame af = buildAnatomicalFrame(Segment::Foot, side, lm);
    checkAxes(af.frame, V(400, -40, 0) / n, V(40, 400, 0) / n, kZ);
    CHECK((af.frame.o_mm - onSide({0, -800, 0}, side)).norm() < 1e-12);
    CHECK(contains(af.method, "ISB calcaneus"));
    // no condyles: the femoral epicondyles, as for the tibia
    lm.erase(key("LC", side));
    lm.erase(key("MC", side));
    lm[key("LE", side)] = onSide({40, -400, 45}, side);
    lm[key("ME", side)] = onSide({40, -400, -45}, side);
    af = buildAnatomicalFrame(Segment::Foot, side, lm);
    checkAxes(af.frame, V(400, -40, 0) / n, V(40, 400, 0) / n, kZ);
    // Dumas: the heel higher than the metatarsal heads; x from the heel to the heads' midpoint,
    // y ⊥ the plantar plane (up), origin the heel
    lm[key("CAL", side)] = onSide({-50, -820, 0}, side);
    lm[key("MH1", side)] = onSide({130, -850, -40}, side);
    lm[key("MH5", side)] = onSide({130, -850, 40}, side);
    const double m = std::sqrt(180.0 * 180 + 30 * 30);
    af = buildAnatomicalFrame(Segment::Foot, side, lm);
    checkAxes(af.frame, V(180, -30, 0) / m, V(30, 180, 0) / m, kZ);
    CHECK((af.frame.o_mm - onSide({-50, -820, 0}, side)).norm() < 1e-12);
    CHECK(contains(af.method, "CAL"));
  }
}

TEST_CASE("hand: the wrist is the styloids' midpoint with US, the radial styloid without") {
  for (Side side : {Side::Right, Side::Left}) {
    CAPTURE(sideName(side));
    LandmarkPositions lm = {{key("MCP2", side), onSide({0, -90, 40}, side)},
                            {key("MCP5", side), onSide({0, -90, -40}, side)},
                            {key("RS", side), onSide({0, 0, 25}, side)}};
    // RS only: Y = n(RS − mid(MCP)) = n(0, 90, 25) (tilted toward the thumb side); X still palmar
    const double n = std::sqrt(90.0 * 90 + 25 * 25);
    AnatomicalFrame af = buildAnatomicalFrame(Segment::Hand, side, lm);
    // the left hand is the mirror image: Y tilts to −z (its thumb side), Z = X × Y still right
    const V y = side == Side::Right ? V(0, 90, 25) : V(0, 90, -25);
    const V z = side == Side::Right ? V(0, -25, 90) : V(0, 25, 90);
    checkAxes(af.frame, kX, y / n, z / n);
    CHECK(contains(af.method, "RS;"));
    lm[key("US", side)] = onSide({0, 0, -25}, side);  // mid(RS, US) is straight above
    af = buildAnatomicalFrame(Segment::Hand, side, lm);
    checkAxes(af.frame, kX, kY, kZ);
    CHECK(contains(af.method, "RS, US"));
    CHECK((af.frame.o_mm - onSide({0, -90, 0}, side)).norm() < 1e-12);
  }
}

TEST_CASE("head: the infraorbital points' midpoint, or whichever one is given") {
  // IO_R 10 mm low, IO_L 10 mm high: both → level; one → tilted toward it
  LandmarkPositions lm = {{"TRAG_R", {0, 0, 70}}, {"TRAG_L", {0, 0, -70}}};
  lm["IO_R"] = {80, -10, 35};
  const double n = std::sqrt(80.0 * 80 + 10 * 10);
  checkAxes(buildAnatomicalFrame(Segment::Head, std::nullopt, lm).frame, V(80, -10, 0) / n,
            V(10, 80, 0) / n, kZ);
  lm["IO_L"] = {80, 10, -35};
  checkAxes(buildAnatomicalFrame(Segment::Head, std::nullopt, lm).frame, kX, kY, kZ);
  lm.erase("IO_R");
  checkAxes(buildAnatomicalFrame(Segment::Head, std::nullopt, lm).frame, V(80, 10, 0) / n,
            V(-10, 80, 0) / n, kZ);
}

TEST_CASE("SARA hinge: its direction replaces the epicondylar line, oriented, centre projected") {
  for (Side side : {Side::Right, Side::Left})
    for (Segment seg : {Segment::Femur, Segment::Humerus}) {
      CAPTURE(sideName(side));
      CAPTURE(segmentName(seg));
      const bool femur = seg == Segment::Femur;
      // epicondyles palpated badly (the lateral one 10 mm anterior, the medial 10 mm posterior)
      const LandmarkPositions lm = {
          {key(femur ? "HJC" : "GH", side), onSide({0, 0, 0}, side)},
          {key(femur ? "LE" : "EL", side), onSide({10, -420, 45}, side)},
          {key(femur ? "ME" : "EM", side), onSide({-10, -420, -45}, side)}};
      // the true axis: medio-lateral, 15 mm in front of and 5 mm above mid-epicondyles, given
      // pointing medially (the sign must be turned to point right) and through a point far out
      HingeAxis h;
      h.direction = onSide({0, 0, -2}, side);  // not unit either
      h.point_mm = onSide({15, -415, 200}, side);
      const AnatomicalFrame af = buildAnatomicalFrame(seg, side, lm, h);
      // distal centre = (15, −415, 0); y = n(HJC − it) = n(−15, 415, 0); z = the axis, x = y × z
      const double n = std::sqrt(15.0 * 15 + 415 * 415);
      checkAxes(af.frame, V(415, 15, 0) / n, V(-15, 415, 0) / n, kZ);
      CHECK((af.frame.o_mm - V::Zero()).norm() < 1e-12);
      CHECK(contains(af.method, "SARA"));
      // without the hinge the bad epicondyles tilt Z by atan(20/90) ≈ 12.5°
      const AnatomicalFrame plain = buildAnatomicalFrame(seg, side, lm);
      CHECK(std::acos(plain.frame.R.col(2).dot(kZ)) * kDegPerRad ==
            doctest::Approx(std::atan2(20.0, 90.0) * kDegPerRad));
    }
}

TEST_CASE("SARA hinge not ⊥ the long axis: Z is the axis' part ⊥ Y") {
  const LandmarkPositions lm = {
      {"HJC_R", {0, 0, 0}}, {"LE_R", {0, -420, 45}}, {"ME_R", {0, -420, -45}}};
  HingeAxis h;
  h.direction = {0, 0.2, 1};  // tilted 11.3° up laterally
  h.point_mm = {0, -420, 0};  // through mid-epicondyles: the centre does not move
  const AnatomicalFrame af = buildAnatomicalFrame(Segment::Femur, Side::Right, lm, h);
  checkAxes(af.frame, kX, kY, kZ);
}

TEST_CASE("refused: every missing landmark named at once, with the segment and side") {
  for (const Case& c : anatomicalPose())
    for (Side side : {Side::Right, Side::Left}) {
      CAPTURE(segmentName(c.segment));
      const auto s = sideOf(c, side);
      const std::string e = errorOf([&] { buildAnatomicalFrame(c.segment, s, {}); });
      CHECK(contains(e, title(c.segment, s) + ": missing landmark"));
      for (const std::string& need : requiredLandmarks(c.segment, s)) {
        // each required key (or alternative) appears, e.g. "HJC_R", "PSIS_R + PSIS_L or SACRUM"
        const std::string first = need.substr(0, need.find(' '));
        CHECK_MESSAGE(contains(e, first), need);
      }
    }
  // two of three missing: both named in one message, the present one not
  const std::string e = errorOf([] {
    buildAnatomicalFrame(Segment::Femur, Side::Left, {{"LE_L", {0, -420, -45}}});
  });
  CHECK(contains(e, "left femur: missing landmarks HJC_L, ME_L"));
  CHECK_FALSE(contains(e, "LE_L"));
  // a landmark of the other side does not stand in
  const std::string other = errorOf([] {
    buildAnatomicalFrame(Segment::Humerus, Side::Right,
                         {{"GH_L", {0, 0, 0}}, {"EL_R", {0, -300, 30}}, {"EM_R", {0, -300, -30}}});
  });
  CHECK(contains(other, "right humerus: missing landmark GH_R"));
  CHECK(contains(errorOf([] { buildAnatomicalFrame(Segment::Femur, std::nullopt, {}); }),
                 "femur: the side is not known"));
}

TEST_CASE("refused: the tibia and foot name the alternatives they accept") {
  // no condyles at all: the message must not suggest that only LE/ME would do
  const std::string tibia = errorOf([] {
    buildAnatomicalFrame(Segment::Tibia, Side::Right,
                         {{"LM_R", {0, 0, 35}}, {"MM_R", {0, 0, -35}}});
  });
  CHECK(contains(tibia, "right tibia"));
  CHECK(contains(tibia, "LC_R"));
  CHECK(contains(tibia, "MC_R"));
  CHECK(contains(tibia, "LE_R"));
  const std::string foot = errorOf([] { buildAnatomicalFrame(Segment::Foot, Side::Left, {}); });
  CHECK(contains(foot, "left foot"));
  CHECK(contains(foot, "CAL_L"));
  CHECK(contains(foot, "LM_L"));
  // one of CAL/MH1/MH5 given: the other two are named
  const std::string dumas = errorOf([] {
    buildAnatomicalFrame(Segment::Foot, Side::Right, {{"CAL_R", {0, 0, 0}}});
  });
  CHECK(contains(dumas, "MH1_R"));
  CHECK(contains(dumas, "MH5_R"));
}

TEST_CASE("refused: coincident landmarks (under 5 mm apart), named with the segment") {
  const std::string e = errorOf([] {
    buildAnatomicalFrame(Segment::Femur, Side::Right,
                         {{"HJC_R", {0, 0, 0}}, {"LE_R", {0, -420, 2}}, {"ME_R", {0, -420, -2}}});
  });
  CHECK(contains(e, "right femur"));
  CHECK(contains(e, "epicondyles"));
  CHECK(contains(e, "coincide (4.0 mm apart"));
  // 6 mm apart is enough
  CHECK_NOTHROW(buildAnatomicalFrame(
      Segment::Femur, Side::Right,
      {{"HJC_R", {0, 0, 0}}, {"LE_R", {0, -420, 3}}, {"ME_R", {0, -420, -3}}}));
  const std::string asis = errorOf([] {
    buildAnatomicalFrame(Segment::Pelvis, std::nullopt,
                         {{"ASIS_R", {0, 0, 1}}, {"ASIS_L", {0, 0, -1}}, {"SACRUM", {-150, 0, 0}}});
  });
  CHECK(contains(asis, "pelvis: ASIS_R and ASIS_L coincide"));
  // the ASIS midpoint on the PSIS midpoint's line along Z: no anterior direction
  const std::string depth = errorOf([] {
    buildAnatomicalFrame(
        Segment::Pelvis, std::nullopt,
        {{"ASIS_R", {0, 0, 120}}, {"ASIS_L", {0, 0, -120}}, {"SACRUM", {1, 0, 90}}});
  });
  CHECK(contains(depth, "pelvis"));
  CHECK(contains(depth, "coincide"));
  const std::string tragi = errorOf([] {
    buildAnatomicalFrame(Segment::Head, std::nullopt,
                         {{"TRAG_R", {0, 0, 0}}, {"TRAG_L", {0, 0, 0}}, {"IO_R", {80, 0, 35}}});
  });
  CHECK(contains(tragi, "head: the tragi coincide"));
}

TEST_CASE("refused: collinear landmarks; 5° off the line is accepted") {
  // femur: epicondylar line along the long axis
  const std::string femur = errorOf([] {
    buildAnatomicalFrame(Segment::Femur, Side::Left,
                         {{"HJC_L", {0, 0, 0}}, {"LE_L", {0, -400, 0}}, {"ME_L", {0, -440, 0}}});
  });
  CHECK(contains(femur, "left femur"));
  CHECK(contains(femur, "collinear"));
  // thorax: IJ, C7 and mid(PX, T8) on one line
  const std::string thorax = errorOf([] {
    buildAnatomicalFrame(
        Segment::Thorax, std::nullopt,
        {{"IJ", {0, 0, 0}}, {"C7", {0, 100, 0}}, {"PX", {10, -180, 0}}, {"T8", {-10, -180, 0}}});
  });
  CHECK(contains(thorax, "thorax"));
  CHECK(contains(thorax, "collinear"));
  // tibia: the long axis along the malleoli
  const std::string tibia = errorOf([] {
    buildAnatomicalFrame(Segment::Tibia, Side::Right,
                         {{"LM_R", {0, 0, 35}},
                          {"MM_R", {0, 0, -35}},
                          {"LC_R", {0, 0, 400}},
                          {"MC_R", {0, 0, 380}}});
  });
  CHECK(contains(tibia, "right tibia"));
  CHECK(contains(tibia, "collinear"));
  // the limit is about 3° (sin = 0.05): 2° off refused, 5° accepted
  const auto femurAt = [](double deg) {
    const double a = deg * kRadPerDeg;
    const V dir(0, std::cos(a), std::sin(a));  // epicondylar line 'deg' off the long axis
    return LandmarkPositions{{"HJC_R", {0, 0, 0}},
                             {"LE_R", V(0, -420, 0) + 45 * dir},
                             {"ME_R", V(0, -420, 0) - 45 * dir}};
  };
  CHECK(contains(errorOf([&] { buildAnatomicalFrame(Segment::Femur, Side::Right, femurAt(2)); }),
                 "collinear"));
  const RigidFrame ok = buildAnatomicalFrame(Segment::Femur, Side::Right, femurAt(5)).frame;
  checkAxes(ok, kX, kY, kZ);  // Z in the plane of the origin and the epicondyles, ⊥ Y
}

TEST_CASE("Harrington 2007: the published regressions, left mirrors z") {
  // full (with leg length): x = −0.24 PD − 9.9, y = −0.16 PW − 0.04 LL − 7.1,
  // z = s(0.28 PD + 0.16 PW + 7.9); PW 240, PD 150, LL 900
  V full = harringtonHipCentre(240, 150, 900.0, Side::Right);
  CHECK(full.x() == doctest::Approx(-45.9));
  CHECK(full.y() == doctest::Approx(-81.5));
  CHECK(full.z() == doctest::Approx(88.3));
  V left = harringtonHipCentre(240, 150, 900.0, Side::Left);
  CHECK(left.x() == doctest::Approx(-45.9));
  CHECK(left.y() == doctest::Approx(-81.5));
  CHECK(left.z() == doctest::Approx(-88.3));
  // single-variable: x as above, y = −0.30 PW − 10.9, z = s(0.33 PW + 7.3)
  V single = harringtonHipCentre(240, 150, std::nullopt, Side::Right);
  CHECK(single.x() == doctest::Approx(-45.9));
  CHECK(single.y() == doctest::Approx(-82.9));
  CHECK(single.z() == doctest::Approx(86.5));
  CHECK(harringtonHipCentre(240, 150, std::nullopt, Side::Left).z() == doctest::Approx(-86.5));
  // a second subject, so that each coefficient is pinned: PW 200, PD 130, LL 850
  full = harringtonHipCentre(200, 130, 850.0, Side::Right);
  CHECK(full.x() == doctest::Approx(-41.1));
  CHECK(full.y() == doctest::Approx(-73.1));
  CHECK(full.z() == doctest::Approx(76.3));
  single = harringtonHipCentre(200, 130, std::nullopt, Side::Left);
  CHECK(single.x() == doctest::Approx(-41.1));
  CHECK(single.y() == doctest::Approx(-70.9));
  CHECK(single.z() == doctest::Approx(-73.3));
  // leg length only moves y
  const V longer = harringtonHipCentre(200, 130, 950.0, Side::Right);
  CHECK(longer.y() - full.y() == doctest::Approx(-4.0));
  CHECK(longer.x() == doctest::Approx(full.x()));
  CHECK(longer.z() == doctest::Approx(full.z()));
}
