import { expect, test, type Page } from '@playwright/test';
import { appState, canvasPixels, settle, watchConsole } from './helpers';

test('an unexpected exception shows the error boundary; reloading keeps the scene', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  await page.locator('[data-param="n-value"]').fill('77');
  await page.locator('[data-param="n-value"]').press('Enter');
  await settle(page);
  await page.evaluate(() => setTimeout(() => { throw new Error('boom from a test'); }, 0));
  const banner = page.locator('.error-boundary');
  await expect(banner).toContainText('boom from a test');
  await expect(banner).toContainText('Die Szene ist gespeichert');
  expect(await page.evaluate(() => localStorage.getItem('phong-lab.scene.v1'))).toMatch(/^#v1\./);
  await banner.getByRole('button', { name: 'Szene neu laden' }).click();
  await settle(page);
  expect((await appState(page)).material.n).toBe(77);
  // without the link, the kept scene comes back too
  await page.goto('/');
  await settle(page);
  expect((await appState(page)).material.n).toBe(77);
});

test('hostile text in a scene file is shown as text, never as HTML', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  const scene = {
    ambient: [0.1, 0.1, 0.1],
    material: { ka: [1, 1, 1], kd: [0.5, 0.5, 0.5], ks: [0.5, 0.5, 0.5], n: 8 },
    lights: [{ name: '<img src=x onerror="window.__pwned=1">', position: [1, 2, 3], Id: [1, 1, 1], Is: [1, 1, 1] }],
    camera: { eye: [0, 0, 4], target: [0, 0, 0], up: [0, 1, 0] },
    points: [{ position: [0, 0, 1], normal: [0, 0, 1] }],
  };
  await page.locator('#scene-import').setInputFiles({ name: '<b>evil</b>.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(scene)) });
  await settle(page);
  await expect(page.locator('.light-chip[data-light="0"]')).toContainText('<img src=x');
  await expect(page.locator('table.values tbody tr[data-light="0"] th')).toContainText('<img');
  expect(await page.locator('main img, .messages img, .messages b').count()).toBe(0);
  expect(await page.evaluate(() => (window as unknown as { __pwned?: number }).__pwned)).toBeUndefined();
  // deeply nested JSON and __proto__ keys are refused with a message
  await page.locator('#scene-import').setInputFiles({ name: 'deep.json', mimeType: 'application/json', buffer: Buffer.from(`${'['.repeat(100_000)}${']'.repeat(100_000)}`) });
  await expect(page.locator('.message-error')).toContainText('deep.json');
  await page.locator('#scene-import').setInputFiles({ name: 'proto.json', mimeType: 'application/json', buffer: Buffer.from('{"__proto__": {"polluted": true}}') });
  await expect(page.locator('.message-error')).toContainText('__proto__: unknown key');
  expect(await page.evaluate(() => ({} as Record<string, unknown>).polluted)).toBeUndefined();
});

test('losing the WebGL context 20 times in a row leaks nothing and the image comes back', async ({ page }) => {
  await page.addInitScript(() => {
    const live = { buffers: 0, programs: 0 };
    (window as unknown as { live: typeof live }).live = live;
    const p = WebGL2RenderingContext.prototype as unknown as Record<string, (...a: unknown[]) => unknown>;
    for (const [c, d, k] of [['createBuffer', 'deleteBuffer', 'buffers'], ['createProgram', 'deleteProgram', 'programs']] as const) {
      const create = p[c], del = p[d];
      p[c] = function (this: WebGL2RenderingContext, ...a: unknown[]) { if ((this.canvas as HTMLCanvasElement).classList?.contains('view3d-canvas')) live[k]++; return create.apply(this, a); };
      p[d] = function (this: WebGL2RenderingContext, ...a: unknown[]) { if (a[0] && (this.canvas as HTMLCanvasElement).classList?.contains('view3d-canvas')) live[k]--; return del.apply(this, a); };
    }
  });
  await page.goto('/');
  await settle(page);
  const result = await page.evaluate(async () => {
    const r = (window as unknown as { phongLab: { view: { renderer: { gl: WebGL2RenderingContext; readCanvas(): Uint8Array; pending: boolean; stats: { frames: number } } } } }).phongLab.view.renderer;
    const live = (window as unknown as { live: { buffers: number; programs: number } }).live;
    const wait = (ms: number) => new Promise((res) => setTimeout(res, ms));
    const before = r.readCanvas();
    const ext = r.gl.getExtension('WEBGL_lose_context')!;
    const counts: Array<{ buffers: number; programs: number }> = [];
    for (let i = 0; i < 20; i++) {
      ext.loseContext();
      await wait(30);
      const frames = r.stats.frames;
      ext.restoreContext();
      // counted once the restored context drew its frame (a busy machine takes longer than a fixed wait)
      const t0 = performance.now();
      while ((r.stats.frames === frames || r.pending) && performance.now() - t0 < 3000) await wait(20);
      await wait(50);
      counts.push({ ...live });
    }
    await wait(500);
    const after = r.readCanvas();
    let diff = 0;
    for (let i = 0; i < before.length; i++) diff = Math.max(diff, Math.abs(before[i] - after[i]));
    return { diff, counts };
  });
  expect(result.diff).toBe(0);
  // a lost context takes its objects with it; each restore builds the same small set again
  // (so nothing accumulates inside a context), the same number every time
  const perRestore = result.counts.slice(1).map((c, i) => c.buffers - result.counts[i].buffers);
  expect(new Set(perRestore.slice(5)).size).toBe(1);
  expect(perRestore[perRestore.length - 1]).toBeLessThanOrEqual(6);
});

test('cancelling an idle callback never cancels somebody else\'s timeout (ids of the two are separate counters)', async ({ page }) => {
  // every idle-callback id handed to the page is made equal to the id of a live "bystander" timeout:
  // were the page to cancel an idle callback with clearTimeout, that bystander would never fire
  await page.addInitScript(() => {
    const ric = window.requestIdleCallback.bind(window), cic = window.cancelIdleCallback.bind(window);
    const real = new Map<number, number>();
    const bystanders = { scheduled: 0, fired: 0 };
    (window as unknown as { bystanders: typeof bystanders }).bystanders = bystanders;
    window.requestIdleCallback = (cb, o) => {
      bystanders.scheduled++;
      const id = window.setTimeout(() => bystanders.fired++, 100);
      real.set(id, ric(cb, o));
      return id;
    };
    window.cancelIdleCallback = (id) => { const r = real.get(id); if (r !== undefined) cic(r); };
  });
  await page.goto('/');
  await settle(page);
  const r = await page.evaluate(async () => {
    const renderer = (window as unknown as { phongLab: { view: { renderer: { gl: WebGL2RenderingContext } } } }).phongLab.view.renderer;
    const wait = (ms: number) => new Promise((res) => setTimeout(res, ms));
    const ext = renderer.gl.getExtension('WEBGL_lose_context')!;
    for (let i = 0; i < 5; i++) {
      ext.loseContext();
      await wait(30);
      ext.restoreContext();
      await wait(120);
    }
    // warm-ups go on after the last restore: wait until every bystander had its time (at most 3 s)
    const b = (window as unknown as { bystanders: { scheduled: number; fired: number } }).bystanders;
    const t0 = performance.now();
    while (b.fired < b.scheduled && performance.now() - t0 < 3000) await wait(50);
    return { ...b };
  });
  expect(r.scheduled).toBeGreaterThan(0);
  expect(r.fired).toBe(r.scheduled);
});

test('a flood of 1000 slider events per second for 10 s queues at most one frame of work per animation frame', async ({ page }) => {
  test.setTimeout(60_000);
  const consoleProblems = watchConsole(page);
  await page.goto('/');
  await settle(page);
  const r = await page.evaluate(async () => {
    const app = (window as unknown as { phongLab: { store: { state: { material: { n: number } }; pending: boolean }; view: { renderer: { stats: { frames: number }; pending: boolean } } } }).phongLab;
    // the store batches its updates into the next animation frame before the renderer hears of them:
    // right after the last event the renderer can be idle with the last value still on its way
    const queued = () => app.store.pending || app.view.renderer.pending;
    const slider = document.querySelector<HTMLInputElement>('[data-param="n"]')!;
    let rafs = 0;
    let running = true;
    let pendingAtFrame = 0;
    const count = () => {
      rafs++;
      if (app.view.renderer.pending) pendingAtFrame++;
      if (running) requestAnimationFrame(count);
    };
    requestAnimationFrame(count);
    const start = app.view.renderer.stats.frames;
    const t0 = performance.now();
    let events = 0, last = 0;
    // 1000 input events per second for 10 s: every few milliseconds, as many as are due by then
    // (while a frame is drawn, events pile up and arrive together, as they would from a real device)
    while (events < 10_000) {
      const due = Math.min(10_000, Math.floor(performance.now() - t0));
      while (events < due) {
        last = 1 + Math.floor(Math.random() * 999);
        slider.value = String(last);
        slider.dispatchEvent(new Event('input', { bubbles: true }));
        events++;
      }
      await new Promise((res) => setTimeout(res, 4));
    }
    // what may follow the flood is one full-quality frame after reduced ones (progressive refinement), no backlog
    const stopped = performance.now();
    while (queued() && performance.now() - stopped < 2000) await new Promise((res) => setTimeout(res, 10));
    const settleMs = performance.now() - stopped;
    running = false;
    await new Promise((res) => requestAnimationFrame(() => requestAnimationFrame(res)));
    const n = app.store.state.material.n;
    const idle = !queued() && settleMs < 600;
    // the last value won: sending it once more changes nothing (the slider is logarithmic, so compare states)
    slider.value = String(last);
    slider.dispatchEvent(new Event('input', { bubbles: true }));
    return { frames: app.view.renderer.stats.frames - start, rafs, events, n, again: app.store.state.material.n, idle, settleMs, pendingAtFrame, seconds: (performance.now() - t0) / 1000 };
  });
  console.log(`flood: ${r.events} events, ${r.rafs} animation frames, ${r.frames} frames drawn`);
  expect(r.events).toBe(10_000);
  expect(r.seconds).toBeLessThan(12);
  // however many events, never more frames than animation frames, and the last value wins
  expect(r.frames).toBeGreaterThan(0);
  expect(r.frames).toBeLessThanOrEqual(r.rafs + 1);
  expect(r.n).toBe(r.again);
  // nothing is left queued once the flood stops (at most the refinement frame, within its delay)
  expect(r.idle, `idle ${r.settleMs} ms after the flood`).toBe(true);
  // no NaN reached an SVG attribute and KaTeX had nothing to warn about, at any of the 10 000 values
  expect(consoleProblems).toEqual([]);
});

test('context loss in the middle of a mesh switch and of a variant warm-up is recovered', async ({ page }) => {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto('/');
  await settle(page);
  const lit = await page.evaluate(async () => {
    type Draft = { mesh: string; lights: unknown[] };
    const app = (window as unknown as { phongLab: { store: { update(f: (d: Draft) => void): void }; view: { renderer: { gl: WebGL2RenderingContext; readCanvas(): Uint8Array; stats: { frames: number } } } } }).phongLab;
    const r = app.view.renderer;
    const ext = r.gl.getExtension('WEBGL_lose_context')!;
    const wait = (ms: number) => new Promise((res) => setTimeout(res, ms));
    // a mesh upload and a new light (a new variant to warm) in the same moment as the loss
    app.store.update((d) => { d.mesh = 'teapot'; d.lights.push({ ...(d.lights[0] as object), name: 'extra' }); });
    ext.loseContext();
    await wait(100);
    ext.restoreContext();
    await wait(800);
    const px = r.readCanvas();
    let n = 0;
    for (let i = 0; i < px.length; i += 4) if (px[i] + px[i + 1] + px[i + 2] > 120) n++;
    return n;
  });
  expect(lit).toBeGreaterThan(1000);
  expect(errors).toEqual([]);
});

test('without float render targets the shader lab compiles and says why it cannot grade', async ({ page }) => {
  await page.addInitScript(() => {
    const original = WebGL2RenderingContext.prototype.getExtension;
    WebGL2RenderingContext.prototype.getExtension = function (this: WebGL2RenderingContext, name: string) {
      return name === 'EXT_color_buffer_float' ? null : (original as (n: string) => unknown).call(this, name);
    } as typeof original;
  });
  await page.goto('/');
  await settle(page);
  await page.locator('.lab-tools [data-action="compile"]').click();
  await expect(page.locator('.lab-status')).toContainText('EXT_color_buffer_float');
  await expect(page.locator('table.values tbody tr[data-light]')).toHaveCount(1);
});

test('a very slow machine gets a notice with what helps', async ({ page }) => {
  await page.addInitScript(() => {
    // every draw call of the main view takes half a second
    const original = WebGL2RenderingContext.prototype.drawElements;
    WebGL2RenderingContext.prototype.drawElements = function (this: WebGL2RenderingContext, ...a: Parameters<typeof original>) {
      if ((this.canvas as HTMLCanvasElement).classList?.contains('view3d-canvas')) {
        const t0 = performance.now();
        while (performance.now() - t0 < 450) { /* a slow machine */ }
      }
      return original.apply(this, a);
    };
  });
  // a damaged link: its message must stay readable when the notice comes
  await page.goto('/#v9.abc');
  await page.waitForFunction(() => (window as unknown as { phongLab?: unknown }).phongLab !== undefined);
  const viewTop = () => page.evaluate(() => document.querySelector('.panel-view')!.getBoundingClientRect().top);
  const before = await viewTop();
  for (let i = 0; i < 4; i++) {
    await page.evaluate(() => (window as unknown as { phongLab: { store: { update(f: (d: { material: { n: number } }) => void): void } } }).phongLab.store.update((d) => { d.material.n += 1; }));
    await page.waitForTimeout(700);
  }
  await expect(page.locator('.message-info')).toContainText('ms pro Bild', { timeout: 15_000 });
  await expect(page.locator('.message-error')).toContainText('Link');
  // the notice floats: the 3D view stays where it was (a notice on a slow projector must not push it below the fold)
  expect(await viewTop()).toBe(before);
});

/** The same sphere scene with every length multiplied by k (attenuation per length and per length², when on). */
function scaledScene(k: number, attenuated = true) {
  return {
    ambient: [0.1, 0.1, 0.1],
    material: { ka: [1, 1, 1], kd: [0.6, 0.5, 0.4], ks: [0.5, 0.5, 0.5], n: 16 },
    lights: [
      { position: [2 * k, 2 * k, 3 * k], Id: [1, 1, 1], Is: [1, 1, 1], attenuation: attenuated ? [0.5, 0.1 / k, 0.02 / (k * k)] : [1, 0, 0] },
      { position: [-3 * k, 1 * k, 2 * k], Id: [0.3, 0.4, 0.8], Is: [0.5, 0.5, 0.5] },
    ],
    camera: { eye: [0, 0, 4 * k], target: [0, 0, 0], up: [0, 1, 0] },
    model: [k, 0, 0, 0, 0, k, 0, 0, 0, 0, k, 0, 0, 0, 0, 1],
    points: [{ position: [0, 0, 1], normal: [0, 0, 1] }], // object coordinates: (0, 0, k) in the world
  };
}

async function importScene(page: Page, name: string, scene: unknown): Promise<Uint8Array> {
  await page.locator('#scene-import').setInputFiles({ name, mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(scene)) });
  // the file is read asynchronously: the scene is in once its message is shown, then the view settles
  await expect(page.locator('.message-info').filter({ hasText: name })).toBeVisible();
  await settle(page);
  return canvasPixels(page);
}

