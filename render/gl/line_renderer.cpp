#include "render/gl/line_renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <glm/gtc/type_ptr.hpp>

#include "render/gl/gl_error.h"

namespace romscope::render {

void LineBatch::clear() {
  lines.clear();
  triangles.clear();
}

void LineBatch::line(const glm::vec3& a, const glm::vec3& b, const glm::vec4& colour) {
  lines.push_back({a, colour});
  lines.push_back({b, colour});
}

void LineBatch::triangle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
                         const glm::vec4& colour) {
  triangles.push_back({a, colour});
  triangles.push_back({b, colour});
  triangles.push_back({c, colour});
}

void addFloorGrid(LineBatch& batch, float half_extent, float spacing, const glm::vec4& colour) {
  if (!(spacing > 0.0f) || !(half_extent > 0.0f)) return;
  const int steps = static_cast<int>(std::floor(half_extent / spacing + 1e-4f));
  const float extent = static_cast<float>(steps) * spacing;
  for (int i = -steps; i <= steps; ++i) {
    const float t = static_cast<float>(i) * spacing;
    batch.line({t, -extent, 0.0f}, {t, extent, 0.0f}, colour);
    batch.line({-extent, t, 0.0f}, {extent, t, 0.0f}, colour);
  }
}

namespace {

// Two unit vectors perpendicular to d (and to each other).
void perpendiculars(const glm::vec3& d, glm::vec3* u, glm::vec3* v) {
  const glm::vec3 helper = std::abs(d.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  *u = glm::normalize(glm::cross(d, helper));
  *v = glm::cross(d, *u);
}

}  // namespace

void addAxes(LineBatch& batch, const glm::mat4& frame, float length, float tube_radius) {
  const glm::vec3 origin(frame[3]);
  static const glm::vec4 kColours[3] = {
      {1.0f, 0.25f, 0.25f, 1.0f}, {0.3f, 1.0f, 0.35f, 1.0f}, {0.35f, 0.6f, 1.0f, 1.0f}};
  for (int k = 0; k < 3; ++k) {
    const glm::vec3 direction(frame[k]);
    const float norm = glm::length(direction);
    if (norm <= 0.0f) continue;
    const glm::vec3 d = direction / norm;
    const glm::vec3 tip = origin + d * length;
    batch.line(origin, tip, kColours[k]);
    if (!(tube_radius > 0.0f)) continue;
    const glm::vec3 head = origin + d * (length * 0.8f);
    const std::array<glm::vec3, 2> shaft = {origin, head};
    addTube(batch, shaft, false, tube_radius, kColours[k]);
    glm::vec3 u, v;  // the cone head: three times the shaft's radius
    perpendiculars(d, &u, &v);
    constexpr int kSides = 8;
    for (int i = 0; i < kSides; ++i) {
      const float t0 = 6.2831853f * static_cast<float>(i) / kSides;
      const float t1 = 6.2831853f * static_cast<float>(i + 1) / kSides;
      const glm::vec3 r0 = 3.0f * tube_radius * (std::cos(t0) * u + std::sin(t0) * v);
      const glm::vec3 r1 = 3.0f * tube_radius * (std::cos(t1) * u + std::sin(t1) * v);
      batch.triangle(head + r0, head + r1, tip, kColours[k]);
      batch.triangle(head + r0, head + r1, head, kColours[k]);
    }
  }
}

void addLandmarkMarker(LineBatch& batch, const glm::vec3& centre, float radius,
                       const glm::vec4& colour) {
  constexpr int kSegments = 24;
  const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int k = 0; k < 3; ++k) {
    const glm::vec3 u = axes[(k + 1) % 3], v = axes[(k + 2) % 3];
    for (int i = 0; i < kSegments; ++i) {
      const float a0 = 6.2831853f * static_cast<float>(i) / kSegments;
      const float a1 = 6.2831853f * static_cast<float>(i + 1) / kSegments;
      batch.line(centre + radius * (std::cos(a0) * u + std::sin(a0) * v),
                 centre + radius * (std::cos(a1) * u + std::sin(a1) * v), colour);
    }
    batch.line(centre - 1.6f * radius * axes[k], centre + 1.6f * radius * axes[k], colour);
  }
}

std::vector<glm::vec3> arcRim(const RomArc& arc, int segments) {
  const float axis_length = glm::length(arc.axis);
  if (segments < 1 || !(axis_length > 0.0f) || !(arc.radius > 0.0f)) return {};
  const glm::vec3 axis = arc.axis / axis_length;
  glm::vec3 start = arc.start_direction - glm::dot(arc.start_direction, axis) * axis;
  if (!(glm::length(start) > 1e-6f)) return {};
  start = glm::normalize(start);
  const glm::vec3 side = glm::cross(axis, start);  // start rotated +90° about axis
  std::vector<glm::vec3> rim;
  rim.reserve(static_cast<std::size_t>(segments) + 1);
  for (int i = 0; i <= segments; ++i) {
    const float t = static_cast<float>(i) / static_cast<float>(segments);
    const float angle = glm::radians(arc.min_deg + (arc.max_deg - arc.min_deg) * t);
    rim.push_back(arc.centre + arc.radius * (std::cos(angle) * start + std::sin(angle) * side));
  }
  return rim;
}

void addRomArc(LineBatch& batch, const RomArc& arc, int segments) {
  const std::vector<glm::vec3> rim = arcRim(arc, segments);
  if (rim.size() < 2) return;
  for (std::size_t i = 0; i + 1 < rim.size(); ++i) {
    batch.triangle(arc.centre, rim[i], rim[i + 1], arc.fill_colour);
    batch.line(rim[i], rim[i + 1], arc.outline_colour);
  }
  batch.line(arc.centre, rim.front(), arc.outline_colour);
  batch.line(arc.centre, rim.back(), arc.outline_colour);
}

