/**
 * The lecture's exercise: "compute the factors of the diffuse and the
 * specular part for light sources 1 to 5". A task is a surface point with
 * its normal, the eye, n and five lights; the lecture's own task and seeded
 * random ones. Grading and the worked solution use src/math only.
 */
import { solveScene, type SolvedLight } from '../scene/solve';
import type { SceneLight, XYZ } from '../scene/types';
import { reflectLecture } from '../math/reflect';
import { direction } from '../math/vec3';
import { mulberry32 } from './random';
import { lectureTask, light, taskScene, type LightKind, type Task, type TaskId } from '../scene/lecture-task';

export { lectureTask, type LightKind, type Task, type TaskId } from '../scene/lecture-task';

/** Absolute tolerance for entered answers (factors lie in [0, 1]; f_att, a light's share and I are given to three places). */
export const tolerance = 0.005;

/**
 * What each kind of light must give, so that every answer tests something:
 * no factor is 0 or 1 (typing a guess does not pass) except for the light
 * behind the surface, whose point is exactly that both are 0; the specular
 * factors spread over the range; the far light is visibly attenuated.
 */
export const kindRanges: Record<LightKind, { diffuse: [number, number]; specular: [number, number]; d?: [number, number]; fatt?: [number, number] }> = {
  headOn: { diffuse: [0.8, 0.98], specular: [0.02, 0.4] },
  grazing: { diffuse: [0.05, 0.3], specular: [0.02, 0.5] },
  behind: { diffuse: [0, 0], specular: [0, 0] },
  mirror: { diffuse: [0.3, 0.9], specular: [0.6, 0.97] },
  far: { diffuse: [0.2, 0.8], specular: [0.15, 0.85], d: [8, 14], fatt: [0.1, 0.7] },
};

/** Whether a solved light has the qualities of its kind (the behind light also needs R·V < 0, so both answers are 0 for a reason). */
export function fitsKind(kind: LightKind, s: SolvedLight): boolean {
  const r = kindRanges[kind];
  const within = (x: number, [lo, hi]: [number, number]) => x >= lo && x <= hi;
  if (kind === 'behind') return s.NdotL <= -0.2 && s.RdotV <= -0.1;
  return within(s.diffuseFactor, r.diffuse) && within(s.specularFactor, r.specular) && (!r.d || within(s.d, r.d)) && (!r.fatt || within(s.fatt, r.fatt));
}

const round = (x: number, step: number) => Math.round(x / step) * step;

/**
 * A random task for a seed: the five kinds in a shuffled order, each light
 * drawn (from the seed alone) until it has its kind's qualities; a setting in
 * which some kind cannot be met draws a new eye and n.
 */
