/**
 * The lecture's exercise: "compute the factors of the diffuse and the
 * specular part for light sources 1 to 5". A task is a surface point with
 * its normal, the eye, n and five lights; the lecture's own task and seeded
 * random ones. Grading and the worked solution use src/math only.
 */
import { solveScene, type SolvedLight } from '../scene/solve';
import type { Scene, SceneLight, XYZ } from '../scene/types';
import { reflectLecture } from '../math/reflect';
import { direction } from '../math/vec3';
import { mulberry32 } from './random';

export type TaskId = 'lecture' | number;

/** Absolute tolerance for entered factors (they lie in [0, 1]). */
export const tolerance = 0.005;

export interface Task {
  id: TaskId;
  scene: Scene;
  /** what each light is there to teach */
  kinds: LightKind[];
}

export type LightKind = 'headOn' | 'grazing' | 'behind' | 'mirror' | 'far' | 'general';

const identity = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];

function taskScene(eye: XYZ, n: number, lights: SceneLight[]): Scene {
  return {
    ambient: [0.1, 0.1, 0.1],
    material: { ka: [0.5, 0.5, 0.5], kd: [0.6, 0.6, 0.6], ks: [0.8, 0.8, 0.8], n },
    lights,
    camera: { eye, target: [0, 0, 0], up: Math.abs(eye[0]) + Math.abs(eye[2]) > 1e-9 ? [0, 1, 0] : [0, 0, -1] },
    model: [...identity],
    points: [{ position: [0, 0, 0], normal: [0, 1, 0] }],
    options: { specular: 'lecture', reflect: 'lecture' },
  };
}

const light = (i: number, position: XYZ, attenuation: XYZ = [1, 0, 0]): SceneLight => ({
  name: `Licht ${i + 1}`, position, Id: [0.8, 0.8, 0.8], Is: [0.8, 0.8, 0.8], attenuation,
});

/** The lecture's five lights around the point (0,0,0) with N = (0,1,0), eye at (2, 2, 1). */
export function lectureTask(): Task {
  const eye: XYZ = [2, 2, 1];
  return {
    id: 'lecture',
    scene: taskScene(eye, 16, [
      light(0, [0, 3, 0]),
      light(1, [3, 0.3, 0]),
      light(2, [0, -2, 1]),
      light(3, [-2, 2, -1.2]),
      light(4, [0, 12, 4], [1, 0.1, 0.02]),
    ]),
    kinds: ['headOn', 'grazing', 'behind', 'mirror', 'far'],
  };
}

const round = (x: number, step: number) => Math.round(x / step) * step;

/** A random task for a seed: the five kinds in a shuffled order, with edge cases (N·L = 0, n = 0). */
export function randomTask(seed: number): Task {
  const rnd = mulberry32(seed);
  const pick = <T>(xs: readonly T[]) => xs[Math.floor(rnd() * xs.length)];
  const theta = 0.3 + rnd() * 0.9, phi = rnd() * 2 * Math.PI, dist = 2 + Math.floor(rnd() * 4);
  const eye: XYZ = [round(dist * Math.sin(theta) * Math.cos(phi), 0.5), round(dist * Math.cos(theta), 0.5), round(dist * Math.sin(theta) * Math.sin(phi), 0.5)];
  if (eye[1] <= 0) eye[1] = 1;
  const n = pick([0, 1, 2, 4, 8, 16, 32, 64]);
  const kinds: LightKind[] = ['headOn', 'grazing', 'behind', 'mirror', 'far'];
  for (let i = kinds.length - 1; i > 0; i--) {
    const j = Math.floor(rnd() * (i + 1));
    [kinds[i], kinds[j]] = [kinds[j], kinds[i]];
  }
  const lights = kinds.map((kind, i) => {
    const d = 2 + Math.floor(rnd() * 3);
    const a = rnd() * 2 * Math.PI;
    switch (kind) {
      case 'headOn': return light(i, [0, d, 0]);
      // exactly in the tangent plane: N·L = 0
      case 'grazing': return light(i, [round(d * Math.cos(a), 0.5) || d, 0, round(d * Math.sin(a), 0.5)]);
      case 'behind': return light(i, [round(Math.cos(a), 0.5), -d, round(Math.sin(a), 0.5)]);
      case 'mirror': {
        // near the mirror image of the eye about N, so R·V is close to 1
        return light(i, [round(-eye[0] + 0.3 * (rnd() - 0.5), 0.1), eye[1], round(-eye[2] + 0.3 * (rnd() - 0.5), 0.1)]);
      }
      case 'far': return light(i, [round(4 * Math.cos(a), 1), 10 + Math.floor(rnd() * 6), round(4 * Math.sin(a), 1)], [1, pick([0.05, 0.1, 0.2]), pick([0.01, 0.02, 0.05])]);
      default: return light(i, [1, 1, 1]);
    }
  });
  return { id: seed, scene: taskScene(eye, n, lights), kinds };
}

