// ISB anatomical frames from landmarks (docs/anatomical-frames.md §2, §3.1).
#include "core/calibration/anatomical_frame.h"

#include <cmath>
#include <cstdio>

#include <Eigen/Geometry>

#include "core/calibration/calibration_error.h"
#include "core/joints/landmark.h"

namespace romscope {
namespace {

constexpr double kMinSpacingMm = 5.0;   // closer landmarks are "coincident"
constexpr double kMinSineAngle = 0.05;  // ≈ 3°: vectors closer to parallel are "collinear"

// Landmark lookup for one segment: collects every missing key so that one message names them all.
class Lookup {
 public:
  Lookup(Segment segment, std::optional<Side> side, const LandmarkPositions& lm)
      : segment_(segment), side_(side), lm_(lm) {}
  // "LE" → "LE_R" on the right side; full keys ("ASIS_L", "IJ") pass through.
  std::string key(const std::string& abbr) const {
    return parseLandmarkKey(abbr) ? abbr : landmarkKey(abbr, side_);
  }
  bool has(const std::string& abbr) const { return lm_.count(key(abbr)) != 0; }
  Eigen::Vector3d get(const std::string& abbr) {
    const auto it = lm_.find(key(abbr));
    if (it != lm_.end()) return it->second;
    missing_.push_back(key(abbr));
    return Eigen::Vector3d::Zero();
  }
  void missing(const std::string& what) { missing_.push_back(what); }
  bool incomplete() const { return !missing_.empty(); }
  void check() const {
    if (missing_.empty()) return;
    std::string list;
    for (const auto& m : missing_) list += (list.empty() ? "" : ", ") + m;
    throw CalibrationError(name() + ": missing landmark" + (missing_.size() > 1 ? "s " : " ") +
                           list);
  }
  std::string name() const {
    return (side_ ? std::string(sideName(*side_)) + " " : std::string()) +
           std::string(segmentName(segment_));
  }
  double s() const { return side_ == Side::Left ? -1.0 : 1.0; }

