import type { Mesh } from './types';

/**
 * UV sphere of radius r around the origin: `segments` around the y axis,
 * `rings` from pole to pole. The normal of each vertex is its exact
 * position direction.
 */
export function uvSphere(segments = 64, rings = 32, r = 1): Mesh {
  segments = Math.max(3, Math.floor(segments));
  rings = Math.max(2, Math.floor(rings));
  const count = (segments + 1) * (rings + 1);
  const positions = new Float32Array(count * 3);
  const normals = new Float32Array(count * 3);
  let v = 0;
  for (let j = 0; j <= rings; j++) {
    const theta = (j / rings) * Math.PI;
    const y = Math.cos(theta), s = Math.sin(theta);
    for (let i = 0; i <= segments; i++) {
      const phi = (i / segments) * 2 * Math.PI;
      const x = s * Math.sin(phi), z = s * Math.cos(phi);
      normals[v] = x; normals[v + 1] = y; normals[v + 2] = z;
      positions[v] = r * x; positions[v + 1] = r * y; positions[v + 2] = r * z;
      v += 3;
    }
  }
  const indices: number[] = [];
  for (let j = 0; j < rings; j++) {
    for (let i = 0; i < segments; i++) {
      const a = j * (segments + 1) + i, b = a + segments + 1;
      // counter-clockwise seen from outside
      if (j !== 0) indices.push(a, b, a + 1);
      if (j !== rings - 1) indices.push(a + 1, b, b + 1);
    }
  }
  return { positions, normals, indices: Uint32Array.from(indices) };
}

/** Icosphere: an icosahedron subdivided `detail` times and pushed onto the sphere. */
export function icoSphere(detail = 3, r = 1): Mesh {
  const t = (1 + Math.sqrt(5)) / 2;
  const verts: number[][] = [
    [-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t],
    [0, -1, -t], [0, 1, -t], [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1],
  ].map((p) => {
    const l = Math.hypot(p[0], p[1], p[2]);
    return [p[0] / l, p[1] / l, p[2] / l];
  });
  let faces: number[][] = [
    [0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4], [11, 10, 2], [10, 7, 6], [7, 1, 8],
    [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9], [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1],
  ];
  detail = Math.max(0, Math.min(7, Math.floor(detail)));
  for (let d = 0; d < detail; d++) {
    const midpoints = new Map<string, number>();
    const mid = (a: number, b: number): number => {
      const key = a < b ? `${a},${b}` : `${b},${a}`;
      let m = midpoints.get(key);
      if (m === undefined) {
        const p = [0, 1, 2].map((k) => (verts[a][k] + verts[b][k]) / 2);
        const l = Math.hypot(p[0], p[1], p[2]);
        m = verts.push([p[0] / l, p[1] / l, p[2] / l]) - 1;
        midpoints.set(key, m);
      }
      return m;
    };
    const next: number[][] = [];
    for (const [a, b, c] of faces) {
      const ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      next.push([a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]);
    }
    faces = next;
  }
  const positions = new Float32Array(verts.length * 3);
  const normals = new Float32Array(verts.length * 3);
  verts.forEach((p, i) => {
    normals.set(p, i * 3);
    positions.set([p[0] * r, p[1] * r, p[2] * r], i * 3);
  });
  return { positions, normals, indices: Uint32Array.from(faces.flat()) };
}
