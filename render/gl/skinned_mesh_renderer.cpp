#include "render/gl/skinned_mesh_renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <glm/gtc/type_ptr.hpp>
#include <string>

#include "core/error/error.h"
#include "render/gl/gl_error.h"
#include "render/humanoid/cpu_skinning.h"

namespace romscope::render {
namespace {

// Transform feedback writes skinned_position then skinned_normal, interleaved.
constexpr GLsizeiptr kFeedbackStride = 6 * sizeof(float);
// The palette block: a real and a dual quaternion (vec4) per joint slot.
constexpr GLsizeiptr kPaletteBytes = 2 * kMaxSkinJoints * sizeof(glm::vec4);

const void* offsetPointer(std::size_t offset) {
  return reinterpret_cast<const void*>(offset);
}

void validate(const SkinnedMesh& mesh) {
  if (mesh.joints.size() > static_cast<std::size_t>(kMaxSkinJoints)) {
    throw Error(ErrorKind::Internal, "SkinnedMeshRenderer: " + std::to_string(mesh.joints.size()) +
                                         " joints, the shader holds " +
                                         std::to_string(kMaxSkinJoints));
  }
  if (mesh.vertices.empty() || mesh.indices.empty() || mesh.indices.size() % 3 != 0) {
    throw Error(ErrorKind::Internal, "SkinnedMeshRenderer: mesh has no triangles");
  }
  const int joint_count = static_cast<int>(mesh.joints.size());
  for (const SkinnedVertex& vertex : mesh.vertices) {
    for (int k = 0; k < kMaxInfluences; ++k) {
      if (vertex.joints[k] < 0 || vertex.joints[k] >= std::max(joint_count, 1)) {
        throw Error(ErrorKind::Internal, "SkinnedMeshRenderer: vertex joint index " +
                                             std::to_string(vertex.joints[k]) + " out of range");
      }
    }
  }
  for (std::uint32_t index : mesh.indices) {
    if (index >= mesh.vertices.size()) {
      throw Error(ErrorKind::Internal, "SkinnedMeshRenderer: triangle index out of range");
    }
  }
}

glm::vec3 rgb(unsigned hex) {
  return glm::vec3(static_cast<float>((hex >> 16) & 0xffu), static_cast<float>((hex >> 8) & 0xffu),
                   static_cast<float>(hex & 0xffu)) /
         255.0f;
}

}  // namespace

PartColours defaultPartColours() {
  // One skin tone for the whole body: it is one continuous skin, and the examined segment stands
  // out by the highlight colour alone.
  PartColours colours{};
  colours.fill(rgb(0xd9b49a));
  return colours;
}

PartColours partIdColours() {
  // Hues spaced by the golden angle: every pair of parts differs strongly in at least one channel.
  PartColours colours{};
  for (int i = 0; i < kMaxPartColours; ++i) {
    const float hue = std::fmod(static_cast<float>(i) * 137.508f, 360.0f) / 60.0f;
    const float value = (i % 2 == 0) ? 1.0f : 0.6f;
    const float x = value * (1.0f - std::fabs(std::fmod(hue, 2.0f) - 1.0f));
    glm::vec3 c;
    switch (static_cast<int>(hue)) {
      case 0:
        c = {value, x, 0};
        break;
      case 1:
        c = {x, value, 0};
        break;
      case 2:
        c = {0, value, x};
        break;
      case 3:
        c = {0, x, value};
        break;
      case 4:
        c = {x, 0, value};
        break;
      default:
        c = {value, 0, x};
        break;
    }
    colours[i] = c;
  }
  return colours;
}

SkinnedMeshRenderer::SkinnedMeshRenderer(const SkinnedMesh& mesh)
    : draw_program_(programFromAssets(
          {{GL_VERTEX_SHADER, "skinned.vert"}, {GL_FRAGMENT_SHADER, "skinned.frag"}})),
      capture_program_(programFromAssets({{GL_VERTEX_SHADER, "skinned.vert"}},
                                         {"skinned_position", "skinned_normal"})) {
  validate(mesh);
  vertex_count_ = mesh.vertices.size();
  index_count_ = mesh.indices.size();
  joint_count_ = mesh.joints.size();
  draw_program_.bindUniformBlock("SkinPalette", kSkinPaletteBinding);
  capture_program_.bindUniformBlock("SkinPalette", kSkinPaletteBinding);

  glBindVertexArray(vertex_array_.id());
  glBindBuffer(GL_ARRAY_BUFFER, vertices_.id());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertex_count_ * sizeof(SkinnedVertex)),
               mesh.vertices.data(), GL_STATIC_DRAW);
  constexpr auto kStride = static_cast<GLsizei>(sizeof(SkinnedVertex));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, kStride,
                        offsetPointer(offsetof(SkinnedVertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, kStride,
                        offsetPointer(offsetof(SkinnedVertex, normal)));
  // Integer attributes need the I variant, or GL converts them to float (docs/humanoid.md §3.1).
  glEnableVertexAttribArray(2);
  glVertexAttribIPointer(2, 4, GL_INT, kStride, offsetPointer(offsetof(SkinnedVertex, joints)));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, kStride,
                        offsetPointer(offsetof(SkinnedVertex, weights)));
  glEnableVertexAttribArray(4);
  glVertexAttribIPointer(4, 1, GL_UNSIGNED_INT, kStride,
                         offsetPointer(offsetof(SkinnedVertex, part)));
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.id());  // recorded in the vertex array
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(index_count_ * sizeof(std::uint32_t)), mesh.indices.data(),
               GL_STATIC_DRAW);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);

  glBindBuffer(GL_UNIFORM_BUFFER, palette_.id());
  glBufferData(GL_UNIFORM_BUFFER, kPaletteBytes, nullptr, GL_DYNAMIC_DRAW);
  glBindBuffer(GL_UNIFORM_BUFFER, 0);
  const std::vector<glm::mat4> identity(kMaxSkinJoints, glm::mat4(1.0f));
  uploadPalette(std::span<const glm::mat4>(identity).first(std::max<std::size_t>(joint_count_, 1)));

  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, feedback_.id());
  glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER,
               static_cast<GLsizeiptr>(vertex_count_) * kFeedbackStride, nullptr, GL_STREAM_READ);
  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, 0);
  checkGl("SkinnedMeshRenderer upload");
}

