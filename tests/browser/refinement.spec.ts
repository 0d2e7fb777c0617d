/**
 * Progressive refinement of the 3D view (issue 15): while input keeps coming
 * and full frames are over the budget, frames are drawn at reduced
 * resolution; when the input pauses, one full-quality frame, the same
 * pixels as a frame drawn without any interaction; idle, nothing.
 */
import { expect, test, type Page } from '@playwright/test';
import { canvasDigest, linkFollows, settle } from './helpers';

type Win = { phongLab: { view: { renderer: { refinement: { frameBudgetMs: number; gpuBudgetMs: number; adaptiveReduction: boolean; refineDelayMs: number; interacting: (() => boolean) | null }; insetReuses: number; stats: { frames: number; reducedFrames: number; fullFrameMs: number; timedOnGpu: boolean }; draw(): void } } } };
const stats = (page: Page) => page.evaluate(() => ({ ...(window as unknown as Win).phongLab.view.renderer.stats }));

/** Opens the app with every interaction frame reduced (SwiftShader here may or may not be over the budget). */
async function openReduced(page: Page, refineDelayMs?: number): Promise<void> {
  await page.goto('/');
  await settle(page);
  await page.evaluate((delay) => {
    const r = (window as unknown as Win).phongLab.view.renderer;
    r.refinement.frameBudgetMs = r.refinement.gpuBudgetMs = -1;
    r.refinement.adaptiveReduction = false;
    if (delay !== undefined) r.refinement.refineDelayMs = delay;
  }, refineDelayMs);
}

test('a drag draws reduced frames when full ones are too slow, then one full frame equal to a fresh page\'s; idle draws nothing', async ({ page, browser }) => {
  // every full frame counts as too slow for this test
  await openReduced(page);
  const box = (await page.locator('.view3d-canvas').boundingBox())!;
  const x = box.x + 20, y = box.y + box.height - 30;
  const s0 = await stats(page);
  const gbuffer = () => page.evaluate(() => {
    const r = (window as unknown as { phongLab: { view: { renderer: { gbufferCreations: number; stats: { deferredDraws: number }; canvas: HTMLCanvasElement } } } }).phongLab.view.renderer;
    return { made: r.gbufferCreations, draws: r.stats.deferredDraws, width: r.canvas.width, height: r.canvas.height };
  });
  const g0 = await gbuffer();
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let i = 1; i <= 25; i++) await page.mouse.move(x + i * 6, y - i * 2);
  const during = await stats(page);
  expect(during.reducedFrames - s0.reducedFrames, 'frames drawn at reduced resolution during the drag').toBeGreaterThan(0);
  // resting with the button held is no input: the full frame comes within the delay anyway
  await page.waitForTimeout(400);
  const rested = await stats(page);
  expect(rested.frames, 'a full frame after the pause').toBeGreaterThan(during.frames);
  expect(rested.reducedFrames).toBe(during.reducedFrames);
  // the reduced frames and the full one drew deferred into one G-buffer, made once for the page
  // (sized by the reduced frames, each of them and the full frame after them made it anew)
  const g1 = await gbuffer();
  expect(g1.draws, 'the default scene draws deferred').toBeGreaterThan(g0.draws);
  expect(g1.made, `G-buffers made by the page up to the end of the drag (canvas ${g1.width}×${g1.height})`).toBe(1);
  const whileHeld = await canvasDigest(page);
  await page.mouse.up();
  await settle(page);
  const after = await canvasDigest(page);
  expect(after).toBe(whileHeld);

  // idle: nothing is drawn
  const idle0 = (await stats(page)).frames;
  await page.waitForTimeout(1000);
  expect((await stats(page)).frames, 'no frames while idle').toBe(idle0);

  // the same frame drawn without any interaction, on this page and on a fresh one opened with the same state
  await page.evaluate(() => {
    const r = (window as unknown as Win).phongLab.view.renderer;
    r.refinement.interacting = null;
    r.draw();
  });
  expect(await canvasDigest(page)).toBe(after);
  await linkFollows(page);
  const url = page.url();
  expect(url).toContain('#');
  const fresh = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  await fresh.goto(url);
  await settle(fresh);
  expect((await stats(fresh)).reducedFrames).toBe(0);
  expect(await canvasDigest(fresh), 'a fresh page with the same state draws the same pixels').toBe(after);
  await fresh.close();
});

