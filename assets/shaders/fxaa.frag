#version 330 core
// Fast approximate antialiasing (after T. Lottes, "FXAA", NVIDIA 2009; the low-cost variant):
// where the luma of the pixel's 2x2 neighbourhoods spans more than a threshold, the pixel is
// blurred along the edge, found from the luma gradient, with bilinear taps; a blur that leaves the
// neighbourhood's luma range (a corner, a thin line) falls back to the two inner taps. Five taps
// on flat areas, nine on edges: what a software rasteriser can afford over a full screen.
uniform sampler2D u_scene;  // the scene, linear filtering, same size as the destination
uniform vec2 u_texel;       // 1 / the texture's size
uniform vec2 u_uv_min;      // the scene's rectangle (texel centres), so taps stay inside it
uniform vec2 u_uv_max;

out vec4 frag_colour;

const float kEdgeThreshold = 1.0 / 8.0;      // contrast, relative to the brightest luma
const float kEdgeThresholdMin = 1.0 / 24.0;  // dark areas: below this no edge
const float kReduceMul = 1.0 / 8.0;
const float kReduceMin = 1.0 / 128.0;
const float kSpanMax = 8.0;  // texels along the edge at most

float luma(vec3 rgb) {
  return dot(rgb, vec3(0.299, 0.587, 0.114));
}

vec3 tap(vec2 uv) {
  return texture(u_scene, clamp(uv, u_uv_min, u_uv_max)).rgb;
}

void main() {
  vec2 uv = gl_FragCoord.xy * u_texel;
  vec3 centre = texture(u_scene, uv).rgb;
  // bilinear taps half a texel off the centre: the means of the four 2x2 blocks around it
  float nw = luma(tap(uv + vec2(-0.5, 0.5) * u_texel));
  float ne = luma(tap(uv + vec2(0.5, 0.5) * u_texel));
  float sw = luma(tap(uv + vec2(-0.5, -0.5) * u_texel));
  float se = luma(tap(uv + vec2(0.5, -0.5) * u_texel));
  float m = luma(centre);
  float lo = min(m, min(min(nw, ne), min(sw, se)));
  float hi = max(m, max(max(nw, ne), max(sw, se)));
  if (hi - lo < max(kEdgeThresholdMin, hi * kEdgeThreshold)) {
    frag_colour = vec4(centre, 1.0);
    return;
  }
  // perpendicular to the luma gradient (east - west, north - south): the direction along the edge
  vec2 along = vec2((sw + se) - (nw + ne), (ne + se) - (nw + sw));
  float reduce = max((nw + ne + sw + se) * 0.25 * kReduceMul, kReduceMin);
  float scale = 1.0 / (min(abs(along.x), abs(along.y)) + reduce);
  along = clamp(along * scale, vec2(-kSpanMax), vec2(kSpanMax)) * u_texel;
  vec3 inner = 0.5 * (tap(uv - along / 6.0) + tap(uv + along / 6.0));
  vec3 outer = 0.5 * inner + 0.25 * (tap(uv - along * 0.5) + tap(uv + along * 0.5));
  float outer_luma = luma(outer);
  frag_colour = vec4(outer_luma < lo || outer_luma > hi ? inner : outer, 1.0);
}
