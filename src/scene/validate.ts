/**
 * Validation of scene files. Every problem is reported with its JSON path
 * and the reason, e.g. `lights[1].Id[2]: must be a finite number >= 0, got -0.5`;
 * all problems are collected, not just the first. The result is a fresh
 * Scene with defaults filled in, never the input object itself.
 */
import { lookAtProblem } from '../math/mat4';
import { locateJsonError } from './json-error';
import { limits, type Scene, type SceneLight, type ScenePoint, type XYZ } from './types';

export interface SceneProblem {
  path: string;
  message: string;
}

export type ParseResult =
  | { ok: true; scene: Scene }
  | { ok: false; problems: SceneProblem[] };

/** At most this many problems are listed; the rest are counted in one line. */
const maxProblems = 50;

export function formatProblem(p: SceneProblem): string {
  return `${p.path || 'scene'}: ${p.message}`;
}

/**
 * Characters that must never reach a terminal or a message as they are:
 * control characters (a newline would break one-problem-per-line, ESC starts
 * terminal sequences), DEL, the C1 controls, line separators and the bidi
 * overrides that reorder what is shown.
 */
const unsafe = /[\u0000-\u001f\u007f-\u009f\u2028\u2029\u202a-\u202e\u2066-\u2069\ufeff]/g;

const escapeChar = (c: string) => {
  const code = c.charCodeAt(0);
  const named: Record<string, string> = { '\n': '\\n', '\r': '\\r', '\t': '\\t' };
  return named[c] ?? (code < 0x100 ? `\\x${code.toString(16).padStart(2, '0')}` : `\\u${code.toString(16).padStart(4, '0')}`);
};

/** Input text for a message: quoted, control characters escaped (\n, \x1b), at most `max` characters of it. */
export function quoteText(text: string, max = 40): string {
  const cut = text.length > max ? `${text.slice(0, max)}…` : text;
  return `"${cut.replace(/["\\]/g, (c) => `\\${c}`).replace(unsafe, escapeChar)}"`;
}

/** A file name for a message: as it is when it is plain, quoted and escaped when it holds anything unsafe. */
export function quoteName(name: string): string {
  unsafe.lastIndex = 0;
  return unsafe.test(name) || name.length > 200 ? quoteText(name, 200) : name;
}

/** A short, safe rendering of a value for messages (never the whole of a huge input). */
export function describe(value: unknown): string {
  if (value === undefined) return 'nothing';
  if (Array.isArray(value)) return `an array of ${value.length} item${value.length === 1 ? '' : 's'}`;
  if (value === null) return 'null';
  if (typeof value === 'object') return 'an object';
  if (typeof value === 'number') return String(value);
  return quoteText(String(value), 37);
}

function editDistance(a: string, b: string): number {
  const row = Array.from({ length: b.length + 1 }, (_, j) => j);
  for (let i = 1; i <= a.length; i++) {
    let diagonal = row[0];
    row[0] = i;
    for (let j = 1; j <= b.length; j++) {
      const above = row[j];
      row[j] = Math.min(row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] === b[j - 1] ? 0 : 1));
      diagonal = above;
    }
  }
  return row[b.length];
}

/** The known key closest to `key`, if it is close enough to be a likely typo. */
export function didYouMean(key: string, known: readonly string[]): string | undefined {
  // a typo is short: a long key is compared with nothing (the comparison costs key × known lengths)
  if (key.length > 64) return undefined;
  let best: string | undefined;
  let bestDistance = Infinity;
  for (const k of known) {
    const d = k.toLowerCase() === key.toLowerCase() ? 0 : editDistance(key.toLowerCase(), k.toLowerCase());
    if (d < bestDistance) {
      best = k;
      bestDistance = d;
    }
  }
  return bestDistance <= Math.max(2, Math.floor(key.length / 3)) ? best : undefined;
}

class Checker {
  problems: SceneProblem[] = [];
  hidden = 0;

