// The body plan: which shells make up each segment and how they are weighted
// (docs/humanoid.md §5.4, §5.5).
#include <algorithm>
#include <stdexcept>

#include "render/humanoid/md5_generator.h"
#include "render/humanoid/md5_geometry.h"

namespace romscope::render {
namespace {

constexpr double kBlend = 0.7;  // blend half-width as a fraction of the local radius

class BodyBuilder {
 public:
  explicit BodyBuilder(const HumanoidSpec& spec)
      : spec_(spec), h_(spec.stature_m), spacing_(spec.ring_spacing * spec.stature_m) {
    model_.joints = humanoidSkeleton(spec);
  }

  HumanoidModel build() {
    torso();
    neckAndHead();
    for (const char* side : {"_L", "_R"}) {
      arm(side);
      leg(side);
    }
    return std::move(model_);
  }

 private:
  int id(const std::string& name) const {
    const int j = findHumanoidJoint(model_.joints, name);
    if (j < 0) throw std::logic_error("humanoid body plan: no joint " + name);
    return j;
  }
  glm::dvec3 pos(const std::string& name) const {
    return model_.joints[static_cast<std::size_t>(id(name))].position;
  }

  HumanoidPart& part(const std::string& name) {
    model_.parts.push_back({name, {}, {}});
    return model_.parts.back();
  }

  void add(HumanoidPart& part, const Shell& shell, const AxialWeights& weights) {
    const int base = static_cast<int>(part.vertices.size());
    for (const ShellVertex& v : shell.vertices)
      part.vertices.push_back(
          {v.position, v.uv, finaliseInfluences(evaluateWeights(weights, v.position), 4)});
    for (const auto& t : shell.triangles)
      part.triangles.push_back({base + t[0], base + t[1], base + t[2]});
  }

  // A limb capsule from joint `from` (which drives it) to joint `to`, handed over from `parent`
  // at `from` and to `to` beyond it. Radii are fractions of H. A part is finished before the
  // next is added (part() may reallocate).
  void limb(HumanoidPart& part, const std::string& parent, const std::string& from,
            const std::string& to, double r0, double r1, double mid_bulge = 0) {
    LoftSpec spec =
        capsuleSpec(pos(from), pos(to), r0 * h_, r1 * h_, spec_.limb_segments, spacing_);
    spec.cap_rings = 4;
    if (mid_bulge > 0) {  // calf / forearm muscle belly
      const double r = (0.7 * r0 + 0.3 * r1 + mid_bulge) * h_;
      spec.stations.insert(spec.stations.begin() + 1, {0.3 * spec.length, r, r, 0});
    }
    AxialWeights w;
    w.origin = pos(from);
    w.axis = spec.axis;
    w.joints = {id(parent), id(from), id(to)};
    w.breaks = {0, spec.length};
    w.half_widths = {kBlend * r0 * h_, kBlend * r1 * h_};
    add(part, loftShell(spec), w);
  }

  // Small sphere at a joint centre, rigid with that joint: hides gaps at large flexion.
  void jointSphere(HumanoidPart& part, const std::string& joint, double radius) {
    add(part, sphereShell(pos(joint), radius * h_, 12, 4), rigidWeights(id(joint)));
  }

  // Torso sections: (z, half width, half depth) as fractions of H; superelliptic.
  LoftSpec torsoSection(double z0, double z1, double cap0, double cap1) const {
    static constexpr double kProfile[][3] = {
        {0.49, 0.090, 0.060}, {0.53, 0.097, 0.062}, {0.57, 0.090, 0.058}, {0.61, 0.080, 0.054},
        {0.66, 0.083, 0.057}, {0.71, 0.088, 0.064}, {0.76, 0.092, 0.066}, {0.80, 0.105, 0.058},
    };
    LoftSpec spec;
    spec.start = glm::dvec3(0, 0, z0 * h_);
    spec.axis = glm::dvec3(0, 0, 1);
    spec.u = glm::dvec3(1, 0, 0);
    spec.length = (z1 - z0) * h_;
    for (const auto& row : kProfile)
      spec.stations.push_back({(row[0] - z0) * h_, row[1] * h_, row[2] * h_, 0});
    spec.cap_start = cap0 * h_;
    spec.cap_end = cap1 * h_;
    spec.section_exponent = 2.6;
    spec.radial = 24;
    spec.ring_spacing = spacing_;
    spec.cap_rings = 4;
    return spec;
  }

