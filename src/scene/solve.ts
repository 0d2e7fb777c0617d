/**
 * Evaluates a scene file in float64: what `phong-lab solve` prints.
 *
 * The lecture's "Implementierung" steps: light positions (world) × View,
 * vertices (object) × Model·View, normals × (T^T)^-1 of Model·View's 3×3;
 * then the equation in camera coordinates.
 */
import { createPointShading, flagNames, Flags, shade, type CameraLight, type PointShading } from '../math/lighting';
import { lookAt, mat3TransformVec3, mat4Identity, mat4Multiply, normalMatrixDirection, transformPoint, type Mat3, type Mat4 } from '../math/mat4';
import type { Vec3 } from '../math/vec3';
import type { Scene } from './types';

export interface CameraSpace {
  view: Mat4;
  modelView: Mat4;
  /** a positive multiple of (T^T)^-1 for T = Model·View (see normalMatrixDirection) */
  normalMatrix: Mat3;
  /** Model·View has no inverse: every normal is degenerate */
  singular: boolean;
  lights: CameraLight[];
}

export function toCameraSpace(scene: Scene): CameraSpace {
  const view = lookAt(mat4Identity(), scene.camera.eye, scene.camera.target, scene.camera.up);
  const modelView = mat4Multiply(mat4Identity(), view, scene.model);
  const normalMatrix: Mat3 = new Array<number>(9).fill(0);
  const det = normalMatrixDirection(normalMatrix, modelView);
  const lights = scene.lights.map((l) => ({
    position: transformPoint([0, 0, 0], view, l.position),
    Id: l.Id,
    Is: l.Is,
    attenuation: l.attenuation,
  }));
  return { view, modelView, normalMatrix, singular: !(det !== 0 && Number.isFinite(det)), lights };
}

export interface SolvedLight {
  L: number[];
  R: number[];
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

function snapshot(position: Vec3, s: PointShading): SolvedPoint {
  return {
    position: v3(position),
    N: v3(s.N),
    V: v3(s.V),
    ambient: v3(s.ambient),
    lights: s.lights.map((t) => ({
      L: v3(t.L), R: v3(t.R), d: t.d, fatt: t.fatt, NdotL: t.NdotL, RdotV: t.RdotV,
      diffuseFactor: t.diffuseFactor, specularFactor: t.specularFactor,
      diffuse: v3(t.diffuse), specular: v3(t.specular), flags: flagNames(t.flags),
    })),
    I: v3(s.I),
    display: v3(s.display),
    flags: flagNames(s.flags),
  };
}

export function solveScene(scene: Scene): Solution {
  const cs = toCameraSpace(scene);
  const shading = createPointShading(scene.lights.length);
  const P: Vec3 = [0, 0, 0];
  const N: Vec3 = [0, 0, 0];
  const extra = cs.singular ? Flags.degenerateNormal : 0;
  const points = scene.points.map((pt) => {
    transformPoint(P, cs.modelView, pt.position);
    mat3TransformVec3(N, cs.normalMatrix, pt.normal);
    shade(shading, P, N, scene.ambient, scene.material, cs.lights, scene.options, extra);
    return snapshot(P, shading);
  });
  return { points };
}
