// The generated md5mesh: committed bytes, and the docs/humanoid.md §5.7 writer checklist checked by
// a small parser that shares no code with the generator.
#include "render/humanoid/md5_generator.h"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>

namespace {

using romscope::render::buildHumanoid;
using romscope::render::generateHumanoidMd5;

struct ParsedJoint {
  std::string name;
  int parent = -1;
  double pos[3] = {0, 0, 0};
  double quat[3] = {0, 0, 0};
};
struct ParsedWeight {
  int joint = 0;
  double bias = 0;
  double offset[3] = {0, 0, 0};
};
struct ParsedMesh {
  std::string shader;
  int numverts = -1, numtris = -1, numweights = -1;
  std::vector<std::pair<int, int>> verts;  // start, count
  std::vector<std::array<int, 3>> tris;
  std::vector<ParsedWeight> weights;
};
struct ParsedFile {
  int version = 0, num_joints = -1, num_meshes = -1;
  std::vector<ParsedJoint> joints;
  std::vector<ParsedMesh> meshes;
  std::vector<std::string> errors;
};

// Line based, like assimp's reader: "( a b c )" groups are split on spaces.
ParsedFile parseMd5(const std::string& text) {
  ParsedFile f;
  std::istringstream in(text);
  std::string line;
  enum { kTop, kJoints, kMesh } state = kTop;
  int index_expected = 0;
  auto error = [&](const std::string& e) { f.errors.push_back(e + ": " + line); };
  while (std::getline(in, line)) {
    const auto comment = line.find("//");
    const std::string body = comment == std::string::npos ? line : line.substr(0, comment);
    std::istringstream ls(body);
    std::string word;
    if (!(ls >> word)) continue;
    std::string p;  // bracket tokens
    if (state == kTop) {
      if (word == "MD5Version")
        ls >> f.version;
      else if (word == "commandline") {
      } else if (word == "numJoints")
        ls >> f.num_joints;
      else if (word == "numMeshes")
        ls >> f.num_meshes;
      else if (word == "joints") {
        ls >> p;
        if (p != "{") error("'{' not on the joints line");
        state = kJoints;
      } else if (word == "mesh") {
        ls >> p;
        if (p != "{") error("'{' not on the mesh line");
        f.meshes.emplace_back();
        state = kMesh;
      } else {
        error("unexpected");
      }
    } else if (word == "}") {
      std::string rest;
      if (ls >> rest || body.find_first_not_of(" \t") != body.find('}')) error("'}' not alone");
      state = kTop;
    } else if (state == kJoints) {
      ParsedJoint j;
      if (word.size() < 2 || word.front() != '"' || word.back() != '"') error("joint name");
      j.name = word.substr(1, word.size() - 2);
      ls >> j.parent >> p >> j.pos[0] >> j.pos[1] >> j.pos[2] >> p >> p >> j.quat[0] >> j.quat[1] >>
          j.quat[2] >> p;
      if (!ls || p != ")") error("joint line");
      f.joints.push_back(j);
    } else {
      ParsedMesh& m = f.meshes.back();
      if (word == "shader") {
        ls >> m.shader;
        if (m.shader.size() >= 2) m.shader = m.shader.substr(1, m.shader.size() - 2);
      } else if (word == "numverts") {
        ls >> m.numverts;
        index_expected = 0;
      } else if (word == "numtris") {
        ls >> m.numtris;
        index_expected = 0;
      } else if (word == "numweights") {
        ls >> m.numweights;
        index_expected = 0;
      } else if (word == "vert") {
        int i, start, count;
        double s, t;
        ls >> i >> p >> s >> t >> p >> start >> count;
        if (!ls || i != index_expected++) error("vert line");
        m.verts.push_back({start, count});
      } else if (word == "tri") {
        int i;
        std::array<int, 3> t;
        ls >> i >> t[0] >> t[1] >> t[2];
        if (!ls || i != index_expected++) error("tri line");
        m.tris.push_back(t);
      } else if (word == "weight") {
        int i;
        ParsedWeight w;
        ls >> i >> w.joint >> w.bias >> p >> w.offset[0] >> w.offset[1] >> w.offset[2] >> p;
        if (!ls || i != index_expected++ || p != ")") error("weight line");
        m.weights.push_back(w);
      } else {
        error("unexpected in mesh");
      }
    }
  }
  if (state != kTop) f.errors.push_back("unterminated block");
  return f;
}

const std::string& generated() {
  static const std::string text = generateHumanoidMd5();
  return text;
}

}  // namespace

TEST_CASE("the committed humanoid.md5mesh is the generator's output") {
  const std::string path = std::string(ROMSCOPE_ASSETS_DIR) + "/humanoid.md5mesh";
  std::ifstream in(path, std::ios::binary);
  REQUIRE_MESSAGE(in.good(),
                  "missing " << path << ": run romscope_make_humanoid assets/humanoid.md5mesh");
  const std::string committed((std::istreambuf_iterator<char>(in)), {});
  CHECK_MESSAGE(committed == generated(),
                "assets/humanoid.md5mesh is stale: run romscope_make_humanoid "
                "assets/humanoid.md5mesh and commit it");
  CHECK(generateHumanoidMd5() == generated());  // deterministic within one process too
}

