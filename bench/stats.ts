/** Statistics for interleaved benchmark rounds: medians, per-round ratios and bootstrap intervals. */
import { mulberry32 } from '../src/lesson/random';

export function median(xs: readonly number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
}

/** The q-quantile (0..1) by linear interpolation between order statistics. */
export function quantile(xs: readonly number[], q: number): number {
  const s = [...xs].sort((a, b) => a - b);
  const pos = (s.length - 1) * q, lo = Math.floor(pos), hi = Math.ceil(pos);
  return s[lo] + (s[hi] - s[lo]) * (pos - lo);
}

/** The app's seeded generator (mulberry32), so that a run's shuffles and resamples can be repeated. */
export const rng = mulberry32;

/** Fisher–Yates, in place. */
export function shuffle<T>(xs: T[], random: () => number): T[] {
  for (let i = xs.length - 1; i > 0; i--) {
    const j = Math.floor(random() * (i + 1));
    [xs[i], xs[j]] = [xs[j], xs[i]];
  }
  return xs;
}

/**
 * The median of per-round ratios a[r]/b[r] (both measured in round r) with
 * a 95 % percentile-bootstrap interval: rounds resampled with replacement.
 */
export function ratioInterval(a: readonly number[], b: readonly number[], random: () => number, resamples = 2000): { median: number; lo: number; hi: number } {
  if (a.length !== b.length || a.length === 0) throw new Error(`ratioInterval: ${a.length} against ${b.length} rounds`);
  const ratios = a.map((x, i) => x / b[i]);
  const medians: number[] = [];
  const sample = new Array<number>(ratios.length);
  for (let k = 0; k < resamples; k++) {
    for (let i = 0; i < ratios.length; i++) sample[i] = ratios[Math.floor(random() * ratios.length)];
    medians.push(median(sample));
  }
  return { median: median(ratios), lo: quantile(medians, 0.025), hi: quantile(medians, 0.975) };
}
