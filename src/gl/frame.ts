/**
 * One frame's matrices: camera space in float64 until the upload, then
 * conditioned for float32 (conditioning.ts). Lighting always happens in the
 * scene camera's coordinates; seen from an observer, only the map to clip
 * space changes.
 */
import { mat4 as glMat4 } from 'gl-matrix';
import { mat3Determinant, mat3FromMat4, mat4Identity, mat4Invert, mat4Multiply, transformPoint, type Mat3, type Mat4 } from '../math/mat4';
import { lightToCamera, modelViewMatrix, normalTransform, normalTransformFor, viewMatrix } from '../scene/camera-space';
import type { ReadonlyVec3 } from '../math/vec3';
import type { SceneLight } from '../scene/types';
import type { ViewCamera } from '../scene/observer';
import { cameraScale, clampFloat32, gpuLight, type GpuLight } from './conditioning';
import type { RenderOptions } from './render-options';
import type { RenderScene } from './variants';

export interface Frame {
  view: Mat4;
  /**
   * Model·View with camera space divided by `scale` (see conditioning.ts), then
   * moved by −origin: the GPU's positions are relative to the mesh's centre
   */
  modelView: Float32Array;
  normalMatrix: Float32Array;
  /** from those positions to clip space: the projection · T(origin) */
  projection: Float32Array;
  /**
   * The point the GPU's positions are taken relative to, in scaled camera
   * coordinates and exactly representable in float32: the mesh's centre.
   * Camera coordinates put the origin at the eye, and float32 rounds a P
   * 10⁴ away by 6·10⁻⁴, which turns L by 10⁻⁴ rad (6/255 at n = 10⁴);
   * relative to the mesh, P, L and the lights stay small, and V comes from
   * the eye's offset −origin, whose rounding turns V by 6·10⁻⁸ rad at most.
   * The axes are the camera's: N, L, V and R are the same vectors.
   */
  origin: [number, number, number];
  /** the same map from scaled camera coordinates to clip space, in float64 (gizmos are placed with it on the CPU) */
  clipFromCamera: number[];
  /** the power of two camera space is divided by for the GPU */
  scale: number;
  /** the mesh's bounding-sphere centre, float64 camera coordinates, and its camera-space extent |centre| + radius */
  center: number[];
  extent: number;
  /** the mesh's bounding radius in camera coordinates */
  radius: number;
  /** near and far planes, in scaled camera coordinates */
  near: number;
  far: number;
}

/** The mesh's bounds in object coordinates, as the frame needs them. */
export interface MeshSphere {
  center: readonly number[];
  radius: number;
}

type FrameOptions = Pick<RenderOptions, 'normalMatrix' | 'renormalize' | 'fovY'>;

/** Camera-space matrices of the scene's camera, conditioned for float32. */
export function cameraFrame(s: RenderScene, o: FrameOptions, mesh: MeshSphere, aspect: number): Frame {
  const view = viewMatrix(mat4Identity(), s.camera);
  const mv = modelViewMatrix(mat4Identity(), view, s.model);
  const nm: Mat3 = new Array<number>(9).fill(0);
  // the solver's rule (normalTransformFor): the pitfall × M, (T^T)^-1 with its length, or as a direction
  normalTransform(nm, mv, normalTransformFor({ normals: o.normalMatrix, renormalize: o.renormalize }));
  // the mesh's bounding sphere in camera coordinates decides the scale and the near and far planes
  const center = transformPoint([0, 0, 0], mv, mesh.center as ReadonlyVec3) as number[];
  const size = Math.max(Math.hypot(mv[0], mv[1], mv[2]), Math.hypot(mv[4], mv[5], mv[6]), Math.hypot(mv[8], mv[9], mv[10]));
  const r = mesh.radius * size;
  const extent = Math.hypot(center[0], center[1], center[2]) + r;
  const scale = cameraScale(extent);
  if (scale !== 1) {
    // the normal matrix is not scaled: its length is part of what it shows when normals are not re-normalised
    for (let i = 0; i < 15; i++) if (i % 4 !== 3) mv[i] /= scale;
  }
  // near and far from the mesh alone: light gizmos are drawn along their eye ray inside (gizmoPosition)
  const dist = -center[2] / scale, rs = r / scale;
  const far = (dist + rs) * 1.05 + rs * 0.01;
  const near = Math.max(far * 1e-4, (dist - rs) * 0.95);
  const clip = perspective(o.fovY, aspect, near, far);
  const origin = center.map((x) => Math.fround(clampFloat32(x / scale))) as [number, number, number];
  for (let c = 0; c < 3; c++) mv[12 + c] -= origin[c];
  return { view, modelView: Float32Array.from(mv), normalMatrix: Float32Array.from(nm), projection: Float32Array.from(translated(clip, origin)), clipFromCamera: clip, origin, scale, center, extent, radius: r, near, far };
}