test('scenes beyond float32 (1e100 and 1e-100) draw the same image as at scale 1, and the numbers stay right', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  // scene files cap c2 and c3 at 1e12, so the tiny scene is compared without attenuation
  for (const [k, attenuated] of [[1e100, true], [1e-100, false]] as const) {
    const reference = await importScene(page, 'one.json', scaledScene(1, attenuated));
    let lit = 0;
    for (let i = 0; i < reference.length; i += 4) if (reference[i] > 60) lit++;
    expect(lit).toBeGreaterThan(2000);
    const px = await importScene(page, `scaled-${k}.json`, scaledScene(k, attenuated));
    await expect(page.locator('.message-info').filter({ hasText: `scaled-${k}.json` })).toBeVisible();
    await expect(page.locator('.view3d-message')).toBeHidden();
    let worst = 0;
    for (let i = 0; i < px.length; i++) worst = Math.max(worst, Math.abs(px[i] - reference[i]));
    expect(worst, `scale ${k}: largest channel difference`).toBeLessThanOrEqual(1);
    const NdotL = Number(await page.locator('table.values tbody tr[data-light="0"] .col-NdotL').getAttribute('data-value'));
    expect(NdotL).toBeCloseTo(2 / Math.hypot(2, 2, 2), 9);
  }
});

