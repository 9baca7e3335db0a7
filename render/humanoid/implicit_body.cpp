#include "render/humanoid/implicit_body.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace romscope::render {

double smoothMin(double a, double b, double k) {
  if (k <= 0) return std::min(a, b);
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}

double primitiveDistance(const BodyPrimitive& q, const glm::dvec3& p) {
  if (q.shape == BodyPrimitive::Shape::Ellipsoid) {
    // Bound of the ellipsoid's distance (exact on the surface, smooth, negative inside).
    const glm::dvec3 d = p - q.a;
    const double k0 = glm::length(d / q.radii);
    const double k1 = glm::length(d / (q.radii * q.radii));
    if (k1 == 0) return -std::min({q.radii.x, q.radii.y, q.radii.z});
    return k0 * (k0 - 1.0) / k1;
  }
  // Tapered capsule: distance to the segment minus the radius interpolated along it.
  const glm::dvec3 ab = q.b - q.a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(glm::dot(p - q.a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (q.a + t * ab)) - (q.radii.x + t * (q.radii.y - q.radii.x));
}

double ImplicitBody::distance(const glm::dvec3& p) const {
  std::vector<double> d(primitives.size());
  double field = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < primitives.size(); ++i) {
    d[i] = primitiveDistance(primitives[i], p);
    if (!primitives[i].carve) field = std::min(field, d[i]);
  }
  for (const auto& [i, j] : blended_pairs) {
    const double k = std::min(primitives[i].blend, primitives[j].blend);
    if (std::abs(d[i] - d[j]) < k) field = std::min(field, smoothMin(d[i], d[j], k));
  }
  for (std::size_t i = 0; i < primitives.size(); ++i)
    if (primitives[i].carve)  // smooth subtraction: max(field, −d) with a fillet
      field = -smoothMin(-field, d[i], primitives[i].blend);
  return field;
}

void ImplicitBody::jointDistances(const glm::dvec3& p, std::vector<double>* out) const {
  out->assign(joints.size(), std::numeric_limits<double>::infinity());
  for (const BodyPrimitive& q : primitives) {
    if (q.carve) continue;
    double& slot = (*out)[static_cast<std::size_t>(q.joint)];
    slot = std::min(slot, primitiveDistance(q, p));
  }
}

namespace {

glm::dvec3 primitiveExtent(const BodyPrimitive& q) {
  if (q.shape == BodyPrimitive::Shape::Ellipsoid) return q.radii;
  return glm::dvec3(std::max(q.radii.x, q.radii.y));
}

}  // namespace

glm::dvec3 ImplicitBody::boundsMin() const {
  glm::dvec3 lo(std::numeric_limits<double>::infinity());
  for (const BodyPrimitive& q : primitives)
    lo = glm::min(lo, glm::min(q.a, q.shape == BodyPrimitive::Shape::Capsule ? q.b : q.a) -
                          primitiveExtent(q));
  return lo;
}

glm::dvec3 ImplicitBody::boundsMax() const {
  glm::dvec3 hi(-std::numeric_limits<double>::infinity());
  for (const BodyPrimitive& q : primitives)
    hi = glm::max(hi, glm::max(q.a, q.shape == BodyPrimitive::Shape::Capsule ? q.b : q.a) +
                          primitiveExtent(q));
  return hi;
}

ScalarGrid sampleBody(const ImplicitBody& body, double spacing) {
  ScalarGrid g;
  g.spacing = spacing;
  const glm::dvec3 lo = body.boundsMin() - 2.0 * spacing, hi = body.boundsMax() + 2.0 * spacing;
  g.first = glm::ivec3(glm::floor(lo / spacing));
  g.count = glm::ivec3(glm::ceil(hi / spacing)) - g.first + 1;
  // symmetric about x = 0 (the body is): the two sides get mirror-image vertices
  const int half = std::max(-g.first.x, g.first.x + g.count.x - 1);
  g.first.x = -half;
  g.count.x = 2 * half + 1;
  g.values.resize(static_cast<std::size_t>(g.count.x) * g.count.y * g.count.z);
  double widest_blend = 0;
  for (const BodyPrimitive& q : body.primitives) widest_blend = std::max(widest_blend, q.blend);
  const double margin = 3.0 * spacing + widest_blend;
  struct Box {
    glm::dvec3 lo, hi;
  };
  std::vector<Box> boxes;
  for (const BodyPrimitive& q : body.primitives) {
    ImplicitBody one;
    one.primitives = {q};
    boxes.push_back({one.boundsMin() - margin, one.boundsMax() + margin});
  }
  ImplicitBody near;  // the primitives whose box holds the sample, and their pairs
  near.joints = body.joints;
  std::vector<int> row, index_in_near(body.primitives.size(), -1);
  std::vector<std::pair<int, int>> row_pairs;
  for (int z = 0; z < g.count.z; ++z)
    for (int y = 0; y < g.count.y; ++y) {
      const double py = g.position(0, y, z).y, pz = g.position(0, y, z).z;
      row.clear();
      for (std::size_t k = 0; k < boxes.size(); ++k)
        if (py >= boxes[k].lo.y && py <= boxes[k].hi.y && pz >= boxes[k].lo.z &&
            pz <= boxes[k].hi.z)
          row.push_back(static_cast<int>(k));
      row_pairs.clear();
      for (const auto& [a, b] : body.blended_pairs)
        if (std::find(row.begin(), row.end(), a) != row.end() &&
            std::find(row.begin(), row.end(), b) != row.end())
          row_pairs.emplace_back(a, b);
      std::size_t i = (static_cast<std::size_t>(z) * g.count.y + y) * g.count.x;
      for (int x = 0; x < g.count.x; ++x, ++i) {
        const glm::dvec3 p = g.position(x, y, z);
        near.primitives.clear();
        near.blended_pairs.clear();
        for (int k : row) {
          const bool in = p.x >= boxes[k].lo.x && p.x <= boxes[k].hi.x;
          index_in_near[k] = in ? static_cast<int>(near.primitives.size()) : -1;
          if (in) near.primitives.push_back(body.primitives[k]);
        }
        for (const auto& [a, b] : row_pairs)
          if (index_in_near[a] >= 0 && index_in_near[b] >= 0)
            near.blended_pairs.emplace_back(index_in_near[a], index_in_near[b]);
        double d = near.primitives.empty() ? margin : std::min(margin, near.distance(p));
        if (d == 0) d = 1e-9;  // exactly zero counts as outside: the sign stays unambiguous
        g.values[i] = static_cast<float>(d);
      }
    }
  return g;
}

}  // namespace romscope::render
