/**
 * Light attenuation f_att = min(1, 1 / (c1 + c2·d + c3·d²)).
 *
 * The defaults (c1, c2, c3) = (1, 0, 0) mean no attenuation. A denominator
 * that is zero (or, for unvalidated input, negative or NaN) gives 1: the
 * light is not attenuated rather than infinitely bright. A denominator that
 * overflows to +∞ (a very distant light) gives 0.
 */
export function attenuation(c1: number, c2: number, c3: number, d: number): number {
  const denominator = c1 + c2 * d + c3 * d * d;
  if (!(denominator > 0)) return 1;
  return Math.min(1, 1 / denominator);
}
