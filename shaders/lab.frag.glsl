#version 300 es
// Shader lab: the fixed template around the student's functions. It sums
// lightTerm(i, …) over the lights, so the student's code needs no loop.
precision highp float;
precision highp int;
in vec3 v_position;       // camera coordinates
in vec3 v_normal;         // camera coordinates, interpolated (not unit length)
in vec3 v_normalObject;   // object coordinates, interpolated
uniform vec3 u_Ia;
uniform vec3 u_ka;
uniform vec3 u_kd;
uniform vec3 u_ks;
uniform float u_n;
uniform vec3 u_lightPosition[3];   // camera coordinates (not set in the vertex-side stage)
uniform vec3 u_lightWorld[3];      // world coordinates
uniform vec3 u_Id[3];
uniform vec3 u_Is[3];
uniform vec3 u_attenuation[3];
uniform mat4 u_view;
uniform mat4 u_modelView;
layout(location = 0) out vec4 o_color;
layout(location = 1) out vec4 o_position;
layout(location = 2) out vec4 o_normal;
layout(location = 3) out vec4 o_object;
#line 1
STUDENT_CODE
void main() {
  vec3 I = ambient();
#if VERTEX_SIDE
  vec3 normal = cameraNormal(v_normalObject);
#else
  vec3 normal = v_normal;
#endif
  for (int i = 0; i < LIGHTS; ++i) I += lightTerm(i, normal, v_position);
  o_color = vec4(I, 1.0);
  o_position = vec4(v_position, 1.0);
  o_normal = vec4(v_normal, 1.0);
  o_object = vec4(v_normalObject, 1.0);
}