export function randomTask(seed: number): Task {
  const rnd = mulberry32(seed);
  const pick = <T>(xs: readonly T[]) => xs[Math.floor(rnd() * xs.length)];
  const span = (lo: number, hi: number) => lo + rnd() * (hi - lo);
  const kinds: LightKind[] = ['headOn', 'grazing', 'behind', 'mirror', 'far'];
  for (let i = kinds.length - 1; i > 0; i--) {
    const j = Math.floor(rnd() * (i + 1));
    [kinds[i], kinds[j]] = [kinds[j], kinds[i]];
  }
  let last: Task | null = null;
  for (let attempt = 0; attempt < 200; attempt++) {
    const P: XYZ = [round(span(-1, 1), 0.5) + 0, 0, round(span(-1, 1), 0.5) + 0];
    const theta = span(0.5, 1.1), phi = span(0, 2 * Math.PI), dist = 2 + Math.floor(rnd() * 3);
    const eye: XYZ = [P[0] + round(dist * Math.sin(theta) * Math.cos(phi), 0.5), round(dist * Math.cos(theta), 0.5), P[2] + round(dist * Math.sin(theta) * Math.sin(phi), 0.5)];
    if (eye[1] < 1) eye[1] = 1;
    const n = pick([4, 8, 16, 32]);
    // the mirror direction of V about N = (0, 1, 0): where a light gives the highlight
    const v = [eye[0] - P[0], eye[1] - P[1], eye[2] - P[2]];
    const vl = Math.hypot(v[0], v[1], v[2]);
    const mirror = [-v[0] / vl, v[1] / vl, -v[2] / vl];
    const candidate = (kind: LightKind, i: number): SceneLight => {
      const a = span(0, 2 * Math.PI);
      switch (kind) {
        case 'headOn': return light(i, [P[0] + round(span(-1.5, 1.5), 0.5), round(span(2, 4), 0.5), P[2] + round(span(-1.5, 1.5), 0.5)]);
        case 'grazing': {
          const r = span(2, 4);
          return light(i, [P[0] + round(r * Math.cos(a), 0.5), round(span(0.5, 1), 0.5), P[2] + round(r * Math.sin(a), 0.5)]);
        }
        case 'behind': return light(i, [P[0] + round(span(-2, 2), 0.5), -round(span(1, 3), 0.5), P[2] + round(span(-2, 2), 0.5)]);
        case 'mirror': {
          const r = span(2.5, 4);
          return light(i, [0, 1, 2].map((k) => round(P[k] + r * mirror[k] + span(-0.6, 0.6), 0.5) + 0) as XYZ);
        }
        case 'far': {
          const r = span(8, 13);
          const pos = [0, 1, 2].map((k) => round(P[k] + r * mirror[k] + span(-3, 3), 1) + 0) as XYZ;
          return light(i, pos, [1, pick([0.05, 0.1]), pick([0.01, 0.02])]);
        }
      }
    };
    const lights: SceneLight[] = [];
    let ok = true;
    for (let i = 0; i < kinds.length && ok; i++) {
      ok = false;
      for (let tries = 0; tries < 150; tries++) {
        const l = candidate(kinds[i], i);
        const s = solveScene({ ...taskScene(P, eye, n, [l]) }).points[0].lights[0];
        if (fitsKind(kinds[i], s)) {
          lights.push(l);
          ok = true;
          break;
        }
      }
    }
    last = { id: seed, scene: taskScene(P, eye, n, lights), kinds };
    if (ok) return last;
  }
  // not reached for any seed tested (tests/unit/lesson: 1000 seeds); a task with fewer lights rather than none
  return { ...last!, kinds: kinds.slice(0, last!.scene.lights.length) };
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

/**
 * The answers a typical mistake gives for one light, computed from the task
 * (float64, src/math): a typed answer that equals one of them (within the
 * tolerance) while the right answer is different gets that mistake's hint.
 * Ordered: the first model that explains an answer names it.
 */
export function mistakeModels(task: Task, i: number, solved: readonly SolvedLight[] = solveTask(task)): { diffuse: Array<[string, number]>; specular: Array<[string, number]> } {
  const e = solved[i];
  const l = task.scene.lights[i];
  const P = task.scene.points[0].position, N = task.scene.points[0].normal;
  const n = task.scene.material.n;
  const V: XYZ = [0, 0, 0];
  direction(V, P, task.scene.camera.eye);
  // as a calculator gives it: no clamp to 1 (an unnormalised vector gives a huge number)
  const raw = (x: number) => (n === 0 ? 1 : Math.pow(Math.max(0, x), n));
  const spec = (R: ArrayLike<number>) => raw(R[0] * V[0] + R[1] * V[1] + R[2] * V[2]);
  const toLight = [l.position[0] - P[0], l.position[1] - P[1], l.position[2] - P[2]];
  // L not normalised: N·(p_L − P), and R built from it
  const NdotLu = N[0] * toLight[0] + N[1] * toLight[1] + N[2] * toLight[2];
  const Ru = N.map((c, k) => 2 * c * NdotLu - toLight[k]);
  // the light's position taken as the direction (P not subtracted)
  const Lw: XYZ = [0, 0, 0];
  direction(Lw, [0, 0, 0], l.position);
  const NdotLw = N[0] * Lw[0] + N[1] * Lw[1] + N[2] * Lw[2];
  const Rw = reflectLecture([0, 0, 0], N, Lw);
  // the angle in degrees put into a cosine that expects radians, or radians into one that expects degrees
  const theta = Math.acos(Math.max(-1, Math.min(1, e.NdotL))), alpha = Math.acos(Math.max(-1, Math.min(1, e.RdotV)));
  const deg = 180 / Math.PI;
  return {
    diffuse: [
      ['hint.maxDiffuse', e.NdotL],
      ['hint.lDirection', -e.NdotL],
      ['hint.fattIncluded', e.fatt * e.diffuseFactor],
      ['hint.unnormalisedL', NdotLu],
      ['hint.lightAsDirection', Math.max(0, NdotLw)],
      ['hint.degRad', Math.cos(theta * deg)],
      ['hint.degRad', Math.cos(theta / deg)],
    ],
    specular: [
      ['hint.power', Math.max(0, e.RdotV)],
      ['hint.maxSpecular', Math.pow(Math.abs(e.RdotV), n)],
      ['hint.fattIncluded', e.fatt * e.specularFactor],
      ['hint.reflectSign', raw(-e.RdotV)],
      ['hint.NdotLForSpecular', raw(e.NdotL)],
      ['hint.unnormalisedL', spec(Ru)],
      ['hint.lightAsDirection', spec(Rw)],
      ['hint.degRad', Math.pow(Math.max(0, Math.cos(alpha * deg)), n)],
      ['hint.degRad', Math.pow(Math.max(0, Math.cos(alpha / deg)), n)],
      ['hint.zeroPower', 0],
    ],
  };
}

/** The first mistake that explains a wrong answer, or the generic hint. */
function explain(value: number, expected: number, models: Array<[string, number]>, generic: string): string {
  if (!Number.isFinite(value)) return 'hint.notNumber';
  for (const [key, wrong] of models) {
    if (Number.isFinite(wrong) && Math.abs(wrong - expected) > tolerance && Math.abs(value - wrong) <= tolerance) return key;
  }
  return generic;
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
    const models = mistakeModels(task, i, solved);
    if (!diffuseOk) hints.push(explain(d, e.diffuseFactor, models.diffuse, 'hint.diffuse'));
    if (!specularOk) {
      // x⁰ = 1 only matters with n = 0, which the tasks no longer use; kept for scenes a lecturer makes
      const specModels = models.specular.filter(([k]) => k !== 'hint.zeroPower' || n === 0);
      const hint = explain(s, e.specularFactor, specModels, 'hint.specular');
      hints.push(hint === 'hint.specular' && e.NdotL <= 0 && Math.abs(s) <= tolerance && e.specularFactor > tolerance ? 'hint.behind' : hint);
    }
    return { diffuseOk, specularOk, expected: e, hints: [...new Set(hints)] };
  });
}

