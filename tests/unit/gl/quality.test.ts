import { describe, expect, it } from 'vitest';
import { autoShading, qualityTable } from '../../../src/gl/quality';

describe('auto quality', () => {
  it('picks the cheapest method within the error budget', () => {
    const rows = [
      { method: 'flat' as const, timeToFill: 2, maxError255: 20 },
      { method: 'gouraud' as const, timeToFill: 3, maxError255: 0.8 },
      { method: 'phong' as const, timeToFill: 5, maxError255: 0.001 },
    ];
    expect(autoShading(1, rows)).toBe('gouraud');
    expect(autoShading(0.01, rows)).toBe('phong');
    expect(autoShading(50, rows)).toBe('flat');
    expect(autoShading(1e-9, rows)).toBe('phong'); // nothing fits: the most accurate
  });

  it('reads the committed benchmark table: per-fragment Phong within 1/255', () => {
    const phong = qualityTable.find((r) => r.method === 'phong')!;
    expect(phong.maxError255).toBeLessThan(0.01);
    expect(autoShading()).toBe('phong');
  });
});
