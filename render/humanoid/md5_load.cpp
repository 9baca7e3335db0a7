#include "render/humanoid/md5_load.h"

#include <algorithm>
#include <array>
#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <cmath>
#include <map>
#include <stdexcept>
#include <unordered_map>

#include "core/error/error.h"

namespace romscope::render {
namespace {

constexpr unsigned kImportFlags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                  aiProcess_GenSmoothNormals | aiProcess_LimitBoneWeights |
                                  aiProcess_ValidateDataStructure;

// assimp is row-major, GLM column-major.
glm::mat4 toGlm(const aiMatrix4x4& m) {
  return glm::mat4(m.a1, m.b1, m.c1, m.d1, m.a2, m.b2, m.c2, m.d2, m.a3, m.b3, m.c3, m.d3, m.a4,
                   m.b4, m.c4, m.d4);
}

// An unreadable or malformed file: an input error naming it (docs/errors.md).
[[noreturn]] void fail(const std::string& name, const std::string& what) {
  throw Error(ErrorKind::Input, "cannot load humanoid mesh " + name + ": " + what);
}

// Depth first, children in node order: the MD5 joint order for files whose subtrees are
// contiguous (the generator's).
void collectJoints(const aiNode* node, int parent, const glm::mat4& parent_global,
                   std::vector<SkeletonJoint>* joints) {
  SkeletonJoint j;
  j.name = node->mName.C_Str();
  j.parent = parent;
  j.bind_global = parent_global * toGlm(node->mTransformation);
  j.bind_position = glm::vec3(j.bind_global[3]);
  j.inverse_bind = glm::inverse(j.bind_global);
  const int self = static_cast<int>(joints->size());
  joints->push_back(j);
  const glm::mat4 global = j.bind_global;
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    collectJoints(node->mChildren[c], self, global, joints);
}

float maxAbsDifference(const glm::mat4& a, const glm::mat4& b) {
  float d = 0;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) d = std::max(d, std::abs(a[c][r] - b[c][r]));
  return d;
}

// Area-weighted smooth normals over the whole skin, vertices at one position sharing theirs: the
// mesh blocks repeat the vertices on their borders, and assimp smooths each block alone, which
// would leave a lighting seam where two segments meet.
void smoothNormalsAcrossBlocks(SkinnedMesh* mesh) {
  std::map<std::array<float, 3>, glm::vec3> by_position;
  auto key = [](const glm::vec3& p) { return std::array<float, 3>{p.x, p.y, p.z}; };
  for (std::size_t t = 0; t + 2 < mesh->indices.size(); t += 3) {
    const glm::vec3& a = mesh->vertices[mesh->indices[t]].position;
    const glm::vec3& b = mesh->vertices[mesh->indices[t + 1]].position;
    const glm::vec3& c = mesh->vertices[mesh->indices[t + 2]].position;
    const glm::vec3 area_normal = glm::cross(b - a, c - a);  // counter-clockwise: outward
    for (const glm::vec3* p : {&a, &b, &c}) by_position[key(*p)] += area_normal;
  }
  for (SkinnedVertex& v : mesh->vertices) {
    const auto it = by_position.find(key(v.position));
    if (it != by_position.end() && glm::length(it->second) > 0)
      v.normal = glm::normalize(it->second);
  }
}

SkinnedMesh convert(const aiScene* scene, const std::string& name) {
  const aiNode* hierarchy = scene->mRootNode->FindNode("<MD5_Hierarchy>");
  if (!hierarchy || hierarchy->mNumChildren == 0) fail(name, "no MD5 joint hierarchy");
  if (scene->mNumMeshes == 0) fail(name, "no mesh blocks");
  SkinnedMesh mesh;
  for (unsigned c = 0; c < hierarchy->mNumChildren; ++c)
    collectJoints(hierarchy->mChildren[c], -1, glm::mat4(1.0f), &mesh.joints);
  if (mesh.joints.size() > static_cast<std::size_t>(kMaxSkinJoints))
    fail(name, std::to_string(mesh.joints.size()) + " joints, more than the " +
                   std::to_string(kMaxSkinJoints) + " the renderer supports");

  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* am = scene->mMeshes[m];
    std::string part = am->mName.C_Str();
    if (part.size() > 4 && part.ends_with(".msh")) part.resize(part.size() - 4);
    mesh.parts.push_back(part);
    if (am->mNumBones == 0) fail(name, "mesh " + part + " has no bones");
    if (!am->HasNormals()) fail(name, "mesh " + part + " has no normals");

    // every (joint, weight) of each vertex, from the bones
    std::vector<std::vector<std::pair<int, float>>> influences(am->mNumVertices);
    for (unsigned b = 0; b < am->mNumBones; ++b) {
      const aiBone* bone = am->mBones[b];
      const int joint = mesh.jointIndex(bone->mName.C_Str());
      if (joint < 0) fail(name, std::string("bone ") + bone->mName.C_Str() + " is not a joint");
      const SkeletonJoint& sj = mesh.joints[static_cast<std::size_t>(joint)];
      if (maxAbsDifference(toGlm(bone->mOffsetMatrix), sj.inverse_bind) > 1e-3f)
        fail(name, std::string("bone ") + bone->mName.C_Str() +
                       ": offset matrix is not the inverse of the joint's bind transform");
      for (unsigned w = 0; w < bone->mNumWeights; ++w) {
        const aiVertexWeight& vw = bone->mWeights[w];
        if (vw.mVertexId >= am->mNumVertices) fail(name, "bone weight vertex out of range");
        if (vw.mWeight > 0) influences[vw.mVertexId].push_back({joint, vw.mWeight});
      }
    }

    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    for (unsigned v = 0; v < am->mNumVertices; ++v) {
      auto& list = influences[v];
      if (list.empty()) fail(name, "mesh " + part + ": a vertex has no weights");
      std::sort(list.begin(), list.end(),
                [](const auto& a, const auto& b) { return a.second > b.second; });
      if (list.size() > kMaxInfluences) list.resize(kMaxInfluences);
      float sum = 0;
      for (const auto& [j, w] : list) sum += w;
      SkinnedVertex sv;
      sv.position = glm::vec3(am->mVertices[v].x, am->mVertices[v].y, am->mVertices[v].z);
      sv.normal =
          glm::normalize(glm::vec3(am->mNormals[v].x, am->mNormals[v].y, am->mNormals[v].z));
      for (std::size_t k = 0; k < list.size(); ++k) {
        sv.joints[static_cast<int>(k)] = list[k].first;
        sv.weights[static_cast<int>(k)] = list[k].second / sum;
      }
      sv.part = m;
      mesh.vertices.push_back(sv);
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;  // Triangulate leaves only triangles (or points)
      for (unsigned k = 0; k < 3; ++k) mesh.indices.push_back(base + face.mIndices[k]);
    }
  }
  if (mesh.indices.empty()) fail(name, "no triangles");
  smoothNormalsAcrossBlocks(&mesh);
  return mesh;
}

SkinnedMesh import(Assimp::Importer* importer, const aiScene* scene, const std::string& name) {
  if (!scene) fail(name, importer->GetErrorString());
  if (!scene->mRootNode) fail(name, "empty scene");
  return convert(scene, name);
}

void configure(Assimp::Importer* importer) {
  // the mesh alone: never pick up a neighbouring .md5anim
  importer->SetPropertyBool(AI_CONFIG_IMPORT_MD5_NO_ANIM_AUTOLOAD, true);
}

}  // namespace

SkinnedMesh loadSkinnedMesh(const std::string& path) {
  Assimp::Importer importer;
  configure(&importer);
  const aiScene* scene = importer.ReadFile(path, kImportFlags);
  return import(&importer, scene, path);
}

SkinnedMesh loadSkinnedMeshFromMemory(const std::string& md5_text,
                                      const std::string& name_for_errors) {
  if (md5_text.empty()) fail(name_for_errors, "empty text");
  Assimp::Importer importer;
  configure(&importer);
  const aiScene* scene =
      importer.ReadFileFromMemory(md5_text.data(), md5_text.size(), kImportFlags, "md5mesh");
  return import(&importer, scene, name_for_errors);
}

}  // namespace romscope::render
