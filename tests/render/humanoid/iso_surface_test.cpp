// Tests render/humanoid/iso_surface: the marching cubes give closed, consistently oriented
// surfaces of the field's topology (sphere: Euler 2, torus: 0, two spheres: two components).
#include "render/humanoid/iso_surface.h"

#include <cmath>
#include <functional>
#include <stdexcept>

#include <doctest/doctest.h>

#include "core/error/error.h"

namespace {

using namespace romscope::render;

ScalarGrid sample(const std::function<double(glm::dvec3)>& f, double spacing, int half) {
  ScalarGrid g;
  g.spacing = spacing;
  g.first = glm::ivec3(-half);
  g.count = glm::ivec3(2 * half + 1);
  for (int z = 0; z < g.count.z; ++z)
    for (int y = 0; y < g.count.y; ++y)
      for (int x = 0; x < g.count.x; ++x)
        g.values.push_back(static_cast<float>(f(g.position(x, y, z))));
  return g;
}

double volume(const TriangleMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles)
    v += glm::dot(m.vertices[t[0]], glm::cross(m.vertices[t[1]], m.vertices[t[2]])) / 6.0;
  return v;
}

}  // namespace

TEST_CASE("a sphere: closed, genus 0, outward, the right volume") {
  const TriangleMesh m =
      polygonise(sample([](glm::dvec3 p) { return glm::length(p) - 0.7; }, 0.1, 10));
  const MeshTopology t = meshTopology(m);
  CHECK(t.closedManifold());
  CHECK(t.euler() == 2);
  CHECK(t.components == 1);
  const double exact = 4.0 / 3.0 * M_PI * 0.7 * 0.7 * 0.7;
  CHECK(volume(m) == doctest::Approx(exact).epsilon(0.05));  // positive: counter-clockwise outside
}

TEST_CASE("a torus has Euler characteristic 0; two spheres are two components") {
  auto torus = [](glm::dvec3 p) {
    const double ring = std::hypot(p.x, p.y) - 0.6;
    return std::hypot(ring, p.z) - 0.25;
  };
  const MeshTopology t = meshTopology(polygonise(sample(torus, 0.05, 20)));
  CHECK(t.closedManifold());
  CHECK(t.euler() == 0);
  auto pair = [](glm::dvec3 p) {
    return std::min(glm::length(p - glm::dvec3(0.5, 0, 0)),
                    glm::length(p + glm::dvec3(0.5, 0, 0))) -
           0.3;
  };
  const TriangleMesh two = polygonise(sample(pair, 0.05, 20));
  CHECK(meshTopology(two).components == 2);
  CHECK(meshTopology(two).euler() == 4);
  const TriangleMesh one = largestComponent(two);
  CHECK(meshTopology(one).components == 1);
  CHECK(meshTopology(one).euler() == 2);
  CHECK(one.triangles.size() * 2 == two.triangles.size());  // mirror images: equal halves
}

TEST_CASE("every ambiguous face agrees between its two cubes: random fields stay closed") {
  // a noisy field at the grid's own scale has many saddle faces and ambiguous cubes
  auto noisy = [](glm::dvec3 p) {
    return glm::length(p) - 0.8 +
           0.12 * std::sin(37 * p.x) * std::sin(41 * p.y) * std::sin(43 * p.z);
  };
  const MeshTopology t = meshTopology(polygonise(sample(noisy, 0.05, 20)));
  CHECK(t.edges_not_shared_by_two == 0);
  CHECK(t.edges_same_direction == 0);
}

TEST_CASE("polygonise refuses a surface that would be cut open by the grid's boundary") {
  CHECK_THROWS_AS(polygonise(sample([](glm::dvec3 p) { return glm::length(p) - 2.0; }, 0.1, 10)),
                  romscope::Error);
  ScalarGrid bad;
  bad.count = glm::ivec3(3);
  CHECK_THROWS_AS(polygonise(bad), romscope::Error);
}