export function taskFor(id: TaskId): Task {
  return id === 'lecture' ? lectureTask() : randomTask(id);
}

export interface Graded {
  diffuseOk: boolean;
  specularOk: boolean;
  expected: SolvedLight;
  /** message keys explaining a wrong answer */
  hints: string[];
}

/** Parses a decimal number typed with a comma or a point; NaN when it is not one. */
export function parseAnswer(text: string): number {
  const v = text.trim().replace(',', '.');
  return /^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(v) ? Number(v) : NaN;
}

export function solveTask(task: Task): SolvedLight[] {
  return solveScene(task.scene).points[0].lights;
}

export function grade(task: Task, answers: ReadonlyArray<{ diffuse: string; specular: string }>): Graded[] {
  const solved = solveTask(task);
  const n = task.scene.material.n;
  return solved.map((e, i) => {
    const a = answers[i] ?? { diffuse: '', specular: '' };
    const d = parseAnswer(a.diffuse), s = parseAnswer(a.specular);
    const hints: string[] = [];
    const diffuseOk = Math.abs(d - e.diffuseFactor) <= tolerance;
    const specularOk = Math.abs(s - e.specularFactor) <= tolerance;
    if (!diffuseOk) {
      if (!Number.isFinite(d)) hints.push('hint.notNumber');
      else if (e.NdotL < 0 && Math.abs(d - e.NdotL) <= tolerance) hints.push('hint.maxDiffuse');
      else if (Math.abs(d + e.NdotL) <= tolerance) hints.push('hint.lDirection');
      else hints.push('hint.diffuse');
    }
    if (!specularOk) {
      if (!Number.isFinite(s)) hints.push('hint.notNumber');
      else if (n !== 1 && Math.abs(s - Math.max(0, e.RdotV)) <= tolerance) hints.push('hint.power');
      else if (e.RdotV < 0 && Math.abs(s - Math.pow(Math.abs(e.RdotV), n)) <= tolerance) hints.push('hint.maxSpecular');
      else if (n === 0 && Math.abs(s) <= tolerance) hints.push('hint.zeroPower');
      else if (e.NdotL <= 0 && Math.abs(s) <= tolerance && e.specularFactor > tolerance) hints.push('hint.behind');
      else hints.push('hint.specular');
    }
    return { diffuseOk, specularOk, expected: e, hints };
  });
}

/** The worked solution for one light, in world coordinates (as the task is given). */
export function solutionSteps(task: Task, i: number) {
  const l = task.scene.lights[i];
  const P = task.scene.points[0].position, N = task.scene.points[0].normal;
  const L: XYZ = [0, 0, 0];
  const d = direction(L, P, l.position);
  const V: XYZ = [0, 0, 0];
  direction(V, P, task.scene.camera.eye);
  const R = reflectLecture([0, 0, 0], N, L);
  const solved = solveTask(task)[i];
  return { L, d, V, R: [...R], NdotL: solved.NdotL, RdotV: solved.RdotV, n: task.scene.material.n, diffuseFactor: solved.diffuseFactor, specularFactor: solved.specularFactor, fatt: solved.fatt };
}
