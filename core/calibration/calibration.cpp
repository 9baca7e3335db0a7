// Anatomical calibration from a static trial and functional trials (CAST).
#include "core/calibration/calibration.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/calibration/calibration_error.h"
#include "core/calibration/functional.h"
#include "core/calibration/trial_poses.h"
#include "core/geometry/rotation.h"
#include "core/io/input_error.h"
#include "core/joints/landmark.h"

namespace romscope {
namespace {

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string segmentTitle(Segment s, std::optional<Side> side) {
  return (side ? std::string(sideName(*side)) + " " : std::string()) + std::string(segmentName(s));
}

// The still part of the static trial: the longest run of frames in which every point that is
// seen stays within the tolerance of its median position over the trial.
std::pair<std::size_t, std::size_t> stillRun(const TrcData& trc,
                                             const std::vector<std::size_t>& columns,
                                             const CalibrationOptions& options,
                                             const std::string& source) {
  const std::size_t n = trc.frameCount();
  std::vector<Eigen::Vector3d> median(columns.size(), Eigen::Vector3d::Zero());
  for (std::size_t c = 0; c < columns.size(); ++c)
    for (int a = 0; a < 3; ++a) {
      std::vector<double> v;
      for (std::size_t f = 0; f < n; ++f)
        if (trc.present(f, columns[c])) v.push_back(trc.marker(f, columns[c])[a]);
      if (v.empty()) continue;
      std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
      median[c][a] = v[v.size() / 2];
    }
  std::size_t best_begin = 0, best_len = 0, begin = 0;
  double worst = 0;
  std::string worst_label;
  for (std::size_t f = 0; f <= n; ++f) {
    bool still = f < n;
    for (std::size_t c = 0; still && c < columns.size(); ++c) {
      if (!trc.present(f, columns[c])) continue;
      const double* p = trc.marker(f, columns[c]);
      const double d = (Eigen::Vector3d(p[0], p[1], p[2]) - median[c]).norm();
      if (d > options.still_tolerance_mm) {
        still = false;
        if (d > worst) worst = d, worst_label = trc.labels[columns[c]];
      }
    }
    if (still) continue;
    if (f - begin > best_len) best_begin = begin, best_len = f - begin;
    begin = f + 1;
  }
  const double seconds = static_cast<double>(best_len) / trc.data_rate_hz;
  if ((seconds + 1e-9 < options.min_still_s || best_len < 3) && worst_label.empty())
    // nothing moved: the trial is just short (not "marker  moved 0 mm")
    throw CalibrationError(source + ": the static trial is too short: " + fmt("%.2f", seconds) +
                           " s; calibration needs " + fmt("%.1f", options.min_still_s) +
                           " s with every marker within " +
                           fmt("%.0f", options.still_tolerance_mm) + " mm");
  if (seconds + 1e-9 < options.min_still_s || best_len < 3)
    throw CalibrationError(source + ": the static trial is not still: its longest still part is " +
                           fmt("%.2f", seconds) + " s (marker " + worst_label + " moved " +
                           fmt("%.0f", worst) + " mm from its median); calibration needs " +
                           fmt("%.1f", options.min_still_s) + " s with every marker within " +
                           fmt("%.0f", options.still_tolerance_mm) + " mm");
  return {best_begin, best_begin + best_len};
}

// The carrier layout in its own frame: the mean marker positions over the still run.
CarrierDefinition layoutFromStill(const TrcData& trc, const MarkerSetCarrier& c,
                                  const std::vector<std::size_t>& cols, std::size_t b,
                                  std::size_t e, const std::string& source) {
  std::vector<Eigen::Vector3d> mean;
  for (std::size_t i = 0; i < cols.size(); ++i) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int k = 0;
    for (std::size_t f = b; f < e; ++f)
      if (trc.present(f, cols[i])) {
        const double* p = trc.marker(f, cols[i]);
        sum += Eigen::Vector3d(p[0], p[1], p[2]);
        ++k;
      }
    if (k == 0)
      throw CalibrationError(source + ": marker " + trc.labels[cols[i]] + " of carrier \"" +
                             c.def.name + "\" is never seen in the still part of the static trial");
    mean.push_back(sum / k);
  }
  const auto frame = carrierFrame(mean);
  if (!frame)
    throw CalibrationError(source + ": the first three markers of carrier \"" + c.def.name +
                           "\" are collinear in the static trial");
  CarrierDefinition def{c.def.name, {}};
  for (const auto& m : mean) def.markers_mm.push_back(frame->transpose() * (m - mean[0]));
  return def;
}

// Expresses a carrier-defined layout in its own carrier frame (origin marker 1).
CarrierDefinition inOwnFrame(const CarrierDefinition& d) {
  const Eigen::Matrix3d F = *carrierFrame(d.markers_mm);
  CarrierDefinition out{d.name, {}};
  for (const auto& m : d.markers_mm)
    out.markers_mm.push_back(F.transpose() * (m - d.markers_mm[0]));
  return out;
}

struct StaticSegment {
  const MarkerSetCarrier* carrier = nullptr;
  SegmentCalibration cal;
  std::vector<std::optional<PoseSample>> poses;  // per still frame
};

// Mean position of a global point (per still frame) in a segment's carrier frame.
std::optional<Eigen::Vector3d> meanInFrame(const StaticSegment& s,
                                           const std::vector<std::optional<Eigen::Vector3d>>& p) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int k = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p[i] && s.poses[i]) {
      sum += s.poses[i]->R.transpose() * (*p[i] - s.poses[i]->o_mm);
      ++k;
    }
  if (k == 0) return std::nullopt;
  return sum / k;
}

