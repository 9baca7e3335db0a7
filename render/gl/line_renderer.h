#pragma once
// Batched coloured lines and triangles in 3D for the scene's helpers: floor grid, ISB axes gizmo,
// ROM arc, bones. A LineBatch is plain data (built without GL, testable); LineRenderer uploads a
// batch into one dynamic VBO and issues one draw per primitive type.
#include <glm/glm.hpp>
#include <span>
#include <vector>

#include "render/gl/gl_objects.h"

namespace romscope::render {

struct ColouredVertex {
  glm::vec3 position{0.0f};
  glm::vec4 colour{1.0f};
};

struct LineBatch {
  std::vector<ColouredVertex> lines;      // pairs
  std::vector<ColouredVertex> triangles;  // triples, either winding (drawn without culling)
  void clear();
  bool empty() const { return lines.empty() && triangles.empty(); }
  void line(const glm::vec3& a, const glm::vec3& b, const glm::vec4& colour);
  void triangle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
                const glm::vec4& colour);
};

// Square grid in the plane z = 0 (the MD5 floor), centred on the origin.
void addFloorGrid(LineBatch& batch, float half_extent, float spacing, const glm::vec4& colour);
// Three lines from frame's origin along its columns 0, 1, 2 in red, green, blue; with
// tube_radius > 0, solid arrows (tubes with a cone head) that stay visible from across a room
// (core GL draws lines one pixel wide).
void addAxes(LineBatch& batch, const glm::mat4& frame, float length, float tube_radius = 0.0f);

// A tube of `sides` faces along path (closed: back to the first point), flat-coloured.
void addTube(LineBatch& batch, std::span<const glm::vec3> path, bool closed, float radius,
             const glm::vec4& colour, int sides = 6);
// A circle of radius around centre, perpendicular to normal, drawn as a tube.
void addRing(LineBatch& batch, const glm::vec3& centre, const glm::vec3& normal, float radius,
             float tube_radius, const glm::vec4& colour, int segments = 64);

// A point to look at (the landmark to digitise): three rings and a cross around centre.
void addLandmarkMarker(LineBatch& batch, const glm::vec3& centre, float radius,
                       const glm::vec4& colour);

// The sector a joint swept: from start_direction rotated by min_deg to max_deg about axis
// (right-handed), radius long, around centre. Filled translucent, outlined opaque.
struct RomArc {
  glm::vec3 centre{0.0f};
  glm::vec3 axis{1.0f, 0.0f, 0.0f};
  glm::vec3 start_direction{0.0f, 0.0f, -1.0f};  // made orthogonal to axis
  float min_deg = 0.0f;
  float max_deg = 90.0f;
  float radius = 0.2f;
  glm::vec4 fill_colour{1.0f, 0.6f, 0.1f, 0.3f};
  glm::vec4 outline_colour{1.0f, 0.6f, 0.1f, 1.0f};
};
// Points of the arc's rim from min to max (segments + 1 points); empty when degenerate.
std::vector<glm::vec3> arcRim(const RomArc& arc, int segments);
void addRomArc(LineBatch& batch, const RomArc& arc, int segments = 48);
// The rim of an arc only (no fill), as a tube with tick marks at both ends: the normal range
// drawn beside the ROM reached.
void addRangeOutline(LineBatch& batch, const RomArc& arc, float tube_radius,
                     const glm::vec4& colour, int segments = 48);

// A line from each joint to its parent (parents[i] < 0: root, no line).
void addBones(LineBatch& batch, std::span<const glm::vec3> joint_positions,
              std::span<const int> parents, const glm::vec4& colour);

class LineRenderer {
 public:
  LineRenderer();
  // Draws the batch into the bound framebuffer with the current depth/blend state, with culling
  // off for its triangles (restored afterwards). Triangles first, lines over them.
  void draw(const LineBatch& batch, const glm::mat4& model_view_projection);

 private:
  ShaderProgram program_;
  VertexArray vertex_array_;
  Buffer vertices_;
};

}  // namespace romscope::render
