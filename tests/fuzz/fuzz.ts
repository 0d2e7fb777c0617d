/**
 * Fuzzing every way data gets in: scene JSON, the URL state, OBJ files,
 * stored progress, number fields. Seeded (fast-check), so a failure is
 * reproducible. Each input must either load or give named problems; none may
 * throw, hang (each parse is timed), or yield NaN in what loads.
 * `npm test` runs 10^3 inputs per parser, `npm run fuzz` 10^5.
 */
import fc from 'fast-check';
import { parseObj } from '../../src/mesh/obj';
import { parseSceneText, validateScene } from '../../src/scene/validate';
import { presets } from '../../src/scene/presets';
import { decodeState, encodeState } from '../../src/ui/permalink';
import { presetState } from '../../src/ui/state';
import { loadProgress, progressKey } from '../../src/lesson/progress';
import { parseAnswer } from '../../src/lesson/exercise';

export interface FuzzReport {
  parser: string;
  inputs: number;
  loaded: number;
  rejected: number;
  slowestMs: number;
}

const maxMs = 250;

function allFinite(v: unknown, depth = 0): boolean {
  if (depth > 50) return true;
  if (typeof v === 'number') return Number.isFinite(v);
  if (Array.isArray(v)) return v.every((x) => allFinite(x, depth + 1));
  if (v && typeof v === 'object') return Object.values(v).every((x) => allFinite(x, depth + 1));
  return true;
}

/** A JSON value mutated in one place: a number changed, a key dropped, added or retyped. */
function mutate(value: unknown, rnd: () => number): unknown {
  const weird = [NaN, Infinity, -1, -0, 1e308, 1e-320, 0, 2 ** 53, '1', null, true, [], {}, '<script>alert(1)</script>', '__proto__', [1, 2], [1, 2, 3, 4]];
  const pick = <T>(xs: readonly T[]) => xs[Math.floor(rnd() * xs.length)];
  if (Array.isArray(value)) {
    const copy = value.map((x) => (rnd() < 0.3 ? mutate(x, rnd) : x));
    if (rnd() < 0.1) copy.pop();
    if (rnd() < 0.1) copy.push(pick(weird));
    return copy;
  }
  if (value && typeof value === 'object') {
    const out: Record<string, unknown> = {};
    for (const [k, v] of Object.entries(value)) {
      if (rnd() < 0.05) continue;
      out[rnd() < 0.03 ? `${k}x` : k] = rnd() < 0.3 ? mutate(v, rnd) : v;
    }
    if (rnd() < 0.05) out[pick(['__proto__', 'constructor', 'extra', 'lights'])] = pick(weird);
    return out;
  }
  return rnd() < 0.5 ? pick(weird) : typeof value === 'number' ? value * (rnd() * 4 - 2) : value;
}

function timed<T>(f: () => T): [T, number] {
  const t0 = performance.now();
  const r = f();
  return [r, performance.now() - t0];
}

export function fuzzScenes(count: number, seed: number): FuzzReport {
  const report: FuzzReport = { parser: 'scene JSON', inputs: 0, loaded: 0, rejected: 0, slowestMs: 0 };
  const bases = Object.values(presets).map((p) => p());
  fc.assert(
    fc.property(fc.integer({ min: 0, max: 2 ** 31 - 1 }), fc.oneof(fc.string({ maxLength: 200 }), fc.constant('')), (s, junk) => {
      let state = s;
      const rnd = () => ((state = (state * 1103515245 + 12345) % 2147483648) / 2147483648);
      const text = rnd() < 0.15 ? junk : rnd() < 0.1 ? JSON.stringify(mutate(bases[s % bases.length], rnd)).slice(0, Math.floor(rnd() * 400)) : JSON.stringify(mutate(bases[s % bases.length], rnd));
      const [r, ms] = timed(() => parseSceneText(text));
      report.inputs++;
      report.slowestMs = Math.max(report.slowestMs, ms);
      if (ms > maxMs) throw new Error(`parse took ${ms} ms`);
      if (r.ok) {
        report.loaded++;
        if (!allFinite(r.scene)) throw new Error('a loaded scene has a non-finite number');
        if (!validateScene(JSON.parse(JSON.stringify(r.scene))).ok) throw new Error('a loaded scene does not validate again');
        if (Object.getPrototypeOf(r.scene) !== Object.prototype) throw new Error('prototype changed');
      } else {
        report.rejected++;
        if (r.problems.length === 0 || !r.problems.every((p) => typeof p.message === 'string' && p.message.length > 0)) throw new Error('rejected without a named problem');
      }
    }),
    { seed, numRuns: count },
  );
  return report;
}

export function fuzzPermalinks(count: number, seed: number): FuzzReport {
  const report: FuzzReport = { parser: 'URL state', inputs: 0, loaded: 0, rejected: 0, slowestMs: 0 };
  const valid = encodeState(presetState('shinyThree', null, 'de'));
  const json = JSON.parse(Buffer.from(valid.slice(4), 'base64url').toString('utf8'));
  fc.assert(
    fc.property(fc.integer({ min: 0, max: 2 ** 31 - 1 }), fc.string({ maxLength: 300 }), (s, junk) => {
      let state = s;
      const rnd = () => ((state = (state * 1103515245 + 12345) % 2147483648) / 2147483648);
      let hash: string;
      const kind = s % 4;
      if (kind === 0) hash = `#${junk}`;
      else if (kind === 1) hash = valid.slice(0, Math.floor(rnd() * valid.length));
      else if (kind === 2) {
        const chars = valid.split('');
        for (let i = 0; i < 3; i++) chars[4 + Math.floor(rnd() * (chars.length - 4))] = 'A-_z9'[Math.floor(rnd() * 5)];
        hash = chars.join('');
      } else hash = `#v1.${Buffer.from(JSON.stringify(mutate(json, rnd))).toString('base64url')}`;
      const [r, ms] = timed(() => decodeState(hash, null));
      report.inputs++;
      report.slowestMs = Math.max(report.slowestMs, ms);
      if (ms > maxMs) throw new Error(`decode took ${ms} ms`);
      if (r === null) return;
      if (r.ok) {
        report.loaded++;
        if (!allFinite(r.state)) throw new Error('a decoded state has a non-finite number');
      } else {
        report.rejected++;
        if (!r.error) throw new Error('rejected without a reason');
      }
    }),
    { seed, numRuns: count },
  );
  return report;
}

