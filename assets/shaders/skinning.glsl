// Dual-quaternion skinning (Kavan et al. 2008; docs/humanoid.md §3.3) shared by the draw program
// (skinned.vert + skinned.frag) and the transform-feedback capture program (skinned.vert alone),
// so tests check the drawn code path against render/humanoid/cpu_skinning's reference.
// Attribute locations match SkinnedMeshRenderer's vertex array.
layout(location = 0) in vec3 a_position;  // bind pose, MD5 model space
layout(location = 1) in vec3 a_normal;
layout(location = 2) in ivec4 a_joints;   // glVertexAttribIPointer: real integers
layout(location = 3) in vec4 a_weights;   // sum to 1, largest first
layout(location = 4) in uint a_part;

const int kMaxSkinJoints = 64;
// Per joint, global × inverse_bind as a unit dual quaternion: the rotation (x, y, z, w) and
// ½·(0, t)·rotation. std140: vec4 arrays have a 16-byte stride.
layout(std140) uniform SkinPalette {
  vec4 u_bone_real[kMaxSkinJoints];
  vec4 u_bone_dual[kMaxSkinJoints];
};

struct SkinTransform {
  vec4 real;
  vec4 dual;
};

SkinTransform blendBones(ivec4 joints, vec4 weights) {
  vec4 first = u_bone_real[joints.x];
  SkinTransform s;
  s.real = vec4(0.0);
  s.dual = vec4(0.0);
  for (int k = 0; k < 4; ++k) {
    if (weights[k] == 0.0) continue;
    vec4 real = u_bone_real[joints[k]];
    // q and −q are the same rotation: blend on the first influence's side
    float w = dot(real, first) < 0.0 ? -weights[k] : weights[k];
    s.real += w * real;
    s.dual += w * u_bone_dual[joints[k]];
  }
  float len = length(s.real);
  s.real /= len;
  s.dual /= len;
  return s;
}

vec3 rotateBy(SkinTransform s, vec3 v) {
  return v + 2.0 * cross(s.real.xyz, cross(s.real.xyz, v) + s.real.w * v);
}

vec3 transformBy(SkinTransform s, vec3 p) {
  vec3 t = 2.0 * (s.real.w * s.dual.xyz - s.dual.w * s.real.xyz + cross(s.real.xyz, s.dual.xyz));
  return rotateBy(s, p) + t;
}
