/**
 * The checker that scene validation and its messages are built from: each
 * problem with its JSON path, suggestions for likely typos, and input text
 * quoted with every control character escaped, so nothing a file holds
 * reaches a terminal or a message as it is.
 */
import { limits, type XYZ } from './types';

export interface SceneProblem {
  path: string;
  message: string;
}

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

export class Checker {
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
export function join(path: string, key: string): string {
  if (!/^[A-Za-z_$][\w$]{0,63}$/.test(key)) return `${path}[${quoteText(key)}]`;
  return path ? `${path}.${key}` : key;
}