// Loads the segments of the marker set: columns, layout, poses over the still run.
std::vector<StaticSegment> staticSegments(const CalibrationInput& in, std::size_t b, std::size_t e,
                                          double& residual_rms, double& residual_p99) {
  const TrcData& trc = in.static_trial;
  std::vector<StaticSegment> segs;
  std::vector<double> residuals;
  for (const auto& c : in.marker_set.carriers) {
    if (!c.segment) continue;
    StaticSegment s;
    s.carrier = &c;
    const auto cols = carrierColumns(trc, c, in.static_source);
    s.cal.segment = *c.segment;
    s.cal.side = c.side;
    s.cal.carrier = c.def.name;
    for (std::size_t i = 0; i < cols.size(); ++i) s.cal.labels.push_back(trc.labels[cols[i]]);
    s.cal.layout =
        c.hasLayout() ? inOwnFrame(c.def) : layoutFromStill(trc, c, cols, b, e, in.static_source);
    int seen = 0;
    for (const auto& tp : carrierPoses(trc, cols, s.cal.layout, b, e)) {
      if (tp) residuals.push_back(tp->rms_mm), ++seen;
      s.poses.push_back(tp ? std::optional<PoseSample>(tp->pose) : std::nullopt);
    }
    if (seen == 0)
      throw CalibrationError(
          in.static_source + ": carrier \"" + c.def.name +
          "\" never shows 3 of its markers in the still part of the static trial");
    segs.push_back(std::move(s));
  }
  if (segs.empty())
    throw CalibrationError(
        "the marker set names no carrier's \"segment\", so there is nothing to calibrate");
  double sq = 0;
  for (double r : residuals) sq += r * r;
  residual_rms = std::sqrt(sq / static_cast<double>(residuals.size()));
  std::sort(residuals.begin(), residuals.end());
  residual_p99 = residuals[std::min(residuals.size() - 1, residuals.size() * 99 / 100)];
  return segs;
}

// Every landmark of the marker set, per still frame, in tracker coordinates.
std::map<std::string, std::vector<std::optional<Eigen::Vector3d>>> landmarkTracks(
    const CalibrationInput& in, std::size_t b, std::size_t e) {
  std::map<std::string, std::vector<std::optional<Eigen::Vector3d>>> tracks;
  for (const auto& [key, label] : in.marker_set.landmarks) {
    const auto col = in.static_trial.findLabel(label);
    if (!col)
      throw InputError(in.static_source, "has no marker labeled " + label + " (landmark " + key +
                                             " of the marker set)");
    auto& t = tracks[key];
    for (std::size_t f = b; f < e; ++f) {
      if (!in.static_trial.present(f, *col)) {
        t.emplace_back();
        continue;
      }
      const double* p = in.static_trial.marker(f, *col);
      t.emplace_back(Eigen::Vector3d(p[0], p[1], p[2]));
    }
  }
  return tracks;
}

