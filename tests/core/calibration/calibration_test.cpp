// Tests core/calibration/calibration.cpp: calibrate() on the synthetic subject of
// core/sim/anatomical_subject.cpp, whose skeleton (segment origins and landmarks, right side; the
// left mirrors z) gives the ground truth written out below.
#include "core/calibration/calibration.h"

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include <doctest/doctest.h>

#include "core/calibration/calibration_error.h"
#include "core/geometry/rotation.h"
#include "core/io/input_error.h"
#include "core/joints/landmark.h"
#include "core/measure/calibrated.h"
#include "core/sim/anatomical_subject.h"
#include "support/error_of.h"

using namespace romscope;

namespace {

using V = Eigen::Vector3d;

std::string errorOf(const std::function<void()>& f) {
  return test::errorOf<std::exception>(f);
}

template <class E>
bool throwsType(const std::function<void()>& f) {
  try {
    f();
  } catch (const E&) {
    return true;
  } catch (...) {
    return false;
  }
  return false;
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

AnatomicalSubjectConfig config(Joint joint, Side side, MarkerNoiseSpec noise = {0.0},
                               unsigned seed = 3) {
  AnatomicalSubjectConfig c;
  c.joint = joint;
  c.side = side;
  c.noise = noise;
  c.seed = seed;
  return c;
}

CalibrationInput staticInput(const AnatomicalSubject& s, double seconds = 2.0) {
  CalibrationInput in;
  in.marker_set = s.markerSet();
  in.static_trial = s.staticTrial(seconds);
  in.static_source = "static.trc";
  return in;
}

double* sample(TrcData& trc, std::size_t frame, const std::string& label) {
  const auto col = trc.findLabel(label);
  REQUIRE(col);
  return trc.coords_mm.data() + (frame * trc.labels.size() + *col) * 3;
}

void hide(TrcData& trc, std::size_t begin, std::size_t end, const std::string& label) {
  for (std::size_t f = begin; f < end; ++f) {
    double* p = sample(trc, f, label);
    p[0] = p[1] = p[2] = std::numeric_limits<double>::quiet_NaN();
  }
}

std::string key(const char* abbr, Side side) {
  return landmarkKey(abbr, side);
}

V onSide(V p, Side side) {
  if (side == Side::Left) p.z() = -p.z();
  return p;
}

// A landmark of a segment's calibration in that segment's anatomical frame.
V inAnatomical(const SegmentCalibration& s, const std::string& k) {
  REQUIRE(s.landmarks.count(k));
  return s.anatomical.fromParent(s.landmarks.at(k));
}

// The hip centre of a femur calibration in the ISB pelvis frame that the femur's carrier saw at
// the static pose (every landmark is expressed in every carrier).
V hipCentreInPelvis(const SegmentCalibration& femur) {
  const AnatomicalFrame pelvis =
      buildAnatomicalFrame(Segment::Pelvis, std::nullopt, femur.landmarks);
  return pelvis.frame.fromParent(femur.landmarks.at(key("HJC", *femur.side)));
}

const MethodRecord* method(const Calibration& c, const std::string& item) {
  for (const auto& m : c.methods)
    if (m.item == item) return &m;
  return nullptr;
}

CarrierObservation observe(const TrcData& trc, std::size_t f,
                           const std::vector<std::string>& labels) {
  CarrierObservation obs;
  obs.count = static_cast<int>(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const auto col = trc.findLabel(labels[i]);
    REQUIRE(col);
    obs.visible[i] = trc.present(f, *col);
    const double* p = trc.marker(f, *col);
    obs.position_mm[i] = {p[0], p[1], p[2]};
  }
  return obs;
}

struct AngleErrors {
  double max_deg = 0, rms_deg = 0;
};

// Raw-angle errors (deg) of a motion trial read through the calibration.
AngleErrors angleErrors(const AnatomicalSubject& subject, const Calibration& cal) {
  const CalibratedJoint cj = calibratedJoint(cal, subject.preset(), true);
  MeasurementPipeline pipeline(cj.config);
  const SubjectTrial trial = subject.motionTrial(2.0, [](double t) {
    return V(50 * std::sin(1.3 * t) - 30, 10 * std::sin(0.7 * t + 1), 20 * std::cos(1.1 * t));
  });
  AngleErrors e;
  double sq = 0;
  for (std::size_t f = 0; f < trial.data.frameCount(); ++f) {
    const auto d = observe(trial.data, f, cj.distal_labels);
    const auto p = observe(trial.data, f, cj.proximal_labels);
    const AngleFrame a = pipeline.process(d, &p);
    REQUIRE(a.valid);
    for (int k = 0; k < 3; ++k) {
      const double err = std::abs(a.raw_deg[k] - trial.truth_raw_deg[f][k]);
      e.max_deg = std::max(e.max_deg, err);
      sq += err * err;
    }
  }
  e.rms_deg = std::sqrt(sq / (3.0 * static_cast<double>(trial.data.frameCount())));
  return e;
}

// The femur's anatomical X (anterior) in tracker coordinates at the static pose.
V femurAnterior(const Calibration& cal, Side side) {
  const SegmentCalibration* femur = cal.find(Segment::Femur, side);
  REQUIRE(femur);
  return femur->static_pose.R * femur->anatomical.R.col(0);
}

}  // namespace

TEST_CASE("calibrate: misalignment, landmarks in the anatomical frames, layout, gate") {
  for (Side side : {Side::Right, Side::Left}) {
    CAPTURE(sideName(side));
    AnatomicalSubjectConfig sc = config(Joint::Knee, side);
    sc.misalign_min_deg = sc.misalign_max_deg = 37.0;  // every carrier 37° off its bone
    const AnatomicalSubject subject(sc);
    const Calibration cal = calibrate(staticInput(subject));
    REQUIRE(cal.segments.size() == 2);
    const SegmentCalibration* femur = cal.find(Segment::Femur, side);
    const SegmentCalibration* tibia = cal.find(Segment::Tibia, side);
    REQUIRE(femur);
    REQUIRE(tibia);
    CHECK(femur->carrier == "femur_p");
    CHECK(tibia->carrier == "tibia_d");
    CHECK(femur->side == side);
    CHECK(femur->misalignment_deg == doctest::Approx(37.0).epsilon(1e-6));
    CHECK(tibia->misalignment_deg == doctest::Approx(37.0).epsilon(1e-6));
    // each landmark where the skeleton puts it, in its own segment's anatomical frame …
    CHECK((inAnatomical(*femur, key("HJC", side)) - V::Zero()).norm() < 1e-6);
    CHECK((inAnatomical(*femur, key("LE", side)) - onSide({0, -420, 45}, side)).norm() < 1e-6);
    CHECK((inAnatomical(*femur, key("ME", side)) - onSide({0, -420, -45}, side)).norm() < 1e-6);
    CHECK((inAnatomical(*tibia, key("LM", side)) - onSide({0, 0, 35}, side)).norm() < 1e-6);
    CHECK((inAnatomical(*tibia, key("MC", side)) - onSide({0, 390, -40}, side)).norm() < 1e-6);
    // … and in the other segment's (the tibia's origin is 810 mm below the hip centre)
    CHECK((inAnatomical(*femur, key("LM", side)) - onSide({0, -810, 35}, side)).norm() < 1e-6);
    CHECK((inAnatomical(*tibia, key("HJC", side)) - V(0, 810, 0)).norm() < 1e-6);
    // the anatomical frames at the static pose are aligned (the joint is at zero)
    const Eigen::Matrix3d Af = femur->static_pose.R * femur->anatomical.R;
    const Eigen::Matrix3d At = tibia->static_pose.R * tibia->anatomical.R;
    CHECK(rotationAngleBetween(Af, At) * kDegPerRad < 1e-6);
    // the layout, in the carrier's own frame: marker 1 at the origin, marker 2 on +X, marker 3
    // in the XY plane, and the distances between the markers as in the static trial (the sway
    // makes the mean positions a few 1e-5 mm off rigid)
    REQUIRE(femur->layout.markers_mm.size() == 4);
    const auto& L = femur->layout.markers_mm;
    CHECK(L[0].norm() < 1e-9);
    CHECK(std::hypot(L[1].y(), L[1].z()) < 1e-9);
    CHECK(L[1].x() > 0);
    CHECK(std::abs(L[2].z()) < 1e-9);
    CHECK(L[2].y() > 0);
    const TrcData trc = subject.staticTrial(0.1);
    for (std::size_t i = 0; i < 4; ++i)
      for (std::size_t j = i + 1; j < 4; ++j) {
        const double* pi = trc.marker(0, *trc.findLabel(femur->labels[i]));
        const double* pj = trc.marker(0, *trc.findLabel(femur->labels[j]));
        const double d = (V(pi[0], pi[1], pi[2]) - V(pj[0], pj[1], pj[2])).norm();
        CHECK((L[i] - L[j]).norm() == doctest::Approx(d).epsilon(1e-6));
      }
    CHECK(femur->labels ==
          std::vector<std::string>{"femur_p.M1", "femur_p.M2", "femur_p.M3", "femur_p.M4"});
    // still the whole 2 s; noise-free fits: the gate sits at its floor (1.5 mm, distance 2×)
    CHECK(cal.static_seconds == doctest::Approx(2.0));
    CHECK(cal.static_residual_mm < 1e-3);
    CHECK(cal.gate_residual_mm == doctest::Approx(1.5));
    CHECK(cal.gate_distance_mm == doctest::Approx(3.0));
    const MethodRecord* hjc = method(cal, key("HJC", side));
    REQUIRE(hjc);
    CHECK(hjc->method == "landmark");
    CHECK(method(cal, key("GH", side)) == nullptr);  // no humerus in this marker set
  }
}

TEST_CASE("the gate grows with the static trial's residuals") {
  const AnatomicalSubject subject(config(Joint::Elbow, Side::Right, MarkerNoiseSpec::fromPerAxisSd(0.6)));
  const Calibration cal = calibrate(staticInput(subject));
  CHECK(cal.static_residual_mm > 0.3);
  CHECK(cal.gate_residual_mm > 1.5);  // 4 × the 99th percentile residual, not the floor
  CHECK(cal.gate_distance_mm == doctest::Approx(2 * cal.gate_residual_mm));
}

TEST_CASE("no HJC landmark: Harrington 2007 from the pelvic landmarks, full or single-variable") {
  for (Side side : {Side::Right, Side::Left}) {
    CAPTURE(sideName(side));
    AnatomicalSubjectConfig sc = config(Joint::Hip, side);
    sc.landmark_joint_centres = false;
    const AnatomicalSubject subject(sc);
    CalibrationInput in = staticInput(subject);
    REQUIRE(in.marker_set.landmarks.count(key("HJC", side)) == 0);
    // The subject's pelvis: ASIS at z = ±120, PSIS 150 mm behind at z = ±45 → PW 240, PD 150.
    // Leg length ASIS → MM: MM = femur origin (−30, −80, 85) + tibia (0, −810, 0) + (0, 0, −35)
    // = (−30, −890, 50); ASIS (0, 0, 120) → LL = √(30² + 890² + 70²).
    const double ll = std::sqrt(30.0 * 30 + 890 * 890 + 70 * 70);
    const double s = side == Side::Right ? 1 : -1;
    {
      const Calibration cal = calibrate(in);
      const SegmentCalibration* femur = cal.find(Segment::Femur, side);
      REQUIRE(femur);
      const V h = hipCentreInPelvis(*femur);
      CHECK(h.x() == doctest::Approx(-0.24 * 150 - 9.9));
      CHECK(h.y() == doctest::Approx(-0.16 * 240 - 0.04 * ll - 7.1));
      CHECK(h.z() == doctest::Approx(s * (0.28 * 150 + 0.16 * 240 + 7.9)));
      CHECK((femur->anatomical.o_mm - femur->landmarks.at(key("HJC", side))).norm() < 1e-9);
      const MethodRecord* m = method(cal, key("HJC", side));
      REQUIRE(m);
      CHECK(m->method == "harrington2007");
      CHECK(contains(m->quality, "PW 240 mm"));
      CHECK(contains(m->quality, "PD 150 mm"));
    }
    in.marker_set.landmarks.erase(key("MM", side));  // no leg length
    {
      const Calibration cal = calibrate(in);
      const V h = hipCentreInPelvis(*cal.find(Segment::Femur, side));
      CHECK(h.x() == doctest::Approx(-45.9));
      CHECK(h.y() == doctest::Approx(-0.30 * 240 - 10.9));
      CHECK(h.z() == doctest::Approx(s * (0.33 * 240 + 7.3)));
      REQUIRE(method(cal, key("HJC", side)));
      CHECK(method(cal, key("HJC", side))->method == "harrington2007-single");
    }
    // without the pelvic landmarks there is no way to the hip centre: the message says which
    for (const char* k : {"ASIS_R", "ASIS_L", "PSIS_R", "PSIS_L"}) in.marker_set.landmarks.erase(k);
    in.marker_set.carriers.erase(in.marker_set.carriers.begin());  // the pelvis needs them too
    const std::string e = errorOf([&] { calibrate(in); });
    CHECK(contains(e, std::string(sideName(side)) + " femur"));
    CHECK(contains(e, "no " + key("HJC", side)));
    CHECK(contains(e, "ASIS_R"));
  }
}

TEST_CASE("SCoRE from a functional hip trial puts the HJC within 1 mm of the truth") {
  for (Side side : {Side::Right, Side::Left}) {
    CAPTURE(sideName(side));
    AnatomicalSubjectConfig sc = config(Joint::Hip, side, MarkerNoiseSpec::fromPerAxisSd(0.25), 17);
    sc.landmark_joint_centres = false;
    const AnatomicalSubject subject(sc);
    CalibrationInput in = staticInput(subject);
    in.functional.push_back({Joint::Hip, side, subject.functionalTrial(8.0, 50.0).data, "hip.trc"});
    const Calibration cal = calibrate(in);
    const SegmentCalibration* femur = cal.find(Segment::Femur, side);
    REQUIRE(femur);
    // the true centre is the femur's origin, (−30, −80, ±85) in the pelvis frame
    const V h = hipCentreInPelvis(*femur);
    CHECK((h - onSide({-30, -80, 85}, side)).norm() < 1.0);
    const MethodRecord* m = method(cal, key("HJC", side));
    REQUIRE(m);
    CHECK(m->method == "score");
    CHECK(m->source == "hip.trc");
    CHECK(contains(m->quality, "gap RMS"));
  }
}

TEST_CASE("SARA from a functional knee trial corrects badly palpated epicondyles") {
  const AnatomicalSubject subject(config(Joint::Knee, Side::Right));
  CalibrationInput in = staticInput(subject);
  // the lateral epicondyle palpated 12 mm anterior over the whole static trial
  const V anterior = femurAnterior(calibrate(in), Side::Right);
  for (std::size_t f = 0; f < in.static_trial.frameCount(); ++f) {
    double* p = sample(in.static_trial, f, "LM.LE_R");
    for (int a = 0; a < 3; ++a) p[a] += 12.0 * anterior[a];
  }
  const double landmarks_only = angleErrors(subject, calibrate(in)).max_deg;
  REQUIRE(landmarks_only > 1.0);  // the test's premise: the bad landmark shows in the angles
  in.functional.push_back(
      {Joint::Knee, Side::Right, subject.functionalTrial(4.0, 90.0).data, "knee.trc"});
  const Calibration cal = calibrate(in);
  CHECK(angleErrors(subject, cal).max_deg < 0.01);
  const SegmentCalibration* femur = cal.find(Segment::Femur, Side::Right);
  REQUIRE(femur);
  CHECK(contains(femur->method, "SARA"));
  const MethodRecord* m = method(cal, "right knee axis");
  REQUIRE(m);
  CHECK(m->method == "sara");
  CHECK(m->source == "knee.trc");
  // the femur frame is the true one: ME where the skeleton has it, LE 12 mm in front of it
  CHECK((inAnatomical(*femur, "ME_R") - V(0, -420, -45)).norm() < 1e-3);
  CHECK((inAnatomical(*femur, "LE_R") - V(12, -420, 45)).norm() < 1e-3);
}

TEST_CASE("SARA with marker noise keeps the knee angles within 0.5 deg RMS") {
  const AnatomicalSubject subject(config(Joint::Knee, Side::Left, MarkerNoiseSpec{0.25}, 5));
  CalibrationInput in = staticInput(subject);
  in.functional.push_back(
      {Joint::Knee, Side::Left, subject.functionalTrial(4.0, 90.0).data, "knee.trc"});
  CHECK(angleErrors(subject, calibrate(in)).rms_deg < 0.5);
}

TEST_CASE("a short movement at the start of the static trial is left out of the still part") {
  const AnatomicalSubject subject(config(Joint::Elbow, Side::Left));
  CalibrationInput in = staticInput(subject, 3.0);
  for (std::size_t f = 0; f < 30; ++f) sample(in.static_trial, f, "humerus_p.M2")[1] += 30.0;
  const Calibration cal = calibrate(in);
  CHECK(cal.static_seconds == doctest::Approx(2.5));  // frames 30…179 at 60 Hz
  CHECK(cal.segments[0].misalignment_deg ==
        doctest::Approx(subject.misalignmentDeg(0)).epsilon(1e-6));
  CHECK(cal.static_residual_mm < 1e-3);  // the moved frames did not enter the layout
}

TEST_CASE("refused: a required landmark missing, named with the segment and carrier") {
  const AnatomicalSubject subject(config(Joint::Knee, Side::Right));
  CalibrationInput in = staticInput(subject);
  in.marker_set.landmarks.erase("LE_R");
  const std::string e = errorOf([&] { calibrate(in); });
  CHECK(contains(e, "right femur"));
  CHECK(contains(e, "LE_R"));
  CHECK(contains(e, "femur_p"));
  // a landmark in the marker set but never seen in the still part: the same message
  CalibrationInput unseen = staticInput(subject);
  hide(unseen.static_trial, 0, unseen.static_trial.frameCount(), "LM.LM_R");
  const std::string u = errorOf([&] { calibrate(unseen); });
  CHECK(contains(u, "right tibia"));
  CHECK(contains(u, "LM_R"));
}

TEST_CASE("refused: a static trial that is not still names the marker and how far it moved") {
  const AnatomicalSubject subject(config(Joint::Knee, Side::Right));
  CalibrationInput in = staticInput(subject);
  for (std::size_t f = 0; f < in.static_trial.frameCount(); ++f)  // ±30 mm at 2 Hz
    sample(in.static_trial, f, "tibia_d.M3")[0] +=
        30.0 * std::sin(2 * kPi * 2.0 * static_cast<double>(f) / 60.0);
  const std::string e = errorOf([&] { calibrate(in); });
  CHECK(contains(e, "static.trc"));
  CHECK(contains(e, "not still"));
  CHECK(contains(e, "marker tibia_d.M3 moved 3"));  // 30 mm and the sway
  CHECK(contains(e, "0.5 s"));
  CHECK(throwsType<CalibrationError>([&] { calibrate(in); }));
  // still but too short: 0.4 s; no marker is blamed
  const std::string s = errorOf([&] { calibrate(staticInput(subject, 0.4)); });
  CHECK(contains(s, "static.trc: the static trial is too short: 0.40 s"));
  CHECK(contains(s, "needs 0.5 s"));
  CHECK_FALSE(contains(s, "moved"));
  CalibrationInput empty = staticInput(subject, 0.0);
  CHECK(contains(errorOf([&] { calibrate(empty); }), "static.trc: has no frames"));
}

TEST_CASE("refused: a carrier with fewer than three markers") {
  const AnatomicalSubject subject(config(Joint::Knee, Side::Right));
  {  // default labels NAME_1, NAME_2 only
    CalibrationInput in = staticInput(subject);
    in.marker_set.carriers[0].labels.clear();
    auto& labels = in.static_trial.labels;
    for (auto& l : labels) {
      if (l == "femur_p.M1") l = "femur_p_1";
      if (l == "femur_p.M2") l = "femur_p_2";
    }
    const std::string e = errorOf([&] { calibrate(in); });
    CHECK(contains(e, "static.trc"));
    CHECK(contains(e, "carrier \"femur_p\" has 2 marker(s)"));
    CHECK(throwsType<InputError>([&] { calibrate(in); }));
  }
  {  // a marker set built in code with two labels
    CalibrationInput in = staticInput(subject);
    in.marker_set.carriers[1].labels.resize(2);
    const std::string e = errorOf([&] { calibrate(in); });
    CHECK(contains(e, "tibia_d"));
    CHECK(contains(e, "2"));
    CHECK(contains(e, "at least 3"));
  }
}

TEST_CASE("refused: a marker set with no segment, or a landmark label not in the static trial") {
  const AnatomicalSubject subject(config(Joint::Ankle, Side::Left));
  CalibrationInput in = staticInput(subject);
  for (auto& c : in.marker_set.carriers) c.segment.reset(), c.side.reset();
  CHECK(contains(errorOf([&] { calibrate(in); }), "names no carrier's \"segment\""));
  CalibrationInput lm = staticInput(subject);
  lm.marker_set.landmarks["CAL_L"] = "Heel.Marker";
  const std::string e = errorOf([&] { calibrate(lm); });
  CHECK(contains(e, "static.trc"));
  CHECK(contains(e, "Heel.Marker"));
  CHECK(contains(e, "CAL_L"));
  CHECK(throwsType<InputError>([&] { calibrate(lm); }));
}

TEST_CASE("refused: a marker set built in code with a landmark key that is not ISB") {
  const AnatomicalSubject subject(config(Joint::Knee, Side::Right));
  CalibrationInput in = staticInput(subject);
  in.marker_set.landmarks["KNEE_R"] = "LM.LE_R";
  const std::string e = errorOf([&] { calibrate(in); });
  CHECK(contains(e, "\"KNEE_R\" is not an ISB landmark key"));
  CHECK(throwsType<CalibrationError>([&] { calibrate(in); }));
}

TEST_CASE("refused: functional trials with too little motion, or for a joint without carriers") {
  const AnatomicalSubject subject(config(Joint::Knee, Side::Right));
  CalibrationInput in = staticInput(subject);
  in.functional.push_back(
      {Joint::Knee, Side::Right, subject.functionalTrial(4.0, 5.0).data, "small.trc"});
  const std::string e = errorOf([&] { calibrate(in); });
  CHECK(contains(e, "knee_right=small.trc"));
  CHECK(contains(e, "turned through"));
  CHECK(contains(e, "at least 20"));
  CalibrationInput hip = staticInput(subject);
  hip.functional.push_back(
      {Joint::Hip, Side::Right, subject.functionalTrial(4.0, 90.0).data, "hip.trc"});
  const std::string h = errorOf([&] { calibrate(hip); });
  CHECK(contains(h, "hip_right=hip.trc"));
  CHECK(contains(h, "no carrier on the pelvis"));
  CalibrationInput ankle = staticInput(subject);  // tibia present, foot not
  ankle.functional.push_back(
      {Joint::Ankle, Side::Right, subject.functionalTrial(4.0, 90.0).data, "ankle.trc"});
  CHECK(contains(errorOf([&] { calibrate(ankle); }), "no carrier on the right foot"));
  CalibrationInput left = staticInput(subject);  // the other side's knee
  left.functional.push_back(
      {Joint::Knee, Side::Left, subject.functionalTrial(4.0, 90.0).data, "kl.trc"});
  CHECK(contains(errorOf([&] { calibrate(left); }), "no carrier on the left femur"));
}

TEST_CASE("static trial gaps: a landmark missing in some frames still calibrates") {
  const AnatomicalSubject subject(config(Joint::Shoulder, Side::Right));
  const Calibration ref = calibrate(staticInput(subject));
  CalibrationInput in = staticInput(subject);
  const std::size_t n = in.static_trial.frameCount();
  hide(in.static_trial, 0, n / 2, "LM.EL_R");  // first half
  hide(in.static_trial, n / 3, n, "LM.IJ");    // last two thirds
  const Calibration cal = calibrate(in);
  REQUIRE(cal.segments.size() == ref.segments.size());
  for (std::size_t i = 0; i < cal.segments.size(); ++i) {
    CHECK((cal.segments[i].anatomical.R - ref.segments[i].anatomical.R).norm() < 1e-9);
    CHECK((cal.segments[i].anatomical.o_mm - ref.segments[i].anatomical.o_mm).norm() < 1e-6);
    for (const char* k : {"EL_R", "IJ"})
      CHECK((cal.segments[i].landmarks.at(k) - ref.segments[i].landmarks.at(k)).norm() < 1e-6);
  }
  CHECK(cal.static_seconds == doctest::Approx(ref.static_seconds));
}

TEST_CASE("static trial gaps in a carrier marker: some frames work, never seen is refused") {
  const AnatomicalSubject subject(config(Joint::Shoulder, Side::Right));
  const Calibration ref = calibrate(staticInput(subject));
  CalibrationInput in = staticInput(subject);
  const std::size_t n = in.static_trial.frameCount();
  hide(in.static_trial, n / 4, n / 2, "humerus_d.M4");  // a quarter of the frames
  const Calibration cal = calibrate(in);
  for (std::size_t i = 0; i < cal.segments.size(); ++i) {
    CHECK(rotationAngleBetween(cal.segments[i].anatomical.R, ref.segments[i].anatomical.R) *
              kDegPerRad <
          0.1);
    const SegmentCalibration& s = cal.segments[i];
    const SegmentCalibration& r = ref.segments[i];
    // the anatomical origin in tracker coordinates at the static pose
    CHECK((s.static_pose.toParent(s.anatomical.o_mm) - r.static_pose.toParent(r.anatomical.o_mm))
              .norm() < 0.5);
  }
  CalibrationInput never = staticInput(subject);
  hide(never.static_trial, 0, n, "thorax_p.M3");
  const std::string e = errorOf([&] { calibrate(never); });
  CHECK(contains(e, "static.trc"));
  CHECK(contains(e, "marker thorax_p.M3 of carrier \"thorax_p\""));
  CHECK(contains(e, "never seen"));
  // a carrier with its layout given and two of its markers never seen: no pose at all
  CalibrationInput two = staticInput(subject);
  two.marker_set.carriers[0].def.markers_mm = ref.segments[0].layout.markers_mm;
  hide(two.static_trial, 0, n, "thorax_p.M3");
  hide(two.static_trial, 0, n, "thorax_p.M4");
  const std::string t = errorOf([&] { calibrate(two); });
  CHECK(contains(t, "carrier \"thorax_p\" never shows 3 of its markers"));
}
