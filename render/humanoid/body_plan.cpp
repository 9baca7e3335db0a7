// The adult body plan (docs/humanoid.md §5.2, §5.4): where the primitives of humanoidBody() sit,
// in metres for a 1.75 m adult and scaled with stature. The flesh is the ANSUR II male median
// body: breadths, depths, circumferences and weight measured on the generated skin are within
// 1.5 cm (circumferences 2.5 cm, weight 10 %) of the medians (tests/render/humanoid/
// proportions_test.cpp); the skeleton's joint heights are Drillis & Contini's fractions of stature.

#include "core/error/error.h"
#include "render/humanoid/implicit_body.h"

namespace romscope::render {
namespace {

using Shape = BodyPrimitive::Shape;

class PlanBuilder {
 public:
  explicit PlanBuilder(const HumanoidSpec& spec) : scale_(spec.stature_m / 1.75) {
    body_.joints = humanoidSkeleton(spec);
  }

  ImplicitBody build() {
    torso();
    head();
    for (double side : {1.0, -1.0}) {
      arm(side);
      hand(side);
      leg(side);
      foot(side);
    }
    relate();
    return std::move(body_);
  }

 private:
  int joint(const std::string& name) const {
    const int j = findHumanoidJoint(body_.joints, name);
    if (j < 0) throw Error(ErrorKind::Internal, "humanoid body plan: no joint " + name);
    return j;
  }
  glm::dvec3 at(const std::string& name) const {
    return body_.joints[static_cast<std::size_t>(joint(name))].position / scale_;
  }
  static std::string sided(const std::string& base, double side) {
    return base + (side > 0 ? "_L" : "_R");
  }
  static glm::dvec3 mirror(glm::dvec3 p, double side) { return {p.x * side, p.y, p.z}; }

  // Coordinates of a 1.75 m body, left side (+X) given, mirrored by `side`.
  void ellipsoid(const std::string& j, glm::dvec3 c, glm::dvec3 r, double blend, double side = 1) {
    body_.primitives.push_back(
        {Shape::Ellipsoid, mirror(c, side) * scale_, {}, r * scale_, joint(j), blend * scale_});
  }
  void capsule(const std::string& j, glm::dvec3 a, glm::dvec3 b, double r0, double r1, double blend,
               double side = 1) {
    body_.primitives.push_back({Shape::Capsule, mirror(a, side) * scale_, mirror(b, side) * scale_,
                                glm::dvec3(r0, r1, 0) * scale_, joint(j), blend * scale_});
  }

  void torso() {
    ellipsoid("pelvis", {0, 0.0, 0.94}, {0.155, 0.13, 0.12}, 0.04);
    for (double s : {1.0, -1.0}) {
      ellipsoid("pelvis", {0.07, 0.045, 0.89}, {0.09, 0.095, 0.11}, 0.03, s);       // buttock
      ellipsoid(sided("hip", s), {0.12, 0.0, 0.88}, {0.045, 0.06, 0.07}, 0.03, s);  // trochanter
    }
    ellipsoid("lumbar", {0, 0.0, 1.075}, {0.163, 0.122, 0.155}, 0.05);
    ellipsoid("thorax", {0, 0.0, 1.26}, {0.143, 0.13, 0.19}, 0.05);
    for (double s : {1.0, -1.0}) {
      ellipsoid("thorax", {0.06, -0.07, 1.31}, {0.085, 0.045, 0.075}, 0.04, s);  // pectoral
      ellipsoid("thorax", {0.07, 0.072, 1.32}, {0.08, 0.05, 0.09}, 0.03, s);     // scapula
      capsule(sided("clavicle", s), {0.0, 0.02, 1.43}, {0.17, 0.01, 1.415}, 0.05, 0.045, 0.03,
              s);  // trapezius over the clavicle
    }
    capsule("neck", {0, 0.012, 1.40}, {0, 0.015, 1.54}, 0.063, 0.057, 0.03);
  }

