/**
 * The 2D lab is drawn as the camera sees its plane, never mirrored: the
 * lecture's L = (−1/√2, 1/√2, 0) points up and to the left, R up and to the
 * right, and for random scenes the drawn turn from N to L has the sign of
 * (N × L)·z in camera coordinates.
 */
import { expect, test, type Page } from '@playwright/test';
import { choosePreset, settle, watchConsole } from './helpers';

async function drawnDirections(page: Page): Promise<Record<string, [number, number]>> {
  return page.evaluate(() => {
    const out: Record<string, [number, number]> = {};
    for (const name of ['N', 'L', 'R', 'V']) {
      const line = document.querySelector(`svg.lab2d line.arrow.sym-${name}`);
      if (!line) continue;
      const [x1, y1, x2, y2] = ['x1', 'y1', 'x2', 'y2'].map((a) => Number(line.getAttribute(a)));
      out[name] = [x2 - x1, -(y2 - y1)]; // y up, as in the numbers
    }
    return out;
  });
}

test('the lecture example is drawn as on the slides: L up-left, R up-right, N up', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  await choosePreset(page, 'reflection');
  await page.locator('#lab2d').scrollIntoViewIfNeeded();
  await settle(page);
  const d = await drawnDirections(page);
  const s = Math.SQRT1_2;
  const unit = (v: [number, number]) => v.map((x) => x / Math.hypot(...v));
  expect(unit(d.N)[0]).toBeCloseTo(0, 3);
  expect(unit(d.N)[1]).toBeCloseTo(1, 3);
  expect(unit(d.L)[0]).toBeCloseTo(-s, 3);
  expect(unit(d.L)[1]).toBeCloseTo(s, 3);
  expect(unit(d.R)[0]).toBeCloseTo(s, 3);
  expect(unit(d.R)[1]).toBeCloseTo(s, 3);
});

test('for random scenes the drawing keeps the camera\'s orientation and the angles of the numbers', async ({ page }) => {
  const consoleProblems = watchConsole(page);
  await page.goto('/');
  await settle(page);
  await page.locator('#lab2d').scrollIntoViewIfNeeded();
  let seed = 7;
  const rnd = () => ((seed = (seed * 48271) % 2147483647) / 2147483647) * 2 - 1;
  for (let k = 0; k < 12; k++) {
    const light = [rnd() * 4, Math.abs(rnd()) * 3 + 0.3, rnd() * 4];
    const eye = [rnd() * 5, Math.abs(rnd()) * 3 + 0.5, rnd() * 5 + 0.1];
    await page.evaluate(({ light, eye }) => {
      const app = (window as unknown as { phongLab: { store: { update(f: (d: { lights: { position: number[] }[]; camera: { eye: number[] } }) => void): void } } }).phongLab;
      app.store.update((d) => { d.lights[0].position = light; d.camera.eye = eye; });
    }, { light, eye });
    await settle(page);
    const sol = await page.evaluate(() => {
      const p = (window as unknown as { phongLab: { solution(): { N: number[]; lights: { L: number[]; NdotL: number }[] } } }).phongLab.solution();
      return { N: [...p.N], L: [...p.lights[0].L], NdotL: p.lights[0].NdotL };
    });
    const d = await drawnDirections(page);
    const cross2 = d.N[0] * d.L[1] - d.N[1] * d.L[0];
    const crossZ = sol.N[0] * sol.L[1] - sol.N[1] * sol.L[0];
    // the in-plane angle between N and L is the true one
    const cos2 = (d.N[0] * d.L[0] + d.N[1] * d.L[1]) / (Math.hypot(...d.N) * Math.hypot(...d.L));
    expect(cos2, `scene ${k}`).toBeCloseTo(sol.NdotL, 3);
    if (Math.abs(crossZ) > 1e-3) expect(Math.sign(cross2), `scene ${k}: light ${light}, eye ${eye}`).toBe(Math.sign(crossZ));
  }
  // no NaN reached an SVG attribute (the 2D lab, the 3D view's labels) and KaTeX warned about nothing
  expect(consoleProblems).toEqual([]);
});

