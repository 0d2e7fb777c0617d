import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { reflectGLSL, reflectGLSLFromL, reflectLecture } from '../../../src/math/reflect';
import { dot, negate, normalize, vec3, type Vec3 } from '../../../src/math/vec3';

const s = Math.SQRT1_2;

describe("the lecture's reflection example", () => {
  const N: Vec3 = [0, 1, 0];
  const L: Vec3 = [-s, s, 0];

  it('R = 2·N·(N·L) − L gives (1/√2, 1/√2, 0)', () => {
    const R = reflectLecture(vec3(), N, L);
    expect(R[0]).toBeCloseTo(s, 15);
    expect(R[1]).toBeCloseTo(s, 15);
    expect(R[2]).toBe(0);
  });

  it('GLSL reflect(I, N) with I = −L gives the same', () => {
    const I = negate(vec3(), L);
    expect(I[0]).toBeCloseTo(s, 15);
    expect(I[1]).toBeCloseTo(-s, 15);
    const R = reflectGLSL(vec3(), I, N);
    expect(R[0]).toBeCloseTo(s, 15);
    expect(R[1]).toBeCloseTo(s, 15);
    expect(reflectGLSLFromL(vec3(), N, L)).toEqual(R);
  });

  it('works when out aliases L or N', () => {
    const L2: Vec3 = [-s, s, 0];
    reflectLecture(L2, N, L2);
    expect(L2[0]).toBeCloseTo(s, 15);
    const N2: Vec3 = [0, 1, 0];
    reflectLecture(N2, N2, L);
    expect(N2[0]).toBeCloseTo(s, 15);
    expect(N2[1]).toBeCloseTo(s, 15);
    const N3: Vec3 = [0, 1, 0];
    reflectGLSLFromL(N3, N3, L);
    expect(N3[0]).toBeCloseTo(s, 15);
    const I: Vec3 = [s, -s, 0];
    reflectGLSL(I, I, N);
    expect(I[1]).toBeCloseTo(s, 15);
  });
});

const unitVector = fc
  .tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }))
  .filter(([x, y, z]) => Math.hypot(x, y, z) > 1e-3)
  .map((v) => {
    const out = vec3();
    normalize(out, v);
    return out;
  });

describe('reflection properties', () => {
  it('R is unit, makes the same angle with N as L, lies in the plane of N and L, and both formulas agree', () => {
    fc.assert(
      fc.property(unitVector, unitVector, (N, L) => {
        const R = reflectLecture(vec3(), N, L);
        const Rg = reflectGLSLFromL(vec3(), N, L);
        expect(Math.abs(Math.hypot(...R) - 1)).toBeLessThan(1e-14);
        expect(Math.abs(dot(N, R) - dot(N, L))).toBeLessThan(1e-14);
        // R + L is parallel to N: (R + L) = 2(N·L)N
        for (let i = 0; i < 3; i++) expect(Math.abs(R[i] + L[i] - 2 * dot(N, L) * N[i])).toBeLessThan(1e-14);
        for (let i = 0; i < 3; i++) expect(Math.abs(R[i] - Rg[i])).toBeLessThan(1e-15);
      }),
      { seed: 42, numRuns: 5000 },
    );
  });
});
