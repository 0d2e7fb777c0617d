import { expect, test } from '@playwright/test';
import { chromiumArgs, findChromium } from './find-chromium';
import { settle } from './helpers';

// `npm test` soaks for 2 minutes; `npm run soak` for 30 (SOAK_SECONDS=1800).
const seconds = Number(process.env.SOAK_SECONDS ?? 120);
test.use({ launchOptions: { executablePath: findChromium(), args: [...chromiumArgs, '--enable-precise-memory-info', '--js-flags=--expose-gc'] } });
test.setTimeout((seconds + 120) * 1000);

test(`soak: ${seconds} s of scripted use leave the heap flat and raise no error`, async ({ page }) => {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  await page.goto('/');
  await settle(page);
  const frameMs = () => page.evaluate(() => {
    const r = (window as unknown as { phongLab: { view: { renderer: { draw(): void; gl: WebGL2RenderingContext } } } }).phongLab.view.renderer;
    const px = new Uint8Array(4);
    const times: number[] = [];
    for (let i = 0; i < 15; i++) {
      const t0 = performance.now();
      r.draw();
      r.gl.readPixels(0, 0, 1, 1, r.gl.RGBA, r.gl.UNSIGNED_BYTE, px);
      times.push(performance.now() - t0);
    }
    return times.sort((a, b) => a - b)[7];
  });
  const heap = () => page.evaluate(async () => {
    const g = (window as unknown as { gc?: () => void }).gc;
    g?.();
    await new Promise((r) => setTimeout(r, 50));
    g?.();
    return (performance as unknown as { memory: { usedJSHeapSize: number } }).memory.usedJSHeapSize;
  });
  const presets = ['sphere', 'shinyThree', 'fiveLights', 'reflection', 'scaled'];
  const meshes = ['uvSphere', 'torus', 'teapot', 'cube', 'icoSphere'];
  const round = async (i: number) => {
    await page.locator('#preset').selectOption(presets[i % presets.length]);
    const slider = page.locator('[data-param="n"]');
    await slider.focus();
    for (let k = 0; k < 5; k++) await page.keyboard.press(k % 2 ? 'ArrowLeft' : 'ArrowRight');
    await page.locator('[data-control="mesh"] select').selectOption(meshes[i % meshes.length]);
    const handle = page.locator('svg.lab2d [data-handle="light"]');
    if (await handle.count()) {
      await handle.focus();
      await page.keyboard.press('ArrowUp');
      await page.keyboard.press('ArrowLeft');
    }
    if (i % 3 === 0) await page.locator('#lang-toggle').click();
    if (i % 4 === 0) {
      await page.locator('body').press('p');
      await page.locator('body').press('PageDown');
      await page.locator('body').press('p');
    }
    if (i % 5 === 0) await page.locator('[data-action="check"]').click();
    if (i % 7 === 0) {
      await page.locator('#scene-import').setInputFiles({ name: 'bad.json', mimeType: 'application/json', buffer: Buffer.from('{"ambient": [1,2]}') });
    }
    await settle(page);
  };
  // warm-up: every preset, mesh and variant once
  for (let i = 0; i < 10; i++) await round(i);
  const startFrame = await frameMs();
  const samples: number[] = [await heap()];
  const t0 = Date.now();
  let i = 10;
  while (Date.now() - t0 < seconds * 1000) {
    await round(i++);
    if (i % 10 === 0) samples.push(await heap());
  }
  await page.locator('#preset').selectOption('sphere');
  await page.locator('[data-control="mesh"] select').selectOption('uvSphere');
  await settle(page);
  samples.push(await heap());
  const endFrame = await frameMs();
  const growthMB = (samples[samples.length - 1] - samples[0]) / 1e6;
  console.log(`soak: ${i - 10} rounds in ${seconds} s; heap ${(samples[0] / 1e6).toFixed(1)} → ${(samples[samples.length - 1] / 1e6).toFixed(1)} MB (${growthMB.toFixed(2)} MB); frame ${startFrame.toFixed(1)} → ${endFrame.toFixed(1)} ms (${(endFrame / startFrame).toFixed(2)}×)`);
  expect(errors).toEqual([]);
  expect(growthMB).toBeLessThan(5);
  // frame time: asserted within 10 % only in the long soak (a 2-minute run on this machine is too noisy for it)
  if (seconds >= 1800) expect(endFrame / startFrame).toBeLessThan(1.1);
});
