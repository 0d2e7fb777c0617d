import { describe, expect, it } from 'vitest';
import { diffuseFactor, powInteger, specularFactor, squaringLimit } from '../../../src/math/specular';

describe('specularFactor = max(0, R·V)^n', () => {
  it('is the power of the clamped cosine', () => {
    expect(specularFactor(0.5, 2)).toBe(0.25);
    expect(specularFactor(0.9, 32)).toBe(powInteger(0.9, 32));
    expect(specularFactor(0.9, 32.5)).toBe(Math.pow(0.9, 32.5));
    expect(specularFactor(0.9, squaringLimit + 1)).toBe(Math.pow(0.9, squaringLimit + 1));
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

/** A finite double > 0 as mantissa·2^exponent, both exact (BigInt, integer). */
function exactParts(x: number): [bigint, number] {
  const view = new DataView(new ArrayBuffer(8));
  view.setFloat64(0, x);
  const bits = view.getBigUint64(0);
  const biased = Number((bits >> 52n) & 0x7ffn);
  const fraction = bits & ((1n << 52n) - 1n);
  return biased === 0 ? [fraction, -1074] : [fraction | (1n << 52n), biased - 1075];
}

/** |x − c^n| / c^n with c^n computed exactly in integers. */
function relativeErrorOfPower(x: number, c: number, n: number): number {
  const [m, e] = exactParts(c);
  const [a, f] = exactParts(x);
  const exact = m ** BigInt(n); // c^n = exact·2^(e·n)
  const shift = f - e * n; // x = a·2^f = (a·2^shift)·2^(e·n)
  const [num, den] = shift >= 0 ? [a << BigInt(shift), exact] : [a, exact << BigInt(-shift)];
  const diff = num > den ? num - den : den - num;
  return Number((diff << 80n) / den) / 2 ** 80;
}

describe('powInteger: c^n by repeated squaring', () => {
  const u = 2 ** -53;
  it('stays within (n − 1)·2⁻⁵³ of the exact power, measured against integer arithmetic', () => {
    let seed = 7;
    const random = () => ((seed = (seed * 16807) % 2147483647) / 2147483647);
    for (const n of [1, 2, 3, 5, 7, 32, 48, 100, 120, 255, 777, 1000, squaringLimit]) {
      let worst = 0;
      for (let k = 0; k < 12; k++) {
        // c^n between 1e-300 and 1, so that the result is a normal float64
        const c = Math.exp(-random() * 690 / n);
        const x = powInteger(c, n);
        const error = relativeErrorOfPower(x, c, n);
        worst = Math.max(worst, error);
        expect(error, `c = ${c}, n = ${n}`).toBeLessThanOrEqual(Math.max(1, n - 1) * u);
      }
      if (n === 1) expect(worst).toBe(0);
    }
  });
  it('is exact where every product is: powers of two and small integers', () => {
    expect(powInteger(0.5, 1074)).toBe(2 ** -1074);
    expect(powInteger(3, 33)).toBe(3 ** 33);
    expect(powInteger(0, 5)).toBe(0);
    expect(powInteger(1, squaringLimit)).toBe(1);
  });
  it('overflows and underflows where c^n does, with no NaN', () => {
    expect(powInteger(0.5, 1076)).toBe(0);
    expect(powInteger(2, 1024)).toBe(Infinity);
    expect(specularFactor(1e10, 40, Number.MAX_VALUE)).toBe(Number.MAX_VALUE);
    expect(specularFactor(1e-10, 40, Number.MAX_VALUE)).toBe(0);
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