  fail(path: string, message: string): undefined {
    if (this.problems.length < maxProblems) this.problems.push({ path, message });
    else this.hidden++;
    return undefined;
  }

  object(path: string, value: unknown, required: readonly string[], optional: readonly string[]): Record<string, unknown> | undefined {
    if (typeof value !== 'object' || value === null || Array.isArray(value)) {
      return this.fail(path, `must be an object, got ${describe(value)}`);
    }
    const record = value as Record<string, unknown>;
    const known = [...required, ...optional];
    for (const key of Object.keys(record)) {
      if (!known.includes(key)) {
        // suggestions only for the problems that are listed (so 10⁵ unknown keys cost 10⁵ look-ups, not 10⁵ comparisons)
        const hint = this.problems.length < maxProblems ? didYouMean(key, known) : undefined;
        this.fail(join(path, key), `unknown key${hint ? ` (did you mean "${hint}"?)` : ''}; allowed: ${known.join(', ')}`);
      }
    }
    for (const key of required) {
      if (!Object.hasOwn(record, key)) this.fail(join(path, key), 'is required');
    }
    return record;
  }

  number(path: string, value: unknown, min: number, max: number): number | undefined {
    if (typeof value !== 'number' || !Number.isFinite(value)) {
      return this.fail(path, `must be a finite number, got ${describe(value)}`);
    }
    if (value < min) return this.fail(path, `must be a finite number >= ${min}, got ${value}`);
    if (value > max) return this.fail(path, `must be a finite number <= ${max}, got ${value}`);
    return value;
  }

  vector(path: string, value: unknown, length: number, min: number, max: number): number[] | undefined {
    if (!Array.isArray(value) || value.length !== length) {
      return this.fail(path, `must be an array of ${length} numbers, got ${describe(value)}`);
    }
    const out: number[] = [];
    let ok = true;
    value.forEach((v: unknown, i) => {
      const n = this.number(`${path}[${i}]`, v, min, max);
      if (n === undefined) ok = false;
      else out.push(n);
    });
    return ok ? out : undefined;
  }

  colour(path: string, value: unknown): XYZ | undefined {
    return this.vector(path, value, 3, 0, limits.maxColour) as XYZ | undefined;
  }

  position(path: string, value: unknown): XYZ | undefined {
    return this.vector(path, value, 3, -limits.maxCoordinate, limits.maxCoordinate) as XYZ | undefined;
  }

  choice<T extends string>(path: string, value: unknown, allowed: readonly T[]): T | undefined {
    if (typeof value === 'string' && (allowed as readonly string[]).includes(value)) return value as T;
    return this.fail(path, `must be one of ${allowed.map((a) => `"${a}"`).join(', ')}, got ${describe(value)}`);
  }

  list(path: string, value: unknown, min: number, max: number): unknown[] | undefined {
    if (!Array.isArray(value)) return this.fail(path, `must be an array, got ${describe(value)}`);
    if (value.length < min || value.length > max) {
      return this.fail(path, `must have ${min} to ${max} entries, got ${value.length}`);
    }
    return value;
  }
}

/** A key in a path: `a.b` for plain names, `a["x y"]` (quoted, escaped) for anything else. */
function join(path: string, key: string): string {
  if (!/^[A-Za-z_$][\w$]{0,63}$/.test(key)) return `${path}[${quoteText(key)}]`;
  return path ? `${path}.${key}` : key;
}

const identity = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];

/**
 * Checks an already-parsed JSON value against the scene format. It reads as
 * the format does (README, "The scene format"): one block per top-level key,
 * each a few checker calls, which is why it is longer than sixty lines.
 */
