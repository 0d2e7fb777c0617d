/**
 * A triangle mesh in object coordinates: per-vertex positions and normals
 * (xyz each) and triangle indices. Normals need not be unit length; the
 * shaders normalise after the normal matrix.
 */
export interface Mesh {
  positions: Float32Array;
  normals: Float32Array;
  indices: Uint32Array;
  /**
   * Whether the surface is closed (isClosed), when it is known already: the
   * import worker works it out for a large OBJ (seconds at 10⁶ triangles),
   * so the page does not have to.
   */
  closed?: boolean;
}

export function vertexCount(mesh: Mesh): number {
  return mesh.positions.length / 3;
}

export function triangleCount(mesh: Mesh): number {
  return mesh.indices.length / 3;
}

/** Axis-aligned bounds of points (xyz, flat); no points: min +∞, max −∞. */
export function bounds(p: ArrayLike<number>): { min: [number, number, number]; max: [number, number, number] } {
  const min: [number, number, number] = [Infinity, Infinity, Infinity];
  const max: [number, number, number] = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < p.length; i += 3) {
    for (let k = 0; k < 3; k++) {
      if (p[i + k] < min[k]) min[k] = p[i + k];
      if (p[i + k] > max[k]) max[k] = p[i + k];
    }
  }
  return { min, max };
}

/**
 * Whether the surface is closed: every edge, by position (seams with
 * duplicated vertices count as one), is shared by exactly two triangles.
 * Seen from outside, a closed mesh shows no back faces.
 */
export function isClosed(mesh: Mesh): boolean {
  const p = mesh.positions;
  const ids = new Map<string, number>();
  // positions equal up to rounding (a seam at 0 and 2π) are one point
  const b = bounds(p);
  const q = 1e-6 * Math.max(1e-30, Math.hypot(b.max[0] - b.min[0], b.max[1] - b.min[1], b.max[2] - b.min[2]));
  const id = (v: number) => {
    const key = `${Math.round(p[v * 3] / q)},${Math.round(p[v * 3 + 1] / q)},${Math.round(p[v * 3 + 2] / q)}`;
    let i = ids.get(key);
    if (i === undefined) {
      i = ids.size;
      ids.set(key, i);
    }
    return i;
  };
  const remap = new Uint32Array(p.length / 3);
  for (let v = 0; v < remap.length; v++) remap[v] = id(v);
  const edges = new Map<number, number>();
  const n = ids.size;
  const idx = mesh.indices;
  for (let t = 0; t < idx.length; t += 3) {
    for (let k = 0; k < 3; k++) {
      const a = remap[idx[t + k]], b = remap[idx[t + ((k + 1) % 3)]];
      if (a === b) continue;
      const key = a < b ? a * n + b : b * n + a;
      edges.set(key, (edges.get(key) ?? 0) + 1);
    }
  }
  for (const c of edges.values()) if (c !== 2) return false;
  return edges.size > 0;
}

/** Centres a mesh at the origin and scales it to radius 1 (copies). */
export function fitToUnitSphere(mesh: Mesh): Mesh {
  const p = mesh.positions;
  const { center: c, radius: r } = boundingSphere(p);
  const s = r > 0 ? 1 / r : 1;
  const out = new Float32Array(p.length);
  for (let i = 0; i < p.length; i += 3) for (let k = 0; k < 3; k++) out[i + k] = (p[i + k] - c[k]) * s;
  return { positions: out, normals: mesh.normals, indices: mesh.indices };
}

/**
 * A sphere around points (xyz, flat): the centre of their bounding box and
 * the distance of the farthest point from it. Tighter than half the box's
 * diagonal (1 against √3 for a sphere mesh). The centre is min/2 + max/2:
 * halving is exact, and neither the sum nor the width (max − min) can
 * overflow, as they would at ±1e308. No points:
 * the origin and radius 0. Used to fit meshes (fitToUnitSphere, the OBJ
 * reader) and to bound the orbit's zoom.
 */
export function boundingSphere(p: ArrayLike<number>): { center: [number, number, number]; radius: number } {
  if (p.length < 3) return { center: [0, 0, 0], radius: 0 };
  const { min, max } = bounds(p);
  const center = [0, 1, 2].map((k) => min[k] / 2 + max[k] / 2) as [number, number, number];
  let radius = 0;
  for (let i = 0; i < p.length; i += 3) radius = Math.max(radius, Math.hypot(p[i] - center[0], p[i + 1] - center[1], p[i + 2] - center[2]));
  return { center, radius };
}