  void head() {
    ellipsoid("head", {0, 0.012, 1.655}, {0.077, 0.097, 0.095}, 0.03);            // cranium
    ellipsoid("head", {0, -0.028, 1.585}, {0.058, 0.068, 0.068}, 0.025);          // face and jaw
    capsule("head", {0, -0.088, 1.645}, {0, -0.106, 1.598}, 0.009, 0.013, 0.01);  // nose
    capsule("head", {-0.042, -0.08, 1.662}, {0.042, -0.08, 1.662}, 0.013, 0.013, 0.012);  // brow
    for (double s : {1.0, -1.0}) {
      ellipsoid("head", {0.077, 0.012, 1.625}, {0.012, 0.022, 0.032}, 0.008, s);   // ear
      ellipsoid("head", {0.033, -0.096, 1.636}, {0.016, 0.014, 0.013}, 0.008, s);  // eye socket
      body_.primitives.back().carve = true;
    }
  }

  void arm(double side) {
    const glm::dvec3 shoulder = mirror(at(sided("shoulder", side)), side);
    const glm::dvec3 elbow = mirror(at(sided("elbow", side)), side);
    const glm::dvec3 twist = mirror(at(sided("forearm_twist", side)), side);
    const glm::dvec3 wrist = mirror(at(sided("wrist", side)), side);
    const std::string sh = sided("shoulder", side), el = sided("elbow", side);
    const std::string tw = sided("forearm_twist", side);
    ellipsoid(sh, {0.195, 0.0, 1.395}, {0.05, 0.058, 0.075}, 0.03, side);  // deltoid
    capsule(sh, shoulder, elbow, 0.049, 0.04, 0.025, side);
    ellipsoid(sh, glm::mix(shoulder, elbow, 0.5) + glm::dvec3(0, -0.012, 0), {0.042, 0.045, 0.09},
              0.02, side);  // biceps
    capsule(el, elbow, twist, 0.038, 0.033, 0.02, side);
    ellipsoid(el, glm::mix(elbow, wrist, 0.22) + glm::dvec3(0, -0.005, 0), {0.05, 0.047, 0.085},
              0.025, side);  // forearm muscle belly
    capsule(tw, twist, wrist + glm::dvec3(0, 0, 0.01), 0.033, 0.026, 0.02, side);
    ellipsoid(tw, wrist + glm::dvec3(0, 0, 0.006), {0.03, 0.02, 0.025}, 0.015, side);
  }

  // Palm forward (−Y), thumb lateral: a palm, four fingers side by side and a two-piece thumb.
  void hand(double side) {
    const std::string w = sided("wrist", side);
    const glm::dvec3 c = mirror(at(w), side);  // wrist centre, left-side coordinates
    ellipsoid(w, c + glm::dvec3(0.002, 0.0, -0.059), {0.042, 0.016, 0.058}, 0.012, side);  // palm
    struct Finger {
      double x, base_z, tip_x, tip_z, r0, r1;
    };
    // side by side and overlapping down to the tips (a gap that opens and closes again
    // between two fingers would be a hole through the hand)
    static constexpr Finger kFingers[] = {{0.0235, -0.104, 0.0245, -0.177, 0.0095, 0.0082},
                                          {0.0085, -0.107, 0.0085, -0.187, 0.0095, 0.0082},
                                          {-0.0065, -0.104, -0.0070, -0.179, 0.009, 0.008},
                                          {-0.0210, -0.097, -0.0225, -0.159, 0.0085, 0.0075}};
    for (const Finger& f : kFingers)
      capsule(w, c + glm::dvec3(f.x, -0.002, f.base_z), c + glm::dvec3(f.tip_x, -0.012, f.tip_z),
              f.r0, f.r1, 0.006, side);
    ellipsoid(w, c + glm::dvec3(0.025, -0.012, -0.039), {0.022, 0.018, 0.035}, 0.01, side);
    const glm::dvec3 cmc = c + glm::dvec3(0.032, -0.014, -0.034);
    const glm::dvec3 mcp = c + glm::dvec3(0.05, -0.03, -0.074);
    const glm::dvec3 tip = c + glm::dvec3(0.058, -0.04, -0.114);
    capsule(w, cmc, mcp, 0.013, 0.011, 0.01, side);
    capsule(w, mcp, tip, 0.011, 0.009, 0.006, side);
  }