export function validateScene(input: unknown): ParseResult {
  const c = new Checker();
  const root = c.object('', input, ['ambient', 'material', 'camera', 'points'], ['lights', 'model', 'options']);
  if (!root) return { ok: false, problems: c.problems };

  const ambient = c.colour('ambient', root.ambient);

  let material: Scene['material'] | undefined;
  const m = root.material === undefined ? undefined : c.object('material', root.material, ['ka', 'kd', 'ks', 'n'], []);
  if (m) {
    const ka = c.colour('material.ka', m.ka);
    const kd = c.colour('material.kd', m.kd);
    const ks = c.colour('material.ks', m.ks);
    let n = c.number('material.n', m.n, 0, limits.maxExponent);
    if (n !== undefined && n > 0 && n < limits.minPositiveExponent) {
      n = c.fail('material.n', `must be 0 or at least ${limits.minPositiveExponent}, got ${n}: for 0 < n < 1 max(0, R·V)^n is ill-conditioned where R·V nears 0, and no GPU computes it to 1/255`);
    }
    if (ka && kd && ks && n !== undefined) material = { ka, kd, ks, n };
  }

  const lights: SceneLight[] = [];
  const lightList = root.lights === undefined ? [] : c.list('lights', root.lights, 0, limits.maxLights);
  lightList?.forEach((value, i) => {
    const p = `lights[${i}]`;
    const l = c.object(p, value, ['position', 'Id', 'Is'], ['attenuation', 'name']);
    if (!l) return;
    const position = c.position(`${p}.position`, l.position);
    const Id = c.colour(`${p}.Id`, l.Id);
    const Is = c.colour(`${p}.Is`, l.Is);
    const attenuation = l.attenuation === undefined
      ? ([1, 0, 0] as XYZ)
      : (c.vector(`${p}.attenuation`, l.attenuation, 3, 0, limits.maxAttenuation) as XYZ | undefined);
    let name: string | undefined;
    if (l.name !== undefined) {
      if (typeof l.name !== 'string' || l.name.length > limits.maxNameLength) {
        c.fail(`${p}.name`, `must be a text of at most ${limits.maxNameLength} characters, got ${describe(l.name)}`);
      } else name = l.name;
    }
    if (position && Id && Is && attenuation) lights.push(name === undefined ? { position, Id, Is, attenuation } : { name, position, Id, Is, attenuation });
  });

  let camera: Scene['camera'] | undefined;
  const cam = root.camera === undefined ? undefined : c.object('camera', root.camera, ['eye', 'target', 'up'], []);
  if (cam) {
    const eye = c.position('camera.eye', cam.eye);
    const target = c.position('camera.target', cam.target);
    const up = c.position('camera.up', cam.up);
    if (eye && target && up) {
      const problem = lookAtProblem(eye, target, up);
      if (problem === 'eye-equals-target') c.fail('camera.target', 'must differ from camera.eye (no view direction)');
      else if (problem === 'up-zero') c.fail('camera.up', 'must not be the zero vector');
      else if (problem === 'up-parallel') c.fail('camera.up', 'must not be parallel to the view direction (target - eye)');
      else camera = { eye, target, up };
    }
  }

  let model: number[] | undefined = [...identity];
  if (root.model !== undefined) {
    model = c.vector('model', root.model, 16, -limits.maxCoordinate, limits.maxCoordinate);
    if (model && (model[3] !== 0 || model[7] !== 0 || model[11] !== 0 || model[15] !== 1)) {
      c.fail('model', 'must be an affine matrix: entries [3], [7], [11] must be 0 and [15] must be 1 (column-major, as gl-matrix)');
      model = undefined;
    }
  }

  const points: ScenePoint[] = [];
  const pointList = root.points === undefined ? undefined : c.list('points', root.points, 1, limits.maxPoints);
  pointList?.forEach((value, i) => {
    const p = `points[${i}]`;
    const pt = c.object(p, value, ['position', 'normal'], []);
    if (!pt) return;
    const position = c.position(`${p}.position`, pt.position);
    const normal = c.position(`${p}.normal`, pt.normal);
    if (position && normal) points.push({ position, normal });
  });

  let options: Scene['options'] | undefined = { specular: 'lecture', reflect: 'lecture' };
  if (root.options !== undefined) {
    const o = c.object('options', root.options, [], ['specular', 'reflect']);
    if (!o) options = undefined;
    else {
      const specular = o.specular === undefined ? 'lecture' : c.choice('options.specular', o.specular, ['lecture', 'gated'] as const);
      const reflect = o.reflect === undefined ? 'lecture' : c.choice('options.reflect', o.reflect, ['lecture', 'glsl'] as const);
      options = specular && reflect ? { specular, reflect } : undefined;
    }
  }

  if (c.hidden > 0) c.problems.push({ path: '', message: `... and ${c.hidden} more problem${c.hidden === 1 ? '' : 's'}` });
  if (c.problems.length > 0 || !ambient || !material || !camera || !model || !options) {
    return { ok: false, problems: c.problems };
  }
  return { ok: true, scene: { ambient: ambient as XYZ, material, lights, camera, model, points, options } };
}

