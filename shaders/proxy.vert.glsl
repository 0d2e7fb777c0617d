#version 300 es
// The deferred lighting pass's geometry: a convex polyhedron around the mesh's bounding sphere,
// moved by the mesh's own Model·View and projection, so that its front faces cover every pixel
// the mesh can cover, each once (or, where that cannot be used, one triangle over the whole
// viewport with identity matrices). z = 0 keeps it clear of the near and far planes: the
// renderer uses the polyhedron only where w > 0 at every vertex.
in vec3 a_position;

uniform mat4 u_modelView;
uniform mat4 u_projection;

void main() {
  gl_Position = u_projection * (u_modelView * vec4(a_position, 1.0));
  gl_Position.z = 0.0;
}