test('no label of the 2D lab lies on another or on a handle, with the construction on', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  for (const preset of ['reflection', 'sphere', 'fiveLights']) {
    await choosePreset(page, preset);
    await page.locator('#lab-construction').check();
    await page.locator('#lab2d').scrollIntoViewIfNeeded();
    await settle(page);
    const boxes = await page.evaluate(() => [...document.querySelectorAll('svg.lab2d text.arrow-label, svg.lab2d g.handle')].map((e) => {
      const r = e.getBoundingClientRect();
      return { what: e.textContent || e.getAttribute('data-handle') || '', x: r.left, y: r.top, w: r.width, h: r.height, handle: e.tagName === 'g' };
    }));
    for (let i = 0; i < boxes.length; i++) for (let j = i + 1; j < boxes.length; j++) {
      const a = boxes[i], b = boxes[j];
      if (a.handle && b.handle) continue; // handles sit where their points are
      const hit = a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
      expect(hit, `${preset}: "${a.what}" and "${b.what}"`).toBe(false);
    }
    await page.locator('#lab-construction').uncheck();
  }
});

test('on a phone the 2D lab is at least 300 px wide and its light is dragged by touch', async ({ browser }) => {
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const page = await context.newPage();
  await page.goto('/');
  await settle(page);
  await choosePreset(page, 'reflection');
  const svg = page.locator('svg.lab2d');
  await svg.scrollIntoViewIfNeeded();
  expect((await svg.boundingBox())!.width).toBeGreaterThanOrEqual(300);
  const handle = page.locator('svg.lab2d g.handle[data-handle="light"]');
  const b = (await handle.boundingBox())!;
  const before = await page.evaluate(() => (window as unknown as { phongLab: { store: { state: { lights: { position: number[] }[] } } } }).phongLab.store.state.lights[0].position);
  const cdp = await context.newCDPSession(page);
  const x = b.x + b.width / 2, y = b.y + b.height / 2;
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y }] });
  for (let i = 1; i <= 8; i++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: x + i * 4, y: y - i * 2 }] });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await settle(page);
  const after = await page.evaluate(() => (window as unknown as { phongLab: { store: { state: { lights: { position: number[] }[] } } } }).phongLab.store.state.lights[0].position);
  expect(after).not.toEqual(before);
  await context.close();
});

test('not re-normalised: the lab shows |N|, true angles and no cos θ, and its steps never run under the plots', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 720 });
  await page.goto('/');
  await settle(page);
  await choosePreset(page, 'scaled');
  await page.locator('#normal-controls [data-control="renormalize"] input').uncheck();
  await page.locator('#lab2d').scrollIntoViewIfNeeded();
  await settle(page);
  const readout = async (key: string) => Number(await page.locator(`.readouts dd[data-readout="${key}"]`).getAttribute('data-value'));
  const length = await readout('Nlength');
  expect(Math.abs(length - 1)).toBeGreaterThan(0.05);
  // θ is the angle between N and L: acos(N·L / |N|), not acos(N·L)
  expect(await readout('theta')).toBeCloseTo((Math.acos((await readout('NdotL')) / length) * 180) / Math.PI, 9);
  const steps = page.locator('.r-formula[data-formula="lecture"] li');
  await expect(steps.first()).not.toContainText('cos θ');
  await expect(steps.nth(1)).toContainText('≠ 1');
  const box = async (selector: string) => (await page.locator(selector).boundingBox())!;
  const a = await box('.lab .r-steps'), b = await box('.lab .plots');
  const apart = a.x >= b.x + b.width || b.x >= a.x + a.width || a.y >= b.y + b.height || b.y >= a.y + a.height;
  expect(apart, `steps ${JSON.stringify(a)} and plots ${JSON.stringify(b)} overlap`).toBe(true);
  // normalised again: the lecture's cos θ, no |N|
  await page.locator('#normal-controls [data-control="renormalize"] input').check();
  await settle(page);
  await expect(page.locator('.readouts dd[data-readout="Nlength"]')).toHaveCount(0);
  await expect(steps.first()).toContainText('cos θ = L·N');
});
