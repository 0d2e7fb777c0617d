import { describe, expect, it } from 'vitest';
import { diffuseFactor, specularFactor } from '../../../src/math/specular';

describe('specularFactor = max(0, R·V)^n', () => {
  it('is the power of the clamped cosine', () => {
    expect(specularFactor(0.5, 2)).toBe(0.25);
    expect(specularFactor(0.9, 32)).toBe(Math.pow(0.9, 32));
    expect(specularFactor(-0.5, 2)).toBe(0);
  });
  it('treats 0^0 as 1: n = 0 gives 1 for every R·V', () => {
    expect(specularFactor(0, 0)).toBe(1);
    expect(specularFactor(-1, 0)).toBe(1);
    expect(specularFactor(0.3, 0)).toBe(1);
  });
  it('never exceeds 1, even for a cosine rounded above 1 and a huge exponent', () => {
    expect(specularFactor(1 + 1e-15, 1e6)).toBe(1);
  });
  it('underflows to 0 for huge exponents, never NaN', () => {
    expect(specularFactor(0.5, 1e6)).toBe(0);
    expect(specularFactor(NaN, 10)).toBe(0);
  });
});

describe('diffuseFactor = max(0, N·L)', () => {
  it('clamps negative cosines to 0 and rounding above 1 to 1', () => {
    expect(diffuseFactor(-0.2)).toBe(0);
    expect(diffuseFactor(0.7)).toBe(0.7);
    expect(diffuseFactor(1 + 1e-16 * 4)).toBe(1);
    expect(diffuseFactor(-0)).toBe(0);
  });
});
