/**
 * The scene file format, shared by `phong-lab solve`, the app's import and
 * export, and the presets. Positions of lights and the camera are in world
 * coordinates, points and their normals in object coordinates; View is
 * lookAt(eye, target, up) and the model matrix is column-major as gl-matrix.
 */
import type { ReflectFormula, SpecularMode } from '../math/lighting';

export type RGB = [number, number, number];
export type XYZ = [number, number, number];

export interface SceneLight {
  /** optional display name, plain text */
  name?: string;
  /** world coordinates */
  position: XYZ;
  Id: RGB;
  Is: RGB;
  /** (c1, c2, c3) of f_att = min(1, 1/(c1 + c2·d + c3·d²)) */
  attenuation: XYZ;
}

export interface SceneMaterial {
  ka: RGB;
  kd: RGB;
  ks: RGB;
  n: number;
}

export interface SceneCamera {
  eye: XYZ;
  target: XYZ;
  up: XYZ;
}

export interface ScenePoint {
  /** object coordinates */
  position: XYZ;
  /** object coordinates, need not be unit length */
  normal: XYZ;
}

export interface SceneOptions {
  specular: SpecularMode;
  reflect: ReflectFormula;
}

export interface Scene {
  /** I_a */
  ambient: RGB;
  material: SceneMaterial;
  lights: SceneLight[];
  camera: SceneCamera;
  /** 16 numbers, column-major */
  model: number[];
  points: ScenePoint[];
  options: SceneOptions;
}

export const limits = {
  maxLights: 16,
  maxPoints: 100_000,
  /** largest colour, coefficient or intensity value: keeps every sum finite */
  maxColour: 1e6,
  maxExponent: 1e6,
  /**
   * n is 0 or at least this. For 0 < n < 1, x^n has the derivative n·x^(n−1),
   * unbounded as R·V = x → 0⁺: float32's rounding of R·V (about 6·10⁻⁸) is
   * magnified without bound along the highlight's edge (0.1–43/255 measured).
   * For n ≥ 1 the sensitivity is at most n·6·10⁻⁸, and the stable power
   * handles the peak. docs/accuracy.md.
   */
  minPositiveExponent: 1,
  maxAttenuation: 1e12,
  /** largest coordinate magnitude for positions and matrix entries */
  maxCoordinate: 1e150,
  maxNameLength: 80,
  maxFileBytes: 50 * 1024 * 1024,
} as const;
