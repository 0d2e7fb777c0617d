import { describe, expect, it } from 'vitest';
import { grade, lectureTask, parseAnswer, randomTask, solutionSteps, solveTask, tolerance } from '../../../src/lesson/exercise';
import { isCorrect, questions } from '../../../src/lesson/quiz';
import { emptyProgress, loadProgress, progressKey, saveProgress } from '../../../src/lesson/progress';
import { validateScene } from '../../../src/scene/validate';

describe("the lecture's five-light task", () => {
  const task = lectureTask();
  const solved = solveTask(task);

  it('has a light for each lesson: head-on, grazing, behind, mirror direction, far and attenuated', () => {
    expect(solved[0].diffuseFactor).toBeCloseTo(1, 12);
    expect(solved[1].diffuseFactor).toBeGreaterThan(0);
    expect(solved[1].diffuseFactor).toBeLessThan(0.15);
    expect(solved[2].NdotL).toBeLessThan(0);
    expect(solved[2].diffuseFactor).toBe(0);
    expect(solved[3].RdotV).toBeGreaterThan(0.95);
    expect(solved[4].fatt).toBeLessThan(0.5);
  });

  it('grades right answers right (within the stated tolerance) and wrong ones with a hint', () => {
    const right = solved.map((s) => ({ diffuse: (s.diffuseFactor + tolerance * 0.8).toFixed(4), specular: s.specularFactor.toFixed(4) }));
    expect(grade(task, right).every((g) => g.diffuseOk && g.specularOk)).toBe(true);
    const wrong = solved.map((s) => ({ diffuse: s.NdotL.toFixed(4), specular: Math.max(0, s.RdotV).toFixed(4) }));
    const g = grade(task, wrong);
    expect(g[2].diffuseOk).toBe(false);
    expect(g[2].hints).toContain('hint.maxDiffuse');
    expect(g[0].specularOk).toBe(g[0].expected.specularFactor === Math.max(0, g[0].expected.RdotV));
    expect(g[3].hints).toContain('hint.power');
    expect(grade(task, [{ diffuse: 'x', specular: '' }])[0].hints).toContain('hint.notNumber');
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

  it('are valid scenes with finite answers, and include the edge cases', () => {
    let grazingExact = 0, nZero = 0, behindSpecular = 0;
    for (let seed = 1; seed <= 300; seed++) {
      const t = randomTask(seed);
      expect(validateScene(JSON.parse(JSON.stringify(t.scene))).ok).toBe(true);
      for (const s of solveTask(t)) {
        for (const v of [s.diffuseFactor, s.specularFactor, s.NdotL, s.RdotV, s.fatt]) expect(Number.isFinite(v)).toBe(true);
      }
      const k = t.kinds.indexOf('grazing');
      if (Math.abs(solveTask(t)[k].NdotL) < 1e-12) grazingExact++;
      if (t.scene.material.n === 0) nZero++;
      const b = t.kinds.indexOf('behind');
      if (solveTask(t)[b].specularFactor > 0) behindSpecular++;
    }
    expect(grazingExact).toBe(300);
    expect(nZero).toBeGreaterThan(10);
    expect(behindSpecular).toBeGreaterThan(10);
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
