#version 300 es
// Per-fragment Phong: the interpolated normal is normalised again here.
// GBUFFER adds camera-space position and normal outputs for the accuracy tests.
// DEFERRED: the same shading, run once per pixel over a polyhedron around the
// mesh (proxy.vert), with P, N and the facing read from the G-buffer (gbuffer.frag)
// instead of interpolated here: the same numbers, so the same pixels.
precision highp float;
precision highp int;

#ifdef DEFERRED
uniform highp sampler2D u_gPosition;
uniform highp sampler2D u_gNormal;
#else
in vec3 v_position;
in vec3 v_normal;
#endif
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
#ifdef DEFERRED
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec4 gP = texelFetch(u_gPosition, pixel, 0);
  if (gP.w < 0.0) discard;   // no mesh here: the background stays
  vec4 gN = texelFetch(u_gNormal, pixel, 0);
  gl_FragDepth = gP.w;       // the mesh's depth, for what is drawn over it (the hedgehog)
  vec3 P = gP.xyz;
  vec3 N = gN.xyz;
  bool frontFacing = gN.w > 0.0;
#else
  vec3 P = v_position;
  vec3 N = v_normal;
  bool frontFacing = gl_FrontFacing;
#endif
  float len = length(N);
  if (RENORMALIZE) N = len > 0.0 ? N / len : vec3(0.0);
  if (FLIP_BACK_FACES && !frontFacing) N = -N;
#if SHADING == 2
  vec3 I = lighting(P, N, RENORMALIZE);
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
  o_position = vec4(P, 1.0);
  o_normal = vec4(N, 1.0);
#endif
}
