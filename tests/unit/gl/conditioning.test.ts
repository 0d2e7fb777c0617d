import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { FLT_MAX, cameraScale, clampFloat32, farLight, fitsFloat32, gpuLight, type GpuLight } from '../../../src/gl/conditioning';
import { attenuation } from '../../../src/math/attenuation';

const fresh = (): GpuLight => ({ position: [0, 0, 0], attenuation: [0, 0, 0], moved: false });

/** f_att and the unit direction to the light from point P, as the shader computes them, but in float64 */
function shaderView(l: GpuLight, P: number[]) {
  const t = l.position.map((x, i) => x - P[i]);
  const d = Math.hypot(t[0], t[1], t[2]);
  return { f: attenuation(l.attenuation[0], l.attenuation[1], l.attenuation[2], d), L: t.map((x) => x / d) };
}

describe('cameraScale', () => {
  it('leaves ordinary scenes unscaled', () => {
    for (const e of [2 ** -16, 1e-3, 1, 4.2, 1e4, 2 ** 16]) expect(cameraScale(e)).toBe(1);
  });

  it('is a power of two that brings the extent near 1', () => {
    fc.assert(fc.property(fc.double({ min: -300, max: 300, noNaN: true }), (e10) => {
      const extent = 10 ** e10;
      const s = cameraScale(extent);
      expect(Number.isInteger(Math.log2(s))).toBe(true);
      const fitted = extent / s;
      expect(fitted).toBeGreaterThanOrEqual(2 ** -16);
      expect(fitted).toBeLessThanOrEqual(2 ** 16);
      if (s !== 1) {
        expect(fitted).toBeGreaterThan(0.7);
        expect(fitted).toBeLessThan(1.42);
      }
    }), { seed: 7, numRuns: 2000 });
  });

  it('gives 1 for zero, negative and non-finite extents', () => {
    for (const e of [0, -1, NaN, Infinity]) expect(cameraScale(e)).toBe(1);
  });
});

describe('clampFloat32 and fitsFloat32', () => {
  it('keeps values inside float32 and maps NaN to 0', () => {
    expect(clampFloat32(1e300)).toBe(FLT_MAX);
    expect(clampFloat32(-Infinity)).toBe(-FLT_MAX);
    expect(clampFloat32(NaN)).toBe(0);
    expect(clampFloat32(0.25)).toBe(0.25);
    expect(Number.isFinite(Math.fround(FLT_MAX))).toBe(true);
  });

  it('tells values that overflow float32', () => {
    expect(fitsFloat32([1, 3e38, -3e38])).toBe(true);
    expect(fitsFloat32([1, 3.5e38])).toBe(false);
    expect(fitsFloat32([NaN])).toBe(false);
  });
});

describe('gpuLight', () => {
  it('uploads an ordinary light unchanged', () => {
    const l = gpuLight(fresh(), [1, 2, 3], [1, 0.1, 0.01], [0, 0, -4], 5, 1);
    expect(l.position).toEqual([1, 2, 3]);
    expect(l.attenuation).toEqual([1, 0.1, 0.01]);
    expect(l.moved).toBe(false);
  });

  it('scales distances exactly: the attenuation polynomial takes s and s²', () => {
    const s = 2 ** 300;
    const l = gpuLight(fresh(), [s, 2 * s, -3 * s], [0.5, 2 / s, 3 / (s * s)], [0, 0, -4 * s], 5 * s, s);
    expect(l.position).toEqual([1, 2, -3]);
    expect(l.attenuation[0]).toBe(0.5);
    expect(l.attenuation[1]).toBeCloseTo(2, 12);
    expect(l.attenuation[2]).toBeCloseTo(3, 12);
  });

  it('brings a far light closer without changing what the mesh sees (direction, f_att) beyond 1e-5', () => {
    const coordinate = fc.double({ min: -1, max: 1, noNaN: true });
    fc.assert(fc.property(
      fc.double({ min: -120, max: 120, noNaN: true }), // log10 of the scene size
      fc.double({ min: 6.5, max: 140, noNaN: true }), // log10 of the light's distance in scene sizes
      fc.tuple(coordinate, coordinate, coordinate), // direction to the light
      fc.tuple(coordinate, coordinate, coordinate), // a surface point inside the mesh's sphere
      fc.tuple(fc.double({ min: 0, max: 10, noNaN: true }), fc.double({ min: 0, max: 10, noNaN: true }), fc.double({ min: 0, max: 10, noNaN: true })),
      fc.boolean(),
      (sizeExp, farExp, dir, point, cRaw, attenuated) => {
        const size = 10 ** sizeExp;
        const len = Math.hypot(...dir);
        fc.pre(len > 1e-3);
        const center = [0, 0, -3 * size];
        const extent = 4 * size;
        const s = cameraScale(extent);
        const D = size * 10 ** farExp;
        const position = dir.map((x, i) => center[i] + (x / len) * D);
        // attenuation meant for the scene's size (c2 per size, c3 per size²), or none
        const c = attenuated ? [cRaw[0] + 0.1, cRaw[1] / size, cRaw[2] / (size * size)] : [1, 0, 0];
        const l = gpuLight(fresh(), position, c, center, extent, s);
        expect(l.moved).toBe(D > farLight * extent);
        for (const v of [...l.position, ...l.attenuation]) expect(Number.isFinite(Math.fround(v))).toBe(true);
        const P = point.map((x, i) => center[i] + x * size);
        const truth = { f: attenuation(c[0], c[1], c[2], Math.hypot(...position.map((x, i) => x - P[i]))), L: position.map((x, i) => (x - P[i])) };
        const tl = Math.hypot(...truth.L);
        truth.L = truth.L.map((x) => x / tl);
        const gpu = shaderView(l, P.map((x) => x / s));
        expect(Math.abs(gpu.f - truth.f)).toBeLessThanOrEqual(1e-5 * truth.f + 1e-30);
        for (let i = 0; i < 3; i++) expect(Math.abs(gpu.L[i] - truth.L[i])).toBeLessThan(1e-5);
      },
    ), { seed: 11, numRuns: 3000 });
  });

  it('never uploads an infinite attenuation, even when f_att underflows', () => {
    const l = gpuLight(fresh(), [0, 0, 1e150], [1e12, 1e12, 1e12], [0, 0, -1], 2, 1);
    expect(l.moved).toBe(true);
    expect(l.attenuation[0]).toBe(FLT_MAX);
    const m = gpuLight(fresh(), [0, 0, 1], [1e12, 1e12, 1e12], [0, 0, -1], 2, 2 ** 400);
    expect(m.attenuation[2]).toBe(FLT_MAX);
  });
});
