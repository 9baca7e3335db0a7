// The figure's proportions measured on its generated skin against the ANSUR II male medians
// (Gordon et al. 2014; docs/humanoid.md §5.2 lists the medians, the measuring heights and why):
// horizontal slices of the welded mesh at the survey's landmarks give breadths, depths and
// circumferences (the convex hull's perimeter, as a tape around the skin), and the enclosed
// volume (divergence theorem) at 1.05 kg/L gives the weight.
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "generated_humanoid.h"

namespace {

using romscope::render::SkinnedMesh;

// One closed cut of the skin by a horizontal plane: its points in (x, y) and, per point, the
// mesh block (segment) of the triangle it was cut from.
struct Loop {
  std::vector<glm::dvec2> points;
  std::vector<std::string> parts;
};

struct WeldedSkin {
  std::vector<glm::dvec3> vertices;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise from outside
  std::vector<std::string> triangle_part;
};

WeldedSkin weldedSkin(const SkinnedMesh& mesh) {
  std::map<std::array<float, 3>, int> ids;
  std::vector<int> id_of(mesh.vertices.size());
  WeldedSkin s;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const glm::vec3& p = mesh.vertices[i].position;
    const auto [it, added] =
        ids.emplace(std::array<float, 3>{p.x, p.y, p.z}, static_cast<int>(ids.size()));
    if (added) s.vertices.emplace_back(p);
    id_of[i] = it->second;
  }
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    s.triangles.push_back(
        {id_of[mesh.indices[t]], id_of[mesh.indices[t + 1]], id_of[mesh.indices[t + 2]]});
    s.triangle_part.push_back(mesh.parts[mesh.vertices[mesh.indices[t]].part]);
  }
  return s;
}

const WeldedSkin& skin() {
  static const WeldedSkin s = weldedSkin(romscope::test::generatedHumanoid());
  return s;
}

