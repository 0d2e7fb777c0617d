/**
 * Learning progress in localStorage under a versioned key. Anything that
 * does not have the expected shape (corrupt, an old version, hand-edited)
 * is ignored with a notice and replaced on the next save.
 */
export const progressKey = 'phong-lab.progress.v1';

export interface Progress {
  version: 1;
  /** task id → per light [diffuse right, specular right] */
  exercises: Record<string, Array<[boolean, boolean]>>;
  /** question id → answered right */
  quizzes: Record<string, boolean>;
}

export function emptyProgress(): Progress {
  return { version: 1, exercises: {}, quizzes: {} };
}

export type LoadResult = { progress: Progress; notice: 'none' | 'corrupt' | 'unavailable' };

function isProgress(v: unknown): v is Progress {
  if (typeof v !== 'object' || v === null || Array.isArray(v)) return false;
  const p = v as Record<string, unknown>;
  if (p.version !== 1 || typeof p.exercises !== 'object' || p.exercises === null || typeof p.quizzes !== 'object' || p.quizzes === null) return false;
  for (const [, value] of Object.entries(p.exercises as Record<string, unknown>)) {
    if (!Array.isArray(value) || value.length > 16 || !value.every((x) => Array.isArray(x) && x.length === 2 && typeof x[0] === 'boolean' && typeof x[1] === 'boolean')) return false;
  }
  return Object.values(p.quizzes as Record<string, unknown>).every((x) => typeof x === 'boolean');
}

export function loadProgress(storage: Storage | undefined = safeStorage()): LoadResult {
  if (!storage) return { progress: emptyProgress(), notice: 'unavailable' };
  let text: string | null;
  try {
    text = storage.getItem(progressKey);
  } catch {
    return { progress: emptyProgress(), notice: 'unavailable' };
  }
  if (text === null) return { progress: emptyProgress(), notice: 'none' };
  try {
    const v: unknown = JSON.parse(text);
    if (isProgress(v)) {
      // copy into fresh objects: keys like __proto__ stay plain data
      const progress = emptyProgress();
      for (const [k, x] of Object.entries(v.exercises)) Object.defineProperty(progress.exercises, k, { value: x, enumerable: true, writable: true, configurable: true });
      for (const [k, x] of Object.entries(v.quizzes)) Object.defineProperty(progress.quizzes, k, { value: x, enumerable: true, writable: true, configurable: true });
      return { progress, notice: 'none' };
    }
  } catch {
    // fall through
  }
  return { progress: emptyProgress(), notice: 'corrupt' };
}

export function saveProgress(p: Progress, storage: Storage | undefined = safeStorage()): boolean {
  try {
    storage?.setItem(progressKey, JSON.stringify(p));
    return !!storage;
  } catch {
    return false;
  }
}

function safeStorage(): Storage | undefined {
  try {
    return globalThis.localStorage;
  } catch {
    return undefined;
  }
}
