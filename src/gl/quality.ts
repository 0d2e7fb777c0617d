/**
 * The "auto" quality: the cheapest shading method whose error stays within a
 * budget, read from the benchmark's table (src/gl/quality-table.json,
 * written by `npm run bench`).
 */
import table from './quality-table.json';
import type { ShadingMethod } from './render-options';

export interface QualityRow {
  method: ShadingMethod | 'blinn';
  /** median frame time relative to an unlit fill, averaged over the benchmark's scenes */
  timeToFill: number;
  /** largest error against the float64 reference seen in the benchmark, in 1/255 */
  maxError255: number;
}

export const qualityTable: readonly QualityRow[] = (table as { rows: QualityRow[] }).rows;

/** The default budget: the displayed 8-bit value is off by at most one step. */
export const defaultBudget255 = 1;

export function autoShading(budget255 = defaultBudget255, rows: readonly QualityRow[] = qualityTable): ShadingMethod {
  const ok = rows.filter((r) => r.method !== 'blinn' && r.maxError255 <= budget255).sort((a, b) => a.timeToFill - b.timeToFill);
  return (ok[0]?.method as ShadingMethod | undefined) ?? 'phong';
}
