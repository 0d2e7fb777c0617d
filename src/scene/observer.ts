/**
 * The observer: a second viewpoint from which the 3D view shows the scene's
 * own camera (the lecture's eye, the origin of camera coordinates and the end
 * of V) together with the point, its vectors and the lights. Every number
 * stays the scene eye's; the observer only decides what the student sees.
 */
import { mat3TransformVec3, normalMatrixDirection, transformPoint } from '../math/mat4';
import { reflectLecture } from '../math/reflect';
import { cross, dot, normalize, type Vec3 } from '../math/vec3';
import type { Scene, XYZ } from './types';

export interface ViewCamera {
  eye: XYZ;
  target: XYZ;
  up: XYZ;
}

/** The point and its vectors in world coordinates: P, and the unit N, V, L_i, R_i. */
export function worldVectors(scene: Pick<Scene, 'camera' | 'model' | 'lights'>, point: { position: readonly number[]; normal: readonly number[] }): { P: Vec3; N: Vec3; V: Vec3; L: Vec3[]; R: Vec3[] } {
  const P = transformPoint([0, 0, 0], scene.model, point.position as XYZ) as Vec3;
  const nm = new Array<number>(9).fill(0);
  normalMatrixDirection(nm, scene.model);
  const N = mat3TransformVec3([0, 0, 0], nm, point.normal as XYZ) as Vec3;
  normalize(N, N);
  const toward = (q: readonly number[]): Vec3 => {
    const v: Vec3 = [q[0] - P[0], q[1] - P[1], q[2] - P[2]];
    normalize(v, v);
    return v;
  };
  const V = toward(scene.camera.eye);
  const L = scene.lights.map((l) => toward(l.position));
  const R = L.map((l) => reflectLecture([0, 0, 0], N, l) as Vec3);
  return { P, N, V, L, R };
}

/**
 * The unit direction most nearly perpendicular to all the given directions:
 * the eigenvector of Σ v·vᵀ with the smallest eigenvalue (by power iteration
 * on tr·I − Σ v·vᵀ). Seen along it, the vectors are drawn at full length.
 */
export function broadsideDirection(vectors: readonly Vec3[]): Vec3 {
  const A = [0, 0, 0, 0, 0, 0, 0, 0, 0];
  for (const v of vectors) for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) A[r * 3 + c] += v[r] * v[c];
  const tr = A[0] + A[4] + A[8];
  let x: Vec3 = [0.31, 0.52, 0.79];
  for (let k = 0; k < 64; k++) {
    const y: Vec3 = [0, 0, 0];
    for (let r = 0; r < 3; r++) y[r] = tr * x[r] - (A[r * 3] * x[0] + A[r * 3 + 1] * x[1] + A[r * 3 + 2] * x[2]);
    if (!(normalize(y, y) > 0)) return [0, 0, 1];
    x = y;
  }
  return x;
}

/** The scene's extent that the observer frames: the eye, the point, the mesh's unit sphere and the nearby lights. */
export function defaultObserver(scene: Pick<Scene, 'camera' | 'model' | 'lights'>, point: { position: readonly number[]; normal: readonly number[] }, fovY = (45 * Math.PI) / 180): ViewCamera {
  const { P, N, V, L, R } = worldVectors(scene, point);
  const eye = scene.camera.eye;
  const eyeDistance = Math.hypot(eye[0] - P[0], eye[1] - P[1], eye[2] - P[2]);
  // seen broadside to N, V, L_i and R_i (N and V weigh most), and a little from above the surface
  const w = broadsideDirection([N, N, N, V, V, V, ...L, ...R]);
  const toEye: Vec3 = [eye[0] - scene.camera.target[0], eye[1] - scene.camera.target[1], eye[2] - scene.camera.target[2]];
  const side = dot(w, toEye);
  if (side < -1e-9 || (Math.abs(side) <= 1e-9 && dot(w, [0.2, 0.3, 1]) < 0)) for (let k = 0; k < 3; k++) w[k] = -w[k];
  const d: Vec3 = [w[0] + 0.45 * N[0], w[1] + 0.45 * N[1], w[2] + 0.45 * N[2]];
  if (!(normalize(d, d) > 0)) d.splice(0, 3, 0, 0, 1);
  // what is framed: P, the eye, the mesh (the unit sphere through M) and lights not far beyond the eye
  const modelScale = Math.max(Math.hypot(scene.model[0], scene.model[1], scene.model[2]), Math.hypot(scene.model[4], scene.model[5], scene.model[6]), Math.hypot(scene.model[8], scene.model[9], scene.model[10]));
  const centre = transformPoint([0, 0, 0], scene.model, [0, 0, 0]);
  const reach = Math.max(eyeDistance, modelScale) * 1.6;
  const points: Array<{ p: ArrayLike<number>; r: number }> = [{ p: P, r: 0 }, { p: eye, r: 0 }, { p: centre, r: modelScale }];
  for (const l of scene.lights) {
    if (Math.hypot(l.position[0] - P[0], l.position[1] - P[1], l.position[2] - P[2]) <= reach) points.push({ p: l.position, r: 0 });
  }
  const mid: Vec3 = [0, 0, 0];
  for (const q of points) for (let k = 0; k < 3; k++) mid[k] += q.p[k] / points.length;
  let radius = 0;
  for (const q of points) radius = Math.max(radius, Math.hypot(q.p[0] - mid[0], q.p[1] - mid[1], q.p[2] - mid[2]) + q.r);
  // all points in one place: any size frames it (scale-free, so tiny and huge scenes look alike)
  if (!(radius > 0) || !Number.isFinite(radius)) radius = Math.max(Math.abs(mid[0]), Math.abs(mid[1]), Math.abs(mid[2])) || 1;
  const distance = (radius * 1.25) / Math.sin(fovY / 2);
  // world y up, unless the observer looks nearly straight down or up
  const up: XYZ = Math.abs(d[1]) < 0.95 ? [0, 1, 0] : [0, 0, -1];
  // the screen's right direction (seen from the side of +z where the choice is free, as on the slides)
  const right = cross([0, 0, 0], up, d);
  normalize(right, right);
  const screenUp = cross([0, 0, 0], d, right);
  // panned so the framed content sits up and left of the inset in the lower right corner (for a 4:3 view)
  const halfH = distance * Math.tan(fovY / 2), halfW = halfH * (4 / 3);
  const target: XYZ = [0, 1, 2].map((k) => mid[k] + right[k] * 0.2 * halfW - screenUp[k] * 0.16 * halfH) as XYZ;
  const observerEye: XYZ = [target[0] + d[0] * distance, target[1] + d[1] * distance, target[2] + d[2] * distance];
  return { eye: observerEye, target, up };
}