test('a light 1e39 away lights the sphere like a light 1e6 away (the direction is what counts)', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  const at = (d: number) => ({ ...scaledScene(1), lights: [{ position: [d / Math.sqrt(3), d / Math.sqrt(3), d / Math.sqrt(3)], Id: [1, 1, 1], Is: [1, 1, 1] }] });
  const near = await importScene(page, 'near.json', at(1e6));
  const far = await importScene(page, 'far.json', at(1e39));
  await expect(page.locator('.view3d-message')).toBeHidden();
  let worst = 0, lit = 0;
  for (let i = 0; i < far.length; i++) worst = Math.max(worst, Math.abs(far[i] - near[i]));
  for (let i = 0; i < far.length; i += 4) if (far[i] > 100) lit++;
  expect(lit).toBeGreaterThan(1000);
  expect(worst).toBeLessThanOrEqual(1);
});

test('what cannot fit float32 (un-normalised normals of a 1e-100 model) gets a message in the view instead of NaN pixels', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  await page.locator('#normal-controls [data-control="renormalize"] input').uncheck();
  await importScene(page, 'tiny.json', scaledScene(1e-100, false));
  await expect(page.locator('.view3d-message')).toBeVisible();
  await expect(page.locator('.view3d-message')).toContainText('float32');
  const NdotL = Number(await page.locator('table.values tbody tr[data-light="0"] .col-NdotL').getAttribute('data-value'));
  // not normalised, N = (T^T)^-1·n is 10^100 long: the table shows that N·L, computed in float64
  expect(NdotL / 1e100).toBeCloseTo(2 / Math.hypot(2, 2, 2), 9);
  // back to a normal scene: the view draws again
  await page.locator('#preset').selectOption('sphere');
  await settle(page);
  await expect(page.locator('.view3d-message')).toBeHidden();
});

