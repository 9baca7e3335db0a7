#pragma once
// GPU dual-quaternion skinning of a SkinnedMesh: uploaded once (interleaved VBO + EBO), the bone
// palette converted to dual quaternions in a std140 uniform block, drawn with simple lighting and
// per-part colours. The same vertex shader also runs as a transform-feedback program, so tests
// compare what is drawn with the CPU reference and benches time it.
#include <array>
#include <glm/glm.hpp>
#include <span>
#include <vector>

#include "render/gl/gl_objects.h"
#include "render/humanoid/skinned_mesh.h"

namespace romscope::render {

inline constexpr int kMaxPartColours = 32;        // skinned.frag's colour table; higher parts clamp
inline constexpr GLuint kSkinPaletteBinding = 0;  // uniform-block binding point of the palette

using PartColours = std::array<glm::vec3, kMaxPartColours>;
PartColours defaultPartColours();  // one skin tone for every part
PartColours partIdColours();       // saturated, far apart colours: one per part for masks

struct SkinStyle {
  PartColours part_colours = defaultPartColours();
  int highlighted_part = -1;  // SkinnedMesh::parts index, −1 for none
  glm::vec3 highlight_colour{1.0f, 0.55f, 0.1f};
  float alpha = 1.0f;  // global alpha (the caller enables blending when < 1)
  bool unlit = false;  // flat part colours without lighting (colour-ID masks)
  glm::vec3 light_direction_view{0.35f, 0.55f, 0.76f};  // towards the light, view space
};

struct SkinnedCapture {
  std::vector<glm::vec3> positions;  // MD5 model space, one per mesh vertex
  std::vector<glm::vec3> normals;
};

class SkinnedMeshRenderer {
 public:
  // Uploads the mesh; throws std::invalid_argument when it has more than kMaxSkinJoints joints,
  // a joint index out of range, or no triangles.
  explicit SkinnedMeshRenderer(const SkinnedMesh& mesh);

  // palette: global × inverse_bind per joint (MD5 space), rigid (rotation and translation), at
  // least jointCount() and at most kMaxSkinJoints matrices. Draws into the bound framebuffer with
  // the current GL state (depth, culling and blending are the caller's).
  // subset: only the triangles setSubset() named (the ghost's moving part).
  void draw(const glm::mat4& view, const glm::mat4& projection, const glm::mat4& model,
            std::span<const glm::mat4> palette, const SkinStyle& style, bool subset = false);
  // The triangles (index triples into the mesh's vertices) draw(..., subset = true) draws.
  void setSubset(std::span<const std::uint32_t> indices);
  std::size_t subsetTriangleCount() const { return subset_count_ / 3; }

  // Runs the skinning vertex shader with transform feedback (rasteriser off) and reads back.
  SkinnedCapture captureSkinned(std::span<const glm::mat4> palette);
  std::vector<glm::vec3> captureSkinnedPositions(std::span<const glm::mat4> palette);
  // Mean milliseconds of one GPU skinning pass (palette upload + transform feedback of every
  // vertex, no read-back), timed between glFinish calls over `repeats` passes.
  double timeGpuSkinningMs(std::span<const glm::mat4> palette, int repeats);

  std::size_t vertexCount() const { return vertex_count_; }
  std::size_t triangleCount() const { return index_count_ / 3; }
  std::size_t jointCount() const { return joint_count_; }

 private:
  void uploadPalette(std::span<const glm::mat4> palette);
  void runCapturePass();

  ShaderProgram draw_program_;
  ShaderProgram capture_program_;
  VertexArray vertex_array_;
  Buffer vertices_;
  Buffer indices_;
  Buffer palette_;
  Buffer feedback_;
  Buffer subset_indices_;
  std::size_t subset_count_ = 0;
  std::size_t vertex_count_ = 0;
  std::size_t index_count_ = 0;
  std::size_t joint_count_ = 0;
};

}  // namespace romscope::render