test('the budget decides: fast full frames are never reduced; a reduced frame differs from the full one that follows', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  const box = (await page.locator('.view3d-canvas').boundingBox())!;
  const drag = async (budget: number) => {
    await page.evaluate((b) => {
      const r = (window as unknown as Win).phongLab.view.renderer;
      r.refinement.frameBudgetMs = r.refinement.gpuBudgetMs = b;
      r.refinement.adaptiveReduction = false;
      // the full frame comes this long after the last reduced one: longer than the two frames the read below
      // waits, however loaded the machine (with 120 ms, a slow CI machine drew the full frame before the read)
      r.refinement.refineDelayMs = 2000;
    }, budget);
    const before = (await stats(page)).reducedFrames;
    const reuses0 = await page.evaluate(() => (window as unknown as Win).phongLab.view.renderer.insetReuses);
    await page.mouse.move(box.x + 20, box.y + box.height - 30);
    await page.mouse.down();
    for (let i = 1; i <= 12; i++) await page.mouse.move(box.x + 20 + i * 5, box.y + box.height - 30);
    // the frame on the canvas once the last move is drawn, still during the drag
    await page.evaluate(() => new Promise<void>((ok) => requestAnimationFrame(() => requestAnimationFrame(() => {
      (window as unknown as { __mid: Uint8Array }).__mid = (window as unknown as { phongLab: { view: { renderer: { readCanvas(): Uint8Array } } } }).phongLab.view.renderer.readCanvas();
      ok();
    }))));
    await page.mouse.up();
    await settle(page);
    const reusesDuring = (await page.evaluate(() => (window as unknown as Win).phongLab.view.renderer.insetReuses)) - reuses0;
    // against the full frame of the same state after the drag: how many pixels differ, in all and in the camera's inset
    const { differing, pixels, meanDifference, insetPixels, insetDiffering } = await page.evaluate(() => {
      const mid = (window as unknown as { __mid: Uint8Array }).__mid;
      const r = (window as unknown as { phongLab: { view: { renderer: { readCanvas(): Uint8Array; canvas: HTMLCanvasElement; insetRect(): { x: number; y: number; width: number; height: number } | null } } } }).phongLab.view.renderer;
      const now = r.readCanvas();
      const w = r.canvas.width, inset = r.insetRect()!;
      let n = 0, inInset = 0, insetN = 0, sum = 0;
      for (let i = 0; i < now.length; i += 4) {
        sum += Math.abs(now[i] - mid[i]) + Math.abs(now[i + 1] - mid[i + 1]) + Math.abs(now[i + 2] - mid[i + 2]);
        const x = (i / 4) % w, y = Math.floor(i / 4 / w);
        const inside = x >= inset.x && x < inset.x + inset.width && y >= inset.y && y < inset.y + inset.height;
        if (inside) inInset++;
        if (now[i] !== mid[i] || now[i + 1] !== mid[i + 1] || now[i + 2] !== mid[i + 2]) {
          n++;
          if (inside) insetN++;
        }
      }
      return { differing: n, pixels: now.length / 4, meanDifference: sum / now.length * 4 / 3, insetPixels: inInset, insetDiffering: insetN };
    });
    return { reduced: (await stats(page)).reducedFrames - before, differing, pixels, meanDifference, insetPixels, insetDiffering, reusesDuring };
  };
  const never = await drag(1e9);
  expect(never.reduced, 'full frames under the budget: none reduced').toBe(0);
  expect(never.differing, 'at full quality the drag\'s last frame is already the final one').toBe(0);
  const always = await drag(-1);
  expect(always.reduced).toBeGreaterThan(0);
  // edges and the highlight at half resolution: a visible share of the pixels changes when the full frame comes
  expect(always.differing, 'the reduced frame differs from the full one').toBeGreaterThan(500);
  // and is the same image at a lower resolution, not a blank or stale one (its target has the canvas's formats
  // and is scaled up into the canvas): few pixels differ, by little on average (measured: 1.3 % and 0.05/255)
  expect(always.differing / always.pixels, 'share of the reduced frame\'s pixels that differ').toBeLessThan(0.05);
  expect(always.meanDifference, 'mean difference per channel, in 1/255').toBeLessThan(0.5);
  // but not in the camera's inset: a reduced frame puts it over the upscaled view at full resolution, from the
  // copy kept by the full frames while an orbit leaves the scene's camera where it is (no second mesh draw)
  expect(always.insetPixels, 'the default scene shows the inset').toBeGreaterThan(5000);
  expect(always.insetDiffering, 'inset pixels of the reduced frame that differ from the full frame').toBe(0);
  expect(always.reusesDuring, 'reduced frames that copied the inset').toBeGreaterThanOrEqual(always.reduced);
});

