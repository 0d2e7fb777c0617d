import { readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { testChromiumArgs, findChromium } from './find-chromium';
import { settle } from './helpers';

// `npm test` soaks for 30 seconds (a smoke test of the long run); `npm run soak` for 30 minutes (SOAK_SECONDS=1800).
const seconds = Number(process.env.SOAK_SECONDS ?? 30);
/** the long soak asserts the frame times; the short one only reports them, from fewer samples */
const long = seconds >= 1800;
test.use({ launchOptions: { executablePath: findChromium(), args: [...testChromiumArgs, '--enable-precise-memory-info', '--js-flags=--expose-gc'] } });
// the warm-up (60 rounds in the long run) and the measurements at both ends come on top of the soak itself
test.setTimeout((seconds + 600) * 1000);

test(`soak: ${seconds} s of scripted use leave the heap flat and raise no error`, async ({ page }) => {
  const errors: string[] = [];
  // with the stack, so a failure here says where
  page.on('pageerror', (e) => errors.push(`${String(e)}\n${e.stack ?? ''}`));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  await page.goto('/');
  await settle(page);
  // the shader lab loads on its own once the page is idle: part of the start, not growth during the run
  await page.locator('.lab-editor .cm-editor').waitFor();
  /** ms per frame: the median of 41 samples (11 in the short soak) of four draws and one read-back (which waits for them), divided by four */
  const samplesPerMedian = long ? 41 : 11;
  const frameMs = (p: Page = page) => p.evaluate((n) => {
    const r = (window as unknown as { phongLab: { view: { renderer: { draw(): void; gl: WebGL2RenderingContext } } } }).phongLab.view.renderer;
    const px = new Uint8Array(4);
    const times: number[] = [];
    for (let i = 0; i < n; i++) {
      const t0 = performance.now();
      for (let k = 0; k < 4; k++) r.draw();
      r.gl.readPixels(0, 0, 1, 1, r.gl.RGBA, r.gl.UNSIGNED_BYTE, px);
      times.push((performance.now() - t0) / 4);
    }
    return times.sort((a, b) => a - b)[n >> 1];
  }, samplesPerMedian);
  const heap = () => page.evaluate(async () => {
    const g = (window as unknown as { gc?: () => void }).gc;
    g?.();
    await new Promise((r) => setTimeout(r, 50));
    g?.();
    return (performance as unknown as { memory: { usedJSHeapSize: number } }).memory.usedJSHeapSize;
  });
  const presets = ['sphere', 'shinyThree', 'fiveLights', 'reflection', 'scaled'];
  const meshes = ['uvSphere', 'torus', 'teapot', 'cube', 'icoSphere'];
  const goodScene = readFileSync(new URL('../../examples/reflection.json', import.meta.url));
  const canvas = page.locator('.view3d-canvas');
  /** every range slider, checkbox and select the controls declare, by its data-param */
  const controls = await page.evaluate(() => Array.from(document.querySelectorAll<HTMLInputElement | HTMLSelectElement>('input[type="range"][data-param], input[type="checkbox"][data-param], select[data-param]'))
    .map((e) => e.dataset.param!).filter((id) => id !== 'mesh' && id !== 'detail'));
  expect(controls.length).toBeGreaterThan(20);
  const touch = async (id: string) => {
    const el = page.locator(`[data-param="${id}"]`).first();
    if (!(await el.isVisible())) return;
    const kind = await el.evaluate((e) => (e instanceof HTMLSelectElement ? 'select' : (e as HTMLInputElement).type));
    if (kind === 'select') {
      const options = await el.evaluate((e) => Array.from((e as HTMLSelectElement).options).map((o) => o.value));
      await el.selectOption(options[(options.indexOf(await el.inputValue()) + 1) % options.length]);
    } else if (kind === 'checkbox') {
      await el.click();
      await el.click();
    } else {
      await el.focus();
      await page.keyboard.press('ArrowRight');
      await page.keyboard.press('ArrowLeft');
      await page.keyboard.press('ArrowRight');
    }
  };
  const dragLight3d = async () => {
    const b = (await canvas.boundingBox())!;
    const at = await page.evaluate(() => {
      const app = (window as unknown as { phongLab: { view: { project(p: number[]): [number, number] | null }; store: { state: { lights: { position: number[] }[] } } } }).phongLab;
      return app.store.state.lights.length ? app.view.project(app.store.state.lights[0].position) : null;
    });
    if (!at || at[0] < 5 || at[1] < 5 || at[0] > b.width - 5 || at[1] > b.height - 5) return;
    await page.mouse.move(b.x + at[0], b.y + at[1]);
    await page.mouse.down();
    await page.mouse.move(b.x + at[0] - 20, b.y + at[1] + 15, { steps: 4 });
    await page.mouse.move(b.x + at[0], b.y + at[1], { steps: 4 });
    await page.mouse.up();
  };
  const dragLight2d = async () => {
    const handle = page.locator('svg.lab2d [data-handle="light"]').first();
    if (!(await handle.count()) || !(await handle.isVisible())) return;
    // the lab redraws its SVG on every change: a handle found a moment ago may have been replaced
    const h = await handle.boundingBox();
    if (!h) return;
    await page.mouse.move(h.x + h.width / 2, h.y + h.height / 2);
    await page.mouse.down();
    await page.mouse.move(h.x + h.width / 2 + 12, h.y + h.height / 2 - 8, { steps: 4 });
    await page.mouse.up();
    await handle.focus();
    await page.keyboard.press('ArrowUp');
    await page.keyboard.press('ArrowLeft');
  };
  const round = async (i: number) => {
    await page.locator('#preset').selectOption(presets[i % presets.length]);
    // four of the declared controls per round, so every parameter is changed again and again
    for (let k = 0; k < 4; k++) await touch(controls[(i * 4 + k) % controls.length]);
    await page.locator('[data-control="mesh"] select').selectOption(meshes[i % meshes.length]);
    await dragLight3d();
    await dragLight2d();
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
    if (i % 7 === 3) {
      await page.locator('#scene-import').setInputFiles({ name: 'reflection.json', mimeType: 'application/json', buffer: goodScene });
    }
    await settle(page);
  };
  /** the same view at the start and the end: the sphere preset on the UV sphere with the first render settings */
  type Settings = { render: Record<string, unknown>; detail: number; lang: string };
  const initial = await page.evaluate(() => {
    const s = (window as unknown as { phongLab: { store: { state: { render: Record<string, unknown>; detail: number; lang: string } } } }).phongLab.store.state;
    return JSON.stringify({ render: s.render, detail: s.detail, lang: s.lang });
  });
  const sizes: string[] = [];
  const baselineFrame = async (p: Page = page) => {
    await p.evaluate((json) => {
      const v = JSON.parse(json) as Settings;
      (window as unknown as { phongLab: { store: { update(f: (d: Settings) => void): void } } }).phongLab.store.update((d) => { d.render = v.render; d.detail = v.detail; d.lang = v.lang; });
    }, initial);
    await p.locator('#preset').selectOption('sphere');
    await p.locator('[data-control="mesh"] select').selectOption('uvSphere');
    await settle(p);
    sizes.push(await p.locator('.view3d-canvas').evaluate((c: HTMLCanvasElement) => `${c.width}×${c.height}`));
    // the least of three medians: a background hiccup can only make a median slower
    return Math.min(await frameMs(p), await frameMs(p), await frameMs(p));
  };
  // warm-up: every preset, mesh and variant once; the long soak also lets the JIT settle (its code is heap too)
  const warmRounds = seconds >= 600 ? 60 : 5;
  for (let i = 0; i < warmRounds; i++) await round(i);
  const startFrame = await baselineFrame();
  const samples: Array<[number, number]> = [[0, await heap()]];
  const t0 = Date.now();
  let i = warmRounds;
  while (Date.now() - t0 < seconds * 1000) {
    await round(i++);
    if (i % 10 === 0) samples.push([(Date.now() - t0) / 1000, await heap()]);
  }
  let endFrame = await baselineFrame();
  samples.push([(Date.now() - t0) / 1000, await heap()]);
  // The machine drifts over half an hour (other processes, clocks), so the end is also compared with a
  // fresh page showing the same view, measured now and interleaved with the soaked one: the soaked
  // app must be as fast as a new one.
  const fresh = await page.context().newPage();
  await fresh.goto('/');
  await settle(fresh);
  await baselineFrame(fresh);
  // the same view: the same state in both pages (a setting left over from the soak would make the comparison say nothing)
  const stateOf = (p: Page) => p.evaluate(() => JSON.parse(JSON.stringify((window as unknown as { phongLab: { store: { state: Record<string, unknown> } } }).phongLab.store.state)) as Record<string, unknown>);
  const [soakedState, freshState] = [await stateOf(page), await stateOf(fresh)];
  const differing = Object.keys({ ...soakedState, ...freshState }).filter((k) => JSON.stringify(soakedState[k]) !== JSON.stringify(freshState[k]));
  console.log(`soak: state differing from the fresh page's: ${differing.map((k) => `${k}: ${JSON.stringify(soakedState[k]).slice(0, 200)} vs ${JSON.stringify(freshState[k]).slice(0, 200)}`).join('; ') || 'none'}`);
  // and the same program: the used page once drew this view with the generic program for good, because
  // its specialised variant had been pushed out of the program cache while the warm-up still counted it
  // as warm (the 1.37× of issue 15)
  const variantOf = (p: Page) => p.evaluate(() => {
    const r = (window as unknown as { phongLab: { view: { renderer: { lastVariant: { key: string; generic: boolean } | null; programs: { size: number } } } } }).phongLab.view.renderer;
    return { key: r.lastVariant?.key, generic: r.lastVariant?.generic, cached: r.programs.size };
  });
  const [soakedVariant, freshVariant] = [await variantOf(page), await variantOf(fresh)];
  // frame times interleaved in rounds, the used page and the fresh one alternately: the ratio of each round, their median and range
  const rounds = long ? 9 : 3;
  const ratios: number[] = [];
  let freshFrame = Infinity;
  for (let k = 0; k < rounds; k++) {
    const used = await frameMs(page), anew = await frameMs(fresh);
    endFrame = Math.min(endFrame, used);
    freshFrame = Math.min(freshFrame, anew);
    ratios.push(used / anew);
  }
  ratios.sort((a, b) => a - b);
  console.log(`soak: used/fresh frame time per round ${ratios.map((r) => r.toFixed(2)).join(' ')}: median ${ratios[rounds >> 1].toFixed(2)}×; programs cached ${soakedVariant.cached} (fresh page ${freshVariant.cached}); drawn with ${soakedVariant.generic ? 'the generic program' : 'a specialised program'} (fresh page: ${freshVariant.generic ? 'generic' : 'specialised'})`);
  expect(differing).toEqual([]);
  expect({ key: soakedVariant.key, generic: soakedVariant.generic }).toEqual({ key: freshVariant.key, generic: freshVariant.generic });
  await fresh.close();
  const growthMB = (samples[samples.length - 1][1] - samples[0][1]) / 1e6;
  // the trend: a least-squares line through the samples, over the whole run
  const mt = samples.reduce((a, [t]) => a + t, 0) / samples.length, mh = samples.reduce((a, [, h]) => a + h, 0) / samples.length;
  const slope = samples.reduce((a, [t, h]) => a + (t - mt) * (h - mh), 0) / Math.max(1e-9, samples.reduce((a, [t]) => a + (t - mt) ** 2, 0));
  const trendMB = (slope * seconds) / 1e6;
  console.log(`soak: ${i - warmRounds} rounds in ${seconds} s over ${controls.length} controls; heap ${(samples[0][1] / 1e6).toFixed(1)} → ${(samples[samples.length - 1][1] / 1e6).toFixed(1)} MB (${growthMB.toFixed(2)} MB, trend ${trendMB.toFixed(2)} MB over the run, ${samples.length} samples); frame ${startFrame.toFixed(1)} → ${endFrame.toFixed(1)} ms (${(endFrame / startFrame).toFixed(2)}×), a fresh page now ${freshFrame.toFixed(1)} ms (soaked/fresh ${(endFrame / freshFrame).toFixed(2)}×), at ${sizes.join(', ')} px`);
  // the same view every time, or the frame times say nothing
  expect(new Set(sizes).size).toBe(1);
  expect(errors).toEqual([]);
  expect(growthMB).toBeLessThan(5);
  expect(trendMB).toBeLessThan(5);
  // frame time, end against start: asserted within 10 % only in the long soak (a 2-minute run on this
  // machine is too noisy for it); used against fresh, the median of the interleaved rounds, likewise
  if (long) {
    expect(endFrame / startFrame).toBeLessThan(1.1);
    expect(ratios[rounds >> 1]).toBeLessThan(1.05);
  }
});
