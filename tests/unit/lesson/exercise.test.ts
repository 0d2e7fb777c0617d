import { describe, expect, it } from 'vitest';
import { extraAnswers, farLight, fitsKind, grade, gradeExtra, lectureTask, mistakeModels, parseAnswer, randomTask, solutionSteps, solveTask, tolerance } from '../../../src/lesson/exercise';
import { presets } from '../../../src/scene/presets';
import { run } from '../../../src/cli/main';

const sub = (a: readonly number[], b: readonly number[]) => a.map((x, i) => x - b[i]);
const dot = (a: readonly number[], b: readonly number[]) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const norm = (a: readonly number[]) => {
  const l = Math.hypot(a[0], a[1], a[2]);
  return a.map((x) => x / l);
};
import { isCorrect, questions } from '../../../src/lesson/quiz';
import { emptyProgress, loadProgress, progressKey, saveProgress } from '../../../src/lesson/progress';
import { validateScene } from '../../../src/scene/validate';

const typed = (x: number) => x.toFixed(4).replace('.', ',');

describe("the lecture's five-light task", () => {
  const task = lectureTask();
  const solved = solveTask(task);

  it('has a light for each lesson, and no answer a guess of 0 or 1 passes except for the light behind the surface', () => {
    expect(task.kinds).toEqual(['headOn', 'grazing', 'behind', 'mirror', 'far']);
    solved.forEach((s, i) => expect(fitsKind(task.kinds[i], s), task.kinds[i]).toBe(true));
    solved.forEach((s, i) => {
      for (const v of [s.diffuseFactor, s.specularFactor]) {
        if (task.kinds[i] === 'behind') expect(v).toBe(0);
        else {
          expect(Math.abs(v), `light ${i + 1}`).toBeGreaterThan(10 * tolerance);
          expect(Math.abs(1 - v), `light ${i + 1}`).toBeGreaterThan(10 * tolerance);
        }
      }
    });
    // the specular factors spread over the range, not all near 0
    const spec = solved.map((s) => s.specularFactor).filter((v) => v > 0).sort((x, y) => x - y);
    expect(spec).toHaveLength(4);
    expect(spec[3] - spec[0]).toBeGreaterThan(0.6);
    // only the far light is attenuated, and visibly
    expect(solved.map((s) => s.fatt < 1)).toEqual([false, false, false, false, true]);
    expect(solved[4].fatt).toBeLessThan(0.5);
  });

  it('is the preset "Übung: fünf Lichtquellen", and phong-lab solve of that preset is the answer key', () => {
    expect(presets.fiveLights()).toEqual(task.scene);
    let out = '';
    const code = run(['solve', '-'], { stdout: (t) => (out += t), stderr: () => {}, readStdin: () => JSON.stringify(presets.fiveLights()) });
    expect(code).toBe(0);
    const key = JSON.parse(out).points[0];
    key.lights.forEach((l: { diffuseFactor: number; specularFactor: number; fatt: number }, i: number) => {
      expect(l.diffuseFactor).toBe(solved[i].diffuseFactor);
      expect(l.specularFactor).toBe(solved[i].specularFactor);
      expect(l.fatt).toBe(solved[i].fatt);
    });
    expect(key.I[0]).toBe(extraAnswers(task).total);
  });

  it('grades right answers right (within the stated tolerance), typed with a comma', () => {
    const right = solved.map((s) => ({ diffuse: typed(s.diffuseFactor + tolerance * 0.8), specular: typed(s.specularFactor) }));
    expect(grade(task, right).every((g) => g.diffuseOk && g.specularOk && g.hints.length === 0)).toBe(true);
    const x = extraAnswers(task);
    const g = gradeExtra(task, { fatt: typed(x.fatt), share: typed(x.share), total: typed(x.total) });
    expect([g.fatt.ok, g.share.ok, g.total.ok]).toEqual([true, true, true]);
    // the share and I agree with the equation: I = I_a·k_a + Σ shares
    expect(x.total).toBeCloseTo(x.ambient + x.shares.reduce((a, b) => a + b, 0), 14);
    expect(grade(task, [{ diffuse: 'x', specular: '' }])[0].hints).toContain('hint.notNumber');
  });

  it('names each typical mistake when its answer is typed', () => {
    const P = task.scene.points[0].position, eye = task.scene.camera.eye, n = task.scene.material.n;
    const V = norm(sub(eye, P));
    const cases: Array<[number, 'diffuse' | 'specular', number, string]> = [];
    solved.forEach((s, i) => {
      const l = task.scene.lights[i];
      const Lu = sub(l.position, P);
      const Lw = norm(l.position);
      const Ru = [-Lu[0], Lu[1], -Lu[2]], Rw = [-Lw[0], Lw[1], -Lw[2]]; // 2N(N·L) − L with N = (0, 1, 0)
      const pow = (x: number) => Math.pow(Math.max(0, x), n);
      cases.push(
        [i, 'diffuse', s.fatt * s.diffuseFactor, 'hint.fattIncluded'],
        [i, 'specular', s.fatt * s.specularFactor, 'hint.fattIncluded'],
        // reflect(L, N) instead of reflect(−L, N): R comes out negated
        [i, 'specular', pow(-s.RdotV), 'hint.reflectSign'],
        [i, 'specular', pow(s.NdotL), 'hint.NdotLForSpecular'],
        [i, 'specular', Math.max(0, s.RdotV), 'hint.power'],
        [i, 'diffuse', Math.cos((Math.acos(s.NdotL) * 180) / Math.PI), 'hint.degRad'],
        [i, 'diffuse', Lu[1], 'hint.unnormalisedL'],
        [i, 'specular', pow(dot(Ru, V)), 'hint.unnormalisedL'],
        [i, 'diffuse', Math.max(0, Lw[1]), 'hint.lightAsDirection'],
        [i, 'specular', pow(dot(Rw, V)), 'hint.lightAsDirection'],
      );
    });
    const named = new Set<string>();
    for (const [i, field, value, hint] of cases) {
      const right = field === 'diffuse' ? solved[i].diffuseFactor : solved[i].specularFactor;
      if (Math.abs(value - right) <= tolerance) continue; // this light cannot tell this mistake from the right answer
      const answers = solved.map((s) => ({ diffuse: typed(s.diffuseFactor), specular: typed(s.specularFactor) }));
      answers[i][field] = typed(value);
      const g = grade(task, answers)[i];
      expect(field === 'diffuse' ? g.diffuseOk : g.specularOk, `${hint} at light ${i + 1}`).toBe(false);
      // another mistake may give the same number here; then either name is right
      const models = mistakeModels(task, i)[field].filter(([, w]) => Math.abs(w - value) <= tolerance).map(([k]) => k);
      expect(models, `${hint} at light ${i + 1}`).toContain(hint);
      expect(g.hints).toContain(models[0]);
      if (models[0] === hint) named.add(hint);
    }
    // every mistake is named by its own hint for at least one light of the lecture's task
    expect([...named].sort()).toEqual(['hint.degRad', 'hint.fattIncluded', 'hint.lightAsDirection', 'hint.NdotLForSpecular', 'hint.power', 'hint.reflectSign', 'hint.unnormalisedL'].sort());
  });

  it('names the mistakes in f_att, the share and I', () => {
    const x = extraAnswers(task), far = solved[farLight(task)], c = task.scene.lights[farLight(task)].attenuation;
    const right = { fatt: typed(x.fatt), share: typed(x.share), total: typed(x.total) };
    const hintFor = (field: keyof typeof right, value: number) => gradeExtra(task, { ...right, [field]: typed(value) })[field].hint;
    expect(hintFor('fatt', c[0] + c[1] * far.d + c[2] * far.d ** 2)).toBe('hint.fattForm');
    expect(hintFor('fatt', 0.9)).toBe('hint.fatt');
    // the solver's diffuse and specular parts carry f_att already
    expect(x.share).toBeCloseTo(far.fatt * (0.5 * 0.6 * far.diffuseFactor + 0.5 * 0.4 * far.specularFactor), 14);
    expect(hintFor('share', x.share / far.fatt)).toBe('hint.shareNoFatt');
    expect(hintFor('share', far.diffuse[0])).toBe('hint.shareOnlyDiffuse');
    expect(hintFor('share', far.fatt * (far.diffuseFactor + far.specularFactor))).toBe('hint.shareFactors');
    expect(hintFor('total', x.total - x.ambient)).toBe('hint.totalNoAmbient');
    expect(hintFor('total', x.ambient + solved.reduce((a, l) => a + (l.diffuse[0] + l.specular[0]) / l.fatt, 0))).toBe('hint.totalNoFatt');
    expect(hintFor('total', x.total + 0.3)).toBe('hint.total');
    expect(gradeExtra(task, { ...right, total: 'abc' }).total.hint).toBe('hint.notNumber');
  });

  it('accepts a decimal comma', () => {
    expect(parseAnswer('0,25')).toBe(0.25);
    expect(parseAnswer(' .5 ')).toBe(0.5);
    expect(Number.isNaN(parseAnswer('1/2'))).toBe(true);
  });

  it('gives a worked solution whose numbers are the core\'s', () => {
    const st = solutionSteps(task, 3);
    expect(st.NdotL).toBe(solved[3].NdotL);
    expect(Math.hypot(...st.L)).toBeCloseTo(1, 14);
    expect(st.R[1]).toBeCloseTo(st.NdotL, 14); // R·N = L·N
  });
});