test('an orbit drag reuses the camera inset instead of drawing the mesh again, and its pixels are those of a fresh draw', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  const reuses = () => page.evaluate(() => (window as unknown as Win).phongLab.view.renderer.insetReuses);
  const box = (await page.locator('.view3d-canvas').boundingBox())!;
  const r0 = await reuses();
  await page.mouse.move(box.x + 20, box.y + box.height - 30);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) await page.mouse.move(box.x + 20 + i * 8, box.y + box.height - 30 - i * 2);
  await page.mouse.up();
  await settle(page);
  expect(await reuses(), 'orbit frames copied the inset').toBeGreaterThan(r0);
  const reused = await canvasDigest(page);
  // the same frame with the inset drawn anew: identical
  await page.evaluate(() => {
    const r = (window as unknown as { phongLab: { view: { renderer: { gl: WebGL2RenderingContext; insetImage: { release(gl: WebGL2RenderingContext): void }; draw(): void } } } }).phongLab.view.renderer;
    r.insetImage.release(r.gl);
    r.draw();
  });
  expect(await canvasDigest(page)).toBe(reused);
  // a change of the scene (n) draws the inset anew
  const before = await reuses();
  await page.locator('[data-param="n-value"]').fill('9');
  await page.locator('[data-param="n-value"]').press('Enter');
  await settle(page);
  expect(await reuses()).toBe(before);
});

test('a light drag is drawn at full quality where full frames count as too slow (the view lights its kept G-buffer), and the inset follows the light (the kept copy, which shows the old light, is not used)', async ({ page }) => {
  // the full frame long after the read during the drag
  await openReduced(page, 2000);
  const box = (await page.locator('.view3d-canvas').boundingBox())!;
  // the light's dot, where it is on the canvas (the default scene has it in view)
  const at = await page.evaluate(() => {
    const app = (window as unknown as { phongLab: { view: { project(p: number[]): [number, number] | null }; store: { state: { lights: { position: number[] }[] } } } }).phongLab;
    return app.view.project(app.store.state.lights[0].position);
  });
  expect(at, 'the light is on the canvas').not.toBeNull();
  // the inset's pixels, read from the canvas two frames from now
  const inset = () => page.evaluate(() => new Promise<number[]>((ok) => requestAnimationFrame(() => requestAnimationFrame(() => {
    const r = (window as unknown as { phongLab: { view: { renderer: { readCanvas(): Uint8Array; canvas: HTMLCanvasElement; insetRect(): { x: number; y: number; width: number; height: number } | null } } } }).phongLab.view.renderer;
    const px = r.readCanvas(), w = r.canvas.width, q = r.insetRect()!;
    const out: number[] = [];
    for (let y = q.y; y < q.y + q.height; y++) for (let x = q.x; x < q.x + q.width; x++) out.push(px[(y * w + x) * 4], px[(y * w + x) * 4 + 1], px[(y * w + x) * 4 + 2]);
    ok(out);
  }))));
  const s0 = await stats(page);
  const still = await inset();
  await page.mouse.move(box.x + at![0], box.y + at![1]);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) await page.mouse.move(box.x + at![0] - i * 5, box.y + at![1] + i * 4);
  const moving = await inset();
  await page.mouse.up();
  await settle(page);
  const after = await stats(page);
  expect(after.reducedFrames - s0.reducedFrames, 'no reduced frames during the drag').toBe(0);
  expect(after.frames - s0.frames, 'a frame for each move').toBeGreaterThan(5);
  let differing = 0;
  for (let i = 0; i < still.length; i += 3) if (still[i] !== moving[i] || still[i + 1] !== moving[i + 1] || still[i + 2] !== moving[i + 2]) differing++;
  // a stale copy would leave every pixel as it was
  expect(differing, 'inset pixels that changed while the light moved').toBeGreaterThan(200);
});

test('measured, not forced: a single key press gets one full frame, a drag reduced frames from its second frame on', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  // every full frame counts as too slow; the renderer's own measuring of reduced frames stays on
  await page.evaluate(() => {
    const r = (window as unknown as Win).phongLab.view.renderer;
    r.refinement.frameBudgetMs = r.refinement.gpuBudgetMs = -1;
  });
  const slider = page.locator('#controls input[type="range"][data-param="n"]');
  await slider.focus();
  await settle(page);
  const s0 = await stats(page);
  await page.keyboard.press('ArrowRight');
  await settle(page);
  const s1 = await stats(page);
  expect(s1.frames, 'the key press was drawn').toBeGreaterThan(s0.frames);
  expect(s1.reducedFrames, 'a single change: no reduced frame before its full one').toBe(s0.reducedFrames);
  // a drag: its first frame is a full one, then reduced ones while it lasts
  const box = (await page.locator('.view3d-canvas').boundingBox())!;
  const x = box.x + 20, y = box.y + box.height - 30;
  await page.mouse.move(x, y);
  // the hover before the press is an input too: the drag starts well after it
  await page.waitForTimeout(500);
  await page.mouse.down();
  for (let i = 1; i <= 20; i++) await page.mouse.move(x + i * 6, y - i * 2);
  const during = await stats(page);
  await page.mouse.up();
  await settle(page);
  expect(during.reducedFrames, 'reduced frames during the drag').toBeGreaterThan(s1.reducedFrames);
  expect(during.frames - s1.frames, 'and at least one full frame among them, the first').toBeGreaterThan(during.reducedFrames - s1.reducedFrames);
});

