import { describe, expect, it } from 'vitest';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync, mkdirSync, truncateSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { run } from '../../../src/cli/main';

const dir = mkdtempSync(join(tmpdir(), 'phong-lab-cli-'));
const example = readFileSync('examples/reflection.json', 'utf8');

function cli(args: string[], stdin = ''): { code: number; out: string; err: string } {
  let out = '';
  let err = '';
  const code = run(args, { stdout: (t) => (out += t), stderr: (t) => (err += t), readStdin: () => stdin });
  return { code, out, err };
}

function file(name: string, content: string): string {
  const p = join(dir, name);
  writeFileSync(p, content);
  return p;
}

describe('phong-lab solve', () => {
  it('prints the solution as JSON, and reads standard input with -', () => {
    const r = cli(['solve', 'examples/reflection.json']);
    expect(r.code).toBe(0);
    expect(r.err).toBe('');
    const sol = JSON.parse(r.out);
    const light = sol.points[0].lights[0];
    expect(light.NdotL).toBeCloseTo(Math.SQRT1_2, 15);
    expect(light.diffuseFactor).toBeCloseTo(Math.SQRT1_2, 15);
    expect(light.flags).toEqual([]);
    expect(sol.points[0].flags).toEqual(['overexposed']);
    expect(Object.keys(light)).toEqual(['L', 'R', 'd', 'fatt', 'NdotL', 'RdotV', 'diffuseFactor', 'specularFactor', 'diffuse', 'specular', 'flags']);
    expect(Object.keys(sol.points[0])).toEqual(['position', 'N', 'V', 'ambient', 'lights', 'I', 'display', 'flags']);
    const viaStdin = cli(['solve', '-'], example);
    expect(viaStdin.out).toBe(r.out);
  });

  it('round-trips: the printed numbers are float64 values that parse back exactly', () => {
    const r = cli(['solve', 'examples/reflection.json']);
    const sol = JSON.parse(r.out);
    expect(JSON.stringify(JSON.parse(JSON.stringify(sol)))).toBe(JSON.stringify(sol));
    const I = sol.points[0].I;
    expect(I[0]).toBe(sol.points[0].ambient[0] + (sol.points[0].lights[0].diffuse[0] + sol.points[0].lights[0].specular[0]));
  });

  it('prints a German table by default and an English one with --lang en', () => {
    const de = cli(['solve', 'examples/reflection.json', '--table']);
    expect(de.code).toBe(0);
    expect(de.out).toContain('Punkt 1');
    expect(de.out).toContain('0,7071');
    expect(de.out).toContain('überbelichtet');
    const en = cli(['solve', '--table', '--lang', 'en', 'examples/reflection.json']);
    expect(en.out).toContain('Point 1');
    expect(en.out).toContain('0.7071');
    expect(en.out).toContain('overexposed');
  });

  it('bad scene content exits with 2 and lists every problem with its path', () => {
    const scene = JSON.parse(example);
    scene.lights[0].Id[2] = -0.5;
    scene.material.kd = [1, 1];
    const r = cli(['solve', file('bad.json', JSON.stringify(scene))]);
    expect(r.code).toBe(2);
    expect(r.out).toBe('');
    const lines = r.err.trim().split('\n');
    expect(lines).toContain(`${join(dir, 'bad.json')}: lights[0].Id[2]: must be a finite number >= 0, got -0.5`);
    expect(lines).toContain(`${join(dir, 'bad.json')}: material.kd: must be an array of 3 numbers, got an array of 2 items`);
  });

  it.each([
    ['missing.json', null, 'no such file'],
    ['empty.json', '', 'is empty'],
    ['notjson.json', 'hello', 'is not valid JSON: expected a value, found "h" at line 1, column 1'],
    ['trailing.json', '{"ambient": [1,2,3],}', 'trailing comma'],
    ['array.json', '[1, 2]', 'scene: must be an object'],
  ])('%s gives a clear message and status 2', (name, content, message) => {
    const path = content === null ? join(dir, name) : file(name, content);
    const r = cli(['solve', path]);
    expect(r.code).toBe(2);
    expect(r.err).toContain(message);
    expect(r.err).not.toMatch(/\n\s+at /); // no stack trace
  });

  it('refuses a file over 50 MB without reading it', () => {
    const p = file('huge.json', '');
    truncateSync(p, 50 * 1024 * 1024 + 1);
    const r = cli(['solve', p]);
    expect(r.code).toBe(2);
    expect(r.err).toMatch(/is too large \(50\.0 MB; at most 50 MB\)/);
  });

  it('a directory, a usage error and an unknown option are status 2 with a message', () => {
    mkdirSync(join(dir, 'sub'), { recursive: true });
    expect(cli(['solve', join(dir, 'sub')]).err).toContain('is a directory');
    expect(cli([]).code).toBe(2);
    expect(cli(['frobnicate']).err).toContain('unknown command "frobnicate"');
    expect(cli(['solve']).err).toContain('missing FILE');
    expect(cli(['solve', 'a', '--color']).err).toContain('unknown option "--color"');
    expect(cli(['solve', 'a', '--lang', 'fr']).err).toContain('--lang: must be de or en, got "fr"');
  });
});