/** The zoom's limits: never nearer the mesh than this share of its bounding radius beyond it, never farther than `zoomFar`. */
export const zoomMargin = 0.05;
export const zoomFar = 200;

/**
 * The eye's next distance from its target when zooming by `factor` (< 1 in):
 * a ray from `target` along the unit `direction` (towards the eye) leaves the
 * mesh's bounding sphere (`center`, `radius`, world coordinates) at s₂; zooming
 * in stops at s₂·(1 + zoomMargin), so the eye never enters the mesh (the view
 * went black inside the sphere). An eye already nearer is not pushed out: it
 * only stops moving in; beside the mesh it stops zoomMargin·radius from the
 * target. Zooming out ends at zoomFar. Never NaN: a
 * non-finite or zero distance stays as it is.
 */
export function zoomDistance(distance: number, factor: number, target: readonly number[], direction: readonly number[], center: readonly number[], radius: number): number {
  if (!(distance > 0) || !Number.isFinite(distance) || !(factor > 0) || !Number.isFinite(factor)) return distance;
  const wanted = distance * factor;
  if (factor >= 1) return Math.max(distance, Math.min(zoomFar, wanted));
  // no usable bounding sphere (none, or not finite): only the step towards the target is limited
  if (!(radius > 0) || !Number.isFinite(radius)) radius = 0;
  // |target + s·direction − center|² = radius²: s² + 2s·b + c = 0
  const o = [target[0] - center[0], target[1] - center[1], target[2] - center[2]];
  const b = o[0] * direction[0] + o[1] * direction[1] + o[2] * direction[2];
  const c = o[0] * o[0] + o[1] * o[1] + o[2] * o[2] - radius * radius;
  const disc = b * b - c;
  let nearest = 0;
  if (radius > 0 && Number.isFinite(disc) && disc >= 0) {
    const s2 = -b + Math.sqrt(disc);
    // the ray meets the sphere ahead of the target: the eye stays beyond where it leaves it
    if (s2 > 0) nearest = s2 + radius * zoomMargin;
  }
  // beside the mesh, the eye may come near the target, but not onto it
  return Math.max(wanted, Math.min(distance, Math.max(nearest, radius * zoomMargin)));
}

/**
 * Turns an eye around its target: yaw about the up vector, pitch towards it
 * (kept within ±89°), at the same distance. Writes the new eye into `out`.
 */
export function orbitEye(out: XYZ, camera: ViewCamera, yaw: number, pitch: number): XYZ {
  const { eye, target, up } = camera;
  const u: Vec3 = [0, 0, 0];
  normalize(u, up);
  const off = [eye[0] - target[0], eye[1] - target[1], eye[2] - target[2]];
  const r = Math.hypot(off[0], off[1], off[2]);
  // basis: u up, a and b spanning the horizontal plane
  const ref: Vec3 = Math.abs(u[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
  const a: Vec3 = [0, 0, 0], b: Vec3 = [0, 0, 0];
  normalize(a, cross(a, u, ref));
  cross(b, a, u);
  const h = dot(off as Vec3, u), x = dot(off as Vec3, a), y = dot(off as Vec3, b);
  let theta = Math.atan2(y, x) + yaw;
  const phi = Math.max(-1.553, Math.min(1.553, Math.asin(Math.max(-1, Math.min(1, h / r))) + pitch));
  if (!Number.isFinite(theta)) theta = 0;
  const ch = Math.cos(phi), sh = Math.sin(phi);
  for (let k = 0; k < 3; k++) out[k] = target[k] + r * (ch * (Math.cos(theta) * a[k] + Math.sin(theta) * b[k]) + sh * u[k]);
  return out;
}
