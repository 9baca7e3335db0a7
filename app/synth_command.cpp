// romscope synth: trials of a synthetic subject whose carriers are strapped on off the anatomy
// (core/sim/anatomical_subject.h), written as files to try calibrate and analyze on.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "app/angle_choice.h"
#include "app/commands.h"
#include "core/geometry/rotation.h"
#include "core/io/input_error.h"
#include "core/io/marker_set.h"
#include "core/io/output_file.h"
#include "core/sim/anatomical_subject.h"
#include "core/tracking/marker_noise.h"

namespace romscope::app {
namespace {

// The exam movement in the preset's raw angles: the first clinical angle through 90 % of its
// normal range each way (one cycle in 8 s), the other two smaller.
Eigen::Vector3d examMotion(const JointPreset& p, double t) {
  const double s = std::sin(2 * kPi * t / 8.0);
  if (p.joint == Joint::Shoulder)
    return {-60 + 30 * s, 80 + 50 * s, 25 * std::sin(2 * kPi * t / 16.0)};
  const ClinicalAngle& main = p.angles[0];
  const double clinical[3] = {
      0.9 * (s > 0 ? main.normal.positive_deg : main.normal.negative_deg) * s,
      8 * std::sin(2 * kPi * t / 11.0), 12 * std::sin(2 * kPi * t / 16.0)};
  Eigen::Vector3d raw = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < 3; ++k)  // ISB presets: each clinical angle is ±1 raw angle
    for (std::size_t j = 0; j < 3; ++j)
      if (p.angles[k].coefficient[j] != 0)
        raw[static_cast<Eigen::Index>(j)] =
            (clinical[k] - p.angles[k].offset_deg) / p.angles[k].coefficient[j];
  return raw;
}

void writeText(const std::filesystem::path& p, const std::string& text) {
  writeFileAtomically(p, text);  // whole or not at all
}

std::string truthCsv(const SubjectTrial& t, const JointPreset& preset) {
  std::string csv = "frame,time_s,angle1_deg,angle2_deg,angle3_deg";
  for (const auto& a : preset.angles) csv += "," + a.column;
  csv += "\n";
  char buf[256];
  for (std::size_t f = 0; f < t.truth_raw_deg.size(); ++f) {
    const Eigen::Vector3d& r = t.truth_raw_deg[f];
    const Eigen::Vector3d c = clinicalAngles(preset, r);
    std::snprintf(buf, sizeof buf, "%ld,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n",
                  t.data.frame_numbers[f], t.data.times_s[f], r[0], r[1], r[2], c[0], c[1], c[2]);
    csv += buf;
  }
  return csv;
}

int synth(const SynthOptions& o) {
  AnatomicalSubjectConfig c;
  const auto joint = parseJoint(o.joint);
  const auto side = parseSide(o.side);
  if (!joint) throw UsageError("unknown --joint \"" + o.joint + "\"");
  if (!side) throw UsageError("unknown --side \"" + o.side + "\"");
  if (!(o.misalign_deg >= 0 && o.misalign_deg <= 90))
    throw UsageError("--misalign-deg must be 0–90");
  if (!(o.noise_mm >= 0 && o.noise_mm <= 10)) throw UsageError("--noise-mm must be 0–10");
  c.joint = *joint;
  c.side = *side;
  c.misalign_min_deg = 0.5 * o.misalign_deg;
  c.misalign_max_deg = 1.5 * o.misalign_deg;
  c.noise = MarkerNoiseSpec{o.noise_mm};  // --noise-mm is 3D RMS, as the subject takes it
  c.seed = o.seed;
  c.landmark_joint_centres = !o.functional;
  const AnatomicalSubject subject(c);
  std::error_code ec;
  std::filesystem::create_directories(o.output_dir, ec);
  if (ec) throw InputError(o.output_dir, "cannot be created: " + ec.message());
  const std::filesystem::path dir(o.output_dir);
  writeText(dir / "markerset.json", markerSetToJson(subject.markerSet()).dump(2) + "\n");
  writeTrc(dir / "static.trc", subject.staticTrial(3.0));
  const SubjectTrial motion =
      subject.motionTrial(o.seconds, [&](double t) { return examMotion(subject.preset(), t); });
  writeTrc(dir / "motion.trc", motion.data);
  writeText(dir / "truth.csv", truthCsv(motion, subject.preset()));
  std::printf("wrote %s/{markerset.json,static.trc,motion.trc,truth.csv}", o.output_dir.c_str());
  if (o.functional) {
    writeTrc(dir / "functional.trc", subject.functionalTrial(30.0, 50.0).data);
    std::printf(" and functional.trc");
  }
  std::printf("\ncarriers strapped on %.1f° (%s) and %.1f° (%s) off the anatomy\n",
              subject.misalignmentDeg(0), subject.markerSet().carriers[0].def.name.c_str(),
              subject.misalignmentDeg(1), subject.markerSet().carriers[1].def.name.c_str());
  return kExitOk;
}

}  // namespace

int runSynth(const SynthOptions& options) {
  return synth(options);  // errors end through the one guard (app/command_guard.h)
}

}  // namespace romscope::app
