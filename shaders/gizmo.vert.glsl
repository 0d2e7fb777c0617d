#version 300 es
// A light gizmo: one point at the light's position (camera coordinates).
precision highp float;
uniform vec3 u_lightPosition;
uniform mat4 u_projection;
uniform float u_size;
void main() {
  gl_Position = u_projection * vec4(u_lightPosition, 1.0);
  gl_PointSize = u_size;
}
