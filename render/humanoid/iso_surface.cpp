#include "render/humanoid/iso_surface.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <numeric>
#include <string>

#include "core/error/error.h"

namespace romscope::render {
namespace {

// Unit cube: corner c has coordinates (c & 1, c >> 1 & 1, c >> 2 & 1).
glm::dvec3 cornerPosition(int c) {
  return glm::dvec3(c & 1, (c >> 1) & 1, (c >> 2) & 1);
}

struct CubeEdge {
  int from, to, axis;
};

struct CubeTables {
  std::array<CubeEdge, 12> edges{};
  // per case (bit c set: corner c inside), the cycles of crossed edges, counter-clockwise from
  // outside the surface
  std::array<std::vector<std::vector<int>>, 256> cycles;
};

int edgeBetween(const CubeTables& t, int a, int b) {
  for (int e = 0; e < 12; ++e)
    if ((t.edges[e].from == a && t.edges[e].to == b) ||
        (t.edges[e].from == b && t.edges[e].to == a))
      return e;
  throw Error(ErrorKind::Internal, "iso_surface: corners are not adjacent");
}

glm::dvec3 edgeMidpoint(const CubeTables& t, int e) {
  return 0.5 * (cornerPosition(t.edges[e].from) + cornerPosition(t.edges[e].to));
}

// The oriented segments a face contributes: next[start] = end, with the inside corner on the
// right seen from outside the cube (so that the cycles run counter-clockwise seen from outside
// the surface).
void faceSegments(const CubeTables& t, int inside_mask, int axis, int side,
                  std::array<int, 12>* next) {
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  std::array<int, 4> q{};
  const int uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int k = 0; k < 4; ++k) q[k] = (side << axis) | (uv[k][0] << u) | (uv[k][1] << v);
  glm::dvec3 normal(0.0);
  normal[axis] = side ? 1.0 : -1.0;
  auto inside = [&](int c) { return ((inside_mask >> c) & 1) != 0; };
  std::array<int, 4> face_edge{};
  std::vector<int> crossed;
  for (int k = 0; k < 4; ++k) {
    face_edge[k] = edgeBetween(t, q[k], q[(k + 1) % 4]);
    if (inside(q[k]) != inside(q[(k + 1) % 4])) crossed.push_back(k);
  }
  auto add = [&](int e1, int e2, int inside_corner) {
    const glm::dvec3 m1 = edgeMidpoint(t, e1), m2 = edgeMidpoint(t, e2);
    const double s = glm::dot(glm::cross(m2 - m1, cornerPosition(inside_corner) - m1), normal);
    if (s < 0)
      (*next)[e1] = e2;
    else
      (*next)[e2] = e1;
  };
  if (crossed.size() == 2) {
    int corner = -1;
    for (int k = 0; k < 4; ++k)
      if (inside(q[k])) corner = q[k];
    add(face_edge[crossed[0]], face_edge[crossed[1]], corner);
  } else if (crossed.size() == 4) {
    for (int k = 0; k < 4; ++k)
      if (inside(q[k])) add(face_edge[(k + 3) % 4], face_edge[k], q[k]);
  }
}

CubeTables buildTables() {
  CubeTables t;
  int n = 0;
  for (int axis = 0; axis < 3; ++axis)
    for (int c = 0; c < 8; ++c)
      if (((c >> axis) & 1) == 0) t.edges[n++] = {c, c | (1 << axis), axis};
  for (int mask = 1; mask < 255; ++mask) {
    std::array<int, 12> next{};
    next.fill(-1);
    for (int axis = 0; axis < 3; ++axis)
      for (int side = 0; side < 2; ++side) faceSegments(t, mask, axis, side, &next);
    std::array<bool, 12> used{};
    for (int e = 0; e < 12; ++e) {
      if (next[e] < 0 || used[e]) continue;
      std::vector<int> cycle;
      for (int k = e; !used[k]; k = next[k]) {
        if (next[k] < 0)
          throw Error(ErrorKind::Internal,
                      "iso_surface: open cycle in case " + std::to_string(mask));
        used[k] = true;
        cycle.push_back(k);
      }
      t.cycles[mask].push_back(cycle);
    }
  }
  return t;
}

const CubeTables& tables() {
  static const CubeTables t = buildTables();
  return t;
}

}  // namespace