/** A scene with `points` points on the unit sphere and `lights` lights (valid input for phong-lab solve). */
function bigScene(points: number, lights: number): string {
  const base = JSON.parse(example);
  base.lights = Array.from({ length: lights }, (_, i) => ({ position: [3 * Math.cos(i), 2, 3 * Math.sin(i) + 1], Id: [0.5, 0.4, 0.3], Is: [1, 1, 1], attenuation: [1, 0.01, 0.001] }));
  base.points = Array.from({ length: points }, (_, i) => {
    const z = 1 - (2 * (i + 0.5)) / points, r = Math.sqrt(1 - z * z), a = i * 2.399963;
    const n = [r * Math.cos(a), r * Math.sin(a), z];
    return { position: n, normal: n };
  });
  return JSON.stringify(base);
}

/** What formatJson wrote before it was written out directly: JSON.stringify, then each array of numbers joined onto one line. */
const formatJsonByRegex = (value: unknown) =>
  JSON.stringify(value, null, 2).replace(/\[\s+([-+\d.eE,\s]+?)\s+\]/g, (_, inner: string) => `[${inner.split(/,\s*/).join(', ')}]`);

describe('formatJson', () => {
  it('writes what JSON.stringify with two spaces and one-line number arrays wrote, for solutions and for odd values', async () => {
    const { formatJson } = await import('../../../src/cli/main');
    const { parseSceneText } = await import('../../../src/scene/validate');
    const { solveScene } = await import('../../../src/scene/solve');
    const parsed = parseSceneText(bigScene(50, 16));
    if (!parsed.ok) throw new Error(JSON.stringify(parsed.problems));
    const solution = solveScene(parsed.scene);
    expect(formatJson(solution)).toBe(formatJsonByRegex(solution));
    const odd = {
      empty: [], none: {}, nested: [[1, 2], [3, [4]]], mixed: [1, 'two', null, true, { a: [-0, 1e21, 1e-7, -2.5e-300] }],
      nonFinite: [NaN, Infinity, 1], skipped: undefined, fn: () => 1, inArray: [undefined, () => 1],
      'quote"key\n': 'line\nbreak "quoted" \u001b[31m', deep: { a: { b: { c: [0.1, 0.2, 0.30000000000000004] } } }, big: 1e300, neg: -1,
    };
    expect(formatJson(odd)).toBe(formatJsonByRegex(odd));
    // random trees of numbers, strings, arrays and objects
    let seed = 7;
    const rnd = () => ((seed = (Math.imul(seed, 1103515245) + 12345) >>> 0) / 2 ** 32);
    const tree = (depth: number): unknown => {
      const r = rnd();
      if (depth > 3 || r < 0.3) return rnd() < 0.5 ? (rnd() - 0.5) * 10 ** Math.floor(rnd() * 40 - 20) : rnd() < 0.5 ? `s${Math.floor(rnd() * 100)}` : rnd() < 0.5;
      if (r < 0.6) return Array.from({ length: Math.floor(rnd() * 5) }, () => (rnd() < 0.6 ? rnd() * 100 - 50 : tree(depth + 1)));
      return Object.fromEntries(Array.from({ length: Math.floor(rnd() * 5) }, (_, i) => [`k${i}`, tree(depth + 1)]));
    };
    for (let i = 0; i < 500; i++) {
      const v = tree(0);
      expect(formatJson(v)).toBe(formatJsonByRegex(v));
    }
  });
});

