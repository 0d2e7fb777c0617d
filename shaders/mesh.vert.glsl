#version 300 es
// Vertices × Model·View into camera coordinates, normals × the normal matrix.
// SHADING: 0 flat, 1 Gouraud, 2 per-fragment Phong.
precision highp float;
precision highp int;

in vec3 a_position;
in vec3 a_normal;
#if SHADING == 0
in vec3 a_center;   // flat: the face is lit once, at its centre, with its face normal
#endif

uniform mat4 u_modelView;
uniform mat4 u_projection;
uniform mat3 u_normalMatrix;
#if SHADING != 2 && defined(GENERIC)
uniform bool u_renormalize;
#define RENORMALIZE u_renormalize
#endif

#if SHADING == 2
out vec3 v_position;
out vec3 v_normal;
#else
#include "lighting"
#if SHADING == 0
flat out vec3 v_color;
#else
out vec3 v_color;
#endif
out vec3 v_position;
out vec3 v_normal;
#endif

void main() {
  vec4 P = u_modelView * vec4(a_position, 1.0);
  v_position = P.xyz;
  v_normal = u_normalMatrix * a_normal;
#if SHADING != 2
  float len = length(v_normal);
#if SHADING == 0
  vec3 Plit = (u_modelView * vec4(a_center, 1.0)).xyz;
#else
  vec3 Plit = P.xyz;
#endif
  vec3 Nlit = RENORMALIZE ? (len > 0.0 ? v_normal / len : vec3(0.0)) : v_normal;
  v_color = lighting(Plit, Nlit, RENORMALIZE);
#endif
  gl_Position = u_projection * P;
}