/**
 * The frame seen from an observer: lighting stays in the scene camera's
 * coordinates; only the map to clip space changes:
 * Projection_obs · View_obs · View⁻¹ · scale.
 */
export function observerFrame(frame: Frame, observer: ViewCamera, fovY: number, aspect: number): Frame {
  const viewInverse = mat4Invert(mat4Identity(), frame.view);
  if (!viewInverse) return frame;
  const observerFromCamera = mat4Multiply(mat4Identity(), viewMatrix(mat4Identity(), observer), viewInverse);
  const c = transformPoint([0, 0, 0], observerFromCamera, frame.center as unknown as [number, number, number]);
  const dist = -c[2], r = frame.radius;
  const far = Math.max((dist + r) * 1.05 + r * 0.01, r * 1e-3);
  const near = Math.max(far * 1e-4, (dist - r) * 0.95);
  const m = mat4Multiply(mat4Identity(), perspective(fovY, aspect, near, far), observerFromCamera);
  for (let i = 0; i < 12; i++) m[i] *= frame.scale;
  // clip coordinates are homogeneous: one power of two for the whole matrix keeps it inside float32
  let big = 0;
  for (const x of m) big = Math.max(big, Math.abs(x));
  const k = big > 0 && Number.isFinite(big) ? 2 ** -Math.round(Math.log2(big)) : 1;
  for (let i = 0; i < 16; i++) m[i] *= k;
  // the GPU's positions are relative to the frame's origin; the gizmos are placed from scaled camera coordinates
  return { ...frame, projection: Float32Array.from(translated(m, frame.origin)), clipFromCamera: Array.from(m), near, far };
}

function perspective(fovY: number, aspect: number, near: number, far: number): number[] {
  return glMat4.perspective(new Array<number>(16) as unknown as glMat4, fovY, aspect, near, far) as unknown as number[];
}

/** The lights for the GPU: conditioned (conditioning.ts), relative to the frame's origin. */
export function gpuLights(frame: Frame, lights: readonly SceneLight[]): GpuLight[] {
  return lights.map((l) => {
    const p = lightToCamera([0, 0, 0], frame.view, l.position) as number[];
    const g = gpuLight({ position: [0, 0, 0], attenuation: [0, 0, 0], moved: false }, p, l.attenuation, frame.center, frame.extent, frame.scale);
    for (let c = 0; c < 3; c++) g.position[c] = clampFloat32(g.position[c] - frame.origin[c]);
    return g;
  });
}

/**
 * A light's gizmo in normalised device coordinates, placed in float64 on the
 * CPU: at the light's place on screen however far it is (no near or far
 * plane clips it), or null behind the viewer.
 */
