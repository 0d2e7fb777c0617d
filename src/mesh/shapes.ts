import type { Mesh } from './types';

/** Torus around the y axis: ring radius R, tube radius r. */
export function torus(R = 1, r = 0.4, segments = 96, sides = 48): Mesh {
  segments = Math.max(3, Math.floor(segments));
  sides = Math.max(3, Math.floor(sides));
  const count = (segments + 1) * (sides + 1);
  const positions = new Float32Array(count * 3);
  const normals = new Float32Array(count * 3);
  let v = 0;
  for (let i = 0; i <= segments; i++) {
    const u = (i / segments) * 2 * Math.PI;
    const cu = Math.cos(u), su = Math.sin(u);
    for (let j = 0; j <= sides; j++) {
      const w = (j / sides) * 2 * Math.PI;
      const cw = Math.cos(w), sw = Math.sin(w);
      normals[v] = cw * cu; normals[v + 1] = sw; normals[v + 2] = cw * su;
      positions[v] = (R + r * cw) * cu; positions[v + 1] = r * sw; positions[v + 2] = (R + r * cw) * su;
      v += 3;
    }
  }
  const indices: number[] = [];
  for (let i = 0; i < segments; i++) {
    for (let j = 0; j < sides; j++) {
      const a = i * (sides + 1) + j, b = a + sides + 1;
      indices.push(a, a + 1, b, a + 1, b + 1, b);
    }
  }
  return { positions, normals, indices: Uint32Array.from(indices) };
}

/** Cube from −s to s with flat normals: 4 vertices of its own per face. */
export function cube(s = 1): Mesh {
  const faces: Array<[number[], number[], number[]]> = [
    // normal, u axis, v axis (u × v = normal, so triangles wind counter-clockwise)
    [[1, 0, 0], [0, 0, -1], [0, 1, 0]],
    [[-1, 0, 0], [0, 0, 1], [0, 1, 0]],
    [[0, 1, 0], [1, 0, 0], [0, 0, -1]],
    [[0, -1, 0], [1, 0, 0], [0, 0, 1]],
    [[0, 0, 1], [1, 0, 0], [0, 1, 0]],
    [[0, 0, -1], [-1, 0, 0], [0, 1, 0]],
  ];
  const positions = new Float32Array(24 * 3);
  const normals = new Float32Array(24 * 3);
  const indices: number[] = [];
  faces.forEach(([n, u, w], f) => {
    const corners = [[-1, -1], [1, -1], [1, 1], [-1, 1]];
    corners.forEach(([a, b], k) => {
      const i = (f * 4 + k) * 3;
      for (let c = 0; c < 3; c++) {
        positions[i + c] = s * (n[c] + a * u[c] + b * w[c]);
        normals[i + c] = n[c];
      }
    });
    const o = f * 4;
    indices.push(o, o + 1, o + 2, o, o + 2, o + 3);
  });
  return { positions, normals, indices: Uint32Array.from(indices) };
}

/** A square in the xz plane from −s to s, normal +y, divided into `divisions`² quads. */
export function plane(s = 1, divisions = 32): Mesh {
  divisions = Math.max(1, Math.floor(divisions));
  const n = divisions + 1;
  const positions = new Float32Array(n * n * 3);
  const normals = new Float32Array(n * n * 3);
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      const v = (j * n + i) * 3;
      positions[v] = s * (2 * i / divisions - 1);
      positions[v + 2] = s * (2 * j / divisions - 1);
      normals[v + 1] = 1;
    }
  }
  const indices: number[] = [];
  for (let j = 0; j < divisions; j++) {
    for (let i = 0; i < divisions; i++) {
      const a = j * n + i;
      indices.push(a, a + n, a + 1, a + 1, a + n, a + n + 1);
    }
  }
  return { positions, normals, indices: Uint32Array.from(indices) };
}
