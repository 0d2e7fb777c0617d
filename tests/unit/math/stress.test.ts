import { describe, expect, it } from 'vitest';
import { runStress } from '../../fuzz/stress';

describe('numerical stress (10^4 adversarial cases; npm run stress runs 10^6)', () => {
  it('keeps every output finite and in range, every flag right, and the R formulas within 1e-12', () => {
    const report = runStress(10_000, 2026);
    expect(report.failures).toEqual([]);
    expect(report.worstReflectDisagreement.value).toBeLessThanOrEqual(1e-12);
    expect(report.worstUnitError.value).toBeLessThan(1e-14);
    // the crafted cases did happen
    expect(report.flagCounts.lightAtPoint).toBeGreaterThan(500);
    expect(report.flagCounts.eyeAtPoint).toBeGreaterThan(500);
    expect(report.flagCounts.degenerateNormal).toBeGreaterThan(1000);
    expect(report.flagCounts.specularBehindSurface).toBeGreaterThan(100);
  });
});
