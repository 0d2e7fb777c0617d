/**
 * The lecture's own exercise task, apart from the generator and the grading:
 * the five-light preset needs it on the first screen, the rest of
 * src/lesson/exercise.ts (the generator and the grading) loads with the
 * exercise panel. Scene data, so it lives with the scenes: the lesson builds
 * on it, never the other way round.
 */
import type { Scene, SceneLight, XYZ } from './types';

export type TaskId = 'lecture' | number;

export interface Task {
  id: TaskId;
  scene: Scene;
  /** what each light is there to teach */
  kinds: LightKind[];
}

export type LightKind = 'headOn' | 'grazing' | 'behind' | 'mirror' | 'far';

const identity = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];

/** Grey lights and material, so that every intensity is one number; the lights' colours tell them apart in the 3D view only through their gizmos. */
export function taskScene(P: XYZ, eye: XYZ, n: number, lights: SceneLight[]): Scene {
  return {
    ambient: [0.2, 0.2, 0.2],
    material: { ka: [0.5, 0.5, 0.5], kd: [0.6, 0.6, 0.6], ks: [0.4, 0.4, 0.4], n },
    lights,
    camera: { eye, target: [...P], up: [0, 1, 0] },
    model: [...identity],
    points: [{ position: P, normal: [0, 1, 0] }],
    options: { specular: 'lecture', reflect: 'lecture' },
  };
}

export const light = (i: number, position: XYZ, attenuation: XYZ = [1, 0, 0]): SceneLight => ({
  name: `Licht ${i + 1}`, position, Id: [0.5, 0.5, 0.5], Is: [0.5, 0.5, 0.5], attenuation,
});

/**
 * The lecture's five lights at the point P = (1, 0, 0) with N = (0, 1, 0) and
 * the eye at (3, 2, 1) (so V = (2, 2, 1)/3), n = 8. The preset "Übung: fünf
 * Lichtquellen" is this scene, so the projected numbers are the answers.
 */
export function lectureTask(): Task {
  return {
    id: 'lecture',
    scene: taskScene([1, 0, 0], [3, 2, 1], 8, [
      light(0, [0, 3, 0]),
      light(1, [-2.5, 0.5, 0]),
      light(2, [1, -3, 1]),
      light(3, [-2, 2, -1]),
      light(4, [-10, 5, -2], [1, 0.1, 0.01]),
    ]),
    kinds: ['headOn', 'grazing', 'behind', 'mirror', 'far'],
  };
}