describe('random tasks', () => {
  it('are the same for the same seed and differ between seeds', () => {
    expect(randomTask(42)).toEqual(randomTask(42));
    expect(JSON.stringify(randomTask(42).scene)).not.toBe(JSON.stringify(randomTask(43).scene));
  });

  it('over 1000 seeds: valid scenes, every light of its kind, and never all specular answers within the tolerance of 0', () => {
    for (let seed = 1; seed <= 1000; seed++) {
      const t = randomTask(seed);
      expect(t.scene.lights, `seed ${seed}`).toHaveLength(5);
      expect(validateScene(JSON.parse(JSON.stringify(t.scene))).ok).toBe(true);
      const solved = solveTask(t);
      solved.forEach((s, i) => {
        for (const v of [s.diffuseFactor, s.specularFactor, s.NdotL, s.RdotV, s.fatt]) expect(Number.isFinite(v)).toBe(true);
        expect(fitsKind(t.kinds[i], s), `seed ${seed}, ${t.kinds[i]}`).toBe(true);
      });
      expect(solved.filter((s) => s.specularFactor > tolerance).length, `seed ${seed}`).toBeGreaterThanOrEqual(4);
      expect(Number.isFinite(extraAnswers(t).total)).toBe(true);
    }
  });
});

describe('quizzes', () => {
  it('every question has at least one right choice, and isCorrect needs exactly the right set', () => {
    for (const q of questions) {
      const right = q.choices.filter((c) => c.correct).map((c) => c.id);
      expect(right.length).toBeGreaterThan(0);
      if (!q.multiple) expect(right).toHaveLength(1);
      expect(isCorrect(q, right)).toBe(true);
      expect(isCorrect(q, [...right, q.choices.find((c) => !c.correct)!.id])).toBe(false);
    }
  });
});

describe('progress storage', () => {
  class MemoryStorage {
    data = new Map<string, string>();
    getItem(k: string) { return this.data.get(k) ?? null; }
    setItem(k: string, v: string) { this.data.set(k, v); }
    removeItem(k: string) { this.data.delete(k); }
    clear() { this.data.clear(); }
    key() { return null; }
    get length() { return this.data.size; }
  }

  it('round-trips and ignores corrupt or old data with a notice', () => {
    const s = new MemoryStorage() as unknown as Storage;
    const p = emptyProgress();
    p.quizzes.light = true;
    p.exercises.lecture = [[true, false]];
    expect(saveProgress(p, s)).toBe(true);
    expect(loadProgress(s)).toEqual({ progress: p, notice: 'none' });
    for (const bad of ['{not json', '{"version":0,"exercises":{},"quizzes":{}}', '{"version":1,"exercises":{"a":[[1,2]]},"quizzes":{}}', '[]', '{"version":1,"exercises":{},"quizzes":{"__proto__":"x"}}']) {
      s.setItem(progressKey, bad);
      expect(loadProgress(s)).toEqual({ progress: emptyProgress(), notice: 'corrupt' });
    }
    expect(loadProgress(undefined).notice).toBe('unavailable');
  });
});
