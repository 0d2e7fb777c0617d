import { describe, expect, it } from 'vitest';
import { buildSource, definesKey, resolveIncludes } from '../../../src/gl/shader-source';

describe('resolveIncludes', () => {
  const library = { a: 'float a;\n#include "b"', b: 'float b;', loop: '#include "loop2"', loop2: '#include "loop"' };

  it('replaces each #include line by its chunk, chunks within chunks too', () => {
    expect(resolveIncludes('#version 300 es\n#include "a"\nvoid main() {}', library)).toBe('#version 300 es\nfloat a;\nfloat b;\nvoid main() {}');
    // only whole lines are includes: a mention in a comment stays
    expect(resolveIncludes('// see #include "a" above', library)).toBe('// see #include "a" above');
  });

  it('names a missing chunk and a recursive include with its path', () => {
    expect(() => resolveIncludes('#include "nope"', library)).toThrow('#include "nope": no such shader chunk');
    expect(() => resolveIncludes('#include "loop"', library)).toThrow('#include "loop": included recursively (loop → loop2 → loop)');
  });

  it('resolves the shipped shaders\' lighting chunk', () => {
    const text = resolveIncludes('#include "lighting"');
    expect(text).not.toContain('#include');
    expect(text.length).toBeGreaterThan(200);
  });
});

describe('buildSource and definesKey', () => {
  it('puts the defines, sorted, right after #version, and writes booleans as GLSL bools', () => {
    const out = buildSource('#version 300 es\nprecision highp float;\nvoid main() {}', { LIGHTS: 3, USE_SPECULAR: true, B: false, NAME: 'x' });
    expect(out).toBe('#version 300 es\n#define B false\n#define LIGHTS 3\n#define NAME x\n#define USE_SPECULAR true\nprecision highp float;\nvoid main() {}');
  });

  it('refuses a source without a #version line', () => {
    expect(() => buildSource('precision highp float;', {})).toThrow('#version');
  });

  it('gives one key per define set, whatever the order of its names', () => {
    expect(definesKey({ A: 1, B: true })).toBe(definesKey({ B: true, A: 1 }));
    expect(definesKey({ A: 1, B: true })).not.toBe(definesKey({ A: 2, B: true }));
    expect(definesKey({})).toBe('');
  });
});