/**
 * Parses scene text (a file's content). Empty text, text that is not JSON
 * and text over the size limit get one clear problem each.
 */
export function parseSceneText(text: string): ParseResult {
  if (text.length > limits.maxFileBytes) {
    return { ok: false, problems: [{ path: '', message: `is too large (${text.length} characters; at most ${limits.maxFileBytes} bytes)` }] };
  }
  // a byte-order mark is not part of the text, from a file or from standard input alike
  if (text.charCodeAt(0) === 0xfeff) text = text.slice(1);
  if (text.trim() === '') return { ok: false, problems: [{ path: '', message: 'is empty: expected a JSON object' }] };
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch (e) {
    return { ok: false, problems: [{ path: '', message: `is not valid JSON: ${jsonErrorText(text, e)}` }] };
  }
  // JSON.parse keeps the last of two equal keys without a word; a reader that checks must say so
  const twice = duplicateKey(text);
  if (twice) return { ok: false, problems: [{ path: twice, message: 'is given twice (only one value is allowed)' }] };
  return validateScene(value);
}

function jsonErrorText(text: string, e: unknown): string {
  const where = locateJsonError(text);
  if (where) return `${where.reason} at line ${where.line}, column ${where.column}`;
  return e instanceof Error ? e.message : String(e);
}

/**
 * The path of the first key that an object of valid JSON text gives twice,
 * or null. One pass over the text: strings are skipped whole, each open
 * object keeps the keys it has seen.
 */
export function duplicateKey(text: string): string | null {
  // each open array or object, with where it sits in its parent; a path is only spelled out for a duplicate
  type Frame = { keys: Set<string> | null; parent: Frame | null; at: string | number | null; index: number; key: string | null };
  // iterative: a duplicate may sit 10⁵ levels deep
  const pathTo = (f: Frame | null): string => {
    const chain: Array<string | number> = [];
    for (let g = f; g && g.at !== null; g = g.parent) chain.push(g.at);
    let path = '';
    for (let k = chain.length - 1; k >= 0; k--) {
      const at = chain[k];
      path = typeof at === 'number' ? `${path}[${at}]` : join(path, at);
    }
    return path;
  };
  let top = null as Frame | null;
  let expectKey = false;
  for (let i = 0; i < text.length; i++) {
    const c = text[i];
    if (c === '"') {
      let j = i + 1;
      while (text[j] !== '"') j += text[j] === '\\' ? 2 : 1;
      if (expectKey && top?.keys) {
        const key = JSON.parse(text.slice(i, j + 1)) as string;
        if (top.keys.has(key)) return join(pathTo(top), key);
        top.keys.add(key);
        top.key = key;
        expectKey = false;
      }
      i = j;
    } else if (c === '{' || c === '[') {
      const at: string | number | null = !top ? null : top.keys ? top.key : top.index;
      top = { keys: c === '{' ? new Set() : null, parent: top, at, index: 0, key: null };
      expectKey = c === '{';
    } else if (c === '}' || c === ']') {
      top = top?.parent ?? null;
      expectKey = false;
    } else if (c === ',') {
      if (top?.keys) expectKey = true;
      else if (top) top.index++;
    }
  }
  return null;
}
