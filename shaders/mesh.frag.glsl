#version 300 es
// Per-fragment Phong: the interpolated normal is normalised again here.
// GBUFFER adds camera-space position and normal outputs for the accuracy tests.
precision highp float;
precision highp int;

in vec3 v_position;
in vec3 v_normal;
#if SHADING == 2
#include "lighting"
#elif SHADING == 0
flat in vec3 v_color;
#else
in vec3 v_color;
#endif

// the switches outside the light loop: uniforms of the generic program; a specialised
// program gets them as constants (#define true/false), so the compiler drops what is off
#ifdef GENERIC
uniform bool u_flipBackFaces;
uniform bool u_renormalize;
uniform bool u_overexposure;
#define FLIP_BACK_FACES u_flipBackFaces
#define RENORMALIZE u_renormalize
#define OVEREXPOSURE u_overexposure
#endif

layout(location = 0) out vec4 o_color;
#ifdef GBUFFER
layout(location = 1) out vec4 o_position;
layout(location = 2) out vec4 o_normal;
#endif

void main() {
  vec3 N = v_normal;
  float len = length(N);
  if (RENORMALIZE) N = len > 0.0 ? N / len : vec3(0.0);
  if (FLIP_BACK_FACES && !gl_FrontFacing) N = -N;
#if SHADING == 2
  vec3 I = lighting(v_position, N, RENORMALIZE);
#else
  vec3 I = v_color;
#endif
  if (OVEREXPOSURE && max(I.r, max(I.g, I.b)) > 1.0) {
    // diagonal stripes, so overexposure is not shown by colour alone
    float stripe = mod(floor((gl_FragCoord.x + gl_FragCoord.y) / 6.0), 2.0);
    I = mix(vec3(0.05), vec3(1.0, 0.2, 0.8), stripe);
  }
  o_color = vec4(I, 1.0);
#ifdef GBUFFER
  o_position = vec4(v_position, 1.0);
  o_normal = vec4(N, 1.0);
#endif
}
