import { describe, expect, it } from 'vitest';
import { pickMesh } from '../../../src/mesh/pick';
import { uvSphere } from '../../../src/mesh/sphere';
import { plane } from '../../../src/mesh/shapes';

describe('pickMesh', () => {
  it('hits the front of a sphere first, with the interpolated normal', () => {
    const hit = pickMesh(uvSphere(32, 16), [0.1, 0.2, 5], [0, 0, -1])!;
    expect(hit).not.toBeNull();
    expect(hit.position[2]).toBeGreaterThan(0.9);
    expect(hit.t).toBeCloseTo(5 - hit.position[2], 12);
    const len = Math.hypot(...hit.normal);
    expect(hit.normal[2] / len).toBeGreaterThan(0.95);
    expect(hit.barycentric.reduce((a, b) => a + b)).toBeCloseTo(1, 12);
  });

  it('misses when the ray passes by, and finds a plane exactly', () => {
    expect(pickMesh(uvSphere(16, 8), [3, 0, 5], [0, 0, -1])).toBeNull();
    const hit = pickMesh(plane(1, 4), [0.3, 2, -0.2], [0, -1, 0])!;
    expect(hit.position).toEqual([0.3, 0, -0.2]);
    expect(hit.normal).toEqual([0, 1, 0]);
  });
});