/** The index of the task's far, attenuated light (the one asked for f_att and its share), or -1. */
export function farLight(task: Task): number {
  return task.kinds.indexOf('far');
}

export interface ExtraAnswers { fatt: string; share: string; total: string }

export interface GradedExtra {
  /** f_att of the far light, its share f_att·(I_d·k_d·max(0, N·L) + I_s·k_s·max(0, R·V)^n), and I at the point */
  fatt: { ok: boolean; expected: number; hint: string | null };
  share: { ok: boolean; expected: number; hint: string | null };
  total: { ok: boolean; expected: number; hint: string | null };
}

/** The far light's share of I and the whole I, one number each (the task's intensities and coefficients are grey). */
export function extraAnswers(task: Task, point = solveScene(task.scene).points[0]): { fatt: number; share: number; total: number; ambient: number; shares: number[] } {
  // the solver's diffuse and specular parts already carry f_att
  const shares = point.lights.map((l) => l.diffuse[0] + l.specular[0]);
  const k = farLight(task);
  return { fatt: k >= 0 ? point.lights[k].fatt : NaN, share: k >= 0 ? shares[k] : NaN, total: point.I[0], ambient: point.ambient[0], shares };
}

export function gradeExtra(task: Task, answers: ExtraAnswers): GradedExtra {
  const point = solveScene(task.scene).points[0];
  const x = extraAnswers(task, point);
  const k = farLight(task);
  const far = k >= 0 ? point.lights[k] : null;
  const l = k >= 0 ? task.scene.lights[k] : null;
  const one = (text: string, expected: number, models: Array<[string, number]>, generic: string) => {
    const v = parseAnswer(text);
    const ok = Math.abs(v - expected) <= tolerance;
    return { ok, expected, hint: ok ? null : explain(v, expected, models, generic) };
  };
  const fattModels: Array<[string, number]> = far && l ? [
    // 1/(c1 + c2·d + c3·d²) with d² and d swapped, or with the distance squared twice
    ['hint.fattForm', 1 / (l.attenuation[0] + l.attenuation[1] * far.d * far.d + l.attenuation[2] * far.d)],
    ['hint.fattForm', l.attenuation[0] + l.attenuation[1] * far.d + l.attenuation[2] * far.d * far.d],
  ] : [];
  const shareModels: Array<[string, number]> = far ? [
    ['hint.shareNoFatt', (far.diffuse[0] + far.specular[0]) / far.fatt],
    ['hint.shareOnlyDiffuse', far.diffuse[0]],
    ['hint.shareFactors', far.fatt * (far.diffuseFactor + far.specularFactor)],
  ] : [];
  const totalModels: Array<[string, number]> = [
    ['hint.totalNoAmbient', x.total - x.ambient],
    ['hint.totalNoFatt', point.ambient[0] + point.lights.reduce((a, li) => a + (li.fatt > 0 ? (li.diffuse[0] + li.specular[0]) / li.fatt : 0), 0)],
  ];
  return {
    fatt: one(answers.fatt, x.fatt, fattModels, 'hint.fatt'),
    share: one(answers.share, x.share, shareModels, 'hint.share'),
    total: one(answers.total, x.total, totalModels, 'hint.total'),
  };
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
