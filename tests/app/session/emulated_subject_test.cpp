// One emulated subject (core/sim/emulated_subject.h): every door that serves the built-in
// emulator — the visualiser's SourceControl, `record`/`measure`/`pivot --device sim` (DeviceSpec)
// and `romscope sim` (SimOptions) — builds the same seeded subject, so a calibration that
// `sim --write-static` makes for a seed reads ~0° at rest in the visualiser; and a calibration
// made for other carriers is refused there by its residual gate, with the reason.
#include "core/sim/emulated_subject.h"

#include <cmath>
#include <memory>

#include <doctest/doctest.h>

#include "app/commands.h"
#include "app/session/exam_session.h"
#include "app/session/scripted_exam.h"
#include "app/session/source_control.h"
#include "app/sim_command.h"
#include "core/calibration/calibration.h"

using namespace romscope;
using namespace romscope::app;

namespace {

constexpr unsigned kSeed = 7;

// What the visualiser's built-in emulator serves for this request.
ExamConfig visualiserSubject(unsigned seed) {
  SourceRequest request;  // the emulator, as App opens it
  request.seed = seed;
  return emulatorConfigFor(deviceSpecFor(request)).exam;
}

// What `record --device sim` / `measure --device sim` serve (their DeviceSpec).
ExamConfig deviceSubject(unsigned seed) {
  DeviceSpec spec;
  spec.device = "sim";
  spec.seed = seed;
  spec.misalign_deg = MeasureOptions{}.misalign_deg;
  return emulatorConfigFor(spec).exam;
}

void checkSameSubject(const ExamConfig& a, const ExamConfig& b) {
  const ExamSimulator sa(a), sb(b);
  for (const int c : {kProximalCarrier, kDistalCarrier}) {
    CAPTURE(c);
    CHECK(sa.misalignmentDeg(c) == doctest::Approx(sb.misalignmentDeg(c)));
    CHECK((sa.mounting(c) - sb.mounting(c)).norm() < 1e-12);
  }
  CHECK(a.landmark_seed == b.landmark_seed);
  CHECK(a.reach_fraction == b.reach_fraction);
  SimFrame fa, fb;
  ExamSimulator ra(a), rb(b);
  REQUIRE(ra.next(&fa));
  REQUIRE(rb.next(&fb));
  for (int c = 0; c < 2; ++c)
    for (int i = 0; i < fa.carrier_count[c]; ++i)
      CHECK((fa.carrier_markers[c][i] - fb.carrier_markers[c][i]).norm() < 1e-9);
}

// The subject's static trial, as `romscope sim --write-static` writes it, calibrated.
Calibration staticCalibration(const ExamConfig& subject) {
  const ExamStaticTrial t = examStaticTrial(subject);
  CalibrationInput input;
  input.marker_set = t.marker_set;
  input.static_trial = t.trial;
  input.static_source = "static.trc";
  return calibrate(input);
}

// The visualiser's exam session with that calibration, fed the emulator's subject at rest
// (its 2 s neutral hold); the largest |angle| seen once calibrated.
struct AtRest {
  double max_abs_deg = 0;
  int frames = 0;
};
AtRest feedAtRest(ExamSession& session, const ExamConfig& subject) {
  ExamSimulator sim(subject);
  SimFrame f;
  AtRest out;
  while (sim.next(&f) && f.time_s < 1.8) {
    session.process(trackerFrameFromSim(f, static_cast<std::int64_t>(f.time_s * 1e9)));
    if (!session.last().valid) continue;
    ++out.frames;
    for (int k = 0; k < 3; ++k)
      out.max_abs_deg = std::max(out.max_abs_deg, std::abs(session.last().clinical_deg[k]));
  }
  return out;
}

ExamSettings calibratedSettings(const Calibration& cal) {
  ExamSettings e = defaultExamSettings();
  e.calibration = std::make_shared<const Calibration>(cal);
  return e;
}

}  // namespace

