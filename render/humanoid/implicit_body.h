#pragma once
// The humanoid's skin as an implicit surface (docs/humanoid.md §5.4): signed distances of simple
// primitives (tapered capsules, ellipsoids) placed on the skeleton, each carried by one joint,
// joined by a smooth union only between primitives of related joints (same, parent, grandparent
// or a listed pair), so that a hand never webs onto the thigh nor one thigh onto the other.
// Negative inside, metres, MD5 model frame.
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "render/humanoid/iso_surface.h"
#include "render/humanoid/skeleton.h"

namespace romscope::render {

struct BodyPrimitive {
  enum class Shape { Capsule, Ellipsoid };
  Shape shape = Shape::Capsule;
  glm::dvec3 a{0.0};      // capsule start / ellipsoid centre
  glm::dvec3 b{0.0};      // capsule end
  glm::dvec3 radii{0.0};  // capsule: radius at a (x) and at b (y); ellipsoid: semi-axes
  int joint = 0;          // the joint that carries this flesh
  double blend = 0.02;    // smooth-union radius towards related primitives (m)
  bool carve = false;     // subtracted (eye sockets), smoothly, after the union
};

struct ImplicitBody {
  std::vector<HumanoidJoint> joints;
  std::vector<BodyPrimitive> primitives;
  std::vector<std::pair<int, int>> blended_pairs;  // primitive indices joined smoothly

  double distance(const glm::dvec3& p) const;  // the body's field
  // Per joint: the smallest primitive distance of the flesh it carries (+inf if none).
  void jointDistances(const glm::dvec3& p, std::vector<double>* out) const;
  glm::dvec3 boundsMin() const;  // every primitive's box, not yet padded
  glm::dvec3 boundsMax() const;
};

double primitiveDistance(const BodyPrimitive& primitive, const glm::dvec3& p);
// Polynomial smooth minimum: equals min(a, b) when |a − b| ≥ k.
double smoothMin(double a, double b, double k);

// The field on a grid of the given spacing around the body (two cells of air on every side).
// Far from every primitive the value is clamped to a few cells: only signs and values next to
// the surface matter to polygonise().
ScalarGrid sampleBody(const ImplicitBody& body, double spacing);

// The adult body plan on humanoidSkeleton(spec) (dimensions in docs/humanoid.md §5.2).
ImplicitBody humanoidBody(const HumanoidSpec& spec = {});

}  // namespace romscope::render