export function gizmoPosition(frame: Frame, light: SceneLight): number[] | null {
  const p = (lightToCamera([0, 0, 0], frame.view, light.position) as number[]).map((x) => x / frame.scale);
  const m = frame.clipFromCamera;
  const clip = [0, 1, 3].map((r) => m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r]);
  if (!(clip[2] > 0) || !Number.isFinite(clip[0] / clip[2]) || !Number.isFinite(clip[1] / clip[2])) return null;
  return [clip[0] / clip[2], clip[1] / clip[2], 0];
}

/**
 * The rectangle of normalised device coordinates that the mesh's bounding sphere covers on screen,
 * [xMin, xMax, yMin, yMax], or null where the sphere reaches the eye's plane (w ≤ 0: no finite
 * bound). Exact for any projective map: x_ndc = a·p / b·p (rows a and b of clipFromCamera) takes
 * its extremes over the sphere where the plane (a − t·b)·p = 0 touches it, which is a quadratic in t.
 */
export function sphereScreenBounds(frame: Frame): [number, number, number, number] | null {
  const m = frame.clipFromCamera;
  const c = frame.center.map((x) => x / frame.scale), r = frame.radius / frame.scale;
  const row = (i: number) => [m[i], m[4 + i], m[8 + i], m[12 + i]];
  const w = row(3);
  const B = w[0] * c[0] + w[1] * c[1] + w[2] * c[2] + w[3];
  const bb = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
  // the whole sphere in front of the eye: w > 0 at every point
  if (!(B > r * Math.sqrt(bb))) return null;
  const out: number[] = [];
  for (const i of [0, 1]) {
    const a = row(i);
    const A = a[0] * c[0] + a[1] * c[1] + a[2] * c[2] + a[3];
    const aa = a[0] * a[0] + a[1] * a[1] + a[2] * a[2], ab = a[0] * w[0] + a[1] * w[1] + a[2] * w[2];
    // (A − tB)² = r²·|a − t·b|²
    const qa = B * B - r * r * bb, qb = A * B - r * r * ab, qc = A * A - r * r * aa;
    const disc = qb * qb - qa * qc;
    if (!(qa > 0) || !(disc >= 0)) return null;
    const root = Math.sqrt(disc);
    out.push((qb - root) / qa, (qb + root) / qa);
  }
  return out.every(Number.isFinite) ? (out as [number, number, number, number]) : null;
}

/** Whether the eye lies outside the mesh's bounding sphere (then no back face of a closed mesh can show). */
export function eyeOutside(model: readonly number[], eye: readonly number[], mesh: MeshSphere): boolean {
  const inv = mat4Invert(mat4Identity(), model);
  if (!inv) return false;
  const e = transformPoint([0, 0, 0], inv, eye as ReadonlyVec3);
  const c = mesh.center;
  return Math.hypot(e[0] - c[0], e[1] - c[1], e[2] - c[2]) > mesh.radius * 1.0001;
}

/** The inset's rectangle in canvas pixels (GL: from the lower left): 30 % of the width, in the lower right corner. */
export function insetRectangle(w: number, h: number): { x: number; y: number; width: number; height: number } {
  const width = Math.max(2, Math.round(w * 0.3)), height = Math.max(2, Math.round((width * h) / w));
  const margin = Math.round(Math.min(w, h) * 0.02);
  return { x: w - width - margin, y: margin, width, height };
}

/** m · T(t) for a column-major 4×4 (a new array): what m does to p + t, for p */
function translated(m: ArrayLike<number>, t: ArrayLike<number>): number[] {
  const out = Array.from(m);
  for (let r = 0; r < 4; r++) out[12 + r] = m[12 + r] + m[r] * t[0] + m[4 + r] * t[1] + m[8 + r] * t[2];
  return out;
}

const modelPart: Mat3 = new Array<number>(9).fill(0);

/** Whether the model's 3×3 has a negative determinant (a mirror; View is rigid and keeps the sign). */
export function mirrors(model: readonly number[]): boolean {
  return mat3Determinant(mat3FromMat4(modelPart, model)) < 0;
}
