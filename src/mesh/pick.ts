/**
 * Picking in float64: the first triangle a ray hits (Möller–Trumbore), with
 * the normal interpolated by the hit's barycentric coordinates, as the
 * rasteriser interpolates it.
 */
import type { Mesh } from './types';

export interface Hit {
  t: number;
  triangle: number;
  position: [number, number, number];
  normal: [number, number, number];
  barycentric: [number, number, number];
}

/** What picking reads of a mesh: positions and normals in any coordinates (camera coordinates in float64 for the accuracy test). */
export type PickableMesh = { [K in keyof Pick<Mesh, 'positions' | 'normals' | 'indices'>]: ArrayLike<number> };

export function pickMesh(mesh: PickableMesh, origin: readonly number[], dir: readonly number[], cullBackFaces = false): Hit | null {
  const p = mesh.positions, n = mesh.normals, idx = mesh.indices;
  let best: Hit | null = null;
  const [ox, oy, oz] = origin, [dx, dy, dz] = dir;
  for (let t = 0; t < idx.length; t += 3) {
    const a = idx[t] * 3, b = idx[t + 1] * 3, c = idx[t + 2] * 3;
    const e1x = p[b] - p[a], e1y = p[b + 1] - p[a + 1], e1z = p[b + 2] - p[a + 2];
    const e2x = p[c] - p[a], e2y = p[c + 1] - p[a + 1], e2z = p[c + 2] - p[a + 2];
    const px = dy * e2z - dz * e2y, py = dz * e2x - dx * e2z, pz = dx * e2y - dy * e2x;
    const det = e1x * px + e1y * py + e1z * pz;
    if (det === 0 || (cullBackFaces && det < 0)) continue;
    const inv = 1 / det;
    const sx = ox - p[a], sy = oy - p[a + 1], sz = oz - p[a + 2];
    const u = (sx * px + sy * py + sz * pz) * inv;
    if (u < 0 || u > 1) continue;
    const qx = sy * e1z - sz * e1y, qy = sz * e1x - sx * e1z, qz = sx * e1y - sy * e1x;
    const v = (dx * qx + dy * qy + dz * qz) * inv;
    if (v < 0 || u + v > 1) continue;
    const dist = (e2x * qx + e2y * qy + e2z * qz) * inv;
    if (dist <= 0 || (best && dist >= best.t)) continue;
    const w = 1 - u - v;
    best = {
      t: dist,
      triangle: t / 3,
      position: [ox + dist * dx, oy + dist * dy, oz + dist * dz],
      normal: [w * n[a] + u * n[b] + v * n[c], w * n[a + 1] + u * n[b + 1] + v * n[c + 1], w * n[a + 2] + u * n[b + 2] + v * n[c + 2]],
      barycentric: [w, u, v],
    };
  }
  return best;
}