// The plane z = h cuts every crossing triangle in one segment between two crossed edges; on a
// closed manifold each crossed edge joins exactly two segments, so the segments chain into loops.
std::vector<Loop> slice(double h) {
  const WeldedSkin& s = skin();
  using Edge = std::pair<int, int>;
  struct Segment {
    Edge a, b;
    const std::string* part;
  };
  std::vector<Segment> segments;
  std::map<Edge, std::vector<int>> by_edge;
  std::map<Edge, glm::dvec2> crossing;
  auto above = [&](int v) { return s.vertices[static_cast<std::size_t>(v)].z >= h; };
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    std::vector<Edge> crossed;
    for (int k = 0; k < 3; ++k) {
      const int u = s.triangles[t][k], v = s.triangles[t][(k + 1) % 3];
      if (above(u) == above(v)) continue;
      const Edge e{std::min(u, v), std::max(u, v)};
      const glm::dvec3 p = s.vertices[static_cast<std::size_t>(e.first)];
      const glm::dvec3 q = s.vertices[static_cast<std::size_t>(e.second)];
      const glm::dvec3 c = p + (q - p) * ((h - p.z) / (q.z - p.z));
      crossing[e] = {c.x, c.y};
      crossed.push_back(e);
    }
    if (crossed.size() != 2) continue;
    by_edge[crossed[0]].push_back(static_cast<int>(segments.size()));
    by_edge[crossed[1]].push_back(static_cast<int>(segments.size()));
    segments.push_back({crossed[0], crossed[1], &s.triangle_part[t]});
  }
  std::vector<bool> used(segments.size(), false);
  std::vector<Loop> loops;
  for (std::size_t first = 0; first < segments.size(); ++first) {
    if (used[first]) continue;
    Loop loop;
    int at = static_cast<int>(first);
    Edge from = segments[first].a;
    while (at >= 0 && !used[static_cast<std::size_t>(at)]) {
      used[static_cast<std::size_t>(at)] = true;
      const Segment& seg = segments[static_cast<std::size_t>(at)];
      loop.points.push_back(crossing[from]);
      loop.parts.push_back(*seg.part);
      from = seg.a == from ? seg.b : seg.a;
      at = -1;
      for (int next : by_edge[from])
        if (!used[static_cast<std::size_t>(next)]) at = next;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

bool encloses(const Loop& loop, glm::dvec2 p) {
  bool inside = false;
  const auto& q = loop.points;
  for (std::size_t i = 0, j = q.size() - 1; i < q.size(); j = i++)
    if ((q[i].y > p.y) != (q[j].y > p.y) &&
        p.x < (q[j].x - q[i].x) * (p.y - q[i].y) / (q[j].y - q[i].y) + q[i].x)
      inside = !inside;
  return inside;
}

// The cut through `inside` at height h, kept to the points of the named segments (an arm that
// meets the chest at the armpit is not part of the chest's breadth).
std::vector<glm::dvec2> section(double h, glm::dvec2 inside,
                                const std::vector<std::string>& parts) {
  for (const Loop& loop : slice(h)) {
    if (!encloses(loop, inside)) continue;
    std::vector<glm::dvec2> out;
    for (std::size_t i = 0; i < loop.points.size(); ++i)
      if (std::find(parts.begin(), parts.end(), loop.parts[i]) != parts.end())
        out.push_back(loop.points[i]);
    return out;
  }
  FAIL("no section of the skin at z = " << h << " encloses (" << inside.x << ", " << inside.y
                                        << ")");
  return {};
}

double breadth(const std::vector<glm::dvec2>& p) {
  if (p.empty()) return 0;
  const auto [lo, hi] =
      std::minmax_element(p.begin(), p.end(), [](auto a, auto b) { return a.x < b.x; });
  return hi->x - lo->x;
}

double depth(const std::vector<glm::dvec2>& p) {
  if (p.empty()) return 0;
  const auto [lo, hi] =
      std::minmax_element(p.begin(), p.end(), [](auto a, auto b) { return a.y < b.y; });
  return hi->y - lo->y;
}

// A tape around the section: the perimeter of its convex hull (Andrew's monotone chain).
double circumference(std::vector<glm::dvec2> p) {
  std::sort(p.begin(), p.end(), [](auto a, auto b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
  if (p.size() < 3) return 0;
  auto turn = [](glm::dvec2 o, glm::dvec2 a, glm::dvec2 b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  };
  std::vector<glm::dvec2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); h[k++] = p[i++])
    while (k >= 2 && turn(h[k - 2], h[k - 1], p[i]) <= 0) --k;
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0; h[k++] = p[i])
    while (k >= lower && turn(h[k - 2], h[k - 1], p[i]) <= 0) --k;
  double perimeter = 0;
  for (std::size_t i = 0; i + 1 < k; ++i) perimeter += glm::length(h[i + 1] - h[i]);
  return perimeter;
}

// The largest value of a measure over the heights lo..hi (1 mm steps).
double largest(double lo, double hi, const std::function<double(double)>& measure) {
  double best = 0;
  for (double z = lo; z <= hi + 1e-9; z += 0.001) best = std::max(best, measure(z));
  return best;
}

glm::dvec3 joint(const std::string& name) {
  const SkinnedMesh& mesh = romscope::test::generatedHumanoid();
  const int j = mesh.jointIndex(name);
  REQUIRE(j >= 0);
  return glm::dvec3(mesh.joints[static_cast<std::size_t>(j)].bind_position);
}

const std::vector<std::string> kTrunk = {"thorax", "abdomen", "pelvis"};

struct Measure {
  const char* name;
  double median_mm;  // ANSUR II male median (docs/humanoid.md §5.2)
  double tolerance_mm;
  std::function<double()> on_skin_m;
};

// Heights and ranges as docs/humanoid.md §5.2 gives them (the figure's landmarks).
std::vector<Measure> measures() {
  const glm::dvec3 hip = joint("hip_L"), knee = joint("knee_L"), elbow = joint("elbow_L");
  const glm::dvec3 wrist = joint("wrist_L"), ankle = joint("ankle_L");
  const glm::dvec2 mid(0, 0);
  return {
      {"stature", 1755, 15,
       [] {
         double top = 0;
         for (const glm::dvec3& v : skin().vertices) top = std::max(top, v.z);
         return top;
       }},
      {"bideltoid breadth", 509, 15,
       [] {
         double lo = 0, hi = 0;
         for (const glm::dvec3& v : skin().vertices)
           if (v.z > 1.34 && v.z < 1.45) lo = std::min(lo, v.x), hi = std::max(hi, v.x);
         return hi - lo;
       }},
      {"chest breadth", 289, 15, [=] { return breadth(section(1.27, mid, kTrunk)); }},
      {"chest depth", 253, 15, [=] { return depth(section(1.27, mid, kTrunk)); }},
      {"waist breadth", 325, 15, [=] { return breadth(section(1.05, mid, kTrunk)); }},
      {"hip breadth", 344, 15,
       [=] {
         return largest(0.84, 0.98, [&](double z) {
           return breadth(section(z, mid, {"pelvis", "thigh_L", "thigh_R"}));
         });
       }},
      {"neck circumference", 395, 25,
       [=] {
         return circumference(section(1.47, {0, 0.012}, {"neck"}));
       }},
      {"forearm circumference", 310, 25,
       [=] {
         return largest(elbow.z - 0.12, elbow.z - 0.02, [&](double z) {
           return circumference(section(z, {elbow.x, 0}, {"forearm_L"}));
         });
       }},
      {"wrist circumference", 176, 25,
       [=] {
         return circumference(section(wrist.z + 0.012, {wrist.x, 0}, {"forearm_L", "hand_L"}));
       }},
      {"thigh circumference", 624, 25,
       [=] {
         return circumference(section(0.78, {hip.x, 0}, {"thigh_L", "pelvis"}));
       }},
      {"calf circumference", 392, 25,
       [=] {
         return largest(knee.z - 0.2, knee.z - 0.02, [&](double z) {
           return circumference(section(z, {knee.x, 0.02}, {"shank_L"}));
         });
       }},
      {"head breadth", 154, 15,
       [=] {
         return largest(1.67, 1.73, [&](double z) {
           return breadth(section(z, {0, 0.01}, {"head"}));
         });
       }},
      {"head length", 200, 15,
       [=] {
         return largest(1.658, 1.70, [&](double z) {
           return depth(section(z, {0, 0.01}, {"head"}));
         });
       }},
      {"hand length", 193, 15,
       [=] {
         double bottom = wrist.z;  // the middle finger's tip: the hand's lowest skin
         for (std::size_t t = 0; t < skin().triangles.size(); ++t)
           if (skin().triangle_part[t] == "hand_L")
             for (int v : skin().triangles[t])
               bottom = std::min(bottom, skin().vertices[static_cast<std::size_t>(v)].z);
         return wrist.z - bottom;
       }},
      {"hand breadth", 88, 15,
       [=] {
         return breadth(section(wrist.z - 0.06, {wrist.x, -0.002}, {"hand_L"}));
       }},
      {"foot breadth", 102, 15,
       [=] {
         return largest(0.012, 0.05, [&](double z) {
           return breadth(section(z, {ankle.x, -0.06}, {"foot_L"}));
         });
       }},
  };
}

// Enclosed volume of the closed skin (divergence theorem: a tetrahedron per triangle).
double volumeM3() {
  double v = 0;
  for (const auto& t : skin().triangles) {
    const auto& s = skin().vertices;
    v += glm::dot(s[static_cast<std::size_t>(t[0])],
                  glm::cross(s[static_cast<std::size_t>(t[1])], s[static_cast<std::size_t>(t[2])]));
  }
  return v / 6.0;
}

}  // namespace