test('context loss during a drag: the drag goes on, the view comes back', async ({ page }) => {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto('/');
  await settle(page);
  const canvas = page.locator('.view3d-canvas');
  const b = (await canvas.boundingBox())!;
  const eye0 = (await appState(page)).observer.eye;
  await page.mouse.move(b.x + b.width * 0.3, b.y + b.height * 0.6);
  await page.mouse.down();
  await page.mouse.move(b.x + b.width * 0.4, b.y + b.height * 0.6, { steps: 3 });
  await page.evaluate(() => {
    const w = window as unknown as { phongLab: { view: { renderer: { gl: WebGL2RenderingContext } } }; lose: WEBGL_lose_context };
    w.lose = w.phongLab.view.renderer.gl.getExtension('WEBGL_lose_context')!;
    w.lose.loseContext();
  });
  await page.mouse.move(b.x + b.width * 0.6, b.y + b.height * 0.5, { steps: 5 });
  await page.mouse.up();
  const eye1 = (await appState(page)).observer.eye;
  expect(eye1).not.toEqual(eye0);
  await page.evaluate(() => new Promise((res) => setTimeout(res, 50)));
  await page.evaluate(() => (window as unknown as { lose: WEBGL_lose_context }).lose.restoreContext());
  await page.waitForTimeout(600);
  await settle(page);
  const lit = await page.evaluate(() => {
    const r = (window as unknown as { phongLab: { view: { renderer: { readCanvas(): Uint8Array } } } }).phongLab.view.renderer;
    const px = r.readCanvas();
    let n = 0;
    for (let i = 0; i < px.length; i += 4) if (px[i] > 60) n++;
    return n;
  });
  expect(lit).toBeGreaterThan(1000);
  expect(errors).toEqual([]);
});

