#version 330 core
const int kMaxParts = 32;

uniform vec3 u_part_colour[kMaxParts];
uniform int u_highlight_part;  // −1: none
uniform vec3 u_highlight_colour;
uniform float u_alpha;         // < 1 for the translucent neutral "ghost"
uniform int u_unlit;           // 1: flat part colours (colour-ID masks in tests)
uniform vec3 u_light_direction_view;  // towards the light, unit length

in vec3 v_view_position;
in vec3 v_view_normal;
flat in uint v_part;

out vec4 frag_colour;

void main() {
  int part = min(int(v_part), kMaxParts - 1);
  vec3 base = u_part_colour[part];
  if (part == u_highlight_part) base = mix(base, u_highlight_colour, 0.7);
  if (u_unlit == 1) {
    frag_colour = vec4(base, u_alpha);
    return;
  }
  vec3 n = normalize(v_view_normal);
  if (!gl_FrontFacing) n = -n;
  vec3 to_eye = normalize(-v_view_position);
  float lambert = max(dot(n, u_light_direction_view), 0.0);
  float rim = pow(1.0 - max(dot(n, to_eye), 0.0), 3.0);
  vec3 colour = base * (0.22 + 0.78 * lambert) + vec3(0.18 * rim);
  frag_colour = vec4(colour, u_alpha);
}
