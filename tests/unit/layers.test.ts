import { describe, expect, it } from 'vitest';
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';

// The layers of src/: math ← mesh ← scene ← lesson / gl ← ui (and cli), each folder importing only
// from the folders below it. Read from the source text, so that a new import running back up
// (or a cycle) fails here, with the file that made it.

const root = resolve(import.meta.dirname, '..', '..');

function files(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) return files(path);
    return /\.(ts|mts)$/.test(name) ? [path] : [];
  });
}

interface Edge { from: string; to: string; typeOnly: boolean }

/** Every relative import of a file: static (with whether it is `import type`), re-exports, dynamic import() and worker URLs. */
function imports(file: string): Edge[] {
  const text = readFileSync(file, 'utf8');
  const edges: Edge[] = [];
  const add = (spec: string, typeOnly: boolean) => {
    if (!spec.startsWith('.')) return;
    edges.push({ from: relative(root, file), to: relative(root, resolve(dirname(file), spec.replace(/\?.*$/, ''))), typeOnly });
  };
  for (const m of text.matchAll(/(?:^|\n)\s*(?:import|export)\s+(type\s+)?[^;'"]*?from\s+'([^']+)'/g)) add(m[2], !!m[1]);
  for (const m of text.matchAll(/(?:^|\n)\s*import\s+'([^']+)'/g)) add(m[1], false);
  for (const m of text.matchAll(/import\(\s*'([^']+)'\s*\)/g)) add(m[1], false);
  for (const m of text.matchAll(/new URL\(\s*'([^']+)',\s*import\.meta\.url\s*\)/g)) add(m[1], false);
  return edges;
}

/** The layer of a path under src/: its first folder ('main' for src/main.ts). */
const layer = (path: string) => (path.startsWith('src/') ? (path.split('/').length > 2 ? path.split('/')[1] : 'main') : path.split('/')[0]);

/** What each layer may import at run time. */
const allowed: Record<string, string[]> = {
  math: [],
  mesh: ['math'],
  scene: ['math', 'mesh'],
  lesson: ['math', 'mesh', 'scene'],
  gl: ['math', 'mesh', 'scene', 'shaders'],
  ui: ['math', 'mesh', 'scene', 'lesson', 'gl', 'shaders'],
  // the printable sheets use the app's words and number format (one table for both languages, src/ui/i18n.ts,
  // and the exercise's messages, which the app loads with its exercise panel)
  cli: ['math', 'mesh', 'scene', 'lesson', 'ui/i18n', 'ui/messages-exercise'],
  main: ['ui'],
};
/** Type-only imports may also reach a sibling: the grading (lesson) reads the images the lab's GL code returns. */
const allowedTypes: Record<string, string[]> = { lesson: ['gl'] };

const permitted = (e: Edge) => {
  const from = layer(e.from), to = layer(e.to);
  if (from === to) return true;
  const list = [...(allowed[from] ?? []), ...(e.typeOnly ? allowedTypes[from] ?? [] : [])];
  return list.some((l) => l === to || e.to === `src/${l}`);
};

describe('layers', () => {
  const src = files(join(root, 'src')).flatMap(imports);

  it('finds the imports it checks (the reader works)', () => {
    expect(src.length).toBeGreaterThan(150);
    expect(src).toContainEqual({ from: 'src/ui/file-import.ts', to: 'src/ui/import-worker.ts', typeOnly: false });
    expect(src).toContainEqual({ from: 'src/lesson/shader-grading.ts', to: 'src/gl/shader-lab-gl', typeOnly: true });
    expect(permitted({ from: 'src/scene/presets.ts', to: 'src/lesson/exercise', typeOnly: false })).toBe(false);
    expect(permitted({ from: 'src/gl/x.ts', to: 'src/lesson/shader-stages', typeOnly: true })).toBe(false);
  });

  it('src/ imports only downwards: math ← mesh ← scene ← lesson / gl ← ui, cli', () => {
    expect(src.filter((e) => !permitted(e)).map((e) => `${e.from} → ${e.to}${e.typeOnly ? ' (type)' : ''}`)).toEqual([]);
  });

  it('src/ never imports tests/ or bench/, and tests/ never import bench/', () => {
    expect(src.filter((e) => /^(tests|bench)\//.test(e.to)).map((e) => `${e.from} → ${e.to}`)).toEqual([]);
    const tests = files(join(root, 'tests')).flatMap(imports);
    expect(tests.length).toBeGreaterThan(50);
    expect(tests.filter((e) => e.to.startsWith('bench/')).map((e) => `${e.from} → ${e.to}`)).toEqual([]);
  });
});
