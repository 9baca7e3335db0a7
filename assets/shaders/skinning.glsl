// Linear blend skinning shared by the draw program (skinned.vert + skinned.frag) and the
// transform-feedback capture program (skinned.vert alone), so tests check the drawn code path.
// Attribute locations match SkinnedMeshRenderer's vertex array.
layout(location = 0) in vec3 a_position;  // bind pose, MD5 model space
layout(location = 1) in vec3 a_normal;
layout(location = 2) in ivec4 a_joints;   // glVertexAttribIPointer: real integers
layout(location = 3) in vec4 a_weights;   // sum to 1
layout(location = 4) in uint a_part;

const int kMaxSkinJoints = 64;
// global(joint) × inverse_bind(joint), MD5 model space; std140 mat4 stride is 64 bytes.
layout(std140) uniform SkinPalette {
  mat4 u_bones[kMaxSkinJoints];
};

mat4 skinMatrix(ivec4 joints, vec4 weights) {
  return weights.x * u_bones[joints.x] + weights.y * u_bones[joints.y] +
         weights.z * u_bones[joints.z] + weights.w * u_bones[joints.w];
}