describe('the JSON written point by point', () => {
  it('is exactly the whole solution formatted at once, for 0, 1 and many points', async () => {
    const { formatJson, writeSolutionJson } = await import('../../../src/cli/main');
    const { parseSceneText } = await import('../../../src/scene/validate');
    const { solveScene } = await import('../../../src/scene/solve');
    for (const text of [example, bigScene(1, 1), bigScene(700, 5)]) {
      const parsed = parseSceneText(text);
      if (!parsed.ok) throw new Error(JSON.stringify(parsed.problems));
      const chunks: string[] = [];
      writeSolutionJson(parsed.scene, (t) => chunks.push(t));
      expect(chunks.join('')).toBe(`${formatJson(solveScene(parsed.scene))}\n`);
      // no points (scene files need one, but the writer does not rely on it): "points": [] as formatJson writes it
      const none: string[] = [];
      writeSolutionJson({ ...parsed.scene, points: [] }, (t) => none.push(t));
      expect(none.join('')).toBe(`${formatJson({ points: [] })}\n`);
      // written in pieces of about 64 KiB (a point more at most), not as one string
      for (const c of chunks) expect(c.length).toBeLessThan(65536 + 20_000);
      if (parsed.scene.points.length === 700) expect(chunks.length).toBeGreaterThan(10);
    }
  });
});

// each case starts npx and compiles the CLI with tsx: seconds on a cold or busy machine, so vitest's
// 5-second default is too tight (the subprocess has its own 60-second limit)
describe('npx phong-lab (the installed command)', { timeout: 90_000 }, () => {
  it('runs with no build step and prints only JSON on stdout', () => {
    const r = spawnSync('npx', ['--no-install', 'phong-lab', 'solve', '-'], { input: example, encoding: 'utf8', timeout: 60_000 });
    expect(r.status).toBe(0);
    expect(JSON.parse(r.stdout).points).toHaveLength(1);
  });

  it('streams 2·10⁴ points × 16 lights (130 MB of JSON) within a 64 MB heap', () => {
    // formatted at once, the solution's objects and its string alone need twice that: the old way ran out of memory
    const path = file('big.json', bigScene(20_000, 16));
    const r = spawnSync(process.execPath, ['--max-old-space-size=64', 'bin/phong-lab.mjs', 'solve', path], { encoding: 'utf8', timeout: 80_000, maxBuffer: 1 << 29 });
    expect(r.stderr).toBe('');
    expect(r.status).toBe(0);
    expect(r.stdout.length).toBeGreaterThan(1e8);
    const sol = JSON.parse(r.stdout);
    expect(sol.points).toHaveLength(20_000);
    expect(sol.points[19_999].lights).toHaveLength(16);
  });

  it('exits with 2 and the path on bad input', () => {
    const r = spawnSync('npx', ['--no-install', 'phong-lab', 'solve', '-'], { input: '{"ambient": 1}', encoding: 'utf8', timeout: 60_000 });
    expect(r.status).toBe(2);
    expect(r.stdout).toBe('');
    expect(r.stderr).toContain('stdin: ambient: must be an array of 3 numbers, got 1');
  });
});
