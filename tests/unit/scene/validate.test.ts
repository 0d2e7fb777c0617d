import { describe, expect, it } from 'vitest';
import { didYouMean, duplicateKey, formatProblem, parseSceneText, quoteName, quoteText, validateScene } from '../../../src/scene/validate';
import { readFileSync } from 'node:fs';

function base(): Record<string, unknown> {
  return {
    ambient: [0.1, 0.1, 0.1],
    material: { ka: [1, 1, 1], kd: [0.8, 0.2, 0.2], ks: [1, 1, 1], n: 32 },
    lights: [
      { position: [-1, 1, 0], Id: [1, 1, 1], Is: [1, 1, 1] },
      { position: [2, 2, 2], Id: [1, 1, 1], Is: [1, 1, 1], attenuation: [1, 0.1, 0.01] },
    ],
    camera: { eye: [0, 0, 5], target: [0, 0, 0], up: [0, 1, 0] },
    points: [{ position: [0, 0, 0], normal: [0, 0, 1] }],
  };
}

function problems(scene: unknown): string[] {
  const r = validateScene(scene);
  if (r.ok) return [];
  return r.problems.map(formatProblem);
}

describe('validateScene', () => {
  it('accepts a valid scene and fills in the defaults', () => {
    const r = validateScene(base());
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.scene.lights[0].attenuation).toEqual([1, 0, 0]);
    expect(r.scene.lights[1].attenuation).toEqual([1, 0.1, 0.01]);
    expect(r.scene.model).toEqual([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
    expect(r.scene.options).toEqual({ specular: 'lecture', reflect: 'lecture' });
  });

  it('round-trips: a validated scene written as JSON validates to the same scene', () => {
    const r = validateScene(base());
    if (!r.ok) throw new Error('base scene invalid');
    const again = validateScene(JSON.parse(JSON.stringify(r.scene)));
    expect(again).toEqual(r);
  });

  it('accepts zero lights and optional names', () => {
    const s = base();
    s.lights = [];
    expect(problems(s)).toEqual([]);
    s.lights = [{ name: '<b>Lampe</b>', position: [0, 1, 0], Id: [1, 1, 1], Is: [1, 1, 1] }];
    const r = validateScene(s);
    expect(r.ok && r.scene.lights[0].name).toBe('<b>Lampe</b>');
  });

  it('names the path and the reason of a negative intensity', () => {
    const s = base();
    (s.lights as { Id: number[] }[])[1].Id = [1, 1, -0.5];
    expect(problems(s)).toEqual(['lights[1].Id[2]: must be a finite number >= 0, got -0.5']);
  });

  it('refuses 0 < n < 1 with its reason, and takes n = 0 and n ≥ 1', () => {
    for (const n of [0.5, 0.01, 1e-300, 0.999999]) {
      const scene = base();
      (scene.material as Record<string, unknown>).n = n;
      const found = problems(scene);
      expect(found, String(n)).toHaveLength(1);
      expect(found[0]).toMatch(/^material\.n: must be 0 or at least 1, got .*ill-conditioned/);
    }
    for (const n of [0, 1, 1.5, 1e6]) {
      const scene = base();
      (scene.material as Record<string, unknown>).n = n;
      expect(problems(scene), String(n)).toEqual([]);
    }
  });

  it('lists every problem, not just the first', () => {
    const s = base();
    (s.material as Record<string, unknown>).n = -1;
    s.ambient = [0.1, 0.1];
    (s.camera as Record<string, unknown>).up = 'up';
    const list = problems(s);
    expect(list).toContain('material.n: must be a finite number >= 0, got -1');
    expect(list).toContain('ambient: must be an array of 3 numbers, got an array of 2 items');
    expect(list).toContain('camera.up: must be an array of 3 numbers, got "up"');
    expect(list).toHaveLength(3);
  });

  it('rejects unknown keys with a did-you-mean hint', () => {
    const s = base();
    s.ambiant = s.ambient;
    delete s.ambient;
    const list = problems(s);
    expect(list[0]).toMatch(/^ambiant: unknown key \(did you mean "ambient"\?\)/);
    expect(list).toContain('ambient: is required');
    const t = base();
    (t.lights as Record<string, unknown>[])[0].attenuaton = [1, 0, 0];
    expect(problems(t)[0]).toMatch(/^lights\[0\]\.attenuaton: unknown key \(did you mean "attenuation"\?\)/);
  });

  it('treats __proto__ and constructor keys as unknown data, not as prototypes', () => {
    const s = JSON.parse('{"__proto__": {"polluted": 1}, "constructor": 1}');
    const list = problems(s);
    expect(list.some((p) => p.startsWith('__proto__: unknown key'))).toBe(true);
    expect(list.some((p) => p.startsWith('constructor: unknown key'))).toBe(true);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
  });

  it('catches degenerate cameras', () => {
    const s = base();
    s.camera = { eye: [1, 2, 3], target: [1, 2, 3], up: [0, 1, 0] };
    expect(problems(s)).toEqual(['camera.target: must differ from camera.eye (no view direction)']);
    s.camera = { eye: [0, 0, 5], target: [0, 0, 0], up: [0, 0, 2] };
    expect(problems(s)).toEqual(['camera.up: must not be parallel to the view direction (target - eye)']);
    s.camera = { eye: [0, 0, 5], target: [0, 0, 0], up: [0, 0, 0] };
    expect(problems(s)).toEqual(['camera.up: must not be the zero vector']);
  });

  it('catches non-finite numbers, wrong types, wrong lengths and counts', () => {
    const s = base();
    (s.points as Record<string, unknown>[])[0].position = [0, null, 0];
    expect(problems(s)).toEqual(['points[0].position[1]: must be a finite number, got null']);
    const t = JSON.parse(JSON.stringify(base()).replace('"n":32', '"n":1e400'));
    expect(problems(t)).toEqual(['material.n: must be a finite number, got Infinity']);
    const u = base();
    u.points = [];
    expect(problems(u)).toEqual(['points: must have 1 to 100000 entries, got 0']);
    const v = base();
    v.lights = Array.from({ length: 17 }, () => (base().lights as unknown[])[0]);
    expect(problems(v)).toEqual(['lights: must have 0 to 16 entries, got 17']);
    const w = base();
    w.model = [1, 2, 3];
    expect(problems(w)).toEqual(['model: must be an array of 16 numbers, got an array of 3 items']);
    const x = base();
    x.model = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 2];
    expect(problems(x)[0]).toMatch(/^model: must be an affine matrix/);
    const y = base();
    (y.lights as Record<string, unknown>[])[0].attenuation = [1, -0.1, 0];
    expect(problems(y)).toEqual(['lights[0].attenuation[1]: must be a finite number >= 0, got -0.1']);
    const z = base();
    z.options = { specular: 'blinn' };
    expect(problems(z)).toEqual(['options.specular: must be one of "lecture", "gated", got "blinn"']);
    expect(problems([])).toEqual(['scene: must be an object, got an array of 0 items']);
  });

  it('caps the number of listed problems', () => {
    const s = base();
    s.points = Array.from({ length: 500 }, () => ({ position: [0, 0], normal: [0, 0, 1] }));
    const list = problems(s);
    expect(list).toHaveLength(51);
    expect(list[50]).toBe('scene: ... and 450 more problems');
  });
});

