// StrayLabeler: labeling unlabeled strays to carriers by inter-marker distances.
#include "core/tracking/labeling.h"

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include <Eigen/Geometry>
#include <doctest/doctest.h>

#include "core/error/error.h"

namespace {

using Eigen::Vector3d;
using romscope::CarrierDefinition;
using romscope::CarrierLabel;
using romscope::LabelingOptions;
using romscope::LabelingResult;
using romscope::StrayLabeler;

// Asymmetric, sound definitions (checkCarrierDefinition gives no warnings for either; all nine
// distances of the two differ by more than 10 mm). A is non-planar (marker 4 is 30 mm off the
// plane of 1-2-3), B is a triangle.
CarrierDefinition carrierA() {
  return {"distal", {{0, 0, 0}, {110, 0, 0}, {-10, 65, 0}, {-35, 75, 30}}};
}
CarrierDefinition carrierB() {
  return {"proximal", {{0, 0, 0}, {55, 0, 0}, {115, 105, 0}}};
}
// planar, asymmetric 4-marker carrier
CarrierDefinition carrierPlanar() {
  return {"planar", {{0, 0, 0}, {90, 0, 0}, {-35, 105, 0}, {-25, 65, 0}}};
}

struct Pose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Vector3d t = Vector3d::Zero();
  Vector3d apply(const Vector3d& p) const { return R * p + t; }
};

Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  q.normalize();
  return q.toRotationMatrix();
}

// a pose somewhere in the Polaris measurement volume, centred near `centre`
Pose randomPose(std::mt19937& rng, const Vector3d& centre) {
  std::uniform_real_distribution<double> u(-60.0, 60.0);
  Pose p;
  p.R = randomRotation(rng);
  p.t = centre + Vector3d(u(rng), u(rng), u(rng));
  return p;
}

// Which (carrier, marker) each stray is; carrier −1 = phantom.
struct Truth {
  int carrier;
  int marker;
};

struct Frame {
  std::vector<Vector3d> strays;
  std::vector<Truth> truth;
  void add(const Vector3d& p, int carrier, int marker) {
    strays.push_back(p);
    truth.push_back({carrier, marker});
  }
  void shuffle(std::mt19937& rng) {
    std::vector<std::size_t> order(strays.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    Frame f;
    for (auto k : order) f.add(strays[k], truth[k].carrier, truth[k].marker);
    *this = f;
  }
  // index of the stray that is (carrier, marker), −1 when it is not in the frame
  int indexOf(int carrier, int marker) const {
    for (std::size_t k = 0; k < truth.size(); ++k)
      if (truth[k].carrier == carrier && truth[k].marker == marker) return static_cast<int>(k);
    return -1;
  }
};

Vector3d noisy(const Vector3d& p, std::mt19937& rng, double sigma = 0.15) {
  std::normal_distribution<double> n(0.0, sigma);
  return p + Vector3d(n(rng), n(rng), n(rng));
}

// Adds carrier `c` in pose `pose`, skipping the markers in `missing`.
void addCarrier(Frame& f, const CarrierDefinition& def, int c, const Pose& pose, std::mt19937& rng,
                const std::vector<int>& missing = {}) {
  for (std::size_t i = 0; i < def.markers_mm.size(); ++i) {
    if (std::find(missing.begin(), missing.end(), static_cast<int>(i)) != missing.end()) continue;
    f.add(noisy(pose.apply(def.markers_mm[i]), rng), c, static_cast<int>(i));
  }
}

// The label of carrier c matches the truth exactly (missing markers → −1).
bool labeledExactly(const LabelingResult& r, const Frame& f, int c, int count) {
  const CarrierLabel& l = r.carriers[static_cast<std::size_t>(c)];
  if (l.count != count) return false;
  for (int i = 0; i < count; ++i)
    if (l.stray[static_cast<std::size_t>(i)] != f.indexOf(c, i)) return false;
  return true;
}

const Vector3d kCentreA(-150, 0, -1200);
const Vector3d kCentreB(150, 50, -1100);

}  // namespace

