#pragma once
// Polygonising a sampled scalar field (docs/humanoid.md §5.4): marching cubes whose polygons are
// built per cube from the sign changes on its faces, every face's ambiguity resolved by its own
// four corners (the inside corners cut off one by one), so neighbouring cubes always agree and
// the surface is closed and edge-manifold. One vertex per crossed grid edge: welded by
// construction. Deterministic: cubes and their cycles are visited in a fixed order.
#include <array>
#include <glm/glm.hpp>
#include <vector>

namespace romscope::render {

struct ScalarGrid {
  glm::ivec3 first{0};    // sample (i, j, k) lies at spacing · (first + (i, j, k)): integer steps,
  double spacing = 0.01;  // so a grid centred on x = 0 samples a symmetric body symmetrically
  glm::ivec3 count{0};    // samples per axis
  std::vector<float> values;  // x fastest, then y, then z; negative inside
  glm::dvec3 position(int x, int y, int z) const {
    return spacing * glm::dvec3(first + glm::ivec3(x, y, z));
  }
  float at(int x, int y, int z) const {
    return values[(static_cast<std::size_t>(z) * count.y + y) * count.x + x];
  }
};

struct TriangleMesh {
  std::vector<glm::dvec3> vertices;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside
};

// Throws std::invalid_argument when the grid's values do not match its count, or when the field
// is negative on the grid's boundary (the surface would be open).
TriangleMesh polygonise(const ScalarGrid& grid);

// The connected component with the most triangles, vertices renumbered in their old order.
TriangleMesh largestComponent(const TriangleMesh& mesh);

struct MeshTopology {
  long vertices = 0, edges = 0, faces = 0;
  long components = 0;
  long edges_not_shared_by_two = 0;  // boundary or non-manifold edges
  long edges_same_direction = 0;     // two triangles using an edge the same way: flipped winding
  long euler() const { return vertices - edges + faces; }
  bool closedManifold() const { return edges_not_shared_by_two == 0 && edges_same_direction == 0; }
};
MeshTopology meshTopology(const TriangleMesh& mesh);

}  // namespace romscope::render
