// The one continuous skin (docs/humanoid.md §5.4, §5.5): the implicit body polygonised, kept as
// its one largest component, checked closed and manifold, weighted by distance to the flesh each
// joint carries, and cut into the segment mesh blocks the scene colours (shared vertices are
// repeated in each block that uses them; the loader welds them again for normals).
#include <array>
#include <map>

#include "core/error/error.h"
#include "render/humanoid/implicit_body.h"
#include "render/humanoid/md5_generator.h"

namespace romscope::render {
namespace {

// The mesh blocks, in file order, and the segment each joint's flesh belongs to.
constexpr const char* kPartOrder[] = {"pelvis", "abdomen", "thorax", "neck", "head"};
constexpr const char* kLimbParts[] = {"upperarm", "forearm", "hand", "thigh", "shank", "foot"};

struct JointRole {
  const char* joint;  // base name, sided joints without _L/_R
  const char* part;
  double weight_width;  // m at 1.75 m: how far past the nearest flesh another joint still pulls
};
constexpr JointRole kRoles[] = {
    {"pelvis", "pelvis", 0.05},
    {"lumbar", "abdomen", 0.05},
    {"thorax", "thorax", 0.05},
    {"neck", "neck", 0.035},
    {"head", "head", 0.03},
    {"clavicle", "thorax", 0.04},  // the girdle pulls the upper chest wall (docs/humanoid.md §5.3)
    {"shoulder", "upperarm", 0.025},
    {"elbow", "forearm", 0.025},
    {"forearm_twist", "forearm", 0.025},
    {"wrist", "hand", 0.02},
    {"hip", "thigh", 0.04},
    {"knee", "shank", 0.03},
    {"ankle", "foot", 0.025},
    {"toes", "foot", 0.02},
};

const JointRole* roleOf(const std::string& joint) {
  std::string base = joint;
  if (base.ends_with("_L") || base.ends_with("_R")) base.resize(base.size() - 2);
  for (const JointRole& r : kRoles)
    if (base == r.joint) return &r;
  return nullptr;
}

std::string sideOf(const std::string& joint) {
  return joint.ends_with("_L") ? "_L" : joint.ends_with("_R") ? "_R" : "";
}

// Joints whose flesh may share a vertex: the same, parent and child, grandparent and grandchild,
// and the thorax's children (neck and clavicles, whose flesh meets over the shoulders) — the
// body's blend rule — so that the hanging hand is never pulled by the hip beside it.
std::vector<std::vector<bool>> relatedJoints(const std::vector<HumanoidJoint>& joints) {
  auto parent = [&](int j) { return j < 0 ? -1 : joints[static_cast<std::size_t>(j)].parent; };
  const int n = static_cast<int>(joints.size());
  const int thorax = findHumanoidJoint(joints, "thorax");
  std::vector<std::vector<bool>> related(n, std::vector<bool>(n, false));
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      related[a][b] = a == b || parent(a) == b || parent(b) == a || parent(parent(a)) == b ||
                      parent(parent(b)) == a || (parent(a) == thorax && parent(b) == thorax);
  return related;
}

// Every related joint within its pair's width of the nearest flesh pulls, smoothstep-weighted by
// how much farther its own flesh is; the width is the narrower joint's, so a thin segment never
// pulls a wide neighbour's surface far away. Continuous: at a hand-over both distances are equal.
std::vector<Influence> skinWeights(const ImplicitBody& body, const std::vector<double>& width,
                                   const std::vector<std::vector<bool>>& related,
                                   const glm::dvec3& p, std::vector<double>* scratch) {
  body.jointDistances(p, scratch);
  const std::vector<double>& d = *scratch;
  std::size_t owner = 0;
  for (std::size_t j = 1; j < d.size(); ++j)
    if (d[j] < d[owner]) owner = j;
  std::vector<Influence> out;
  for (std::size_t j = 0; j < d.size(); ++j) {
    const double k = std::min(width[owner], width[j]);
    if (!related[owner][j] || !(k > 0) || !(d[j] - d[owner] < k)) continue;
    const double x = (d[j] - d[owner]) / k;
    out.push_back({static_cast<int>(j), 1.0 - x * x * (3.0 - 2.0 * x)});
  }
  return finaliseInfluences(std::move(out), 4);
}

}  // namespace

HumanoidModel buildHumanoid(const HumanoidSpec& spec) {
  const ImplicitBody body = humanoidBody(spec);
  const TriangleMesh skin =
      largestComponent(polygonise(sampleBody(body, spec.grid_spacing_m * spec.stature_m / 1.75)));
  const MeshTopology topology = meshTopology(skin);
  if (!topology.closedManifold() || topology.euler() != 2)
    throw Error(ErrorKind::Internal,
                "humanoid skin is not one closed genus-0 surface: Euler characteristic " +
                    std::to_string(topology.euler()) + ", " +
                    std::to_string(topology.edges_not_shared_by_two) +
                    " edges not shared by two triangles");

  HumanoidModel model;
  model.joints = body.joints;
  std::vector<double> width(model.joints.size(), 0.0);
  std::vector<int> joint_part(model.joints.size(), -1);
  std::vector<std::string> names(std::begin(kPartOrder), std::end(kPartOrder));
  for (const char* side : {"_L", "_R"})
    for (const char* limb : kLimbParts) names.push_back(std::string(limb) + side);
  for (std::size_t j = 0; j < model.joints.size(); ++j)
    if (const JointRole* r = roleOf(model.joints[j].name)) {
      width[j] = r->weight_width * spec.stature_m / 1.75;
      const std::string part =
          r->part + (std::string(r->part) == "thorax" ? "" : sideOf(model.joints[j].name));
      for (std::size_t k = 0; k < names.size(); ++k)
        if (names[k] == part) joint_part[j] = static_cast<int>(k);
    }

  std::vector<HumanoidVertex> vertices(skin.vertices.size());
  std::vector<int> vertex_part(skin.vertices.size());
  std::vector<double> scratch;
  const std::vector<std::vector<bool>> related = relatedJoints(model.joints);
  for (std::size_t i = 0; i < skin.vertices.size(); ++i) {
    const glm::dvec3& p = skin.vertices[i];
    vertices[i].position = p;
    vertices[i].uv = glm::dvec2(0.5 + p.x / spec.stature_m, p.z / spec.stature_m);
    vertices[i].influences = skinWeights(body, width, related, p, &scratch);
    vertex_part[i] = joint_part[static_cast<std::size_t>(vertices[i].influences.front().joint)];
    if (vertex_part[i] < 0)
      throw Error(ErrorKind::Internal,
                  "humanoid skin: a vertex is carried by a joint without a segment");
  }

  for (const std::string& name : names) model.parts.push_back({name, {}, {}});
  std::vector<std::map<int, int>> local(names.size());  // skin vertex → block vertex
  for (const auto& t : skin.triangles) {
    const int a = vertex_part[t[0]], b = vertex_part[t[1]], c = vertex_part[t[2]];
    const int part = (b == c && a != b) ? b : a;  // the majority, else the first corner's
    HumanoidPart& block = model.parts[static_cast<std::size_t>(part)];
    std::array<int, 3> ids{};
    for (int k = 0; k < 3; ++k) {
      auto [it, added] = local[part].emplace(t[k], static_cast<int>(block.vertices.size()));
      if (added) block.vertices.push_back(vertices[static_cast<std::size_t>(t[k])]);
      ids[k] = it->second;
    }
    block.triangles.push_back({ids[0], ids[2], ids[1]});  // MD5: clockwise seen from outside
  }
  std::erase_if(model.parts, [](const HumanoidPart& p) { return p.triangles.empty(); });
  return model;
}

}  // namespace romscope::render