TEST_CASE("labeling: random poses, noise and shuffles, 4- and 3-marker carriers, cold") {
  std::mt19937 rng(20240601);
  const auto a = carrierA(), b = carrierB();
  StrayLabeler labeler({a, b});
  int ambiguous = 0;
  for (int frame = 0; frame < 1000; ++frame) {
    Frame f;
    addCarrier(f, a, 0, randomPose(rng, kCentreA), rng);
    addCarrier(f, b, 1, randomPose(rng, kCentreB), rng);
    f.shuffle(rng);
    labeler.reset();
    const LabelingResult r = labeler.label(f.strays);
    REQUIRE(r.carrier_count == 2);
    REQUIRE(labeledExactly(r, f, 0, 4));
    REQUIRE(labeledExactly(r, f, 1, 3));
    CHECK(r.carriers[0].valid);
    CHECK(r.carriers[1].valid);
    CHECK(r.carriers[0].visible == 4);
    CHECK(r.carriers[1].visible == 3);
    CHECK_FALSE(r.carriers[0].from_continuity);
    CHECK(r.carriers[0].distance_rms_mm < 1.0);
    CHECK(r.carriers[1].distance_rms_mm < 1.0);
    CHECK(r.unassigned == 0);
    ambiguous += (r.carriers[0].ambiguous ? 1 : 0) + (r.carriers[1].ambiguous ? 1 : 0);
  }
  // independent poses overlap now and then, and strays of both carriers can form B's triangle
  // within noise (a real, if rare, ambiguity: about 1 frame in 60000); sound carriers are not
  // flagged otherwise
  CHECK(ambiguous <= 2);
}

TEST_CASE("labeling: moving carriers with shuffles use the continuity path and stay exact") {
  std::mt19937 rng(7);
  const auto a = carrierA(), b = carrierB();
  StrayLabeler labeler({a, b});
  Pose pa = randomPose(rng, kCentreA), pb = randomPose(rng, kCentreB);
  std::normal_distribution<double> step(0.0, 1.5);   // mm per frame and axis
  std::normal_distribution<double> turn(0.0, 0.01);  // rad per frame and axis
  int continuity_frames = 0;
  for (int frame = 0; frame < 1000; ++frame) {
    for (Pose* p : {&pa, &pb}) {
      const Vector3d w(turn(rng), turn(rng), turn(rng));
      p->R = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() * p->R;
      p->t += Vector3d(step(rng), step(rng), step(rng));
    }
    Frame f;
    addCarrier(f, a, 0, pa, rng);
    addCarrier(f, b, 1, pb, rng);
    f.shuffle(rng);
    const LabelingResult r = labeler.label(f.strays);
    REQUIRE(labeledExactly(r, f, 0, 4));
    REQUIRE(labeledExactly(r, f, 1, 3));
    CHECK(r.carriers[0].valid);
    CHECK(r.carriers[1].valid);
    if (frame == 0) CHECK_FALSE(r.carriers[0].from_continuity);
    continuity_frames += r.carriers[0].from_continuity && r.carriers[1].from_continuity ? 1 : 0;
  }
  CHECK(continuity_frames == 999);
}

TEST_CASE("labeling: swapped stray order between frames, continuity keeps the identities") {
  std::mt19937 rng(11);
  const auto a = carrierA(), b = carrierB();
  StrayLabeler labeler({a, b});
  Pose pa = randomPose(rng, kCentreA);
  const Pose pb = randomPose(rng, kCentreB);
  Frame f;
  addCarrier(f, a, 0, pa, rng);
  addCarrier(f, b, 1, pb, rng);
  LabelingResult r = labeler.label(f.strays);
  REQUIRE(labeledExactly(r, f, 0, 4));
  for (int frame = 0; frame < 20; ++frame) {
    // move A by 4 mm and swap two of its strays in the list (and one of A's with one of B's)
    pa.t += Vector3d(4, 0, 0);
    Frame g;
    addCarrier(g, a, 0, pa, rng);
    addCarrier(g, b, 1, pb, rng);
    std::swap(g.strays[0], g.strays[2]);
    std::swap(g.truth[0], g.truth[2]);
    std::swap(g.strays[1], g.strays[5]);
    std::swap(g.truth[1], g.truth[5]);
    r = labeler.label(g.strays);
    REQUIRE(labeledExactly(r, g, 0, 4));
    REQUIRE(labeledExactly(r, g, 1, 3));
    CHECK(r.carriers[0].from_continuity);
    CHECK(r.carriers[1].from_continuity);
  }
  // a jump beyond the continuity gate falls back to the full search, still exact
  pa.t += Vector3d(0, 80, 0);
  Frame g;
  addCarrier(g, a, 0, pa, rng);
  addCarrier(g, b, 1, pb, rng);
  g.shuffle(rng);
  r = labeler.label(g.strays);
  REQUIRE(labeledExactly(r, g, 0, 4));
  CHECK_FALSE(r.carriers[0].from_continuity);
  CHECK(r.carriers[1].from_continuity);
}