TriangleMesh polygonise(const ScalarGrid& g) {
  const glm::ivec3 n = g.count;
  if (n.x < 2 || n.y < 2 || n.z < 2 || g.values.size() != static_cast<std::size_t>(n.x) * n.y * n.z)
    throw Error(ErrorKind::Internal, "polygonise: the grid's values do not match its size");
  for (int z = 0; z < n.z; ++z)
    for (int y = 0; y < n.y; ++y)
      for (int x = 0; x < n.x; ++x) {
        const bool boundary =
            x == 0 || y == 0 || z == 0 || x == n.x - 1 || y == n.y - 1 || z == n.z - 1;
        if (boundary && g.at(x, y, z) < 0)
          throw Error(ErrorKind::Internal, "polygonise: the surface reaches the grid's boundary");
      }
  const CubeTables& t = tables();
  TriangleMesh mesh;
  std::vector<int> edge_vertex(static_cast<std::size_t>(n.x) * n.y * n.z * 3, -1);
  auto vertexOn = [&](int x, int y, int z, int axis) {
    const std::size_t key = ((static_cast<std::size_t>(z) * n.y + y) * n.x + x) * 3 + axis;
    int& slot = edge_vertex[key];
    if (slot >= 0) return slot;
    glm::ivec3 b(x, y, z);
    b[axis] += 1;
    const double v0 = g.at(x, y, z), v1 = g.at(b.x, b.y, b.z);
    // kept off the corners so that no two vertices coincide and no triangle is degenerate
    const double s = std::clamp(v0 / (v0 - v1), 0.02, 0.98);
    glm::dvec3 p = g.position(x, y, z);
    p[axis] += s * g.spacing;
    slot = static_cast<int>(mesh.vertices.size());
    mesh.vertices.push_back(p);
    return slot;
  };
  for (int z = 0; z + 1 < n.z; ++z)
    for (int y = 0; y + 1 < n.y; ++y)
      for (int x = 0; x + 1 < n.x; ++x) {
        int mask = 0;
        for (int c = 0; c < 8; ++c)
          if (g.at(x + (c & 1), y + ((c >> 1) & 1), z + ((c >> 2) & 1)) < 0) mask |= 1 << c;
        for (const std::vector<int>& cycle : t.cycles[mask]) {
          std::vector<int> ids;
          for (int e : cycle) {
            const CubeEdge& edge = t.edges[e];
            const int c = edge.from;
            ids.push_back(vertexOn(x + (c & 1), y + ((c >> 1) & 1), z + ((c >> 2) & 1), edge.axis));
          }
          for (std::size_t k = 1; k + 1 < ids.size(); ++k)
            mesh.triangles.push_back({ids[0], ids[k], ids[k + 1]});
        }
      }
  return mesh;
}

namespace {

int findRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

std::vector<int> componentRoots(const TriangleMesh& mesh) {
  std::vector<int> parent(mesh.vertices.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& t : mesh.triangles)
    for (int k = 1; k < 3; ++k) {
      const int a = findRoot(parent, t[0]), b = findRoot(parent, t[k]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = findRoot(parent, static_cast<int>(i));
  return parent;
}

}  // namespace

TriangleMesh largestComponent(const TriangleMesh& mesh) {
  const std::vector<int> root = componentRoots(mesh);
  std::map<int, long> size;
  for (const auto& t : mesh.triangles) ++size[root[t[0]]];
  int best = -1;
  long best_size = -1;
  for (const auto& [r, s] : size)
    if (s > best_size) best = r, best_size = s;
  TriangleMesh out;
  std::vector<int> renumber(mesh.vertices.size(), -1);
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    if (root[i] == best) {
      renumber[i] = static_cast<int>(out.vertices.size());
      out.vertices.push_back(mesh.vertices[i]);
    }
  for (const auto& t : mesh.triangles)
    if (root[t[0]] == best)
      out.triangles.push_back({renumber[t[0]], renumber[t[1]], renumber[t[2]]});
  return out;
}

MeshTopology meshTopology(const TriangleMesh& mesh) {
  MeshTopology m;
  std::map<std::pair<int, int>, std::pair<int, int>>
      edges;  // (low, high) → uses low→high, high→low
  std::vector<bool> used(mesh.vertices.size(), false);
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      used[a] = true;
      auto& e = edges[{std::min(a, b), std::max(a, b)}];
      (a < b ? e.first : e.second) += 1;
    }
  m.vertices = std::count(used.begin(), used.end(), true);
  m.edges = static_cast<long>(edges.size());
  m.faces = static_cast<long>(mesh.triangles.size());
  for (const auto& [key, e] : edges) {
    if (e.first + e.second != 2)
      ++m.edges_not_shared_by_two;
    else if (e.first != 1)
      ++m.edges_same_direction;
  }
  const std::vector<int> root = componentRoots(mesh);
  std::vector<bool> seen(mesh.vertices.size(), false);
  for (std::size_t i = 0; i < root.size(); ++i)
    if (used[i] && !seen[root[i]]) seen[root[i]] = true, ++m.components;
  return m;
}

}  // namespace romscope::render