  AxialWeights vertical(const std::string& origin, std::vector<int> joints,
                        std::vector<double> breaks_h, double half_width_h) const {
    AxialWeights w;
    w.origin = pos(origin);
    w.axis = glm::dvec3(0, 0, 1);
    w.joints = std::move(joints);
    for (double b : breaks_h) {
      w.breaks.push_back(b * h_);
      w.half_widths.push_back(half_width_h * h_);
    }
    return w;
  }

  void torso() {
    const double lumbar_above_pelvis = (pos("lumbar").z - pos("pelvis").z) / h_;
    const double thorax_above_lumbar = (pos("thorax").z - pos("lumbar").z) / h_;
    add(part("pelvis"), loftShell(torsoSection(0.49, 0.605, 0.03, 0.02)),
        vertical("pelvis", {id("pelvis"), id("lumbar")}, {lumbar_above_pelvis}, 0.02));
    add(part("abdomen"), loftShell(torsoSection(0.60, 0.70, 0.02, 0.02)),
        vertical("lumbar", {id("pelvis"), id("lumbar"), id("thorax")}, {0, thorax_above_lumbar},
                 0.02));
    add(part("thorax"), loftShell(torsoSection(0.695, 0.80, 0.02, 0.035)),
        vertical("thorax", {id("lumbar"), id("thorax")}, {0}, 0.02));
  }

  void neckAndHead() {
    const glm::dvec3 bottom(0, 0.008 * h_, 0.785 * h_);
    const glm::dvec3 top(0, 0, 0.885 * h_);
    LoftSpec neck = capsuleSpec(bottom, top, 0.032 * h_, 0.029 * h_, 16, spacing_);
    neck.cap_rings = 4;
    AxialWeights w;
    w.origin = pos("neck");
    w.axis = neck.axis;
    w.joints = {id("thorax"), id("neck"), id("head")};
    w.breaks = {0, glm::dot(pos("head") - pos("neck"), neck.axis)};
    w.half_widths = {0.015 * h_, 0.015 * h_};
    add(part("neck"), loftShell(neck), w);

    LoftSpec head;  // ellipsoid: 0.13H tall, 0.092H wide, 0.112H deep
    head.start = glm::dvec3(0, -0.008 * h_, 0.935 * h_);
    head.stations = {{0, 0.046 * h_, 0.056 * h_, 0}};
    head.cap_start = head.cap_end = 0.066 * h_;
    head.radial = 24;
    head.cap_rings = 9;
    add(part("head"), loftShell(head), rigidWeights(id("head")));
  }

