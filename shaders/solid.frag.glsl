#version 300 es
precision highp float;
uniform vec3 u_color;
uniform bool u_round;
out vec4 o_color;
void main() {
  if (u_round) {
    // round light gizmo with a dark rim, readable on light and dark shading
    vec2 q = gl_PointCoord * 2.0 - 1.0;
    float r = dot(q, q);
    if (r > 1.0) discard;
    o_color = vec4(r > 0.55 ? vec3(0.05) : u_color, 1.0);
    return;
  }
  o_color = vec4(u_color, 1.0);
}
