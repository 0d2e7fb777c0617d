import { describe, expect, it } from 'vitest';
import { boundingSphere } from '../../../src/mesh/types';
import { uvSphere } from '../../../src/mesh/sphere';

describe('boundingSphere', () => {
  it('is centred on the box and reaches the farthest point', () => {
    const { center, radius } = boundingSphere([0, 0, 0, 2, 0, 0, 0, 4, 0, 1, 1, 6]);
    expect(center).toEqual([1, 2, 3]);
    // the farthest of the four points from (1, 2, 3): (0, 0, 0) and (2, 0, 0) and (0, 4, 0) at √14, (1, 1, 6) at √10
    expect(radius).toBeCloseTo(Math.sqrt(14), 14);
  });

  it('holds a unit sphere mesh with radius 1, not half its box diagonal (√3)', () => {
    const { center, radius } = boundingSphere(uvSphere(32, 16).positions);
    for (const c of center) expect(Math.abs(c)).toBeLessThan(1e-6);
    expect(radius).toBeCloseTo(1, 6);
  });

  it('does not overflow at ±1e308, and has a defined answer for no points and one point', () => {
    const { center, radius } = boundingSphere([-1e308, 0, 0, 1e308, 0, 0]);
    expect(center).toEqual([0, 0, 0]);
    expect(radius).toBe(1e308);
    expect(boundingSphere([])).toEqual({ center: [0, 0, 0], radius: 0 });
    expect(boundingSphere([5, -3, 2])).toEqual({ center: [5, -3, 2], radius: 0 });
  });
});