TEST_CASE("labeling: one missing marker keeps a 4-marker carrier valid, two make it invalid") {
  std::mt19937 rng(42);
  const auto a = carrierA(), b = carrierB();
  for (bool continuity : {false, true}) {
    LabelingOptions options;
    options.use_continuity = continuity;
    StrayLabeler labeler({a, b}, options);
    for (int frame = 0; frame < 400; ++frame) {
      const int lost = frame % 4;
      Frame f;
      addCarrier(f, a, 0, randomPose(rng, kCentreA), rng, {lost});
      addCarrier(f, b, 1, randomPose(rng, kCentreB), rng);
      f.shuffle(rng);
      const LabelingResult r = labeler.label(f.strays);
      const CarrierLabel& l = r.carriers[0];
      REQUIRE(labeledExactly(r, f, 0, 4));
      CHECK(l.stray[static_cast<std::size_t>(lost)] == -1);
      CHECK(l.valid);
      CHECK(l.visible == 3);
      CHECK(r.carriers[1].valid);

      Frame g;  // two of A's four missing
      addCarrier(g, a, 0, randomPose(rng, kCentreA), rng, {lost, (lost + 1) % 4});
      addCarrier(g, b, 1, randomPose(rng, kCentreB), rng);
      g.shuffle(rng);
      const LabelingResult r2 = labeler.label(g.strays);
      CHECK_FALSE(r2.carriers[0].valid);
      CHECK(r2.carriers[0].visible < 3);
      REQUIRE(labeledExactly(r2, g, 1, 3));
      CHECK(r2.unassigned == 2);
    }
  }
}

TEST_CASE("labeling: a marker lost and found again is picked up on the continuity path") {
  std::mt19937 rng(5);
  const auto a = carrierA();
  StrayLabeler labeler({a});
  Pose pa = randomPose(rng, kCentreA);
  for (int frame = 0; frame < 30; ++frame) {
    pa.t += Vector3d(1, -1, 0.5);
    const bool occluded = frame >= 10 && frame < 20;
    Frame f;
    addCarrier(f, a, 0, pa, rng, occluded ? std::vector<int>{2} : std::vector<int>{});
    f.shuffle(rng);
    const LabelingResult r = labeler.label(f.strays);
    REQUIRE(labeledExactly(r, f, 0, 4));
    CHECK(r.carriers[0].visible == (occluded ? 3 : 4));
    if (frame > 0) CHECK(r.carriers[0].from_continuity);
  }
}

TEST_CASE("labeling: phantom strays nearby are left unassigned") {
  std::mt19937 rng(99);
  const auto a = carrierA(), b = carrierB();
  StrayLabeler labeler({a, b});
  std::uniform_real_distribution<double> u(-150.0, 150.0);
  for (int frame = 0; frame < 300; ++frame) {
    Frame f;
    const Pose pa = randomPose(rng, kCentreA), pb = randomPose(rng, kCentreB);
    addCarrier(f, a, 0, pa, rng);
    addCarrier(f, b, 1, pb, rng);
    for (int k = 0; k < 12; ++k) f.add(kCentreA + Vector3d(u(rng), u(rng), u(rng)), -1, -1);
    f.shuffle(rng);
    if (frame % 2 == 1) labeler.reset();
    const LabelingResult r = labeler.label(f.strays);
    REQUIRE(labeledExactly(r, f, 0, 4));
    REQUIRE(labeledExactly(r, f, 1, 3));
    CHECK(r.unassigned == 12);
  }
}

