/**
 * Shader text from `shaders/*.glsl`: a tiny `#include "name"` resolver and
 * the `#define` block that specialises a program.
 */
import lightingChunk from '../../shaders/chunks/lighting.glsl?raw';

export const chunks: Readonly<Record<string, string>> = { lighting: lightingChunk };

/** Replaces each `#include "name"` line by the chunk's text (chunks may include chunks). */
export function resolveIncludes(source: string, library: Readonly<Record<string, string>> = chunks, seen: string[] = []): string {
  return source.replace(/^[ \t]*#include\s+"([\w./-]+)"[ \t]*$/gm, (_, name: string) => {
    const chunk = library[name];
    if (chunk === undefined) throw new Error(`#include "${name}": no such shader chunk`);
    if (seen.includes(name)) throw new Error(`#include "${name}": included recursively (${[...seen, name].join(' → ')})`);
    return resolveIncludes(chunk, library, [...seen, name]);
  });
}

export type Defines = Readonly<Record<string, string | number | boolean>>;

/** A stable key for a define set: the program cache's key. */
export function definesKey(defines: Defines): string {
  return Object.keys(defines)
    .sort()
    .map((k) => `${k}=${String(defines[k])}`)
    .join(';');
}

/**
 * Inserts `#define NAME value` lines, sorted by name, after the `#version`
 * line and resolves includes. Booleans are written as GLSL's `true` and
 * `false` (the USE_* switches are tested with `if (USE_X)`).
 */
export function buildSource(source: string, defines: Defines): string {
  const lines = Object.keys(defines)
    .sort()
    .map((k) => `#define ${k} ${formatDefine(defines[k])}`)
    .join('\n');
  const resolved = resolveIncludes(source);
  const m = /^[ \t]*#version[^\n]*\n/.exec(resolved);
  if (!m) throw new Error('shader source must start with a #version line');
  return `${m[0]}${lines}\n${resolved.slice(m[0].length)}`;
}

function formatDefine(v: string | number | boolean): string {
  if (typeof v === 'boolean') return v ? 'true' : 'false';
  return String(v);
}
