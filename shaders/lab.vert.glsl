#version 300 es
// Shader lab: the template's vertex shader. It passes the true camera-space
// normal (for grading) and the object-space normal (for the vertex-side stage).
precision highp float;
in vec3 a_position;
in vec3 a_normal;
uniform mat4 u_modelView;
uniform mat4 u_projection;
uniform mat3 u_normalMatrixTrue;
out vec3 v_position;
out vec3 v_normal;
out vec3 v_normalObject;
void main() {
  vec4 P = u_modelView * vec4(a_position, 1.0);
  v_position = P.xyz;
  v_normal = u_normalMatrixTrue * a_normal;
  v_normalObject = a_normal;
  gl_Position = u_projection * P;
}