TEST_CASE("labeling: a phantom where a marker would be") {
  std::mt19937 rng(123);
  const auto a = carrierA();
  const auto& m = a.markers_mm;
  // unit direction from the centroid of markers 1-3 out to marker 4: moving marker 4's phantom
  // along it stretches all three of its distances
  const Vector3d out = (m[3] - (m[0] + m[1] + m[2]) / 3.0).normalized();
  // frame with A in a random pose, marker 4 present or not, and a phantom `offset` mm from
  // marker 4's place
  auto frameWithPhantom = [&](bool marker4_present, double offset) {
    const Pose pa = randomPose(rng, kCentreA);
    Frame f;
    addCarrier(f, a, 0, pa, rng, marker4_present ? std::vector<int>{} : std::vector<int>{3});
    f.add(noisy(pa.apply(m[3] + offset * out), rng), -1, -1);
    f.shuffle(rng);
    return f;
  };
  StrayLabeler labeler({a});
  for (int frame = 0; frame < 200; ++frame) {
    labeler.reset();
    // marker present, phantom 8 mm off it: the real marker is chosen
    Frame f = frameWithPhantom(true, 8.0);
    LabelingResult r = labeler.label(f.strays);
    REQUIRE(labeledExactly(r, f, 0, 4));
    CHECK(r.unassigned == 1);
    // marker present, phantom 1.5 mm off it: the real marker is still chosen
    labeler.reset();
    f = frameWithPhantom(true, 1.5);
    r = labeler.label(f.strays);
    REQUIRE(labeledExactly(r, f, 0, 4));
    // marker missing, phantom 8 mm off its place: not taken for it
    labeler.reset();
    f = frameWithPhantom(false, 8.0);
    r = labeler.label(f.strays);
    REQUIRE(labeledExactly(r, f, 0, 4));
    CHECK(r.carriers[0].stray[3] == -1);
    CHECK(r.carriers[0].valid);
    // the same with a previous frame in which marker 4 was seen: the phantom is its nearest
    // stray, but does not fit
    {
      labeler.reset();
      const Pose pa = randomPose(rng, kCentreA);
      Frame g;
      addCarrier(g, a, 0, pa, rng);
      REQUIRE(labeledExactly(labeler.label(g.strays), g, 0, 4));
      Frame h;
      addCarrier(h, a, 0, pa, rng, {3});
      h.add(noisy(pa.apply(m[3] + 8.0 * out), rng), -1, -1);
      h.shuffle(rng);
      r = labeler.label(h.strays);
      REQUIRE(labeledExactly(r, h, 0, 4));
      CHECK(r.carriers[0].stray[3] == -1);
    }
    // marker missing, phantom 0.5 mm off its place: indistinguishable, taken for it
    labeler.reset();
    f = frameWithPhantom(false, 0.5);
    r = labeler.label(f.strays);
    CHECK(r.carriers[0].visible == 4);
    CHECK(r.carriers[0].stray[3] == f.indexOf(-1, -1));
  }
}

TEST_CASE("labeling: a mirror image of a non-planar 4-marker carrier is not accepted") {
  std::mt19937 rng(8);
  const auto a = carrierA(), b = carrierB();
  CarrierDefinition mirrored = a;
  for (auto& p : mirrored.markers_mm) p.x() = -p.x();
  for (bool continuity : {false, true}) {
    LabelingOptions options;
    options.use_continuity = continuity;
    StrayLabeler labeler({a, b}, options);
    for (int frame = 0; frame < 300; ++frame) {
      Frame f;
      addCarrier(f, mirrored, 0, randomPose(rng, kCentreA), rng);
      addCarrier(f, b, 1, randomPose(rng, kCentreB), rng);
      f.shuffle(rng);
      const LabelingResult r = labeler.label(f.strays);
      CHECK_FALSE(r.carriers[0].valid);  // not even as 3 of 4
      CHECK(r.carriers[0].visible == 0);
      REQUIRE(labeledExactly(r, f, 1, 3));
    }
  }
  // the proper carrier right after a mirrored one is found again
  StrayLabeler labeler({a});
  Frame f;
  addCarrier(f, a, 0, randomPose(rng, kCentreA), rng);
  REQUIRE(labeledExactly(labeler.label(f.strays), f, 0, 4));
}

TEST_CASE("labeling: a mirror image of a planar carrier is a rotation of it and is accepted") {
  std::mt19937 rng(9);
  const auto p = carrierPlanar();
  CarrierDefinition mirrored = p;
  for (auto& q : mirrored.markers_mm) q.x() = -q.x();
  StrayLabeler labeler({p});
  for (int frame = 0; frame < 100; ++frame) {
    Frame f;
    addCarrier(f, mirrored, 0, randomPose(rng, kCentreA), rng);
    f.shuffle(rng);
    labeler.reset();
    const LabelingResult r = labeler.label(f.strays);
    REQUIRE(labeledExactly(r, f, 0, 4));
  }
}

