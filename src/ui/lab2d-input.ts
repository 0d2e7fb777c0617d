/**
 * The 2D lab's drags and keys as changes of the state, in the lab's plane
 * (basis e1, e2 in the plane, e3 out of it, through the point P): the light
 * and the eye move in the plane and keep their distance from it; N turns in
 * the plane, and the object normal follows by M^T.
 */
import { mat3TransformVec3, normalMatrixDirection, objectNormalFromWorld } from '../math/mat4';
import { dot, normalize, subtract, type Vec3 } from '../math/vec3';
import type { XYZ } from '../scene/types';
import type { Store } from './state';

export interface Basis { e1: Vec3; e2: Vec3; e3: Vec3; P: Vec3; scale: number }

/** Places the light or the eye at in-plane coordinates (u, v), keeping its part outside the plane. */
export function placeInPlane(store: Store, b: Basis, which: 'light' | 'eye', u: number, v: number): void {
  store.update((d) => {
    const current = which === 'light' ? d.lights[d.selectedLight].position : d.camera.eye;
    const off = subtract([0, 0, 0], current, b.P);
    const w = dot(off, b.e3);
    const next: XYZ = [0, 1, 2].map((k) => b.P[k] + u * b.e1[k] + v * b.e2[k] + w * b.e3[k]) as XYZ;
    if (which === 'light') d.lights[d.selectedLight].position = next;
    else if (Math.hypot(next[0] - b.P[0], next[1] - b.P[1], next[2] - b.P[2]) > 1e-3) d.camera.eye = next;
  });
}

/** Moves the light or the eye by (du, dv) in the plane (the arrow keys). */
export function moveInPlane(store: Store, b: Basis, which: 'light' | 'eye', du: number, dv: number): void {
  const s = store.state;
  const pos = which === 'light' ? s.lights[s.selectedLight]?.position : s.camera.eye;
  if (!pos) return;
  const off = subtract([0, 0, 0], pos, b.P);
  placeInPlane(store, b, which, dot(off, b.e1) + du, dot(off, b.e2) + dv);
}

/** Sets N to the in-plane direction (x, y); the object normal follows by M^T (the inverse of (M^T)^-1). */
export function setNormalInPlane(store: Store, b: Basis, dir: [number, number]): void {
  const Nw: Vec3 = [0, 1, 2].map((k) => dir[0] * b.e1[k] + dir[1] * b.e2[k]) as Vec3;
  store.update((d) => {
    d.point.normal = objectNormalFromWorld([0, 0, 0], d.model, Nw) as XYZ;
  });
}

/** Turns N in the plane by `angle` (radians; the arrow keys). */
export function rotateNormalInPlane(store: Store, b: Basis, angle: number): void {
  const s = store.state;
  const nm = new Array<number>(9).fill(0);
  normalMatrixDirection(nm, s.model);
  const N = mat3TransformVec3([0, 0, 0], nm, s.point.normal);
  normalize(N, N);
  const a = Math.atan2(dot(N, b.e1), dot(N, b.e2)) - angle;
  setNormalInPlane(store, b, [Math.sin(a), Math.cos(a)]);
}