test('where the GPU times frames (SwiftShader does), GPU time is the cost: its budget decides, not the time to the next frame', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  const s0 = await stats(page);
  expect(s0.timedOnGpu, 'EXT_disjoint_timer_query_webgl2 on this Chromium').toBe(true);
  expect(s0.fullFrameMs, 'a full frame\'s GPU time came in').toBeGreaterThan(0);
  expect(Number.isFinite(s0.fullFrameMs)).toBe(true);
  const box = (await page.locator('.view3d-canvas').boundingBox())!;
  const drag = async (frameBudgetMs: number, gpuBudgetMs: number) => {
    await page.evaluate(([f, g]) => {
      const r = (window as unknown as Win).phongLab.view.renderer;
      r.refinement.frameBudgetMs = f;
      r.refinement.gpuBudgetMs = g;
      r.refinement.adaptiveReduction = false;
    }, [frameBudgetMs, gpuBudgetMs]);
    const before = (await stats(page)).reducedFrames;
    await page.mouse.move(box.x + 20, box.y + box.height - 30);
    await page.mouse.down();
    for (let i = 1; i <= 12; i++) await page.mouse.move(box.x + 20 + i * 5, box.y + box.height - 30);
    await page.mouse.up();
    await settle(page);
    return (await stats(page)).reducedFrames - before;
  };
  expect(await drag(-1, 1e9), 'every frame over the frame budget, none over the GPU budget: none reduced').toBe(0);
  expect(await drag(1e9, -1), 'and the other way round').toBeGreaterThan(0);
});

test('during a light drag every second frame shows the inset as the frame before drew it; once the input pauses it is drawn anew, the pixels of a fresh page', async ({ page, browser }) => {
  await page.goto('/');
  await settle(page);
  // full frames only: what is measured is the inset, not the reduction
  await page.evaluate(() => {
    const r = (window as unknown as Win).phongLab.view.renderer;
    r.refinement.frameBudgetMs = r.refinement.gpuBudgetMs = 1e9;
  });
  const box = (await page.locator('.view3d-canvas').boundingBox())!;
  const at = await page.evaluate(() => {
    const app = (window as unknown as { phongLab: { view: { project(p: number[]): [number, number] | null }; store: { state: { lights: { position: number[] }[] } } } }).phongLab;
    return app.view.project(app.store.state.lights[0].position);
  });
  expect(at, 'the light is on the canvas').not.toBeNull();
  const counts = () => page.evaluate(() => {
    const r = (window as unknown as { phongLab: { view: { renderer: { insetImage: { staleReuses: number }; stats: { frames: number } } } } }).phongLab.view.renderer;
    return { stale: r.insetImage.staleReuses, frames: r.stats.frames };
  });
  const c0 = await counts();
  await page.mouse.move(box.x + at![0], box.y + at![1]);
  await page.mouse.down();
  for (let i = 1; i <= 20; i++) await page.mouse.move(box.x + at![0] - i * 4, box.y + at![1] + i * 3);
  await page.mouse.up();
  await settle(page);
  const c1 = await counts();
  const frames = c1.frames - c0.frames, stale = c1.stale - c0.stale;
  expect(stale, 'frames that showed the inset one frame late').toBeGreaterThan(0);
  // at most every second frame
  expect(stale, `of ${frames} frames`).toBeLessThanOrEqual(Math.ceil(frames / 2));
  // the last frame drew it anew: the same pixels as a fresh page with the same state
  const after = await canvasDigest(page);
  await page.evaluate(() => {
    const r = (window as unknown as { phongLab: { view: { renderer: { gl: WebGL2RenderingContext; insetImage: { release(gl: WebGL2RenderingContext): void }; draw(): void } } } }).phongLab.view.renderer;
    r.insetImage.release(r.gl);
    r.draw();
  });
  expect(await canvasDigest(page), 'the inset drawn anew after the drag').toBe(after);
  await linkFollows(page);
  const fresh = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  await fresh.goto(page.url());
  await settle(fresh);
  expect(await canvasDigest(fresh), 'a fresh page with the same state').toBe(after);
  await fresh.close();
});