TEST_CASE("labeling: an equilateral carrier is reported ambiguous, an asymmetric one is not") {
  std::mt19937 rng(3);
  const CarrierDefinition tri{"tri", {{0, 0, 0}, {60, 0, 0}, {30, 51.9615242, 0}}};
  StrayLabeler labeler({tri});
  StrayLabeler sound({carrierB()});
  for (int frame = 0; frame < 50; ++frame) {
    Frame f;
    addCarrier(f, tri, 0, randomPose(rng, kCentreA), rng);
    labeler.reset();
    const LabelingResult r = labeler.label(f.strays);
    CHECK(r.carriers[0].valid);
    CHECK(r.carriers[0].ambiguous);
    // the identity guessed in the first frame is kept, and so is the flag
    const LabelingResult r2 = labeler.label(f.strays);
    CHECK(r2.carriers[0].from_continuity);
    CHECK(r2.carriers[0].ambiguous);
    CHECK(r2.carriers[0].stray == r.carriers[0].stray);

    Frame g;
    addCarrier(g, carrierB(), 0, randomPose(rng, kCentreB), rng);
    sound.reset();
    const LabelingResult s = sound.label(g.strays);
    REQUIRE(labeledExactly(s, g, 0, 3));
    CHECK_FALSE(s.carriers[0].ambiguous);
  }
}

TEST_CASE("labeling: two carriers competing for a stray are resolved jointly") {
  std::mt19937 rng(31);
  const auto a = carrierA(), b = carrierB();
  const auto& m = a.markers_mm;
  const Vector3d out = (m[3] - (m[0] + m[1] + m[2]) / 3.0).normalized();
  StrayLabeler labeler({a, b});
  for (int frame = 0; frame < 100; ++frame) {
    // A with marker 4 hidden; B's marker 2 sits 1.5 mm from where A's marker 4 would be, so A's
    // best assignment on its own would take B's marker
    const Pose pa = randomPose(rng, kCentreA);
    Pose pb;
    pb.R = randomRotation(rng);
    pb.t = pa.apply(m[3] + 1.5 * out) - pb.R * b.markers_mm[1];
    Frame f;
    addCarrier(f, a, 0, pa, rng, {3});
    addCarrier(f, b, 1, pb, rng);
    f.shuffle(rng);
    labeler.reset();
    const LabelingResult r = labeler.label(f.strays);
    REQUIRE(labeledExactly(r, f, 0, 4));
    REQUIRE(labeledExactly(r, f, 1, 3));
    CHECK(r.carriers[0].stray[3] == -1);
    CHECK(r.carriers[0].valid);
    CHECK(r.carriers[1].valid);
  }
}

TEST_CASE("labeling: a carrier far from every stray is invalid") {
  std::mt19937 rng(77);
  const auto a = carrierA(), b = carrierB();
  StrayLabeler labeler({a, b});
  Pose pa = randomPose(rng, kCentreA);
  const Pose pb = randomPose(rng, kCentreB);
  Frame f;
  addCarrier(f, a, 0, pa, rng);
  addCarrier(f, b, 1, pb, rng);
  REQUIRE(labeledExactly(labeler.label(f.strays), f, 0, 4));
  // A leaves the field of view; random points elsewhere
  std::uniform_real_distribution<double> u(-800.0, 800.0);
  for (int frame = 0; frame < 20; ++frame) {
    Frame g;
    addCarrier(g, b, 1, pb, rng);
    for (int k = 0; k < 4; ++k) g.add(Vector3d(u(rng), u(rng), -2000 + u(rng)), -1, -1);
    g.shuffle(rng);
    const LabelingResult r = labeler.label(g.strays);
    CHECK_FALSE(r.carriers[0].valid);
    CHECK(r.carriers[0].visible == 0);
    CHECK(r.carriers[0].stray[0] == -1);
    REQUIRE(labeledExactly(r, g, 1, 3));
    CHECK(r.unassigned == 4);
  }
  // and it is found again (by the full search) when it comes back
  Frame h;
  addCarrier(h, a, 0, pa, rng);
  addCarrier(h, b, 1, pb, rng);
  const LabelingResult r = labeler.label(h.strays);
  REQUIRE(labeledExactly(r, h, 0, 4));
  CHECK_FALSE(r.carriers[0].from_continuity);
  // no strays at all
  const LabelingResult empty = labeler.label({});
  CHECK_FALSE(empty.carriers[0].valid);
  CHECK_FALSE(empty.carriers[1].valid);
  CHECK(empty.unassigned == 0);
}