 private:
  Segment segment_;
  std::optional<Side> side_;
  const LandmarkPositions& lm_;
  std::vector<std::string> missing_;
};

Eigen::Vector3d unit(const Eigen::Vector3d& v, const Lookup& l, const char* what) {
  const double n = v.norm();
  if (!(n >= kMinSpacingMm)) {
    char mm[32];
    std::snprintf(mm, sizeof mm, "%.1f", n);
    throw CalibrationError(l.name() + ": " + what + " coincide (" + mm +
                           " mm apart; at least 5 mm needed)");
  }
  return v / n;
}

Eigen::Vector3d unitCross(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Lookup& l,
                          const char* what) {
  const Eigen::Vector3d c = a.cross(b);
  const double n = c.norm(), scale = a.norm() * b.norm();
  if (!(scale > 0) || !(n >= kMinSineAngle * scale))
    throw CalibrationError(l.name() + ": " + what + " are (nearly) collinear");
  return c / n;
}

// An orthonormal frame from X and Y (both unit, orthogonal): Z = X × Y.
RigidFrame fromXY(const Eigen::Vector3d& x, const Eigen::Vector3d& y, const Eigen::Vector3d& o) {
  RigidFrame f;
  f.R.col(0) = x;
  f.R.col(1) = y;
  f.R.col(2) = x.cross(y).normalized();
  f.o_mm = o;
  return f;
}

Eigen::Vector3d mid(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return 0.5 * (a + b);
}

AnatomicalFrame pelvis(Lookup& l) {
  const Eigen::Vector3d ar = l.get("ASIS_R"), al = l.get("ASIS_L");
  Eigen::Vector3d back = Eigen::Vector3d::Zero();
  std::string method = "ISB pelvis (ASIS_R, ASIS_L, ";
  if (l.has("PSIS_R") && l.has("PSIS_L")) {
    back = mid(l.get("PSIS_R"), l.get("PSIS_L"));
    method += "PSIS_R, PSIS_L)";
  } else if (l.has("SACRUM")) {
    back = l.get("SACRUM");
    method += "SACRUM)";
  } else {
    l.missing("PSIS_R + PSIS_L or SACRUM");
  }
  l.check();
  const Eigen::Vector3d z = unit(ar - al, l, "ASIS_R and ASIS_L");
  const Eigen::Vector3d v = mid(ar, al) - back;
  const Eigen::Vector3d x = unit(v - v.dot(z) * z, l, "the ASIS midpoint and the PSIS midpoint");
  return {fromXY(x, z.cross(x), mid(ar, al)), method};
}

// Femur and humerus: a long axis from the proximal centre to the epicondyles' midpoint (or the
// point of a functional hinge axis nearest it), the medio-lateral direction from the epicondyles
// (or the hinge axis).
AnatomicalFrame longBone(Lookup& l, const char* centre, const char* lateral, const char* medial,
                         const char* bone, const std::optional<HingeAxis>& hinge) {
  const Eigen::Vector3d c = l.get(centre), lat = l.get(lateral), med = l.get(medial);
  l.check();
  Eigen::Vector3d ml = l.s() * unit(lat - med, l, "the epicondyles");
  Eigen::Vector3d distal = mid(lat, med);
  std::string method = std::string("ISB ") + bone + " (" + l.key(centre) + ", " + l.key(lateral) +
                       ", " + l.key(medial) + ")";
  if (hinge) {
    Eigen::Vector3d a = hinge->direction.normalized();
    if (a.dot(ml) < 0) a = -a;
    distal = hinge->point_mm + (distal - hinge->point_mm).dot(a) * a;
    ml = a;
    method += "; medio-lateral axis and distal centre from the SARA hinge axis";
  }
  const Eigen::Vector3d y = unit(c - distal, l, "the proximal centre and the epicondyles");
  const Eigen::Vector3d x = unitCross(y, ml, l, "the long axis and the epicondylar axis");
  return {fromXY(x, y, c), method};
}

// The tibial condyles' midpoint, or the femoral epicondyles' at the static pose when no condyles.
Eigen::Vector3d tibialCondyles(Lookup& l, std::string& method, Eigen::Vector3d* lat_minus_med) {
  const bool condyles = l.has("LC") && l.has("MC");
  if (!condyles && !(l.has("LE") && l.has("ME"))) {  // name both alternatives, not the fallback's
    l.missing(l.key("LC") + " + " + l.key("MC") + " or " + l.key("LE") + " + " + l.key("ME"));
    if (lat_minus_med) *lat_minus_med = Eigen::Vector3d::Zero();
    return Eigen::Vector3d::Zero();
  }
  const Eigen::Vector3d lc = l.get(condyles ? "LC" : "LE"), mc = l.get(condyles ? "MC" : "ME");
  method += condyles ? l.key("LC") + ", " + l.key("MC")
                     : l.key("LE") + ", " + l.key("ME") + " for the condyles";
  if (lat_minus_med) *lat_minus_med = lc - mc;
  return mid(lc, mc);
}

AnatomicalFrame tibia(Lookup& l) {
  const Eigen::Vector3d lm = l.get("LM"), mm = l.get("MM");
  std::string method = "ISB tibia (" + l.key("LM") + ", " + l.key("MM") + ", ";
  const Eigen::Vector3d ic = tibialCondyles(l, method, nullptr);
  l.check();
  method += ")";
  const Eigen::Vector3d im = mid(lm, mm);
  const Eigen::Vector3d z = l.s() * unit(lm - mm, l, "the malleoli");
  const Eigen::Vector3d x = unitCross(ic - im, z, l, "the tibial long axis and the malleoli");
  return {fromXY(x, z.cross(x), im), method};
}

AnatomicalFrame foot(Lookup& l) {
  if (l.has("CAL") || l.has("MH1") || l.has("MH5")) {
    const Eigen::Vector3d cal = l.get("CAL"), m1 = l.get("MH1"), m5 = l.get("MH5");
    l.check();
    const Eigen::Vector3d x = unit(mid(m1, m5) - cal, l, "the heel and the metatarsal heads");
    const Eigen::Vector3d y =
        unitCross(l.s() * (m5 - cal), m1 - cal, l, "the heel and the metatarsal heads");
    return {fromXY(x, y, cal),
            "foot (CAL, MH1, MH5; Dumas 2006): zero = the foot's plantar frame under the tibia's"};
  }
  // ISB calcaneus: the tibial frame at the static pose, carried by the foot carrier from then on
  const Eigen::Vector3d lm = l.get("LM"), mm = l.get("MM");
  std::string method = "ISB calcaneus = tibia frame at the static trial (";
  Eigen::Vector3d lat_med;
  const Eigen::Vector3d ic = tibialCondyles(l, method, &lat_med);
  if (l.incomplete())  // the Dumas frame is the other way to build a foot: say so
    l.missing("(or " + l.key("CAL") + " + " + l.key("MH1") + " + " + l.key("MH5") + ")");
  l.check();
  method += ", " + l.key("LM") + ", " + l.key("MM") + "; zero = the static pose)";
  const Eigen::Vector3d im = mid(lm, mm);
  const Eigen::Vector3d y = unit(ic - im, l, "the tibial condyles and the malleoli");
  const Eigen::Vector3d x = unitCross(y, l.s() * lat_med, l, "the tibial frontal plane points");
  return {fromXY(x, y, im), method};
}

AnatomicalFrame thorax(Lookup& l) {
  const Eigen::Vector3d ij = l.get("IJ"), px = l.get("PX"), c7 = l.get("C7"), t8 = l.get("T8");
  l.check();
  const Eigen::Vector3d low = mid(px, t8);
  const Eigen::Vector3d y = unit(mid(ij, c7) - low, l, "the upper and lower thorax landmarks");
  const Eigen::Vector3d z = unitCross(c7 - ij, low - ij, l, "IJ, C7 and the PX–T8 midpoint");
  return {fromXY(y.cross(z).normalized(), y, ij), "ISB thorax (IJ, PX, C7, T8)"};
}

AnatomicalFrame forearm(Lookup& l) {
  const Eigen::Vector3d us = l.get("US"), rs = l.get("RS"), el = l.get("EL"), em = l.get("EM");
  l.check();
  const Eigen::Vector3d y = unit(mid(el, em) - us, l, "the epicondyles and the ulnar styloid");
  const Eigen::Vector3d x = unitCross(y, l.s() * (rs - us), l, "the forearm landmarks");
  return {fromXY(x, y, us), "ISB forearm (" + l.key("US") + ", " + l.key("RS") + ", " +
                                l.key("EL") + ", " + l.key("EM") + ")"};
}

AnatomicalFrame hand(Lookup& l) {
  const Eigen::Vector3d m2 = l.get("MCP2"), m5 = l.get("MCP5"), rs = l.get("RS");
  const bool ulnar = l.has("US");
  const Eigen::Vector3d wrist = ulnar ? mid(rs, l.get("US")) : rs;
  l.check();
  const Eigen::Vector3d o = mid(m2, m5);
  const Eigen::Vector3d y = unit(wrist - o, l, "the wrist and the metacarpal heads");
  const Eigen::Vector3d x = unitCross(y, l.s() * (m2 - m5), l, "the hand landmarks");
  return {fromXY(x, y, o), std::string("hand (MCP2, MCP5, ") + (ulnar ? "RS, US" : "RS") +
                               "; non-ISB, axes as the forearm's: zero = hand in line)"};
}

AnatomicalFrame head(Lookup& l) {
  const Eigen::Vector3d tr = l.get("TRAG_R"), tl = l.get("TRAG_L");
  Eigen::Vector3d io = Eigen::Vector3d::Zero();
  if (l.has("IO_R") && l.has("IO_L"))
    io = mid(l.get("IO_R"), l.get("IO_L"));
  else if (l.has("IO_R") || l.has("IO_L"))
    io = l.get(l.has("IO_R") ? "IO_R" : "IO_L");
  else
    l.missing("IO_R or IO_L");
  l.check();
  const Eigen::Vector3d o = mid(tr, tl);
  const Eigen::Vector3d z = unit(tr - tl, l, "the tragi");
  const Eigen::Vector3d v = io - o;
  const Eigen::Vector3d x = unit(v - v.dot(z) * z, l, "the infraorbital point and the tragi");
  return {fromXY(x, z.cross(x), o),
          "head (TRAG_R, TRAG_L, IO; Frankfort plane, romscope's convention)"};
}

}  // namespace

std::vector<std::string> requiredLandmarks(Segment segment, std::optional<Side> side) {
  const auto k = [&](const char* a) { return landmarkKey(a, side); };
  switch (segment) {
    case Segment::Pelvis:
      return {"ASIS_R", "ASIS_L", "PSIS_R + PSIS_L or SACRUM"};
    case Segment::Femur:
      return {k("HJC") + " (or a hip centre method)", k("LE"), k("ME")};
    case Segment::Tibia:
      return {k("LM"), k("MM"), k("LC") + " + " + k("MC") + " or " + k("LE") + " + " + k("ME")};
    case Segment::Foot:
      return {k("CAL") + " + " + k("MH1") + " + " + k("MH5") + ", or the tibia's"};
    case Segment::Thorax:
      return {"IJ", "PX", "C7", "T8"};
    case Segment::Humerus:
      return {k("GH") + " (or a functional shoulder trial)", k("EL"), k("EM")};
    case Segment::Forearm:
      return {k("US"), k("RS"), k("EL"), k("EM")};
    case Segment::Hand:
      return {k("MCP2"), k("MCP5"), k("RS")};
    case Segment::Head:
      return {"TRAG_R", "TRAG_L", "IO_R or IO_L"};
  }
  return {};
}

AnatomicalFrame buildAnatomicalFrame(Segment segment, std::optional<Side> side,
                                     const LandmarkPositions& landmarks,
                                     const std::optional<HingeAxis>& hinge) {
  if (segmentIsBilateral(segment) && !side)
    throw CalibrationError(std::string(segmentName(segment)) + ": the side is not known");
  Lookup l(segment, segmentIsBilateral(segment) ? side : std::nullopt, landmarks);
  switch (segment) {
    case Segment::Pelvis:
      return pelvis(l);
    case Segment::Femur:
      return longBone(l, "HJC", "LE", "ME", "femur", hinge);
    case Segment::Tibia:
      return tibia(l);
    case Segment::Foot:
      return foot(l);
    case Segment::Thorax:
      return thorax(l);
    case Segment::Humerus:
      return longBone(l, "GH", "EL", "EM", "humerus", hinge);
    case Segment::Forearm:
      return forearm(l);
    case Segment::Hand:
      return hand(l);
    case Segment::Head:
      return head(l);
  }
  throw CalibrationError("unknown segment");
}

Eigen::Vector3d harringtonHipCentre(double pw, double pd, std::optional<double> ll, Side side) {
  const double s = side == Side::Left ? -1.0 : 1.0;
  if (ll)
    return {-0.24 * pd - 9.9, -0.16 * pw - 0.04 * *ll - 7.1, s * (0.28 * pd + 0.16 * pw + 7.9)};
  return {-0.24 * pd - 9.9, -0.30 * pw - 10.9, s * (0.33 * pw + 7.3)};
}

}  // namespace romscope