  void arm(const std::string& s) {
    HumanoidPart& upper = part("upperarm" + s);
    limb(upper, "clavicle" + s, "shoulder" + s, "elbow" + s, 0.028, 0.020, 0.002);
    jointSphere(upper, "shoulder" + s, 0.026);

    HumanoidPart& fore = part("forearm" + s);
    {
      LoftSpec spec = capsuleSpec(pos("elbow" + s), pos("wrist" + s), 0.0195 * h_, 0.014 * h_,
                                  spec_.limb_segments, spacing_);
      spec.cap_rings = 4;
      const double belly = 0.0215 * h_;
      spec.stations.insert(spec.stations.begin() + 1, {0.25 * spec.length, belly, belly, 0});
      const double h0 = kBlend * 0.0195 * h_;
      const double h1 = kBlend * 0.014 * h_;
      AxialWeights w;
      w.origin = pos("elbow" + s);
      w.axis = spec.axis;
      // the twist joint takes over gradually along the whole forearm (spreads axial rotation)
      w.joints = {id("shoulder" + s), id("elbow" + s), id("forearm_twist" + s), id("wrist" + s)};
      w.breaks = {0, spec.length / 2, spec.length};
      w.half_widths = {h0, spec.length / 2 - std::max(h0, h1), h1};
      add(fore, loftShell(spec), w);
    }
    jointSphere(fore, "elbow" + s, 0.0185);

    HumanoidPart& hand = part("hand" + s);
    {
      LoftSpec spec;  // flattened: wide across X, thin front to back (palms forward)
      spec.start = pos("wrist" + s);
      spec.axis = glm::dvec3(0, 0, -1);
      spec.u = glm::dvec3(1, 0, 0);
      spec.length = 0.085 * h_;
      spec.stations = {{0, 0.017 * h_, 0.010 * h_, 0},
                       {0.04 * h_, 0.025 * h_, 0.011 * h_, 0},
                       {0.075 * h_, 0.023 * h_, 0.009 * h_, 0}};
      spec.cap_start = 0.012 * h_;
      spec.cap_end = 0.02 * h_;
      spec.section_exponent = 2.4;
      spec.radial = 14;
      spec.ring_spacing = spacing_;
      spec.cap_rings = 4;
      AxialWeights w;
      w.origin = pos("wrist" + s);
      w.axis = spec.axis;
      w.joints = {id("forearm_twist" + s), id("wrist" + s)};
      w.breaks = {0};
      w.half_widths = {0.01 * h_};
      add(hand, loftShell(spec), w);
    }
    jointSphere(hand, "wrist" + s, 0.0135);
  }

  void leg(const std::string& s) {
    HumanoidPart& thigh = part("thigh" + s);
    limb(thigh, "pelvis", "hip" + s, "knee" + s, 0.050, 0.031);
    jointSphere(thigh, "hip" + s, 0.045);

    HumanoidPart& shank = part("shank" + s);
    limb(shank, "hip" + s, "knee" + s, "ankle" + s, 0.030, 0.018, 0.006);
    jointSphere(shank, "knee" + s, 0.029);

    HumanoidPart& foot = part("foot" + s);
    {
      LoftSpec spec;  // rounded box from heel to toe tip, sole on the floor
      const glm::dvec3 ankle = pos("ankle" + s);
      spec.start = glm::dvec3(ankle.x, 0.025 * h_, 0.026 * h_);
      spec.axis = glm::dvec3(0, -1, 0);
      spec.u = glm::dvec3(1, 0, 0);  // v = axis × u = +Z
      spec.length = 0.13 * h_;
      spec.stations = {{0, 0.020 * h_, 0.026 * h_, 0},
                       {0.04 * h_, 0.024 * h_, 0.030 * h_, 0.004 * h_},
                       {0.09 * h_, 0.028 * h_, 0.018 * h_, -0.008 * h_},
                       {0.13 * h_, 0.024 * h_, 0.011 * h_, -0.015 * h_}};
      spec.cap_start = 0.012 * h_;
      spec.cap_end = 0.012 * h_;
      spec.section_exponent = 3.5;
      spec.cap_exponent = 3;
      spec.radial = spec_.limb_segments;
      spec.ring_spacing = spacing_;
      spec.cap_rings = 4;
      AxialWeights w;
      w.origin = pos("toes" + s);
      w.axis = spec.axis;
      w.joints = {id("ankle" + s), id("toes" + s)};
      w.breaks = {0};
      w.half_widths = {0.012 * h_};
      add(foot, loftShell(spec), w);
    }
    jointSphere(foot, "ankle" + s, 0.017);
  }

  const HumanoidSpec& spec_;
  double h_;
  double spacing_;
  HumanoidModel model_;
};

}  // namespace

HumanoidModel buildHumanoid(const HumanoidSpec& spec) {
  return BodyBuilder(spec).build();
}

}  // namespace romscope::render
