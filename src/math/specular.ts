/**
 * The specular factor max(0, R·V)^n.
 *
 * n = 0 gives 1 for every R·V, including 0 (0^0 = 1, as Math.pow and the
 * lecture's equation read literally). R·V is clamped to at most 1 so that
 * rounding in unit vectors cannot push the factor above 1 for huge n;
 * `upTo` = Number.MAX_VALUE lifts that for an un-normalised N, and the
 * result then saturates at Number.MAX_VALUE.
 */
export function specularFactor(RdotV: number, n: number, upTo = 1): number {
  if (n === 0) return 1;
  // Math.min/max keep the value a plain float in optimised code (no boxing)
  const c = RdotV > 0 ? Math.min(RdotV, upTo) : 0;
  return Math.min(Number.MAX_VALUE, Math.pow(c, n));
}

/**
 * The diffuse factor max(0, N·L), clamped to at most 1 against rounding.
 * `upTo` lifts the clamp for an un-normalised N (LightingOptions.renormalize).
 */
export function diffuseFactor(NdotL: number, upTo = 1): number {
  return NdotL > 0 ? Math.min(NdotL, upTo) : 0;
}