StaticSegment* findSegment(std::vector<StaticSegment>& segs, Segment seg,
                           std::optional<Side> side) {
  for (auto& s : segs)
    if (s.cal.segment == seg && (!segmentIsBilateral(seg) || s.cal.side == side)) return &s;
  return nullptr;
}

// The segment (and side, for a bilateral one) in a list; const or not.
template <typename Segments>
auto* findCalibrated(Segments& segs, Segment seg, std::optional<Side> side) {
  decltype(&segs[0]) found = nullptr;
  for (auto& s : segs)
    if (s.segment == seg && (!segmentIsBilateral(seg) || s.side == side)) return &s;
  return found;
}

std::string functionalName(Joint joint, Side side, const std::string& source) {
  return std::string(jointName(joint)) + "_" + std::string(sideName(side)) + "=" + source;
}

// Poses of the two carriers of a joint over a whole functional trial (frames where both fit).
FunctionalPoses functionalPoses(const CalibrationInput& in, const FunctionalTrial& t,
                                const std::vector<SegmentCalibration>& segs) {
  const auto [ps, ds] = jointSegments(t.joint);
  const SegmentCalibration* prox = findCalibrated(segs, ps, segmentSide(ps, t.side));
  const SegmentCalibration* dist = findCalibrated(segs, ds, segmentSide(ds, t.side));
  if (!prox || !dist)
    throw CalibrationError(functionalName(t.joint, t.side, t.source) +
                           ": the marker set has no carrier on the " +
                           segmentTitle(prox ? ds : ps, segmentSide(prox ? ds : ps, t.side)));
  const auto* cp = in.marker_set.find(prox->carrier);
  const auto* cd = in.marker_set.find(dist->carrier);
  const auto pp = carrierPoses(t.data, carrierColumns(t.data, *cp, t.source), prox->layout, 0,
                               t.data.frameCount());
  const auto dd = carrierPoses(t.data, carrierColumns(t.data, *cd, t.source), dist->layout, 0,
                               t.data.frameCount());
  FunctionalPoses out{t.joint, t.side, {}, {}, t.source};
  for (std::size_t f = 0; f < pp.size(); ++f)
    if (pp[f] && dd[f]) out.proximal.push_back(pp[f]->pose), out.distal.push_back(dd[f]->pose);
  return out;
}

// SCoRE centres (hip, shoulder) into the distal segment's landmarks; SARA axes (knee, elbow)
// for the proximal segment's frame.
void applyFunctional(const std::vector<FunctionalPoses>& trials,
                     std::vector<SegmentCalibration>& segs,
                     std::map<const SegmentCalibration*, HingeAxis>& hinges,
                     std::vector<MethodRecord>& methods) {
  for (const FunctionalPoses& t : trials) {
    const auto [ps, ds] = jointSegments(t.joint);
    SegmentCalibration* prox = findCalibrated(segs, ps, segmentSide(ps, t.side));
    SegmentCalibration* dist = findCalibrated(segs, ds, segmentSide(ds, t.side));
    const std::string name = functionalName(t.joint, t.side, t.source);
    if (!prox || !dist)
      throw CalibrationError(name + ": there is no carrier on the " +
                             segmentTitle(prox ? ds : ps, segmentSide(prox ? ds : ps, t.side)));
    try {
      if (t.joint == Joint::Hip || t.joint == Joint::Shoulder) {
        const ScoreResult r = solveScore(t.proximal, t.distal);
        const std::string key = landmarkKey(t.joint == Joint::Hip ? "HJC" : "GH", t.side);
        dist->landmarks[key] = r.centre_distal_mm;
        methods.push_back({key, "score",
                           "gap RMS " + fmt("%.2f", r.gap_rms_mm) + " mm (max " +
                               fmt("%.2f", r.gap_max_mm) + "), motion " +
                               fmt("%.0f", r.motion_deg) + "°, " + std::to_string(r.frames) +
                               " frames",
                           t.source});
      } else if (t.joint == Joint::Knee || t.joint == Joint::Elbow) {
        const SaraResult r = solveSara(t.proximal, t.distal);
        hinges[prox] = HingeAxis{r.point_proximal_mm, r.axis_proximal};
        methods.push_back(
            {std::string(sideName(t.side)) + " " + std::string(jointName(t.joint)) + " axis",
             "sara",
             "s6/(s4+s5) " + fmt("%.4f", r.quality) + ", motion " + fmt("%.0f", r.motion_deg) +
                 "°, " + std::to_string(r.frames) + " frames",
             t.source});
      } else {
        throw CalibrationError(
            "only hip and shoulder (SCoRE) or knee and elbow (SARA) take a "
            "functional trial");
      }
    } catch (const CalibrationError& e) {
      throw CalibrationError(name + ": " + e.what());
    }
  }
}