TEST_CASE("labeling: more than kMaxStrays strays: only the first kMaxStrays are considered") {
  std::mt19937 rng(1);
  const auto a = carrierA(), b = carrierB();
  StrayLabeler labeler({a, b});
  std::uniform_real_distribution<double> u(-1000.0, 1000.0);
  Frame f;
  addCarrier(f, a, 0, randomPose(rng, kCentreA), rng);  // strays 0..3
  for (int k = 0; k < romscope::kMaxStrays - 4; ++k)
    f.add(Vector3d(u(rng), u(rng), -2500 + u(rng)), -1, -1);
  addCarrier(f, b, 1, randomPose(rng, kCentreB), rng);  // strays 50..52: ignored
  for (int k = 0; k < 20; ++k) f.add(Vector3d(u(rng), u(rng), -2500 + u(rng)), -1, -1);
  REQUIRE(f.strays.size() == 73);
  for (int pass = 0; pass < 3; ++pass) {
    const LabelingResult r = labeler.label(f.strays);
    REQUIRE(labeledExactly(r, f, 0, 4));
    CHECK_FALSE(r.carriers[1].valid);
    CHECK(r.unassigned == 73 - 4);
    for (int i = 0; i < 4; ++i) CHECK(r.carriers[0].stray[static_cast<std::size_t>(i)] < 50);
  }
}

TEST_CASE("labeling: 8-marker carrier among 50 strays") {
  std::mt19937 rng(64);
  const CarrierDefinition big{"big",
                              {{0, 0, 0},
                               {120, 0, 0},
                               {-15, 95, 0},
                               {60, 40, 55},
                               {140, 80, 20},
                               {30, 150, 35},
                               {95, 120, -40},
                               {-50, 30, 70}}};
  StrayLabeler labeler({big, carrierB()});
  std::uniform_real_distribution<double> u(-250.0, 250.0);
  for (int frame = 0; frame < 50; ++frame) {
    Frame f;
    const Pose p = randomPose(rng, kCentreA);
    addCarrier(f, big, 0, p, rng, {frame % 8, (frame + 3) % 8});
    addCarrier(f, carrierB(), 1, randomPose(rng, kCentreB), rng);
    while (f.strays.size() < static_cast<std::size_t>(romscope::kMaxStrays))
      f.add(kCentreA + Vector3d(u(rng), u(rng), u(rng)), -1, -1);
    f.shuffle(rng);
    labeler.reset();
    const LabelingResult r = labeler.label(f.strays);
    REQUIRE(labeledExactly(r, f, 0, 8));
    REQUIRE(labeledExactly(r, f, 1, 3));
    CHECK(r.carriers[0].visible == 6);
  }
}

TEST_CASE("labeling: observation copies the labeled positions") {
  std::mt19937 rng(2);
  const auto a = carrierA(), b = carrierB();
  StrayLabeler labeler({a, b});
  Frame f;
  addCarrier(f, a, 0, randomPose(rng, kCentreA), rng, {1});
  addCarrier(f, b, 1, randomPose(rng, kCentreB), rng);
  f.shuffle(rng);
  const LabelingResult r = labeler.label(f.strays);
  const romscope::CarrierObservation obs = labeler.observation(r, 0, f.strays);
  CHECK(obs.count == 4);
  CHECK(obs.visibleCount() == 3);
  CHECK_FALSE(obs.visible[1]);
  for (int i : {0, 2, 3}) {
    const auto si = static_cast<std::size_t>(i);
    CHECK(obs.visible[si]);
    CHECK(obs.position_mm[si] == f.strays[static_cast<std::size_t>(f.indexOf(0, i))]);
  }
  const romscope::CarrierObservation ob = labeler.observation(r, 1, f.strays);
  CHECK(ob.count == 3);
  CHECK(ob.visibleCount() == 3);
  CHECK(labeler.observation(r, 7, f.strays).count == 0);
  CHECK(labeler.observation(r, -1, f.strays).count == 0);
}

TEST_CASE("labeling: carriers outside the supported sizes are refused (input errors)") {
  const CarrierDefinition two{"two", {{0, 0, 0}, {50, 0, 0}}};
  CHECK_THROWS_AS(StrayLabeler({two}), romscope::Error);
  CarrierDefinition nine{"nine", {}};
  for (int k = 0; k < 9; ++k) nine.markers_mm.emplace_back(20.0 * k, 7.0 * k * k, 0);
  CHECK_THROWS_AS(StrayLabeler({nine}), romscope::Error);
  const auto a = carrierA();
  CHECK_THROWS_AS(StrayLabeler({a, a, a, a, a}), romscope::Error);
  CHECK_NOTHROW(StrayLabeler({a, a, a, a}));
  StrayLabeler none({});
  const std::vector<Vector3d> strays{{0, 0, 0}, {1, 2, 3}, {100, 0, 0}};
  const LabelingResult r = none.label(strays);
  CHECK(r.carrier_count == 0);
  CHECK(r.unassigned == 3);
}
