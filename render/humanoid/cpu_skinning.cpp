#include "render/humanoid/cpu_skinning.h"

#include <cmath>

#include "core/error/error.h"

namespace romscope::render {
namespace {

using Vec3 = std::array<double, 3>;

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// The blended, normalised dual quaternion applied to p (rotation + translation) and to n.
void applyDualQuaternion(const DualQuaternion& q, const Vec3& p, const Vec3& n, Vec3* p_out,
                         Vec3* n_out) {
  const Vec3 r{q.real[0], q.real[1], q.real[2]};
  const double w = q.real[3];
  const Vec3 d{q.dual[0], q.dual[1], q.dual[2]};
  const double dw = q.dual[3];
  auto rotate = [&](const Vec3& v) {
    const Vec3 c = cross(r, v);
    const Vec3 inner{c[0] + w * v[0], c[1] + w * v[1], c[2] + w * v[2]};
    const Vec3 outer = cross(r, inner);
    return Vec3{v[0] + 2 * outer[0], v[1] + 2 * outer[1], v[2] + 2 * outer[2]};
  };
  const Vec3 rd = cross(r, d);
  const Vec3 rotated = rotate(p);
  for (int k = 0; k < 3; ++k) (*p_out)[k] = rotated[k] + 2 * (w * d[k] - dw * r[k] + rd[k]);
  *n_out = rotate(n);
}

void skinVertexDq(const SkinnedVertex& v, const std::vector<DualQuaternion>& bones, Vec3* p,
                  Vec3* n) {
  DualQuaternion sum;
  sum.real = {0, 0, 0, 0};
  const DualQuaternion* first = nullptr;
  for (int k = 0; k < kMaxInfluences; ++k) {
    const double weight = v.weights[k];
    if (weight == 0) continue;
    const auto joint = static_cast<std::size_t>(v.joints[k]);
    if (joint >= bones.size())
      throw Error(ErrorKind::Internal, "skinCpu: joint index beyond the palette");
    const DualQuaternion& b = bones[joint];
    if (!first) first = &b;
    double dot = 0;
    for (int c = 0; c < 4; ++c) dot += b.real[c] * first->real[c];
    const double s = dot < 0 ? -weight : weight;  // q and −q are the same rotation
    for (int c = 0; c < 4; ++c) {
      sum.real[c] += s * b.real[c];
      sum.dual[c] += s * b.dual[c];
    }
  }
  double len = 0;
  for (int c = 0; c < 4; ++c) len += sum.real[c] * sum.real[c];
  len = std::sqrt(len);
  if (len == 0)
    sum = DualQuaternion{};
  else
    for (int c = 0; c < 4; ++c) {
      sum.real[c] /= len;
      sum.dual[c] /= len;
    }
  const Vec3 bind{v.position.x, v.position.y, v.position.z};
  const Vec3 normal{v.normal.x, v.normal.y, v.normal.z};
  applyDualQuaternion(sum, bind, normal, p, n);
}

void skinVertexLinear(const SkinnedVertex& v, std::span<const glm::mat4> palette, Vec3* p,
                      Vec3* n) {
  *p = {0, 0, 0};
  *n = {0, 0, 0};
  for (int k = 0; k < kMaxInfluences; ++k) {
    const double w = v.weights[k];
    if (w == 0) continue;
    const auto joint = static_cast<std::size_t>(v.joints[k]);
    if (joint >= palette.size())
      throw Error(ErrorKind::Internal, "skinCpu: joint index beyond the palette");
    const glm::dmat4 m(palette[joint]);
    const glm::dvec3 q = glm::dvec3(m * glm::dvec4(glm::dvec3(v.position), 1.0));
    const glm::dvec3 r = glm::dmat3(m) * glm::dvec3(v.normal);
    for (int c = 0; c < 3; ++c) {
      (*p)[c] += w * q[c];
      (*n)[c] += w * r[c];
    }
  }
}

}  // namespace

DualQuaternion toDualQuaternion(const glm::mat4& m) {
  // Shepperd's method: divide by the largest of the four candidate terms.
  auto r = [&](int row, int col) { return static_cast<double>(m[col][row]); };
  const double trace = r(0, 0) + r(1, 1) + r(2, 2);
  double x, y, z, w;
  if (trace > 0) {
    const double s = 2 * std::sqrt(trace + 1);
    w = s / 4, x = (r(2, 1) - r(1, 2)) / s, y = (r(0, 2) - r(2, 0)) / s,
    z = (r(1, 0) - r(0, 1)) / s;
  } else if (r(0, 0) > r(1, 1) && r(0, 0) > r(2, 2)) {
    const double s = 2 * std::sqrt(1 + r(0, 0) - r(1, 1) - r(2, 2));
    w = (r(2, 1) - r(1, 2)) / s, x = s / 4, y = (r(0, 1) + r(1, 0)) / s,
    z = (r(0, 2) + r(2, 0)) / s;
  } else if (r(1, 1) > r(2, 2)) {
    const double s = 2 * std::sqrt(1 + r(1, 1) - r(0, 0) - r(2, 2));
    w = (r(0, 2) - r(2, 0)) / s, x = (r(0, 1) + r(1, 0)) / s, y = s / 4,
    z = (r(1, 2) + r(2, 1)) / s;
  } else {
    const double s = 2 * std::sqrt(1 + r(2, 2) - r(0, 0) - r(1, 1));
    w = (r(1, 0) - r(0, 1)) / s, x = (r(0, 2) + r(2, 0)) / s, y = (r(1, 2) + r(2, 1)) / s,
    z = s / 4;
  }
  const double len = std::sqrt(x * x + y * y + z * z + w * w);
  DualQuaternion q;
  q.real = {x / len, y / len, z / len, w / len};
  // dual = ½ (0, t) ⊗ real: (−t·v, w t + t × v) / 2 with real = (v, w)
  const Vec3 t{r(0, 3), r(1, 3), r(2, 3)};
  const Vec3 v{q.real[0], q.real[1], q.real[2]};
  const Vec3 tv = cross(t, v);
  for (int k = 0; k < 3; ++k) q.dual[k] = 0.5 * (q.real[3] * t[k] + tv[k]);
  q.dual[3] = -0.5 * (t[0] * v[0] + t[1] * v[1] + t[2] * v[2]);
  return q;
}

void skinCpu(const SkinnedMesh& mesh, std::span<const glm::mat4> palette,
             std::vector<glm::vec3>* positions, std::vector<glm::vec3>* normals,
             SkinningMethod method) {
  std::vector<DualQuaternion> bones;
  if (method == SkinningMethod::DualQuaternion)
    for (const glm::mat4& m : palette) bones.push_back(toDualQuaternion(m));
  const std::size_t n = mesh.vertices.size();
  positions->resize(n);
  if (normals) normals->resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 p, q;
    if (method == SkinningMethod::DualQuaternion)
      skinVertexDq(mesh.vertices[i], bones, &p, &q);
    else
      skinVertexLinear(mesh.vertices[i], palette, &p, &q);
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