export function fuzzObj(count: number, seed: number): FuzzReport {
  const report: FuzzReport = { parser: 'OBJ', inputs: 0, loaded: 0, rejected: 0, slowestMs: 0 };
  const num = fc.oneof(fc.double({ noNaN: false }).map(String), fc.constantFrom('0', '1', '-1', '0.5', 'nan', 'inf', '1e999', 'x', ''));
  const index = fc.oneof(fc.integer({ min: -8, max: 12 }).map(String), fc.constantFrom('1/1', '1//1', '2/3/4', '1/2/3/4', '//', 'a', '0'));
  const line = fc.oneof(
    fc.tuple(num, num, num).map(([a, b, c]) => `v ${a} ${b} ${c}`),
    fc.tuple(num, num, num).map(([a, b, c]) => `vn ${a} ${b} ${c}`),
    fc.array(index, { minLength: 0, maxLength: 6 }).map((xs) => `f ${xs.join(' ')}`),
    fc.constantFrom('# comment', 'o thing', 'g g', 's off', 'usemtl m', 'vt 0 0', '', '\u0000', 'hello world'),
  );
  // a valid file (a pyramid with normals) to mutate, so that some inputs load
  const valid = ['v 0 1 0', 'v -1 0 1', 'v 1 0 1', 'v 1 0 -1', 'v -1 0 -1', 'vn 0 1 0', 'f 1//1 2//1 3//1', 'f 1 3 4', 'f 1 4 5', 'f 1 5 2', 'f 2 5 4 3'];
  const mutated = fc.tuple(fc.array(fc.tuple(fc.nat(valid.length - 1), line), { maxLength: 3 }), fc.boolean()).map(([edits, drop]) => {
    const lines = [...valid];
    for (const [at, l] of edits) lines[at] = l;
    if (drop) lines.splice(edits.length ? edits[0][0] : 0, 1);
    return lines;
  });
  fc.assert(
    fc.property(fc.oneof(fc.array(line, { maxLength: 40 }), mutated), (lines) => {
      const text = lines.join('\n');
      const [r, ms] = timed(() => parseObj(text));
      report.inputs++;
      report.slowestMs = Math.max(report.slowestMs, ms);
      if (ms > maxMs) throw new Error(`parse took ${ms} ms`);
      if (r.ok) {
        report.loaded++;
        const n = r.mesh.positions.length / 3;
        if (!r.mesh.positions.every(Number.isFinite) || !r.mesh.normals.every(Number.isFinite)) throw new Error('non-finite vertex data');
        if (!r.mesh.indices.every((i) => i < n)) throw new Error('index out of range');
      } else {
        report.rejected++;
        if (!r.problems.every((p) => p.line >= 1 && p.message.length > 0)) throw new Error('a problem without a line');
      }
    }),
    { seed, numRuns: count },
  );
  return report;
}

export function fuzzStorage(count: number, seed: number): FuzzReport {
  const report: FuzzReport = { parser: 'stored progress', inputs: 0, loaded: 0, rejected: 0, slowestMs: 0 };
  const data = new Map<string, string>();
  const storage = { getItem: (k: string) => data.get(k) ?? null, setItem: (k: string, v: string) => void data.set(k, v), removeItem: () => {}, clear: () => {}, key: () => null, length: 0 } as unknown as Storage;
  fc.assert(
    fc.property(fc.oneof(fc.string({ maxLength: 200 }), fc.json().map((j) => j), fc.constant('{"version":1,"exercises":{"a":[[true,false]]},"quizzes":{"q":true}}')), (text) => {
      data.set(progressKey, text);
      const [r, ms] = timed(() => loadProgress(storage));
      report.inputs++;
      report.slowestMs = Math.max(report.slowestMs, ms);
      if (r.progress.version !== 1 || typeof r.progress.exercises !== 'object' || typeof r.progress.quizzes !== 'object') throw new Error('bad progress shape');
      if (r.notice === 'none') report.loaded++;
      else report.rejected++;
    }),
    { seed, numRuns: count },
  );
  return report;
}

export function fuzzNumbers(count: number, seed: number): FuzzReport {
  const report: FuzzReport = { parser: 'number fields', inputs: 0, loaded: 0, rejected: 0, slowestMs: 0 };
  fc.assert(
    fc.property(fc.oneof(fc.string({ maxLength: 30 }), fc.double().map(String), fc.double().map((d) => String(d).replace('.', ','))), (text) => {
      const v = parseAnswer(text);
      report.inputs++;
      if (Number.isNaN(v)) report.rejected++;
      else if (Number.isFinite(v) || /^[-+]?\d/.test(text.trim())) report.loaded++;
      else throw new Error(`"${text}" parsed to ${v}`);
    }),
    { seed, numRuns: count },
  );
  return report;
}

export function fuzzAll(count: number, seed = 20261213): FuzzReport[] {
  return [fuzzScenes(count, seed), fuzzPermalinks(count, seed + 1), fuzzObj(count, seed + 2), fuzzStorage(count, seed + 3), fuzzNumbers(count, seed + 4)];
}
