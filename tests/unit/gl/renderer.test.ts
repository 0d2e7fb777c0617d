import { describe, expect, it } from 'vitest';
import { mirrors } from '../../../src/gl/renderer';

describe('mirrors: the winding the renderer takes as front', () => {
  const diag = (x: number, y: number, z: number) => [x, 0, 0, 0, 0, y, 0, 0, 0, 0, z, 0, 5, 6, 7, 1];

  it('is true for an odd number of negative scales, false for an even number and for rotations', () => {
    expect(mirrors(diag(1, 1, 1))).toBe(false);
    expect(mirrors(diag(-1, 1, 1))).toBe(true);
    expect(mirrors(diag(-2, -0.5, 1))).toBe(false);
    expect(mirrors(diag(-1, -1, -1))).toBe(true);
    const c = Math.cos(2), s = Math.sin(2);
    expect(mirrors([c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])).toBe(false);
  });

  it('reads only the 3×3: the translation does not count, a singular model is no mirror', () => {
    expect(mirrors([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -9, -9, -9, 1])).toBe(false);
    expect(mirrors(diag(0, 1, 1))).toBe(false);
  });
});
