#version 330 core
#include "skinning.glsl"

uniform mat4 u_model;  // MD5 → GL world (Z up → Y up)
uniform mat4 u_view;
uniform mat4 u_projection;

// Captured by transform feedback (MD5 model space).
out vec3 skinned_position;
out vec3 skinned_normal;

out vec3 v_view_position;
out vec3 v_view_normal;
flat out uint v_part;

void main() {
  SkinTransform skin = blendBones(a_joints, a_weights);
  skinned_position = transformBy(skin, a_position);
  skinned_normal = normalize(rotateBy(skin, a_normal));
  mat4 model_view = u_view * u_model;
  vec4 view_position = model_view * vec4(skinned_position, 1.0);
  v_view_position = view_position.xyz;
  v_view_normal = mat3(model_view) * skinned_normal;
  v_part = a_part;
  gl_Position = u_projection * view_position;
}
