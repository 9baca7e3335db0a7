#include "render/humanoid/cpu_skinning.h"

#include <array>
#include <cmath>
#include <stdexcept>

namespace romscope::render {
namespace {

// Upper 3×4 of a bone matrix in double, row-major: the inner loop reads 12 contiguous values.
using Affine = std::array<double, 12>;

Affine toAffine(const glm::mat4& m) {
  Affine a;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) a[static_cast<std::size_t>(r * 4 + c)] = m[c][r];
  return a;
}

}  // namespace

void skinCpu(const SkinnedMesh& mesh, std::span<const glm::mat4> palette,
             std::vector<glm::vec3>* positions, std::vector<glm::vec3>* normals) {
  std::vector<Affine> bones(palette.size());
  for (std::size_t j = 0; j < palette.size(); ++j) bones[j] = toAffine(palette[j]);
  const std::size_t n = mesh.vertices.size();
  positions->resize(n);
  if (normals) normals->resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const SkinnedVertex& v = mesh.vertices[i];
    const double px = v.position.x, py = v.position.y, pz = v.position.z;
    const double nx = v.normal.x, ny = v.normal.y, nz = v.normal.z;
    double p[3] = {0, 0, 0};
    double q[3] = {0, 0, 0};
    for (int k = 0; k < kMaxInfluences; ++k) {
      const double w = v.weights[k];
      if (w == 0) continue;
      const auto joint = static_cast<std::size_t>(v.joints[k]);
      if (joint >= bones.size()) throw std::out_of_range("skinCpu: joint index beyond the palette");
      const Affine& b = bones[joint];
      for (int r = 0; r < 3; ++r) {
        const double* row = &b[static_cast<std::size_t>(r * 4)];
        p[r] += w * (row[0] * px + row[1] * py + row[2] * pz + row[3]);
        q[r] += w * (row[0] * nx + row[1] * ny + row[2] * nz);
      }
    }
    (*positions)[i] =
        glm::vec3(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]));
    if (normals) {
      const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
      const double inv = len > 0 ? 1.0 / len : 0.0;
      (*normals)[i] = glm::vec3(static_cast<float>(q[0] * inv), static_cast<float>(q[1] * inv),
                                static_cast<float>(q[2] * inv));
    }
  }
}

}  // namespace romscope::render
