/**
 * The app's mesh catalogue (built from a kind and a detail level), and the
 * preset point carried onto a mesh that does not pass through it.
 */
import { pickMesh } from '../mesh/pick';
import { cube, plane, torus } from '../mesh/shapes';
import { icoSphere, uvSphere } from '../mesh/sphere';
import { teapot } from '../mesh/teapot';
import { fitToUnitSphere, type Mesh } from '../mesh/types';
import type { MeshKind } from './state';

export function buildMesh(kind: Exclude<MeshKind, 'obj'>, detail: number): Mesh {
  const d = Math.max(1, Math.min(4, Math.round(detail)));
  switch (kind) {
    case 'uvSphere': return uvSphere(8 * 2 ** d, 4 * 2 ** d);
    case 'icoSphere': return icoSphere(d + 1);
    case 'torus': return torus(0.7, 0.3, 12 * 2 ** d, 6 * 2 ** d);
    case 'cube': return cube(0.6);
    case 'plane': return plane(1, 2 ** (d + 1));
    case 'teapot': return fitToUnitSphere(teapot(2 + 3 * d));
  }
}

type XYZ = [number, number, number];

/**
 * The point where `mesh`, seen from outside along the direction `normal` points to, is hit by the
 * line through `position` along that direction, with the mesh's unit normal there (interpolated,
 * as the rasteriser interpolates it): a preset's point written for the unit sphere ([0, 0, 1] with
 * normal [0, 0, 1]) then lies on a mesh inside that sphere, such as the teapot, and not in the air
 * in front of it. Null where the line misses the mesh or `normal` has no direction.
 */
export function pointOnMesh(mesh: Mesh, position: readonly number[], normal: readonly number[]): { position: XYZ; normal: XYZ } | null {
  const len = Math.hypot(normal[0], normal[1], normal[2]);
  if (!(len > 0) || !Number.isFinite(len)) return null;
  const d = [normal[0] / len, normal[1] / len, normal[2] / len];
  // from outside the mesh's bounds (fitted meshes lie within the unit sphere), towards the point
  const reach = 4 + Math.hypot(position[0], position[1], position[2]);
  const origin = [position[0] + reach * d[0], position[1] + reach * d[1], position[2] + reach * d[2]];
  const hit = pickMesh(mesh, origin, [-d[0], -d[1], -d[2]], true);
  if (!hit) return null;
  const n = hit.normal, m = Math.hypot(n[0], n[1], n[2]);
  if (!(m > 0)) return null;
  return { position: hit.position, normal: [n[0] / m, n[1] / m, n[2] / m] };
}
