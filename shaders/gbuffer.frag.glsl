#version 300 es
// The deferred G-buffer: what per-fragment Phong reads of the rasterised mesh, exactly as the
// forward fragment shader gets it (the interpolated P and N before any normalisation, in
// float32 targets), the facing, and the depth. The lighting pass (mesh.frag with DEFERRED)
// then shades each covered pixel once.
precision highp float;

in vec3 v_position;
in vec3 v_normal;

layout(location = 0) out vec4 o_position;   // P, and the window depth in w (cleared to −1: no mesh)
layout(location = 1) out vec4 o_normal;     // N, and 1 for a front face, −1 for a back face

void main() {
  o_position = vec4(v_position, gl_FragCoord.z);
  o_normal = vec4(v_normal, gl_FrontFacing ? 1.0 : -1.0);
}
