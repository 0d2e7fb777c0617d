#version 300 es
// The deferred lighting pass's geometry: a convex polyhedron around the mesh's bounding sphere,
// moved by the mesh's own Model·View and projection, so that its front faces cover every pixel
// the mesh can cover, each once (or, where that cannot be used, one triangle over the whole
// viewport with identity matrices). z = 0 keeps it clear of the near and far planes: the
// renderer uses the polyhedron only where w > 0 at every vertex. The screen tiles of the mesh's
// clusters (tile-cover.ts) come in normalised device coordinates with identity matrices, each with
// the bits of the lights that are exactly 0 on its pixels (a_skipLights; 0 for the other shapes).
in vec3 a_position;
in float a_skipLights;
flat out uint v_skipLights;

uniform mat4 u_modelView;
uniform mat4 u_projection;

void main() {
  gl_Position = u_projection * (u_modelView * vec4(a_position, 1.0));
  gl_Position.z = 0.0;
  v_skipLights = uint(a_skipLights);
}
