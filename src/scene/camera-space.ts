/**
 * The lecture's "Implementierung" in one place: how every vector of the
 * equation gets into camera coordinates.
 *
 *   View = lookAt(eye, target, up)          world → camera (rigid)
 *   light positions    View · p_world
 *   vertices           Model·View · p_object   (T = View · Model)
 *   normals            (T^T)^-1 · N_object      (of T's 3×3)
 *
 * `phong-lab solve`, the stepper, the accuracy checks, the renderer, the 2D
 * lab, the 3D view and the shader lab's grading take their matrices from here,
 * so there is one copy of the pipeline to read and to change.
 */
import type { CameraLight } from '../math/lighting';
import { lookAt, mat4Identity, mat4Multiply, normalMatrixDirection, normalMatrixWithLength, transformDirectionTransposed, transformPoint, type Mat3, type Mat4, type ReadonlyMat4 } from '../math/mat4';
import type { ReadonlyVec3, Vec3 } from '../math/vec3';

/** Where a camera is and where it looks: the scene's camera, the observer, the shader lab's eye. */
export interface Viewpoint {
  eye: ReadonlyVec3;
  target: ReadonlyVec3;
  up: ReadonlyVec3;
}

/** A light as scenes and the app's state hold it: the same fields as CameraLight, its position in world coordinates. */
export type WorldLight = CameraLight;

/**
 * How normals are transformed: the lecture's (T^T)^-1 as a direction (scaled
 * for float32, see normalMatrixDirection), (T^T)^-1 with its length (for the
 * pitfall of not re-normalising), or by T's 3×3 like positions (the pitfall of
 * normals × M).
 */
export type NormalTransform = 'inverseTranspose' | 'withLength' | 'model';

/** View = lookAt(eye, target, up): world → camera coordinates. */
export function viewMatrix(out: Mat4, camera: Viewpoint): Mat4 {
  return lookAt(out, camera.eye, camera.target, camera.up);
}

/** T = View · Model: object → camera coordinates. */
export function modelViewMatrix(out: Mat4, view: ReadonlyMat4, model: ReadonlyMat4): Mat4 {
  return mat4Multiply(out, view, model);
}

/**
 * The matrix that takes normals of T = Model·View's object into camera
 * coordinates, as `how` says. Returns whether T is singular (no inverse:
 * every normal is degenerate; out is then zero unless `how` is 'model').
 */
export function normalTransform(out: Mat3, modelView: ReadonlyMat4, how: NormalTransform = 'inverseTranspose'): boolean {
  const det = normalMatrixDirection(out, modelView);
  const singular = !(det !== 0 && Number.isFinite(det));
  if (how === 'withLength' && !singular) normalMatrixWithLength(out, modelView);
  if (how === 'model') {
    const m = modelView;
    out[0] = m[0]; out[1] = m[1]; out[2] = m[2];
    out[3] = m[4]; out[4] = m[5]; out[5] = m[6];
    out[6] = m[8]; out[7] = m[9]; out[8] = m[10];
  }
  return singular;
}

/**
 * Which normal transform a view shows: the pitfall × M (the direction is what
 * shows); without re-normalisation the exact (T^T)^-1 with its length (the
 * length then counts); otherwise (T^T)^-1 as a direction. The renderer and
 * the solver choose by this one rule, so table and pixel agree.
 */
export function normalTransformFor(view: { normals?: 'inverseTranspose' | 'model'; renormalize?: boolean }): NormalTransform {
  if (view.normals === 'model') return 'model';
  return view.renormalize === false ? 'withLength' : 'inverseTranspose';
}

/** A light's position in camera coordinates: View · p_world. */
export function lightToCamera(out: Vec3, view: ReadonlyMat4, worldPosition: ReadonlyVec3): Vec3 {
  return transformPoint(out, view, worldPosition);
}

/** The lights in camera coordinates, as the equation takes them. */
export function lightsToCamera(view: ReadonlyMat4, lights: readonly WorldLight[]): CameraLight[] {
  return lights.map((l) => ({ position: lightToCamera([0, 0, 0], view, l.position), Id: l.Id, Is: l.Is, attenuation: l.attenuation }));
}

/**
 * A direction given in camera coordinates, in world coordinates: by the
 * transpose of View's rotation (View is rigid, so that is its inverse).
 */
export function directionToWorld(out: Vec3, view: ReadonlyMat4, d: ReadonlyVec3): Vec3 {
  return transformDirectionTransposed(out, view, d);
}

/** The camera's axes in world coordinates (the rows of View's rotation): x right, y up, z back (it looks down −z). */
export function cameraAxes(view: ReadonlyMat4): { right: Vec3; up: Vec3; back: Vec3 } {
  return {
    right: [view[0], view[4], view[8]],
    up: [view[1], view[5], view[9]],
    back: [view[2], view[6], view[10]],
  };
}

export interface CameraSpace {
  view: Mat4;
  modelView: Mat4;
  /** takes object normals to camera coordinates (normalTransform); for 'inverseTranspose' a positive multiple of (T^T)^-1 */
  normalMatrix: Mat3;
  /** Model·View has no inverse: every normal is degenerate */
  singular: boolean;
  lights: CameraLight[];
}

/** A scene's matrices and lights in camera coordinates. */
export function toCameraSpace(scene: { camera: Viewpoint; model: ReadonlyMat4; lights: readonly WorldLight[] }, normals: NormalTransform = 'inverseTranspose'): CameraSpace {
  const view = viewMatrix(mat4Identity(), scene.camera);
  const modelView = modelViewMatrix(mat4Identity(), view, scene.model);
  const normalMatrix: Mat3 = new Array<number>(9).fill(0);
  const singular = normalTransform(normalMatrix, modelView, normals);
  return { view, modelView, normalMatrix, singular, lights: lightsToCamera(view, scene.lights) };
}