describe('parseSceneText', () => {
  it('reports empty text, invalid JSON with its line and column, and oversize text', () => {
    const empty = parseSceneText('  \n');
    expect(!empty.ok && empty.problems[0].message).toBe('is empty: expected a JSON object');
    const bad = parseSceneText('{\n  "ambient": [1, 2,]\n}');
    expect(!bad.ok && bad.problems[0].message).toMatch(/^is not valid JSON: .* at line 2, column \d+$/);
    const huge = parseSceneText(' '.repeat(50 * 1024 * 1024 + 1));
    expect(!huge.ok && huge.problems[0].message).toMatch(/^is too large/);
  });

  it('parses a valid file', () => {
    expect(parseSceneText(JSON.stringify(base())).ok).toBe(true);
  });
});

describe('didYouMean', () => {
  it('suggests near keys only', () => {
    expect(didYouMean('Kd', ['ka', 'kd', 'ks'])).toBe('kd');
    expect(didYouMean('positon', ['position', 'Id'])).toBe('position');
    expect(didYouMean('banana', ['position', 'Id'])).toBeUndefined();
  });
});

describe('hostile scene text', () => {
  const base = JSON.parse(readFileSync('examples/reflection.json', 'utf8'));
  it('rejects a key given twice, with its path, at any depth', () => {
    const text = JSON.stringify(base).replace('"n":', '"n": -5, "n":');
    const r = parseSceneText(text);
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.problems.map(formatProblem)).toEqual(['material.n: is given twice (only one value is allowed)']);
    expect(duplicateKey('{"a": [{"b": 1}, {"c": {"d": "x\\"}, \\"d\\": 1", "e": 2}}]}')).toBe(null);
    expect(duplicateKey('{"a": [{"b": 1}, {"c": {"d": 1, "d": 2}}]}')).toBe('a[1].c.d');
    expect(duplicateKey('{"x y": {"k": 1, "k": 2}}')).toBe('["x y"].k');
    // the same key in sibling objects is no duplicate
    expect(duplicateKey('[{"a": 1}, {"a": 2}]')).toBe(null);
  });
  it('drops a byte-order mark', () => {
    expect(parseSceneText(`\ufeff${JSON.stringify(base)}`).ok).toBe(true);
  });
  it('quotes keys and values with control characters escaped', () => {
    const r = parseSceneText(JSON.stringify({ ...base, 'a\nb\u001b[31m\u202e': 1, ambient: 'x\ny' }));
    expect(r.ok).toBe(false);
    if (!r.ok) {
      const text = r.problems.map(formatProblem).join('\n');
      expect(text.split('\n')).toHaveLength(r.problems.length);
      expect(text).not.toMatch(/[\u0000-\u0008\u000b-\u001f\u202e]/);
      expect(text).toContain('["a\\nb\\x1b[31m\\u202e"]: unknown key');
      expect(text).toContain('got "x\\ny"');
    }
    expect(quoteText('x'.repeat(100), 10)).toBe(`"${'x'.repeat(10)}…"`);
    expect(quoteName('plain/file.json')).toBe('plain/file.json');
    expect(quoteName('bad\rname')).toBe('"bad\\rname"');
  });
  it('lists 50 of 10⁵ unknown keys with suggestions, counts the rest, and suggests nothing for a huge key', () => {
    const many: Record<string, unknown> = { ...base };
    for (let i = 0; i < 100_000; i++) many[`ambiant${i}`] = 1;
    const r = parseSceneText(JSON.stringify(many));
    expect(r.ok).toBe(false);
    if (!r.ok) {
      expect(r.problems).toHaveLength(51);
      expect(r.problems[50].message).toBe('... and 99950 more problems');
    }
    expect(didYouMean('a'.repeat(1000), ['ambient'])).toBeUndefined();
    expect(didYouMean('ambiant', ['ambient', 'material'])).toBe('ambient');
  });
});

describe('duplicateKey deep down', () => {
  it('names a duplicate 10⁵ levels deep without recursion', () => {
    const depth = 100_000;
    const text = `${'['.repeat(depth)}{"a": 1, "a": 2}${']'.repeat(depth)}`;
    expect(duplicateKey(text)).toBe(`${'[0]'.repeat(depth)}.a`);
  });
});
