/**
 * Reading a chosen file and checking it: the work of the import worker
 * (src/ui/import-worker.ts), and of the page itself where a worker cannot be
 * started (a copy opened from the file system). Both report progress the same
 * way, so the page shows one bar whichever does the work.
 */
import { parseSceneText, type ParseResult } from '../scene/validate';
import type { ObjResult } from '../mesh/obj';
import { isClosed } from '../mesh/types';

export type ImportKind = 'scene' | 'obj';

/** What a finished read hands back: the checked scene or mesh, or why it was refused. */
export type ImportAnswer =
  /** `points`: how many points the file gave; the page shows the first, so only that one is handed over */
  | { kind: 'scene'; result: ParseResult; points: number }
  | { kind: 'obj'; result: ObjResult };

/** 'reading': bytes of the file so far; 'checking': the parser's position in the text. */
export interface ImportProgress {
  phase: 'reading' | 'checking';
  fraction: number;
}

/** Messages from the worker to the page. */
export type WorkerReply = { type: 'progress'; progress: ImportProgress } | { type: 'done'; answer: ImportAnswer } | { type: 'failed'; failure: ImportFailure };

/** Why a file was not read to its end ('reading': the file system; 'checking': the reader itself, out of memory say). */
export interface ImportFailure {
  during: 'reading' | 'checking';
  reason: string;
}

/** A read that the file system broke off: the file changed, moved or became unreadable after it was chosen. */
export class ReadFailure extends Error {
  override name = 'ReadFailure';
}

/** Progress is passed on at most this often (ms): a bar needs no more, and every message costs the page a task. */
const progressInterval = 50;

/**
 * The file's text, read in the pieces the browser's stream gives (UTF-8, a
 * byte-order mark dropped as Blob.text() drops it). `onBytes` hears the bytes
 * read so far.
 */
export async function readText(file: Blob, onBytes: (loaded: number) => void): Promise<string> {
  const reader = file.stream().getReader();
  const decoder = new TextDecoder('utf-8');
  const parts: string[] = [];
  let loaded = 0;
  for (;;) {
    let piece: ReadableStreamReadResult<Uint8Array>;
    try {
      piece = await reader.read();
    } catch (e) {
      // Chromium reports a file changed on disk as "TypeError: network error"; the message says what it means
      throw new ReadFailure(failureReason(e));
    }
    const { done, value } = piece;
    if (done) break;
    loaded += value.byteLength;
    parts.push(decoder.decode(value, { stream: true }));
    onBytes(loaded);
  }
  parts.push(decoder.decode());
  return parts.join('');
}

/** Reads and checks one file; progress is throttled to one report per 50 ms. */
export async function readAndCheck(kind: ImportKind, file: Blob, onProgress: (p: ImportProgress) => void): Promise<ImportAnswer> {
  let last = -Infinity;
  const report = (phase: ImportProgress['phase'], fraction: number) => {
    const now = performance.now();
    if (now - last < progressInterval) return;
    last = now;
    onProgress({ phase, fraction: Math.min(1, Math.max(0, fraction)) });
  };
  const size = Math.max(1, file.size);
  // the first report says the reader runs (the page falls back to reading itself only when it never hears one)
  report('reading', 0);
  const text = await readText(file, (loaded) => report('reading', loaded / size));
  report('checking', 0);
  if (kind === 'scene') {
    const result = parseSceneText(text);
    const points = result.ok ? result.scene.points.length : 0;
    // 10⁵ points cost the page a third of a second to receive; it uses one
    if (result.ok) result.scene.points = result.scene.points.slice(0, 1);
    return { kind, result, points };
  }
  const { parseObj } = await import('../mesh/obj');
  const result = parseObj(text, undefined, (f) => report('checking', f));
  // the renderer needs to know whether back faces can be seen; here it costs the page nothing
  if (result.ok) result.mesh.closed = isClosed(result.mesh);
  return { kind, result };
}

/** The buffers of a mesh in an answer, handed over to the page instead of copied. */
export function transferables(answer: ImportAnswer): ArrayBuffer[] {
  if (answer.kind !== 'obj' || !answer.result.ok) return [];
  const { positions, normals, indices } = answer.result.mesh;
  return [positions.buffer, normals.buffer, indices.buffer].filter((b): b is ArrayBuffer => b instanceof ArrayBuffer);
}

/** An error as a short reason for a message (the browser's DOMException names say what went wrong). */
export function failureReason(e: unknown): string {
  if (e instanceof ReadFailure) return e.message;
  if (e instanceof DOMException || e instanceof Error) return e.message ? `${e.name}: ${e.message}` : e.name;
  return String(e);
}

export function importFailure(e: unknown): ImportFailure {
  return { during: e instanceof ReadFailure ? 'reading' : 'checking', reason: failureReason(e) };
}