  void leg(double side) {
    const glm::dvec3 hip = mirror(at(sided("hip", side)), side);
    const glm::dvec3 knee = mirror(at(sided("knee", side)), side);
    const glm::dvec3 ankle = mirror(at(sided("ankle", side)), side);
    const std::string h = sided("hip", side), k = sided("knee", side);
    // from below the hip joint: from the joint, its cap reached the abdomen's flank (the lumbar
    // and hip joints are unrelated: their weights would jump there)
    capsule(h, hip - glm::dvec3(0, 0, 0.03), knee, 0.08, 0.055, 0.03, side);
    // quadriceps and hamstrings: deeper than broad and a little lateral, clear of the other
    // thigh and of the hanging hand (docs/humanoid.md §5.2)
    ellipsoid(h, {hip.x + 0.008, -0.005, 0.74}, {0.082, 0.115, 0.2}, 0.03, side);
    ellipsoid(h, knee + glm::dvec3(0, -0.045, 0.005), {0.03, 0.02, 0.035}, 0.015, side);  // patella
    capsule(k, knee, ankle, 0.053, 0.036, 0.025, side);
    ellipsoid(k, {knee.x, 0.026, 0.36}, {0.058, 0.06, 0.12}, 0.03, side);  // calf
    ellipsoid(k, ankle + glm::dvec3(0, 0.005, 0.005), {0.037, 0.03, 0.03}, 0.015,
              side);  // malleoli
  }

  void foot(double side) {
    const glm::dvec3 ankle = mirror(at(sided("ankle", side)), side);
    const std::string a = sided("ankle", side), t = sided("toes", side);
    ellipsoid(a, {ankle.x, 0.03, 0.04}, {0.032, 0.04, 0.04}, 0.02, side);  // heel
    ellipsoid(a, {ankle.x + 0.0025, -0.05, 0.04}, {0.042, 0.09, 0.038}, 0.025, side);
    capsule(a, ankle, {ankle.x + 0.0025, -0.08, 0.04}, 0.035, 0.03, 0.02, side);
    ellipsoid(t, {ankle.x + 0.0075, -0.155, 0.022}, {0.048, 0.045, 0.022}, 0.02, side);
  }

  // Smooth unions only between primitives of the same joint, parent and child, grandparent and
  // grandchild, and the listed neighbours across the shoulders.
  void relate() {
    auto parent = [&](int j) {
      return j < 0 ? -1 : body_.joints[static_cast<std::size_t>(j)].parent;
    };
    auto related = [&](int a, int b) {
      return a == b || parent(a) == b || parent(b) == a || parent(parent(a)) == b ||
             parent(parent(b)) == a;
    };
    const std::pair<std::string, std::string> kExtra[] = {
        {"neck", "clavicle_L"}, {"neck", "clavicle_R"}, {"clavicle_L", "clavicle_R"}};
    auto listed = [&](int a, int b) {
      for (const auto& [x, y] : kExtra)
        if ((joint(x) == a && joint(y) == b) || (joint(x) == b && joint(y) == a)) return true;
      return false;
    };
    const auto& q = body_.primitives;
    for (int i = 0; i < static_cast<int>(q.size()); ++i)
      for (int j = i + 1; j < static_cast<int>(q.size()); ++j) {
        if (q[i].carve || q[j].carve) continue;
        if (related(q[i].joint, q[j].joint) || listed(q[i].joint, q[j].joint))
          body_.blended_pairs.emplace_back(i, j);
      }
  }

  double scale_;
  ImplicitBody body_;
};

}  // namespace

ImplicitBody humanoidBody(const HumanoidSpec& spec) {
  return PlanBuilder(spec).build();
}

}  // namespace romscope::render
