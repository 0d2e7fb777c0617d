/**
 * Evaluates a scene file in float64: what `phong-lab solve` prints.
 *
 * The lecture's "Implementierung" steps: light positions (world) × View,
 * vertices (object) × Model·View, normals × (T^T)^-1 of Model·View's 3×3;
 * then the equation in camera coordinates.
 */
import { createPointShading, flagNames, Flags, shade, type LightingOptions, type PointShading } from '../math/lighting';
import { mat3TransformVec3, transformPoint } from '../math/mat4';
import type { ReadonlyVec3, Vec3 } from '../math/vec3';
import { normalTransformFor, toCameraSpace, type CameraSpace } from './camera-space';
import type { Scene } from './types';

export interface SolvedLight {
  L: number[];
  R: number[];
  /** Blinn-Phong only (see SolveView): the half vector and N·H */
  H?: number[];
  NdotH?: number;
  d: number;
  fatt: number;
  NdotL: number;
  RdotV: number;
  diffuseFactor: number;
  specularFactor: number;
  diffuse: number[];
  specular: number[];
  flags: string[];
}

export interface SolvedPoint {
  position: number[];
  N: number[];
  V: number[];
  ambient: number[];
  lights: SolvedLight[];
  I: number[];
  display: number[];
  flags: string[];
}

export interface Solution {
  points: SolvedPoint[];
}

const v3 = (a: ArrayLike<number>): number[] => [a[0], a[1], a[2]];

/**
 * How the app's view reads the equation, where it differs from the lecture's
 * (the default, and all that `phong-lab solve` prints): Blinn-Phong's N·H in
 * place of R·V, and the pitfall of normals transformed by M instead of (M^T)^-1.
 * The numbers then describe the picture the renderer draws in that mode.
 */
export interface SolveView {
  highlight?: 'phong' | 'blinn';
  normals?: 'inverseTranspose' | 'model';
  /**
   * false: the pitfall of not normalising the transformed normal. N is then
   * (T^T)^-1·N itself (or T·N with normals × M), with its length, and the
   * numbers are those of the un-normalised equation (LightingOptions.renormalize).
   */
  renormalize?: boolean;
}

function snapshot(position: Vec3, s: PointShading, blinn: boolean): SolvedPoint {
  return {
    position: v3(position),
    N: v3(s.N),
    V: v3(s.V),
    ambient: v3(s.ambient),
    lights: s.lights.map((t) => ({
      L: v3(t.L), R: v3(t.R), ...(blinn ? { H: v3(t.H), NdotH: t.NdotH } : {}), d: t.d, fatt: t.fatt, NdotL: t.NdotL, RdotV: t.RdotV,
      diffuseFactor: t.diffuseFactor, specularFactor: t.specularFactor,
      diffuse: v3(t.diffuse), specular: v3(t.specular), flags: flagNames(t.flags),
    })),
    I: v3(s.I),
    display: v3(s.display),
    flags: flagNames(s.flags),
  };
}

/**
 * The scene's points solved one at a time, in order, each handed to `each`
 * as soon as it is done: what solveScene collects, and what the CLI writes
 * out point by point so that its memory does not grow with the output.
 */
export function solvePoints(scene: Scene, view: SolveView, each: (point: SolvedPoint, index: number) => void): void {
  const blinn = view.highlight === 'blinn';
  const raw = view.renormalize === false;
  const options = blinn || raw ? { ...scene.options, ...(blinn ? { highlight: 'blinn' as const } : {}), ...(raw ? { renormalize: false } : {}) } : scene.options;
  // the renderer's rule (normalTransformFor): table and pixel show the same normal
  const cs = toCameraSpace(scene, normalTransformFor(view));
  const shading = createPointShading(scene.lights.length);
  scene.points.forEach((pt, i) => {
    each(snapshot(shadePoint(shading, cs, pt, scene, options), shading, blinn), i);
  });
}

const P: Vec3 = [0, 0, 0];
const N: Vec3 = [0, 0, 0];

/**
 * One surface point (object coordinates) through the camera-space pipeline:
 * its position by Model·View, its normal by the normal matrix, then the
 * equation in camera coordinates, written into `out`. Returns P in camera
 * coordinates (a shared vector: copy it to keep it).
 */
export function shadePoint(
  out: PointShading, cs: CameraSpace, point: { position: ReadonlyVec3; normal: ReadonlyVec3 },
  scene: Pick<Scene, 'ambient' | 'material'>, options: LightingOptions,
): Vec3 {
  transformPoint(P, cs.modelView, point.position);
  mat3TransformVec3(N, cs.normalMatrix, point.normal);
  shade(out, P, N, scene.ambient, scene.material, cs.lights, options, cs.singular ? Flags.degenerateNormal : 0);
  return P;
}

export function solveScene(scene: Scene, view: SolveView = {}): Solution {
  const points: SolvedPoint[] = [];
  solvePoints(scene, view, (p) => points.push(p));
  return { points };
}
