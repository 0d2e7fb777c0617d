/** The largest n that `specularFactor` raises by repeated squaring. */
export const squaringLimit = 1024;

/**
 * The specular factor max(0, R·V)^n.
 *
 * n = 0 gives 1 for every R·V, including 0 (0^0 = 1, as Math.pow and the
 * lecture's equation read literally). R·V is clamped to at most 1 so that
 * rounding in unit vectors cannot push the factor above 1 for huge n;
 * `upTo` = Number.MAX_VALUE lifts that for an un-normalised N, and the
 * result then saturates at Number.MAX_VALUE.
 *
 * An integer n up to `squaringLimit` (every preset's n, and the range a
 * lecture calls shiny) is raised by repeated squaring, `powInteger`: at most
 * 20 multiplications instead of Math.pow, which took about 60 % of a light
 * term's time. Every other n goes to Math.pow. The price is precision in the
 * last digits: squaring stays within (n − 1)·2⁻⁵³ of the exact power (at
 * most 1.1·10⁻¹³ relative), Math.pow within about one unit in the last place.
 * Both are far below what a float32 shader or a display can show.
 */
export function specularFactor(RdotV: number, n: number, upTo = 1): number {
  if (n === 0) return 1;
  // Math.min/max keep the value a plain float in optimised code (no boxing)
  const c = RdotV > 0 ? Math.min(RdotV, upTo) : 0;
  const power = n > 0 && n <= squaringLimit && Math.floor(n) === n ? powInteger(c, n) : Math.pow(c, n);
  return Math.min(Number.MAX_VALUE, power);
}

/**
 * c^n for a whole n ≥ 1 by binary powering (square, and multiply where n's
 * bit is set). Its relative error is at most (n − 1)·2⁻⁵³ to first order, as
 * for any chain of n − 1 multiplications (each squaring doubles the error
 * carried in); measured against the exact power about half of that
 * (tests/unit/math/specular.test.ts), where a float32 shader is at 6·10⁻⁸
 * at best. A result below the smallest normal float64 loses relative
 * precision but not absolute. An intermediate square that overflows to ∞ or
 * underflows to 0 is used only when c^n itself is out of range.
 */
export function powInteger(c: number, n: number): number {
  // n ≤ squaringLimit is a small integer: bit operations on it are exact
  let result = 1, square = c, e = n | 0;
  for (;;) {
    if (e & 1) result *= square;
    e >>= 1;
    if (e === 0) return result;
    square *= square;
  }
}

/**
 * The diffuse factor max(0, N·L), clamped to at most 1 against rounding.
 * `upTo` lifts the clamp for an un-normalised N (LightingOptions.renormalize).
 */
export function diffuseFactor(NdotL: number, upTo = 1): number {
  return NdotL > 0 ? Math.min(NdotL, upTo) : 0;
}
