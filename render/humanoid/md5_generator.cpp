#include "render/humanoid/md5_generator.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/error/error.h"

namespace romscope::render {
namespace {

// Fixed "%.6f" (no "-0.000000"): the output must be byte-identical across builds.
void appendNumber(std::string* out, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", value);
  const std::string_view text(buf);
  *out += text == "-0.000000" ? std::string_view("0.000000") : text;
}

void appendVector(std::string* out, const glm::dvec3& v) {
  *out += "( ";
  for (int k = 0; k < 3; ++k) {
    appendNumber(out, v[k]);
    *out += ' ';
  }
  *out += ')';
}

void appendPart(std::string* out, const HumanoidModel& model, const HumanoidPart& part) {
  std::string& s = *out;
  s += "mesh {\n\tshader \"" + part.name + "\"\n\n";
  s += "\tnumverts " + std::to_string(part.vertices.size()) + "\n";
  std::size_t weight = 0;
  for (std::size_t i = 0; i < part.vertices.size(); ++i) {
    const HumanoidVertex& v = part.vertices[i];
    s += "\tvert " + std::to_string(i) + " ( ";
    appendNumber(out, v.uv.x);
    s += ' ';
    appendNumber(out, 1.0 - v.uv.y);  // MD5 stores t downwards
    s += " ) " + std::to_string(weight) + " " + std::to_string(v.influences.size()) + "\n";
    weight += v.influences.size();
  }
  s += "\n\tnumtris " + std::to_string(part.triangles.size()) + "\n";
  for (std::size_t i = 0; i < part.triangles.size(); ++i) {
    const auto& t = part.triangles[i];
    s += "\ttri " + std::to_string(i) + " " + std::to_string(t[0]) + " " + std::to_string(t[1]) +
         " " + std::to_string(t[2]) + "\n";
  }
  s += "\n\tnumweights " + std::to_string(weight) + "\n";
  weight = 0;
  for (const HumanoidVertex& v : part.vertices)
    for (const Influence& inf : v.influences) {
      // identity joint orientations: the offset is the bind position relative to the joint
      const glm::dvec3 offset =
          v.position - model.joints[static_cast<std::size_t>(inf.joint)].position;
      s += "\tweight " + std::to_string(weight++) + " " + std::to_string(inf.joint) + " ";
      appendNumber(out, inf.weight);
      s += ' ';
      appendVector(out, offset);
      s += '\n';
    }
  s += "}\n\n";
}

}  // namespace

std::string md5meshText(const HumanoidModel& model) {
  std::string s;
  s.reserve(4 << 20);
  s += "MD5Version 10\n";
  s += "commandline \"romscope_make_humanoid\"\n\n";
  s += "numJoints " + std::to_string(model.joints.size()) + "\n";
  s += "numMeshes " + std::to_string(model.parts.size()) + "\n\n";
  s += "joints {\n";
  for (const HumanoidJoint& j : model.joints) {
    s += "\t\"" + j.name + "\"\t" + std::to_string(j.parent) + " ";
    appendVector(&s, j.position);
    s += " ( 0.000000 0.000000 0.000000 )";  // identity: anatomical axes = model axes
    if (j.parent >= 0) s += "\t\t// " + model.joints[static_cast<std::size_t>(j.parent)].name;
    s += "\n";
  }
  s += "}\n\n";
  for (const HumanoidPart& part : model.parts) appendPart(&s, model, part);
  s.pop_back();  // one trailing newline
  return s;
}

std::string generateHumanoidMd5(const HumanoidSpec& spec) {
  return md5meshText(buildHumanoid(spec));
}

void writeHumanoidMd5(const std::string& path, const HumanoidSpec& spec) {
  const std::string text = generateHumanoidMd5(spec);
  const std::string temp = path + ".tmp";
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(ErrorKind::Input, path, "cannot be written (cannot create " + temp + ")");
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(temp, ignored);
      throw Error(ErrorKind::Input, path, "cannot be written");
    }
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw Error(ErrorKind::Input, path, "cannot be written: " + ec.message());
  }
}

}  // namespace romscope::render