test('without localStorage (private mode) the app works, says so, and keeps everything for the page', async ({ page }) => {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  // as Chromium does when site data is blocked: touching localStorage throws
  await page.addInitScript(() => {
    Object.defineProperty(window, 'localStorage', { configurable: true, get() { throw new DOMException('The operation is insecure.', 'SecurityError'); } });
  });
  await page.goto('/');
  await settle(page);
  await expect(page.locator('.message-info').filter({ hasText: 'keinen lokalen Speicher' })).toBeVisible();
  // the 3D view draws
  const lit = await page.evaluate(() => {
    const px = (window as unknown as { phongLab: { view: { renderer: { readCanvas(): Uint8Array } } } }).phongLab.view.renderer.readCanvas();
    let n = 0;
    for (let i = 0; i < px.length; i += 4) if (px[i] > 60) n++;
    return n;
  });
  expect(lit).toBeGreaterThan(1000);
  // a change is kept in the link (the scene cannot go to storage), the exercise grades, the language switches
  const slider = page.locator('[data-param="n"]');
  await slider.focus();
  await page.keyboard.press('ArrowRight');
  await settle(page);
  const n = (await appState(page)).material.n;
  await expect.poll(() => page.evaluate(() => location.hash)).toMatch(/^#v1\./);
  await page.locator('[data-action="check"]').click();
  await expect(page.locator('.exercise-summary')).toBeVisible();
  await page.locator('#lang-toggle').click();
  await expect(page.locator('html')).toHaveAttribute('lang', 'en');
  // a reload with the link restores the scene from the link alone
  await page.reload();
  await settle(page);
  expect((await appState(page)).material.n).toBe(n);
  expect(errors).toEqual([]);
});
