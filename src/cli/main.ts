/**
 * `phong-lab solve FILE [--table] [--lang de|en]`: evaluates a scene file in
 * float64 and prints JSON (or a table for an answer key). FILE `-` reads
 * standard input. `phong-lab sheet --seeds 1-30 [--lang en] [--part tasks|key]`
 * writes printable exercise sheets (HTML, A4). Exit status 0 on success, 2
 * on bad input or usage.
 */
import { solvePoints, solveScene } from '../scene/solve';
import { limits, type Scene } from '../scene/types';
import { formatProblem, parseSceneText, quoteName } from '../scene/validate';
import { formatTable, type TableLanguage } from './table';
import { exerciseSheet, parseSeeds } from './sheet';
import { decodeText, readFileBounded, ReadError } from './io';

export interface CliIO {
  stdout: (text: string) => void;
  stderr: (text: string) => void;
  /** standard input as text; throws a ReadError (one line) when it cannot be read or is too large */
  readStdin: () => string;
}

const usage = `usage: phong-lab solve FILE [--table] [--lang de|en]
  FILE     a scene JSON file, or - for standard input
  --table  print a readable table instead of JSON
  --lang   language of the table: de (default) or en
usage: phong-lab sheet [--seeds LIST] [--lang de|en] [--part both|tasks|key] > sheet.html
  --seeds  task numbers as in the app: 1-30, 3,7,12 or lecture (default: lecture)
  --part   the task pages, the answer key, or both (default)
  print the HTML with a browser (A4, one task per page)`;

function readInput(file: string, io: CliIO): string {
  if (file === '-') return io.readStdin();
  return decodeText(readFileBounded(file, limits.maxFileBytes));
}

export function run(argv: readonly string[], io: CliIO): number {
  const [command, ...rest] = argv;
  if (command === '--help' || command === '-h' || command === 'help') {
    io.stdout(`${usage}\n`);
    return 0;
  }
  if (command === 'sheet') return runSheet(rest, io);
  if (command !== 'solve') {
    io.stderr(`${command === undefined ? 'missing command' : `unknown command "${command}"`}\n${usage}\n`);
    return 2;
  }
  let file: string | undefined;
  let table = false;
  let lang: TableLanguage = 'de';
  for (let i = 0; i < rest.length; i++) {
    const a = rest[i];
    const langOpt = option(rest, i, '--lang');
    if (a === '--table') table = true;
    else if (langOpt) {
      i = langOpt.next;
      const v = languageOf(langOpt.value, io);
      if (!v) return 2;
      lang = v;
    } else if (a.startsWith('-') && a !== '-') {
      io.stderr(`unknown option "${a}"\n${usage}\n`);
      return 2;
    } else if (file === undefined) file = a;
    else {
      io.stderr(`only one FILE may be given, got also "${a}"\n`);
      return 2;
    }
  }
  if (file === undefined) {
    io.stderr(`missing FILE\n${usage}\n`);
    return 2;
  }
  const label = file === '-' ? 'stdin' : file;
  let text: string;
  try {
    text = readInput(file, io);
  } catch (e) {
    if (e instanceof ReadError) {
      io.stderr(`${quoteName(label)}: ${e.message}\n`);
      return 2;
    }
    throw e;
  }
  const parsed = parseSceneText(text);
  if (!parsed.ok) {
    io.stderr(parsed.problems.map((p) => `${quoteName(label)}: ${formatProblem(p)}\n`).join(''));
    return 2;
  }
  if (table) io.stdout(formatTable(parsed.scene, solveScene(parsed.scene), lang));
  else writeSolutionJson(parsed.scene, io.stdout);
  return 0;
}

/** bytes gathered before a write: few system calls, and memory bounded by this and one point */
const chunkSize = 1 << 16;

/**
 * The solution as formatJson would write it, produced point by point: at
 * 10⁵ points × 16 lights the JSON is about 10⁹ characters, past what one
 * string can hold, and the solved points would fill the memory.
 */
