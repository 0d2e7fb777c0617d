import { describe, expect, it } from 'vitest';
import { formatError, lessonScene, scalePosition } from '../../../src/ui/precision';

describe('the numerics lesson', () => {
  it('writes errors with two digits and a power of ten below 0.1, in either language', () => {
    expect(formatError(0.86, 'de')).toBe('0,86');
    expect(formatError(0.86, 'en')).toBe('0.86');
    expect(formatError(1.72e-3, 'de')).toBe('1,7·10⁻³');
    expect(formatError(9.96e-3, 'en')).toBe('1.0·10⁻²');
    expect(formatError(0, 'en')).toBe('0');
    expect(formatError(NaN, 'de')).toBe('–');
  });
  it('places errors on the logarithmic scale 10⁻⁴ … 1 (in 1/255)', () => {
    expect(scalePosition(1e-4)).toBeCloseTo(0, 12);
    expect(scalePosition(1e-2)).toBeCloseTo(0.5, 12);
    expect(scalePosition(1)).toBeCloseTo(1, 12);
    expect(scalePosition(100)).toBe(1);
    expect(scalePosition(1e-9)).toBe(0);
    expect(scalePosition(0)).toBe(0);
    expect(scalePosition(NaN)).toBe(0);
  });
  it('aims its camera at the highlight peak, where N bisects L and V', () => {
    const { scene, fovY } = lessonScene();
    const P = scene.camera.target;
    const unit = (v: number[]) => v.map((x) => x / Math.hypot(...v));
    const L = unit(scene.lights[0].position.map((x, i) => x - P[i]));
    const V = unit(scene.camera.eye.map((x, i) => x - P[i]));
    const N = unit([...P]);
    const H = unit(L.map((x, i) => x + V[i]));
    expect(Math.hypot(...N.map((x, i) => x - H[i]))).toBeLessThan(1e-12);
    // narrow enough that the highlight (factor ≥ 0.01 within about 0.03 rad of R = V at n = 10⁴) fills it
    expect(fovY).toBeGreaterThan(0.005);
    expect(fovY).toBeLessThan(0.05);
  });
});