TEST_CASE("one emulated subject: the same seed is the same subject in every door") {
  const ExamConfig subject = emulatedExam(Joint::Elbow, Side::Right, kSeed);
  CHECK(subject.misalign_deg == kEmulatedMisalignDeg);
  CHECK(ExamSimulator(subject).misalignmentDeg(kDistalCarrier) > 5);  // strapped on off axis
  // the doors' defaults are the subject's
  CHECK(MeasureOptions{}.misalign_deg == kEmulatedMisalignDeg);
  CHECK(SimOptions{}.misalign_deg == kEmulatedMisalignDeg);
  CHECK(DeviceSpec{}.misalign_deg == kEmulatedMisalignDeg);
  CHECK(SourceRequest{}.misalign_deg == kEmulatedMisalignDeg);
  SUBCASE("the visualiser's built-in emulator") {
    checkSameSubject(visualiserSubject(kSeed), subject);
  }
  SUBCASE("record / measure / pivot --device sim") {
    checkSameSubject(deviceSubject(kSeed), subject);
  }
  SUBCASE("another seed is another subject") {
    const ExamSimulator other(emulatedExam(Joint::Elbow, Side::Right, kSeed + 1));
    CHECK(std::abs(other.misalignmentDeg(kDistalCarrier) -
                   ExamSimulator(subject).misalignmentDeg(kDistalCarrier)) > 1e-6);
  }
}

TEST_CASE("a sim --write-static calibration of the seed reads ~0° at rest in the visualiser") {
  const Calibration cal = staticCalibration(emulatedExam(Joint::Elbow, Side::Right, kSeed));
  ExamSession session(calibratedSettings(cal));
  REQUIRE(session.calibrated());
  const AtRest rest = feedAtRest(session, visualiserSubject(kSeed));
  CHECK(session.calibrated());  // the residual gate passed: it stays applied
  CHECK_FALSE(session.calibrationRefusal());
  REQUIRE(rest.frames > 60);
  MESSAGE("calibrated, at rest: largest |angle| " << rest.max_abs_deg << "°");
  // the neutral hold sways ≤ 1°; 2 mm palpation error and 0.25 mm noise add ~1–2°
  CHECK(rest.max_abs_deg < 4.0);

  // the same calibration on another seed's subject (carriers strapped on otherwise) is what the
  // visualiser showed before there was one subject: tens of degrees off at rest
  ExamSession other(calibratedSettings(cal));
  const AtRest wrong = feedAtRest(other, visualiserSubject(kSeed + 1));
  MESSAGE("another seed's subject, at rest: largest |angle| " << wrong.max_abs_deg << "°");
  CHECK(wrong.max_abs_deg > 10.0);
}

TEST_CASE(
    "a calibration made for other carriers is refused by its residual gate, with the reason") {
  const Calibration cal = staticCalibration(emulatedExam(Joint::Elbow, Side::Right, kSeed));
  ExamSession session(calibratedSettings(cal));
  REQUIRE(session.calibrated());
  // the subject wears carriers of another shape: the distal's markers 30 % further apart
  ExamConfig subject = visualiserSubject(kSeed);
  for (auto& m : subject.distal.markers_mm) m *= 1.3;
  ExamSimulator sim(subject);
  SimFrame f;
  for (int i = 0; i < 120 && sim.next(&f); ++i)
    session.process(trackerFrameFromSim(f, static_cast<std::int64_t>(f.time_s * 1e9)));
  CHECK_FALSE(session.calibrated());
  REQUIRE(session.calibrationRefusal());
  const CalibrationMisfit& m = *session.calibrationRefusal();
  CHECK(m.frames == CalibrationFitRule{}.frames);
  CHECK(m.misfits > m.frames / 2);
  CHECK(m.gate_mm == doctest::Approx(cal.gate_residual_mm));
  CHECK(session.calibrationMessage().find("does not fit the carriers in view") !=
        std::string::npos);
  // the angles go on, uncalibrated, on the carriers it was given; the refusal stays until
  // another calibration is applied
  CHECK(session.settings().calibration != nullptr);
  session.apply(session.settings());
  CHECK_FALSE(session.calibrated());
  CHECK(session.calibrationRefusal());
  session.apply(calibratedSettings(cal));  // loaded again: on trial again
  CHECK(session.calibrated());
  CHECK_FALSE(session.calibrationRefusal());
}
