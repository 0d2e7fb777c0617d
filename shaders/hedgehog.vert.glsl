#version 300 es
// Normals hedgehog: each line runs from a vertex along its transformed normal.
precision highp float;
in vec3 a_position;
in vec3 a_normal;
in float a_center;          // slot 2: 0 at the vertex, 1 at the tip
uniform mat4 u_modelView;
uniform mat4 u_projection;
uniform mat3 u_normalMatrix;
uniform float u_length;
void main() {
  vec4 P = u_modelView * vec4(a_position, 1.0);
  vec3 N = u_normalMatrix * a_normal;
  float len = length(N);
  if (len > 0.0) P.xyz += a_center * u_length * N / len;
  gl_Position = u_projection * P;
}
