/**
 * Validation of scene files. Every problem is reported with its JSON path
 * and the reason, e.g. `lights[1].Id[2]: must be a finite number >= 0, got -0.5`;
 * all problems are collected, not just the first. The result is a fresh
 * Scene with defaults filled in, never the input object itself.
 */
import { lookAtProblem } from '../math/mat4';
import { locateJsonError } from './json-error';
import { limits, type Scene, type SceneLight, type ScenePoint, type XYZ } from './types';
import { Checker, describe, join, type SceneProblem } from './checker';
export { describe, didYouMean, formatProblem, quoteName, quoteText, type SceneProblem } from './checker';

export type ParseResult =
  | { ok: true; scene: Scene }
  | { ok: false; problems: SceneProblem[] };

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
