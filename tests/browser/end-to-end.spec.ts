/**
 * End to end through the transforms (#17, item 3): the GPU's camera-space P
 * and N and its colour against float64 values computed from the mesh's own
 * vertices (the ray through each pixel centre, barycentric on the hit
 * triangle, Model·View for P, (T^T)^-1 for N, the lights by View), under
 * rotation, non-uniform scale, mirroring and a moved camera. The pitfall
 * "normals × M" is the negative control: a wrong normal matrix must fail.
 */
import { expect, test, type Page } from '@playwright/test';
import type { EndToEndConfig } from './harness';
import type { EndToEndReport } from '../../src/gl/accuracy';

async function measure(page: Page, cfg: EndToEndConfig): Promise<EndToEndReport> {
  return page.evaluate((c) => (window as unknown as { measureEndToEnd: (c: EndToEndConfig) => EndToEndReport }).measureEndToEnd(c), cfg);
}

/** R_axis(θ) · diag(s) as a column-major 4×4, with a translation */
function model(axis: [number, number, number], angle: number, s: [number, number, number], t: [number, number, number] = [0, 0, 0]): number[] {
  const len = Math.hypot(...axis), [x, y, z] = axis.map((a) => a / len);
  const c = Math.cos(angle), si = Math.sin(angle), C = 1 - c;
  const R = [
    [c + x * x * C, x * y * C - z * si, x * z * C + y * si],
    [y * x * C + z * si, c + y * y * C, y * z * C - x * si],
    [z * x * C - y * si, z * y * C + x * si, c + z * z * C],
  ];
  const m = new Array<number>(16).fill(0);
  for (let col = 0; col < 3; col++) for (let row = 0; row < 3; row++) m[col * 4 + row] = R[row][col] * s[col];
  m[12] = t[0]; m[13] = t[1]; m[14] = t[2]; m[15] = 1;
  return m;
}

test.describe('GPU against float64 from the mesh, through the transforms', () => {
  test.beforeEach(async ({ page }) => {
    await page.goto('/tests/browser/harness.html');
    await expect(page).toHaveTitle('harness ready');
  });

  const cases: Array<[string, EndToEndConfig]> = [
    ['identity model, the default camera', {}],
    ['rotation and non-uniform scale, a moved camera', { model: model([1, 2, 0.5], 0.7, [1.6, 0.7, 1.1]), eye: [2.2, 1.4, 3.1], n: 40 }],
    ['mirrored (scale −1 in x) and rotated', { model: model([0.3, 1, 0.2], -0.9, [-1, 1, 1]), eye: [-1.5, 0.8, 3.0], n: 24 }],
    ['non-uniform, translated, seen from below', { model: model([0, 0, 1], 0.4, [0.8, 1.5, 0.6], [0.3, -0.2, 0.1]), eye: [0.5, -2.4, 2.2], lights: 3, n: 64 }],
    ['Blinn-Phong, mirrored twice (det > 0)', { model: model([1, 0, 0], 0.5, [-1.2, -0.8, 1]), eye: [1, 1, 3], reflectionModel: 'blinn', n: 60 }],
    // camera coordinates put the origin at the eye, and float32 rounds a P 10⁴ away by 6·10⁻⁴: lit from such P, the
    // highlight was 6.5/255 off at n = 10⁴; the GPU's positions are now relative to the mesh's centre (Frame.origin)
    ['the eye 10⁴ away, the highlight at n = 10⁴ filling the image', { n: 10000, ks: 1, aim: 'highlight', eye: [0, 0, 10000], size: 256 }],
  ];

  for (const [name, cfg] of cases) {
    test(name, async ({ page }) => {
      const r = await measure(page, cfg);
      const line = (e: EndToEndReport['alongRay']) => `P ${e.position.toExponential(2)}, N ${e.normal.toExponential(2)} rad, colour ${e.color255.toExponential(2)}/255`;
      console.log(`${name}: ${r.samples} samples; along the GPU's ray ${line(r.alongRay)}; through the pixel centre ${line(r.pixelCentre)}`);
      expect(r.samples).toBeGreaterThan(800);
      // the transforms in float32: P, N and I to float32's precision
      expect(r.alongRay.position, JSON.stringify(r.alongRay.worst.P)).toBeLessThan(5e-6);
      expect(r.alongRay.normal, JSON.stringify(r.alongRay.worst.N)).toBeLessThan(2e-5);
      expect(r.alongRay.color255, JSON.stringify(r.alongRay.worst.color)).toBeLessThan(0.01);
      // the projection: where each pixel looks, to the rasteriser's sub-pixel precision
      expect(r.pixelCentre.position, JSON.stringify(r.pixelCentre.worst.P)).toBeLessThan(3e-3);
      expect(r.pixelCentre.normal, JSON.stringify(r.pixelCentre.worst.N)).toBeLessThan(6e-3);
    });
  }

  test('a wrong normal matrix (× M) fails it under non-uniform scale: the comparison sees the upload', async ({ page }) => {
    const r = await measure(page, { model: model([1, 2, 0.5], 0.7, [1.6, 0.7, 1.1]), eye: [2.2, 1.4, 3.1], normalMatrix: 'model' });
    expect(r.samples).toBeGreaterThan(800);
    expect(r.alongRay.position).toBeLessThan(5e-6);
    expect(r.alongRay.normal).toBeGreaterThan(0.1);
    expect(r.alongRay.color255).toBeGreaterThan(5);
  });
});