// Harrington 2007 for a femur without a hip centre, from the pelvic landmarks as the femur's
// carrier saw them at the static pose.
void harringtonHips(std::vector<SegmentCalibration>& segs, std::vector<MethodRecord>& methods) {
  for (auto& s : segs) {
    if (s.segment != Segment::Femur || !s.side) continue;
    const std::string key = landmarkKey("HJC", s.side);
    if (s.landmarks.count(key)) continue;
    const LandmarkPositions& lm = s.landmarks;
    const AnatomicalFrame pelvis = [&] {
      try {
        return buildAnatomicalFrame(Segment::Pelvis, std::nullopt, lm);
      } catch (const CalibrationError& e) {
        throw CalibrationError(
            segmentTitle(Segment::Femur, s.side) + " (carrier " + s.carrier + "): no " + key +
            ": give it as a landmark, a --functional hip_" + std::string(sideName(*s.side)) +
            " trial, or the pelvic landmarks for Harrington 2007 (" + e.what() + ")");
      }
    }();
    const double pw = (lm.at("ASIS_R") - lm.at("ASIS_L")).norm();
    const Eigen::Vector3d back = lm.count("PSIS_R") && lm.count("PSIS_L")
                                     ? Eigen::Vector3d(0.5 * (lm.at("PSIS_R") + lm.at("PSIS_L")))
                                     : lm.at("SACRUM");
    const double depth = (pelvis.frame.o_mm - back).norm();
    const std::string asis = landmarkKey("ASIS", s.side), mm = landmarkKey("MM", s.side);
    std::optional<double> leg;
    if (lm.count(mm)) leg = (lm.at(asis) - lm.at(mm)).norm();
    s.landmarks[key] = pelvis.frame.toParent(harringtonHipCentre(pw, depth, leg, *s.side));
    methods.push_back({key, leg ? "harrington2007" : "harrington2007-single",
                       "regression (PW " + fmt("%.0f", pw) + " mm, PD " + fmt("%.0f", depth) +
                           " mm" + (leg ? ", LL " + fmt("%.0f", *leg) + " mm" : std::string()) +
                           "); published LOOCV error about 5 mm per axis",
                       "static"});
  }
}

RigidFrame meanPose(const std::vector<std::optional<PoseSample>>& poses) {
  std::vector<Eigen::Matrix3d> R;
  Eigen::Vector3d o = Eigen::Vector3d::Zero();
  for (const auto& p : poses)
    if (p) R.push_back(p->R), o += p->o_mm;
  return {meanRotation(R), o / static_cast<double>(R.size())};
}

}  // namespace

const SegmentCalibration* Calibration::find(Segment segment, std::optional<Side> side) const {
  for (const auto& s : segments)
    if (s.segment == segment && (!segmentIsBilateral(segment) || s.side == side)) return &s;
  return nullptr;
}