TEST_CASE("generated md5mesh follows the writer checklist") {
  const std::string& text = generated();
  REQUIRE(!text.empty());
  CHECK(text.back() == '\n');
  CHECK(text.substr(text.size() - 2) != "\n\n");
  const ParsedFile f = parseMd5(text);
  for (const std::string& e : f.errors) FAIL_CHECK(e);
  CHECK(f.version == 10);
  REQUIRE(f.num_joints == static_cast<int>(f.joints.size()));
  REQUIRE(f.num_meshes == static_cast<int>(f.meshes.size()));
  CHECK(f.joints.size() == 29);
  CHECK(f.meshes.size() == 17);

  std::map<std::string, int> names;
  for (std::size_t j = 0; j < f.joints.size(); ++j) {
    const ParsedJoint& joint = f.joints[j];
    CHECK(names.emplace(joint.name, static_cast<int>(j)).second);
    CHECK(joint.parent < static_cast<int>(j));
    CHECK(joint.parent >= (j == 0 ? -1 : 0));
    CHECK(joint.quat[0] * joint.quat[0] + joint.quat[1] * joint.quat[1] +
              joint.quat[2] * joint.quat[2] <=
          1.0);
  }
  for (const char* n : {"origin", "pelvis", "lumbar", "thorax", "neck", "head", "head_end",
                        "clavicle_L", "shoulder_R", "elbow_R", "forearm_twist_L", "wrist_R",
                        "hand_end_L", "hip_R", "knee_L", "ankle_R", "toes_L", "toe_end_R"})
    CHECK_MESSAGE(names.count(n) == 1, n);
  CHECK(f.joints[static_cast<std::size_t>(names["shoulder_L"])].pos[0] > 0);  // left on +X

  int triangles = 0;
  for (const ParsedMesh& m : f.meshes) {
    CAPTURE(m.shader);
    CHECK(!m.shader.empty());
    CHECK(m.shader.find('.') == std::string::npos);
    REQUIRE(m.numverts == static_cast<int>(m.verts.size()));
    REQUIRE(m.numtris == static_cast<int>(m.tris.size()));
    REQUIRE(m.numweights == static_cast<int>(m.weights.size()));
    CHECK(m.numverts <= 3 * m.numtris);
    triangles += m.numtris;
    std::vector<bool> referenced(m.verts.size(), false);
    for (const auto& t : m.tris)
      for (int v : t) {
        REQUIRE(v >= 0);
        REQUIRE(v < m.numverts);
        referenced[static_cast<std::size_t>(v)] = true;
      }
    for (std::size_t v = 0; v < referenced.size(); ++v)
      if (!referenced[v]) FAIL_CHECK("vertex " << v << " not referenced");
    for (const auto& [start, count] : m.verts) {
      REQUIRE(count >= 1);
      REQUIRE(count <= 4);
      REQUIRE(start >= 0);
      REQUIRE(start + count <= m.numweights);
      double sum = 0;
      for (int k = start; k < start + count; ++k) {
        const ParsedWeight& w = m.weights[static_cast<std::size_t>(k)];
        CHECK(w.bias > 0);
        CHECK(w.joint >= 0);
        CHECK(w.joint < f.num_joints);
        sum += w.bias;
      }
      CHECK(std::abs(sum - 1.0) <= 1e-6);
    }
  }
  CHECK(triangles >= 20000);
  CHECK(triangles <= 150000);
}

TEST_CASE("MD5 vertex formula reproduces the intended bind positions") {
  const auto model = buildHumanoid();
  const ParsedFile f = parseMd5(generated());
  REQUIRE(f.meshes.size() == model.parts.size());
  double worst = 0;
  for (std::size_t m = 0; m < f.meshes.size(); ++m) {
    const ParsedMesh& mesh = f.meshes[m];
    const auto& part = model.parts[m];
    CHECK(mesh.shader == part.name);
    REQUIRE(mesh.verts.size() == part.vertices.size());
    for (std::size_t v = 0; v < mesh.verts.size(); ++v) {
      double p[3] = {0, 0, 0};
      const auto [start, count] = mesh.verts[v];
      for (int k = start; k < start + count; ++k) {
        const ParsedWeight& w = mesh.weights[static_cast<std::size_t>(k)];
        const ParsedJoint& j = f.joints[static_cast<std::size_t>(w.joint)];
        // identity orientations: P = Σ bias·(joint + offset)
        for (int c = 0; c < 3; ++c) p[c] += w.bias * (j.pos[c] + w.offset[c]);
      }
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, std::abs(p[c] - part.vertices[v].position[c]));
    }
  }
  CHECK(worst < 1e-5 * 1.75);
}

TEST_CASE("writeHumanoidMd5 reports an unwritable path") {
  CHECK_THROWS_WITH_AS(romscope::render::writeHumanoidMd5("/nonexistent-dir/x.md5mesh"),
                       doctest::Contains("/nonexistent-dir/x.md5mesh"), std::runtime_error);
}