export function writeSolutionJson(scene: Scene, write: (text: string) => void): void {
  let chunk = '{\n  "points": [';
  let count = 0;
  solvePoints(scene, {}, (point) => {
    chunk += `${count++ === 0 ? '\n' : ',\n'}    ${formatJson(point, '    ')}`;
    if (chunk.length >= chunkSize) {
      write(chunk);
      chunk = '';
    }
  });
  write(`${chunk}${count === 0 ? ']' : '\n  ]'}\n}\n`);
}

/** The value of an option given as `--name value` or `--name=value`; undefined when absent. */
function option(args: readonly string[], i: number, name: string): { value: string | undefined; next: number } | null {
  const a = args[i];
  if (a === name) return { value: args[i + 1], next: i + 1 };
  if (a.startsWith(`${name}=`)) return { value: a.slice(name.length + 1), next: i };
  return null;
}

/** The value of --lang, or null with the message written (for solve and sheet alike). */
function languageOf(v: string | undefined, io: CliIO): TableLanguage | null {
  if (v === 'de' || v === 'en') return v;
  io.stderr(`--lang: must be de or en, got ${v === undefined ? 'nothing' : JSON.stringify(v)}\n`);
  return null;
}

function runSheet(args: readonly string[], io: CliIO): number {
  let seeds = 'lecture';
  let lang: TableLanguage = 'de';
  let part: 'both' | 'tasks' | 'key' = 'both';
  for (let i = 0; i < args.length; i++) {
    const seedOpt = option(args, i, '--seeds'), langOpt = option(args, i, '--lang'), partOpt = option(args, i, '--part');
    const o = seedOpt ?? langOpt ?? partOpt;
    if (!o) {
      io.stderr(`unknown argument ${JSON.stringify(args[i])}\n${usage}\n`);
      return 2;
    }
    i = o.next;
    const v = o.value;
    if (seedOpt) {
      if (v === undefined) { io.stderr('--seeds: missing the task numbers (for example 1-30)\n'); return 2; }
      seeds = v;
    } else if (langOpt) {
      const l = languageOf(v, io);
      if (!l) return 2;
      lang = l;
    } else {
      if (v !== 'both' && v !== 'tasks' && v !== 'key') { io.stderr(`--part: must be both, tasks or key, got ${v === undefined ? 'nothing' : JSON.stringify(v)}\n`); return 2; }
      part = v;
    }
  }
  const parsed = parseSeeds(seeds);
  if (!parsed.ok) {
    io.stderr(`--seeds: ${parsed.error}\n`);
    return 2;
  }
  io.stdout(exerciseSheet(parsed.ids, lang, part));
  return 0;
}

/**
 * JSON with two-space indentation, but each array of finite numbers on one
 * line (`[0.1, 0.2, 0.3]`): JSON.stringify(value, null, 2) with those arrays
 * joined by ', ', written directly (the stringify-then-regex way spent most
 * of the CLI's time at 10⁵ points). `indent` starts every line after the
 * first. Values as JSON.stringify treats them: non-finite numbers are null,
 * undefined and functions are left out of objects and null in arrays.
 */
export function formatJson(value: unknown, indent = ''): string {
  switch (typeof value) {
    case 'number': return Number.isFinite(value) ? String(value) : 'null';
    case 'string': return JSON.stringify(value);
    case 'boolean': return value ? 'true' : 'false';
    case 'object': break;
    default: return 'null';
  }
  if (value === null) return 'null';
  const inner = `${indent}  `;
  if (Array.isArray(value)) {
    if (value.length === 0) return '[]';
    if (value.every((x) => typeof x === 'number' && Number.isFinite(x))) return `[${value.join(', ')}]`;
    return `[\n${value.map((x) => `${inner}${formatJson(x, inner)}`).join(',\n')}\n${indent}]`;
  }
  const record = value as Record<string, unknown>;
  const lines: string[] = [];
  for (const key of Object.keys(record)) {
    const v = record[key];
    if (v === undefined || typeof v === 'function' || typeof v === 'symbol') continue;
    lines.push(`${inner}${JSON.stringify(key)}: ${formatJson(v, inner)}`);
  }
  return lines.length === 0 ? '{}' : `{\n${lines.join(',\n')}\n${indent}}`;
}