TEST_CASE("the figure's breadths, depths and circumferences are the ANSUR II male medians") {
  for (const Measure& m : measures()) {
    const double mm = m.on_skin_m() * 1000.0;
    MESSAGE(std::string(m.name) << ": " << mm << " mm on the skin, median " << m.median_mm << " ± "
                                << m.tolerance_mm);
    CHECK_MESSAGE(std::abs(mm - m.median_mm) <= m.tolerance_mm, m.name);
  }
}

TEST_CASE("the figure weighs the ANSUR II male median at 1.05 kg/L") {
  const double kg = volumeM3() * 1000.0 * 1.05;
  MESSAGE("enclosed volume " << volumeM3() * 1000.0 << " L, " << kg << " kg (median 84.6)");
  CHECK(kg >= 84.6 * 0.9);
  CHECK(kg <= 84.6 * 1.1);
}

namespace {

std::vector<glm::dvec3> verticesOf(const std::string& part) {
  std::vector<glm::dvec3> out;
  for (std::size_t t = 0; t < skin().triangles.size(); ++t)
    if (skin().triangle_part[t] == part)
      for (int v : skin().triangles[t]) out.push_back(skin().vertices[static_cast<std::size_t>(v)]);
  return out;
}

}  // namespace

// The fuller thigh must not reach the hanging hand: where the two touched, the plain minimum
// between unrelated flesh would dent the hand or close a handle (docs/humanoid.md §5.4).
TEST_CASE("the hanging hand keeps clear of the fuller thigh") {
  for (const char* side : {"_L", "_R"}) {
    const std::vector<glm::dvec3> hand = verticesOf(std::string("hand") + side);
    const std::vector<glm::dvec3> thigh = verticesOf(std::string("thigh") + side);
    REQUIRE(!hand.empty());
    REQUIRE(!thigh.empty());
    double gap = 1e9;
    for (const glm::dvec3& h : hand)
      for (const glm::dvec3& t : thigh) gap = std::min(gap, glm::length(h - t));
    MESSAGE("hand" << std::string(side) << " to thigh" << std::string(side) << ": " << gap * 1000.0
                   << " mm");
    CHECK(gap > 0.02);
  }
}