void SkinnedMeshRenderer::uploadPalette(std::span<const glm::mat4> palette) {
  if (palette.size() < joint_count_ || palette.size() > static_cast<std::size_t>(kMaxSkinJoints)) {
    throw Error(ErrorKind::Internal, "SkinnedMeshRenderer: palette has " +
                                         std::to_string(palette.size()) + " matrices for " +
                                         std::to_string(joint_count_) + " joints");
  }
  // std140 block: u_bone_real[64] then u_bone_dual[64], one vec4 each
  std::vector<glm::vec4> block(2 * kMaxSkinJoints, glm::vec4(0, 0, 0, 1));
  for (int j = kMaxSkinJoints; j < 2 * kMaxSkinJoints; ++j) block[j] = glm::vec4(0.0f);
  for (std::size_t j = 0; j < palette.size(); ++j) {
    const DualQuaternion q = toDualQuaternion(palette[j]);
    block[j] = glm::vec4(glm::dvec4(q.real[0], q.real[1], q.real[2], q.real[3]));
    block[kMaxSkinJoints + j] = glm::vec4(glm::dvec4(q.dual[0], q.dual[1], q.dual[2], q.dual[3]));
  }
  glBindBuffer(GL_UNIFORM_BUFFER, palette_.id());
  glBufferSubData(GL_UNIFORM_BUFFER, 0, kPaletteBytes, block.data());
  glBindBuffer(GL_UNIFORM_BUFFER, 0);
  glBindBufferBase(GL_UNIFORM_BUFFER, kSkinPaletteBinding, palette_.id());
}

