import type { Mesh } from './types';
import { teapotControlPoints, teapotPatches } from './teapot-data';

type P3 = [number, number, number];

function parse(): { points: P3[]; patches: number[][] } {
  const points = teapotControlPoints.trim().split(/\s*[|\n]\s*/).map((s) => s.trim().split(/\s+/).map(Number) as P3);
  const patches = teapotPatches.trim().split('\n').map((l) => l.trim().split(/\s+/).map(Number));
  return { points, patches };
}

/** Cubic Bernstein weights and their derivatives at t. */
function bernstein(t: number): [number[], number[]] {
  const s = 1 - t;
  return [
    [s * s * s, 3 * t * s * s, 3 * t * t * s, t * t * t],
    [-3 * s * s, 3 * s * s - 6 * t * s, 6 * t * s - 3 * t * t, 3 * t * t],
  ];
}

function evaluate(cp: P3[], u: number, v: number): { p: P3; du: P3; dv: P3 } {
  const [bu, dbu] = bernstein(u);
  const [bv, dbv] = bernstein(v);
  const p: P3 = [0, 0, 0], du: P3 = [0, 0, 0], dv: P3 = [0, 0, 0];
  for (let i = 0; i < 4; i++) {
    for (let j = 0; j < 4; j++) {
      const c = cp[i * 4 + j];
      for (let k = 0; k < 3; k++) {
        p[k] += bu[i] * bv[j] * c[k];
        du[k] += dbu[i] * bv[j] * c[k];
        dv[k] += bu[i] * dbv[j] * c[k];
      }
    }
  }
  return { p, du, dv };
}

function crossLen(a: P3, b: P3): [P3, number] {
  const c: P3 = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  return [c, Math.hypot(c[0], c[1], c[2])];
}

/**
 * The Utah teapot, tessellated into `divisions`² quads per patch, y up,
 * normals from the patches' partial derivatives (at the degenerate lid and
 * bottom centres, from a point a little inside the patch).
 */
export function teapot(divisions = 10): Mesh {
  divisions = Math.max(1, Math.floor(divisions));
  const { points, patches } = parse();
  const positions: number[] = [];
  const normals: number[] = [];
  const indices: number[] = [];
  const n = divisions + 1;
  for (const patch of patches) {
    const cp = patch.map((i) => points[i]);
    const base = positions.length / 3;
    for (let a = 0; a < n; a++) {
      for (let b = 0; b < n; b++) {
        const u = a / divisions, v = b / divisions;
        const e = evaluate(cp, u, v);
        let [nrm, len] = crossLen(e.du, e.dv);
        if (len < 1e-9) {
          // a collapsed edge (the lid's tip, the bottom's centre): take the normal just inside
          const f = evaluate(cp, u === 0 ? 1e-4 : u === 1 ? 1 - 1e-4 : u, v === 0 ? 1e-4 : v === 1 ? 1 - 1e-4 : v);
          [nrm, len] = crossLen(f.du, f.dv);
        }
        // z up → y up: (x, y, z) ↦ (x, z, −y), a rotation
        positions.push(e.p[0], e.p[2], -e.p[1]);
        normals.push(nrm[0] / len, nrm[2] / len, -nrm[1] / len);
      }
    }
    for (let a = 0; a < divisions; a++) {
      for (let b = 0; b < divisions; b++) {
        const i0 = base + a * n + b, i1 = i0 + n;
        for (const [x, y, z] of [[i0, i1, i0 + 1], [i0 + 1, i1, i1 + 1]]) {
          // skip triangles collapsed at the degenerate edges
          const p = (i: number): P3 => [positions[i * 3], positions[i * 3 + 1], positions[i * 3 + 2]];
          const [px, py, pz] = [p(x), p(y), p(z)];
          const [g, area] = crossLen([py[0] - px[0], py[1] - px[1], py[2] - px[2]], [pz[0] - px[0], pz[1] - px[1], pz[2] - px[2]]);
          if (area < 1e-12) continue;
          const s = normals[x * 3] + normals[y * 3] + normals[z * 3];
          const t = normals[x * 3 + 1] + normals[y * 3 + 1] + normals[z * 3 + 1];
          const w = normals[x * 3 + 2] + normals[y * 3 + 2] + normals[z * 3 + 2];
          // wind counter-clockwise around the normal
          if (g[0] * s + g[1] * t + g[2] * w >= 0) indices.push(x, y, z);
          else indices.push(x, z, y);
        }
      }
    }
  }
  // the data's normals all point the same way; make that outward (the body's side faces away from its axis)
  let outward = 0;
  for (let i = 0; i < positions.length; i += 3) outward += normals[i] * positions[i] + normals[i + 2] * positions[i + 2];
  if (outward < 0) {
    for (let i = 0; i < normals.length; i++) normals[i] = -normals[i];
    for (let i = 0; i < indices.length; i += 3) [indices[i + 1], indices[i + 2]] = [indices[i + 2], indices[i + 1]];
  }
  // centre vertically: the teapot spans y from 0 to 3.15
  for (let i = 1; i < positions.length; i += 3) positions[i] -= 1.575;
  return { positions: Float32Array.from(positions), normals: Float32Array.from(normals), indices: Uint32Array.from(indices) };
}