std::pair<Segment, Segment> jointSegments(Joint joint) {
  switch (joint) {
    case Joint::Neck:
      return {Segment::Thorax, Segment::Head};
    case Joint::Waist:
      return {Segment::Pelvis, Segment::Thorax};
    case Joint::Shoulder:
      return {Segment::Thorax, Segment::Humerus};
    case Joint::Elbow:
      return {Segment::Humerus, Segment::Forearm};
    case Joint::Wrist:
      return {Segment::Forearm, Segment::Hand};
    case Joint::Hip:
      return {Segment::Pelvis, Segment::Femur};
    case Joint::Knee:
      return {Segment::Femur, Segment::Tibia};
    case Joint::Ankle:
      return {Segment::Tibia, Segment::Foot};
  }
  return {Segment::Pelvis, Segment::Pelvis};
}

std::optional<Side> segmentSide(Segment segment, Side joint_side) {
  return segmentIsBilateral(segment) ? std::optional<Side>(joint_side) : std::nullopt;
}

CarrierDefinition carrierInOwnFrame(const CarrierDefinition& d) {
  return inOwnFrame(d);
}

void completeCalibration(Calibration& cal, const std::vector<FunctionalPoses>& functional) {
  std::map<const SegmentCalibration*, HingeAxis> hinges;
  applyFunctional(functional, cal.segments, hinges, cal.methods);
  harringtonHips(cal.segments, cal.methods);
  for (auto& s : cal.segments) {
    const auto h = hinges.find(&s);
    try {
      const AnatomicalFrame af =
          buildAnatomicalFrame(s.segment, s.side, s.landmarks,
                               h == hinges.end() ? std::nullopt : std::optional(h->second));
      s.anatomical = af.frame;
      s.method = af.method;
    } catch (const CalibrationError& err) {
      throw CalibrationError(std::string(err.what()) + " (carrier " + s.carrier + ")");
    }
    s.misalignment_deg =
        rotationAngleBetween(Eigen::Matrix3d::Identity(), s.anatomical.R) * kDegPerRad;
  }
}

Calibration calibrate(const CalibrationInput& in, const CalibrationOptions& options) {
  const TrcData& trc = in.static_trial;
  if (trc.frameCount() == 0) throw CalibrationError(in.static_source + ": has no frames");
  for (const auto& [key, label] : in.marker_set.landmarks)  // a set built in code is unchecked
    if (!parseLandmarkKey(key))
      throw CalibrationError("the marker set's landmark \"" + key +
                             "\" is not an ISB landmark key (e.g. ASIS_R, LE_L, IJ, HJC_R)");
  std::vector<std::size_t> still_cols;
  for (const auto& c : in.marker_set.carriers)
    if (c.segment)
      for (auto col : carrierColumns(trc, c, in.static_source)) still_cols.push_back(col);
  for (const auto& [key, label] : in.marker_set.landmarks)
    if (const auto col = trc.findLabel(label)) still_cols.push_back(*col);
  const auto [b, e] = stillRun(trc, still_cols, options, in.static_source);

  Calibration cal;
  cal.marker_set = in.marker_set;
  cal.static_seconds = static_cast<double>(e - b) / trc.data_rate_hz;
  double p99 = 0;
  std::vector<StaticSegment> segs = staticSegments(in, b, e, cal.static_residual_mm, p99);
  cal.gate_residual_mm = std::max(1.5, 4.0 * p99);
  cal.gate_distance_mm = 2.0 * cal.gate_residual_mm;

  const auto tracks = landmarkTracks(in, b, e);
  for (auto& s : segs)
    for (const auto& [key, track] : tracks)
      if (const auto p = meanInFrame(s, track)) s.cal.landmarks[key] = *p;
  for (const auto& [key, label] : in.marker_set.landmarks) {
    const auto lk = parseLandmarkKey(key);
    if (lk->info->joint_centre && findSegment(segs, lk->info->segment, lk->side))
      cal.methods.push_back({key, "landmark", "given in the static trial as " + label, "static"});
  }
  for (auto& s : segs) {
    s.cal.static_pose = meanPose(s.poses);
    cal.segments.push_back(std::move(s.cal));
  }
  std::vector<FunctionalPoses> functional;
  for (const FunctionalTrial& t : in.functional)
    functional.push_back(functionalPoses(in, t, cal.segments));
  completeCalibration(cal, functional);
  return cal;
}

}  // namespace romscope
