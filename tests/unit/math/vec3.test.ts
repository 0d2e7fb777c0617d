import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { cross, direction, dot, length, multiply, normalize, vec3, type Vec3 } from '../../../src/math/vec3';

describe('length and normalize', () => {
  it('are exact to rounding for lengths from 1e-150 to 1e150 and beyond', () => {
    for (const s of [1e-300, 1e-200, 1e-150, 1e-20, 1, 1e20, 1e150, 1e200, 1e300]) {
      const v = vec3(3 * s, 4 * s, 12 * s);
      expect(length(v) / (13 * s)).toBeCloseTo(1, 14);
      const out = vec3();
      const len = normalize(out, v);
      expect(len / (13 * s)).toBeCloseTo(1, 14);
      expect(out[0]).toBeCloseTo(3 / 13, 15);
      expect(out[1]).toBeCloseTo(4 / 13, 15);
      expect(out[2]).toBeCloseTo(12 / 13, 15);
    }
  });

  it('handles subnormal components, which plain squaring would lose', () => {
    const out = vec3();
    expect(normalize(out, [5e-324, 0, 0])).toBe(5e-324);
    expect(out).toEqual([1, 0, 0]);
  });

  it('gives a zero direction and length 0 for the zero vector, never NaN', () => {
    const out: Vec3 = [9, 9, 9];
    expect(normalize(out, [0, 0, 0])).toBe(0);
    expect(out).toEqual([0, 0, 0]);
  });

  it('gives a zero direction and NaN length for non-finite input, so callers can flag it', () => {
    for (const bad of [[NaN, 0, 0], [Infinity, 1, 0], [0, -Infinity, 0]] as Vec3[]) {
      const out: Vec3 = [9, 9, 9];
      expect(Number.isNaN(normalize(out, bad))).toBe(true);
      expect(out).toEqual([0, 0, 0]);
    }
  });

  it('works in place (out aliases the input)', () => {
    const v: Vec3 = [0, 3, 4];
    expect(normalize(v, v)).toBe(5);
    expect(v).toEqual([0, 0.6, 0.8]);
  });

  it('returns unit vectors for any finite non-zero input (property)', () => {
    const coord = fc.double({ min: -1e300, max: 1e300, noNaN: true });
    fc.assert(
      fc.property(coord, coord, coord, (x, y, z) => {
        fc.pre(x !== 0 || y !== 0 || z !== 0);
        const out = vec3();
        normalize(out, [x, y, z]);
        expect(Math.abs(Math.hypot(...out) - 1)).toBeLessThan(4e-16);
      }),
      { seed: 7, numRuns: 2000 },
    );
  });
});

describe('direction', () => {
  it('returns the distance and the unit direction', () => {
    const out = vec3();
    expect(direction(out, [1, 1, 1], [1, 4, 5])).toBe(5);
    expect(out).toEqual([0, 0.6, 0.8]);
  });

  it('survives a difference that overflows', () => {
    const out = vec3();
    const d = direction(out, [-1.5e308, 0, 0], [1.5e308, 0, 0]);
    expect(d).toBe(Infinity); // 3e308 is beyond float64, the direction is still right
    expect(out).toEqual([1, 0, 0]);
  });
});

describe('products', () => {
  it('dot is the scalar product and multiply the componentwise product', () => {
    expect(dot([1, 2, 3], [4, 5, 6])).toBe(32);
    expect(multiply(vec3(), [1, 2, 3], [4, 5, 6])).toEqual([4, 10, 18]);
    expect(cross(vec3(), [1, 0, 0], [0, 1, 0])).toEqual([0, 0, 1]);
  });

  it('cross works when out aliases an input', () => {
    const a: Vec3 = [1, 0, 0];
    expect(cross(a, a, [0, 1, 0])).toEqual([0, 0, 1]);
  });
});
