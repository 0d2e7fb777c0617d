import { describe, expect, it } from 'vitest';
import { attenuation } from '../../../src/math/attenuation';

describe('f_att = min(1, 1/(c1 + c2·d + c3·d²))', () => {
  it('is 1 for the default constants at any distance', () => {
    for (const d of [0, 0.5, 1, 100, 1e150]) expect(attenuation(1, 0, 0, d)).toBe(1);
  });
  it('follows the formula', () => {
    expect(attenuation(1, 0.5, 0.25, 2)).toBe(1 / 3);
    expect(attenuation(0, 0, 1, 4)).toBe(1 / 16);
    expect(attenuation(0, 1, 0, 8)).toBe(1 / 8);
  });
  it('is capped at 1 when the denominator is below 1', () => {
    expect(attenuation(0.5, 0, 0, 3)).toBe(1);
    expect(attenuation(0, 0, 1, 0.5)).toBe(1);
  });
  it('is 1 for a zero denominator (no attenuation, not infinite light)', () => {
    expect(attenuation(0, 0, 0, 5)).toBe(1);
    expect(attenuation(0, 1, 1, 0)).toBe(1);
  });
  it('is 1 for negative or NaN denominators from unvalidated input', () => {
    expect(attenuation(-1, 0, 0, 1)).toBe(1);
    expect(attenuation(NaN, 0, 0, 1)).toBe(1);
  });
  it('goes to 0, not NaN, when the denominator overflows', () => {
    expect(attenuation(1, 0, 1, 1e200)).toBe(0);
    expect(attenuation(0, 1e12, 1e12, 1e150)).toBe(0);
  });
});