void SkinnedMeshRenderer::draw(const glm::mat4& view, const glm::mat4& projection,
                               const glm::mat4& model, std::span<const glm::mat4> palette,
                               const SkinStyle& style, bool subset) {
  if (subset && subset_count_ == 0) return;
  uploadPalette(palette);
  draw_program_.use();
  glUniformMatrix4fv(draw_program_.uniform("u_model"), 1, GL_FALSE, glm::value_ptr(model));
  glUniformMatrix4fv(draw_program_.uniform("u_view"), 1, GL_FALSE, glm::value_ptr(view));
  glUniformMatrix4fv(draw_program_.uniform("u_projection"), 1, GL_FALSE,
                     glm::value_ptr(projection));
  glUniform3fv(draw_program_.uniform("u_part_colour"), kMaxPartColours,
               glm::value_ptr(style.part_colours[0]));
  glUniform1i(draw_program_.uniform("u_highlight_part"), style.highlighted_part);
  glUniform3fv(draw_program_.uniform("u_highlight_colour"), 1,
               glm::value_ptr(style.highlight_colour));
  glUniform1f(draw_program_.uniform("u_alpha"), style.alpha);
  glUniform1i(draw_program_.uniform("u_unlit"), style.unlit ? 1 : 0);
  const glm::vec3 light = glm::normalize(style.light_direction_view);
  glUniform3fv(draw_program_.uniform("u_light_direction_view"), 1, glm::value_ptr(light));
  glBindVertexArray(vertex_array_.id());
  if (subset) {  // the element buffer is vertex-array state: swapped for this draw only
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, subset_indices_.id());
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(subset_count_), GL_UNSIGNED_INT, nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.id());
  } else {
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(index_count_), GL_UNSIGNED_INT, nullptr);
  }
  glBindVertexArray(0);
  glUseProgram(0);
}

void SkinnedMeshRenderer::setSubset(std::span<const std::uint32_t> indices) {
  subset_count_ = indices.size() - indices.size() % 3;
  glBindVertexArray(0);  // not to change the vertex array's element buffer
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, subset_indices_.id());
  glBufferData(
      GL_ELEMENT_ARRAY_BUFFER,
      static_cast<GLsizeiptr>(std::max<std::size_t>(subset_count_, 1) * sizeof(std::uint32_t)),
      indices.empty() ? nullptr : indices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
}

void SkinnedMeshRenderer::runCapturePass() {
  capture_program_.use();
  glEnable(GL_RASTERIZER_DISCARD);
  glBindVertexArray(vertex_array_.id());
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, feedback_.id());
  glBeginTransformFeedback(GL_POINTS);
  glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(vertex_count_));
  glEndTransformFeedback();
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
  glBindVertexArray(0);
  glDisable(GL_RASTERIZER_DISCARD);
  glUseProgram(0);
}

SkinnedCapture SkinnedMeshRenderer::captureSkinned(std::span<const glm::mat4> palette) {
  uploadPalette(palette);
  runCapturePass();
  std::vector<float> raw(vertex_count_ * 6);
  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, feedback_.id());
  glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0,
                     static_cast<GLsizeiptr>(vertex_count_) * kFeedbackStride, raw.data());
  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, 0);
  checkGl("SkinnedMeshRenderer::captureSkinned");
  SkinnedCapture capture;
  capture.positions.reserve(vertex_count_);
  capture.normals.reserve(vertex_count_);
  for (std::size_t i = 0; i < vertex_count_; ++i) {
    const float* v = raw.data() + 6 * i;
    capture.positions.emplace_back(v[0], v[1], v[2]);
    capture.normals.emplace_back(v[3], v[4], v[5]);
  }
  return capture;
}

std::vector<glm::vec3> SkinnedMeshRenderer::captureSkinnedPositions(
    std::span<const glm::mat4> palette) {
  return captureSkinned(palette).positions;
}

double SkinnedMeshRenderer::timeGpuSkinningMs(std::span<const glm::mat4> palette, int repeats) {
  if (repeats < 1) repeats = 1;
  uploadPalette(palette);
  runCapturePass();  // warm-up: first use may compile or allocate in the driver
  glFinish();
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < repeats; ++i) {
    uploadPalette(palette);
    runCapturePass();
  }
  glFinish();
  const auto stop = std::chrono::steady_clock::now();
  checkGl("SkinnedMeshRenderer::timeGpuSkinningMs");
  return std::chrono::duration<double, std::milli>(stop - start).count() / repeats;
}

}  // namespace romscope::render
