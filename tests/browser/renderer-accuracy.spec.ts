import { expect, test, type Page } from '@playwright/test';
import type { MeasureConfig } from './harness';

type Report = { pixels: number; max255: number; mean255: number; nonFinite: number; max8?: number; worst: unknown; highlight: { pixels: number; peakFactor: number; max255: number }; variant: { generic: boolean; defines: Record<string, unknown> } | null };

async function measure(page: Page, cfg: MeasureConfig): Promise<Report> {
  return page.evaluate((c) => (window as unknown as { measure: (c: MeasureConfig) => Report }).measure(c), cfg);
}

test.describe('GPU image against the float64 reference', () => {
  test.beforeEach(async ({ page }) => {
    await page.goto('/tests/browser/harness.html');
    await expect(page).toHaveTitle('harness ready');
  });

  const bound = 0.01; // in 1/255, interior pixels, per-fragment shading

  const cases: Array<[string, MeasureConfig]> = [
    ['n = 0', { n: 0 }],
    ['n = 1', { n: 1 }],
    ['n = 32', { n: 32 }],
    ['n = 1000', { n: 1000 }],
    ['n = 10000, hot highlight', { n: 10000, ks: 1, Is: 1 }],
    ['n = 1000, hot highlight, GLSL reflect', { n: 1000, ks: 1, Is: 1, reflect: 'glsl' }],
    ['gated specular', { n: 8, specular: 'gated' }],
    ['Blinn-Phong n = 32', { n: 32, reflectionModel: 'blinn' }],
    ['Blinn-Phong n = 10000', { n: 10000, ks: 1, reflectionModel: 'blinn' }],
    ['16 lights, attenuated', { lights: 16, n: 64, attenuated: true }],
    ['scale 1e-3', { n: 200, scale: 1e-3, attenuated: true }],
    ['scale 1e4', { n: 200, scale: 1e4, attenuated: true }],
    ['scale 1e100 (beyond float32, conditioned)', { n: 200, scale: 1e100, attenuated: true }],
    ['scale 1e-100 (below float32, conditioned)', { n: 200, scale: 1e-100, attenuated: true }],
    ['a light 1e39 away, unattenuated', { n: 64, farLight: 1e39 }],
    ['a light 1e5 beyond the sphere (near and far planes from the mesh alone)', { n: 64, farLight: 1e5, farDirection: [0.3, 0.9, -0.3] }],
    ['scale 1e120 with a light 1e25 scene sizes away', { n: 64, scale: 1e120, attenuated: true, farLight: 1e25 }],
    ['specular only', { n: 50, terms: 'specular' }],
    ['generic program, 5 lights', { lights: 5, n: 100, program: 'generic' }],
  ];

  for (const [name, cfg] of cases) {
    test(`per-fragment Phong: ${name}`, async ({ page }) => {
      const r = await measure(page, cfg);
      console.log(`${name}: max ${r.max255.toExponential(2)}/255, mean ${r.mean255.toExponential(2)}/255 over ${r.pixels} px`);
      expect(r.pixels).toBeGreaterThan(5000);
      expect(r.nonFinite).toBe(0);
      expect(r.max255, JSON.stringify(r.worst)).toBeLessThanOrEqual(bound);
      expect(r.max8).toBeLessThanOrEqual(1);
    });
  }

  // Dense sampling of the highlight (#17): the camera looks at the first light's highlight peak with a
  // field of view that just holds the region where the factor is ≥ 0.01, so that a third of the pixels
  // lie inside it and the peak itself is sampled. (The whole-sphere views above put 2 pixels inside the
  // highlight at n = 10⁴.) npm run stress runs the same cases at 1024² for ≥ 10⁵ samples each.
  const denseSize = 384;
  for (const n of [0, 1, 32, 1000, 10000, 100000]) {
    test(`dense highlight, n = ${n}: Phong and Blinn-Phong, gated and not, I_s·k_s = 0.25 and 1`, async ({ page }) => {
      const lines: string[] = [];
      for (const reflectionModel of ['phong', 'blinn'] as const) {
        for (const specular of ['lecture', 'gated'] as const) {
          for (const ks of [0.25, 1]) {
            const r = await measure(page, { n, ks, Is: 1, size: denseSize, aim: 'highlight', reflectionModel, specular });
            const what = `${reflectionModel}, ${specular}, I_s·k_s = ${ks}`;
            lines.push(`${what}: ${r.highlight.pixels} highlight samples, peak factor ${r.highlight.peakFactor.toFixed(6)}, max ${r.highlight.max255.toExponential(2)}/255 (all ${r.max255.toExponential(2)})`);
            expect(r.nonFinite, what).toBe(0);
            // dense: a large share of the image inside the highlight, and its peak among the samples
            expect(r.highlight.pixels, what).toBeGreaterThan(denseSize * denseSize * 0.15);
            expect(r.highlight.peakFactor, what).toBeGreaterThan(0.9995);
            expect(r.highlight.max255, `${what}: ${JSON.stringify(r.worst)}`).toBeLessThanOrEqual(bound);
            expect(r.max255, what).toBeLessThanOrEqual(bound);
          }
        }
      }
      console.log(`n = ${n}:\n  ${lines.join('\n  ')}`);
    });
  }

  test('naive pow against the stable form at n = 10000, densely sampled', async ({ page }) => {
    const cfg = { n: 10000, ks: 1, Is: 1, size: denseSize, aim: 'highlight' } as const;
    const stable = await measure(page, cfg);
    const naive = await measure(page, { ...cfg, specularPower: 'naive' });
    console.log(`n = 10000, ${naive.highlight.pixels} highlight samples: stable max ${stable.highlight.max255.toExponential(2)}/255, naive max ${naive.highlight.max255.toExponential(2)}/255`);
    expect(naive.nonFinite).toBe(0);
    expect(naive.highlight.pixels).toBeGreaterThan(denseSize * denseSize * 0.15);
    // pow(R·V, n) multiplies R·V's rounding (6·10⁻⁸) by n near the peak: about 1.4/255 there,
    // which a sparse image misses (it reported 0.015/255)
    expect(naive.highlight.max255).toBeGreaterThan(0.5);
    expect(stable.highlight.max255 * 100).toBeLessThan(naive.highlight.max255);
  });

  // pow(0, n) = exp2(n·log2(0)) and SwiftShader's log2(0) = −127: without an explicit 0 where R·V ≤ 0 the
  // naive form lit half the sphere at n = 0.01 (84.6/255 off). 0 < n < 1 is ill-conditioned as R·V → 0⁺,
  // hence 1/255 here rather than the stable form's bound
  for (const program of ['specialised', 'generic'] as const) {
    for (const n of [0.01, 0.5]) {
      test(`naive pow, n = ${n}, ${program} program: no highlight where R·V ≤ 0`, async ({ page }) => {
        const r = await measure(page, { n, ks: 1, Is: 1, specularPower: 'naive', program, terms: 'specular' });
        expect(r.pixels).toBeGreaterThan(5000);
        expect(r.nonFinite).toBe(0);
        expect(r.max255, JSON.stringify(r.worst)).toBeLessThanOrEqual(1);
      });
    }
  }

  test('flat and Gouraud shading (reported, not asserted beyond finiteness)', async ({ page }) => {
    for (const shading of ['flat', 'gouraud'] as const) {
      const r = await measure(page, { n: 32, shading });
      console.log(`${shading}: max ${r.max255.toFixed(2)}/255, mean ${r.mean255.toFixed(3)}/255`);
      expect(r.nonFinite).toBe(0);
      expect(r.pixels).toBeGreaterThan(5000);
    }
  });
});