void addTube(LineBatch& batch, std::span<const glm::vec3> path, bool closed, float radius,
             const glm::vec4& colour, int sides) {
  const std::size_t n = path.size();
  if (n < 2 || sides < 3 || !(radius > 0.0f)) return;
  const std::size_t pieces = closed ? n : n - 1;
  for (std::size_t i = 0; i < pieces; ++i) {
    const glm::vec3 a = path[i], b = path[(i + 1) % n];
    const glm::vec3 along = b - a;
    if (!(glm::length(along) > 1e-7f)) continue;
    glm::vec3 u, v;
    perpendiculars(glm::normalize(along), &u, &v);
    for (int k = 0; k < sides; ++k) {
      const float t0 = 6.2831853f * static_cast<float>(k) / static_cast<float>(sides);
      const float t1 = 6.2831853f * static_cast<float>(k + 1) / static_cast<float>(sides);
      const glm::vec3 o0 = radius * (std::cos(t0) * u + std::sin(t0) * v);
      const glm::vec3 o1 = radius * (std::cos(t1) * u + std::sin(t1) * v);
      batch.triangle(a + o0, b + o0, b + o1, colour);
      batch.triangle(a + o0, b + o1, a + o1, colour);
    }
  }
}

void addRing(LineBatch& batch, const glm::vec3& centre, const glm::vec3& normal, float radius,
             float tube_radius, const glm::vec4& colour, int segments) {
  if (!(glm::length(normal) > 1e-7f) || segments < 3) return;
  glm::vec3 u, v;
  perpendiculars(glm::normalize(normal), &u, &v);
  std::vector<glm::vec3> rim;
  rim.reserve(static_cast<std::size_t>(segments));
  for (int i = 0; i < segments; ++i) {
    const float t = 6.2831853f * static_cast<float>(i) / static_cast<float>(segments);
    rim.push_back(centre + radius * (std::cos(t) * u + std::sin(t) * v));
  }
  addTube(batch, rim, true, tube_radius, colour);
}

void addRangeOutline(LineBatch& batch, const RomArc& arc, float tube_radius,
                     const glm::vec4& colour, int segments) {
  const std::vector<glm::vec3> rim = arcRim(arc, segments);
  if (rim.size() < 2) return;
  addTube(batch, rim, false, tube_radius, colour);
  for (const glm::vec3& end : {rim.front(), rim.back()}) {  // ticks from 85 % to 115 % radius
    const glm::vec3 out = end - arc.centre;
    const std::array<glm::vec3, 2> tick = {arc.centre + 0.85f * out, arc.centre + 1.15f * out};
    addTube(batch, tick, false, tube_radius, colour);
  }
}

void addBones(LineBatch& batch, std::span<const glm::vec3> joint_positions,
              std::span<const int> parents, const glm::vec4& colour) {
  const std::size_t count = std::min(joint_positions.size(), parents.size());
  for (std::size_t i = 0; i < count; ++i) {
    const int parent = parents[i];
    if (parent < 0 || static_cast<std::size_t>(parent) >= joint_positions.size()) continue;
    batch.line(joint_positions[static_cast<std::size_t>(parent)], joint_positions[i], colour);
  }
}

LineRenderer::LineRenderer()
    : program_(programFromAssets(
          {{GL_VERTEX_SHADER, "lines.vert"}, {GL_FRAGMENT_SHADER, "lines.frag"}})) {
  glBindVertexArray(vertex_array_.id());
  glBindBuffer(GL_ARRAY_BUFFER, vertices_.id());
  constexpr auto kStride = static_cast<GLsizei>(sizeof(ColouredVertex));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, kStride,
                        reinterpret_cast<const void*>(offsetof(ColouredVertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, kStride,
                        reinterpret_cast<const void*>(offsetof(ColouredVertex, colour)));
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  checkGl("LineRenderer");
}

void LineRenderer::draw(const LineBatch& batch, const glm::mat4& model_view_projection) {
  if (batch.empty()) return;
  const std::size_t line_count = batch.lines.size();
  const std::size_t triangle_count = batch.triangles.size();
  constexpr std::size_t kSize = sizeof(ColouredVertex);
  glBindBuffer(GL_ARRAY_BUFFER, vertices_.id());
  // Re-specifying the store each frame lets the driver orphan the old one instead of stalling.
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>((line_count + triangle_count) * kSize),
               nullptr, GL_STREAM_DRAW);
  if (triangle_count > 0) {
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(triangle_count * kSize),
                    batch.triangles.data());
  }
  if (line_count > 0) {
    glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(triangle_count * kSize),
                    static_cast<GLsizeiptr>(line_count * kSize), batch.lines.data());
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  program_.use();
  glUniformMatrix4fv(program_.uniform("u_model_view_projection"), 1, GL_FALSE,
                     glm::value_ptr(model_view_projection));
  glBindVertexArray(vertex_array_.id());
  if (triangle_count > 0) {
    const GLboolean culling = glIsEnabled(GL_CULL_FACE);
    glDisable(GL_CULL_FACE);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(triangle_count));
    if (culling == GL_TRUE) glEnable(GL_CULL_FACE);
  }
  if (line_count > 0) {
    glDrawArrays(GL_LINES, static_cast<GLint>(triangle_count), static_cast<GLsizei>(line_count));
  }
  glBindVertexArray(0);
  glUseProgram(0);
}

}  // namespace romscope::render
