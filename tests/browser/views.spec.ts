/**
 * The views teach at projector size: in every preset and at every size the
 * 3D view shows N, V, L_i and R_i as arrows you can see, no label lies on
 * another label, an arrowhead or the selected point, and the scene's camera
 * is an object of its own (dragging it moves V; orbiting moves the observer).
 */
import { expect, test, type Page } from '@playwright/test';
import { appState, choosePreset, settle } from './helpers';

const presetNames = ['sphere', 'reflection', 'fiveLights', 'shinyThree', 'scaled'];
const sizes = [[1280, 720], [1920, 1080], [390, 844]] as const;

interface Drawn {
  arrows: Array<{ name: string; length: number; tip: [number, number] }>;
  labels: Array<{ text: string; box: { x: number; y: number; width: number; height: number }; fontSize: number }>;
  point: [number, number] | null;
  inset: { x: number; y: number; width: number; height: number } | null;
}

async function drawn(page: Page): Promise<Drawn> {
  return page.evaluate(() => {
    const svg = document.querySelector('.view3d-overlay')!;
    const arrows = [...svg.querySelectorAll<SVGLineElement>('line.arrow')].map((l) => {
      const [x1, y1, x2, y2] = ['x1', 'y1', 'x2', 'y2'].map((a) => Number(l.getAttribute(a)));
      return { name: l.dataset.vector ?? '', length: Math.hypot(x2 - x1, y2 - y1), tip: [x2, y2] as [number, number] };
    });
    const origin = svg.getBoundingClientRect();
    const labels = [...svg.querySelectorAll<SVGTextElement>('text.arrow-label, text.light-label, text.eye-label, text.axis-label')].map((t) => {
      const r = t.getBoundingClientRect();
      return { text: t.textContent ?? '', box: { x: r.left - origin.left, y: r.top - origin.top, width: r.width, height: r.height }, fontSize: parseFloat(getComputedStyle(t).fontSize) };
    });
    const dot = svg.querySelector('.picked-point');
    const frame = svg.querySelector('.inset-frame')?.getBoundingClientRect();
    const inset = frame ? { x: frame.left - origin.left, y: frame.top - origin.top, width: frame.width, height: frame.height } : null;
    return { arrows, labels, point: dot ? [Number(dot.getAttribute('cx')), Number(dot.getAttribute('cy'))] : null, inset };
  });
}

function overlap(a: Drawn['labels'][number]['box'], b: Drawn['labels'][number]['box']): boolean {
  return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
}

for (const [width, height] of sizes) {
  test(`at ${width}×${height} every preset shows N, V, L and R as arrows, and no label lies on another, an arrowhead or the point`, async ({ page }) => {
    await page.setViewportSize({ width, height });
    await page.goto('/');
    await settle(page);
    for (const name of presetNames) {
      await choosePreset(page, name);
      const s = await appState(page);
      const d = await drawn(page);
      const lit = s.lights.filter((l) => l.enabled).length;
      const names = d.arrows.map((a) => a.name.replace(/\d+$/, ''));
      expect(names.filter((n) => n === 'N'), `${name}: N`).toHaveLength(1);
      expect(names.filter((n) => n === 'V'), `${name}: V`).toHaveLength(1);
      expect(names.filter((n) => n === 'L'), `${name}: L`).toHaveLength(lit);
      expect(names.filter((n) => n === 'R'), `${name}: R`).toHaveLength(lit);
      for (const a of d.arrows) expect(a.length, `${name}: arrow ${a.name} is long enough to read`).toBeGreaterThan(24);
      for (const l of d.labels) expect(l.fontSize, `${name}: label ${l.text}`).toBeGreaterThanOrEqual(16);
      for (let i = 0; i < d.labels.length; i++) {
        if (d.inset) expect(overlap(d.labels[i].box, d.inset), `${name}: label "${d.labels[i].text}" lies on the camera's inset`).toBe(false);
        for (let j = i + 1; j < d.labels.length; j++) {
          expect(overlap(d.labels[i].box, d.labels[j].box), `${name}: labels "${d.labels[i].text}" and "${d.labels[j].text}" overlap`).toBe(false);
        }
        const marks = [...d.arrows.map((a) => a.tip), ...(d.point ? [d.point] : [])];
        for (const m of marks) {
          const markBox = { x: m[0] - 5, y: m[1] - 5, width: 10, height: 10 };
          expect(overlap(d.labels[i].box, markBox), `${name}: label "${d.labels[i].text}" covers a mark at ${m.map(Math.round)}`).toBe(false);
        }
      }
    }
  });
}

test('presenter mode: the 3D view\'s labels are at least 24 px and still do not overlap', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  await choosePreset(page, 'fiveLights');
  await page.keyboard.press('p');
  await settle(page);
  await page.evaluate(() => (window as unknown as { phongLab: { view: { renderer: { requestDraw(): void } } } }).phongLab.view.renderer.requestDraw());
  await settle(page);
  const d = await drawn(page);
  expect(d.labels.length).toBeGreaterThan(5);
  for (const l of d.labels) expect(l.fontSize).toBeGreaterThanOrEqual(24);
  for (let i = 0; i < d.labels.length; i++) for (let j = i + 1; j < d.labels.length; j++) expect(overlap(d.labels[i].box, d.labels[j].box), `${d.labels[i].text}/${d.labels[j].text}`).toBe(false);
});

test('the scene\'s camera is an object: dragging the eye moves V and the numbers, orbiting moves only the observer, the inset shows the camera\'s image', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  await choosePreset(page, 'reflection');
  const before = await appState(page);
  // the eye is drawn where the scene's camera is
  const eye = page.locator('.view3d-overlay .eye-handle');
  await expect(eye).toHaveCount(1);
  const at = await page.evaluate(() => {
    const app = (window as unknown as { phongLab: { view: { project(p: number[]): [number, number] | null }; store: { state: { camera: { eye: number[] } } } } }).phongLab;
    return app.view.project(app.store.state.camera.eye);
  });
  const box = (await eye.boundingBox())!;
  const canvas = (await page.locator('.view3d-canvas').boundingBox())!;
  expect(Math.abs(box.x + box.width / 2 - canvas.x - at![0])).toBeLessThan(2);
  // drag it: the camera moves, V and R·V change, the observer stays
  const rv = async () => Number(await page.locator('#table tr[data-light="0"] td.col-RdotV').getAttribute('data-value'));
  const rv0 = await rv();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(box.x + box.width / 2 - i * 6, box.y + box.height / 2 + i * 4);
  await page.mouse.up();
  await settle(page);
  const moved = await appState(page);
  expect(moved.camera.eye).not.toEqual(before.camera.eye);
  expect(moved.observer).toEqual(before.observer);
  expect(Math.abs((await rv()) - rv0)).toBeGreaterThan(1e-3);
  // orbit on the canvas: the observer turns, the scene's camera and the numbers stay
  const rv1 = await rv();
  await page.mouse.move(canvas.x + 30, canvas.y + 30);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(canvas.x + 30 + i * 10, canvas.y + 30);
  await page.mouse.up();
  await settle(page);
  const orbited = await appState(page);
  expect(orbited.camera).toEqual(moved.camera);
  expect(orbited.observer.eye).not.toEqual(moved.observer.eye);
  expect(await rv()).toBe(rv1);
  // the inset shows the lit mesh (not just background), and switching to the camera's viewpoint removes it
  const insetLit = async () => page.evaluate(() => {
    const r = (window as unknown as { phongLab: { view: { renderer: { readCanvas(): Uint8Array; insetRect(): { x: number; y: number; width: number; height: number } | null; canvas: HTMLCanvasElement } } } }).phongLab.view.renderer;
    const rect = r.insetRect();
    if (!rect) return -1;
    const px = r.readCanvas();
    let lit = 0;
    for (let y = rect.y + 2; y < rect.y + rect.height - 2; y++) for (let x = rect.x + 2; x < rect.x + rect.width - 2; x++) {
      const i = (y * r.canvas.width + x) * 4;
      if (px[i] > 80) lit++;
    }
    return lit;
  });
  expect(await insetLit()).toBeGreaterThan(50);
  await page.locator('select[data-param="viewpoint"]').selectOption('camera');
  await settle(page);
  expect(await insetLit()).toBe(-1);
  await expect(page.locator('.view3d-overlay .eye-handle')).toHaveCount(0);
});

test('the preset menu follows the state: the matching preset, or "eigene Szene" once anything differs', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  const menu = page.locator('#preset');
  await expect(menu).toHaveValue('sphere');
  await choosePreset(page, 'fiveLights');
  await expect(menu).toHaveValue('fiveLights');
  // a light dragged in the 3D view makes it the student's own scene
  const at = await page.evaluate(() => {
    const app = (window as unknown as { phongLab: { view: { project(p: number[]): [number, number] | null }; store: { state: { lights: { position: number[] }[] } } } }).phongLab;
    return app.view.project(app.store.state.lights[1].position)!;
  });
  const b = (await page.locator('.view3d-canvas').boundingBox())!;
  await page.mouse.move(b.x + at[0], b.y + at[1]);
  await page.mouse.down();
  await page.mouse.move(b.x + at[0] + 25, b.y + at[1] + 10, { steps: 4 });
  await page.mouse.up();
  await settle(page);
  await expect(menu).toHaveValue('own');
  await expect(menu.locator('option:checked')).toHaveText('eigene Szene');
  await choosePreset(page, 'reflection');
  await expect(menu).toHaveValue('reflection');
});

test('the page opens with where to start, and its navigation reaches every part, the shader lab included, by keyboard', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  await expect(page.locator('nav.sections .lead')).toContainText('Hier anfangen');
  const links = page.locator('nav.sections a');
  const count = await links.count();
  expect(count).toBeGreaterThanOrEqual(10);
  for (let i = 0; i < count; i++) {
    const href = (await links.nth(i).getAttribute('href'))!;
    await expect(page.locator(href), href).toHaveCount(1);
  }
  await page.locator('nav.sections a[href="#shader-lab"]').focus();
  await page.keyboard.press('Enter');
  await expect(page.locator('#shader-lab')).toBeInViewport();
  // the 3D view is large at projector size: at least 35 % of a 1280×720 screen above the fold
  await page.goto('/');
  await settle(page);
  const box = (await page.locator('.panel-view').boundingBox())!;
  const visible = box.width * Math.max(0, Math.min(box.y + box.height, 720) - Math.max(box.y, 0));
  expect(visible / (1280 * 720)).toBeGreaterThanOrEqual(0.35);
});

test('off screen the 3D view is not drawn during a drag elsewhere, even when the pointer rests, and is current once the drag ends', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  const frames = () => page.evaluate(() => (window as unknown as { phongLab: { view: { renderer: { stats: { frames: number } } } } }).phongLab.view.renderer.stats.frames);
  const handle = page.locator('svg.lab2d g.handle[data-handle="light"]');
  await page.locator('svg.lab2d').evaluate((e) => e.scrollIntoView({ block: 'center' }));
  await expect(page.locator('.view3d-canvas')).not.toBeInViewport();
  await expect(handle).toBeInViewport();
  await settle(page);
  const b = (await handle.boundingBox())!;
  const f0 = await frames();
  const p0 = (await appState(page)).lights[0].position;
  await page.mouse.move(b.x + b.width / 2, b.y + b.height / 2);
  await page.mouse.down();
  for (let i = 1; i <= 20; i++) await page.mouse.move(b.x + b.width / 2 - i * 3, b.y + b.height / 2 + i, { steps: 1 });
  // the pointer held still longer than the pause: the drag is not over yet, so still nothing is drawn there
  await page.waitForTimeout(500);
  const during = (await frames()) - f0;
  await page.mouse.up();
  await settle(page);
  const after = (await frames()) - f0;
  expect((await appState(page)).lights[0].position, 'the drag moved the light').not.toEqual(p0);
  expect(during, 'frames drawn during the drag').toBe(0);
  expect(after, 'the view is brought up to date after it').toBeGreaterThan(during);
  // and it shows the light where the state has it: back on screen, nothing more to draw
  await page.evaluate(() => window.scrollTo(0, 0));
  await settle(page);
  const pending = await page.evaluate(() => (window as unknown as { phongLab: { view: { renderer: { pending: boolean } } } }).phongLab.view.renderer.pending);
  expect(pending).toBe(false);
});

test('zoomed in until the scene\'s eye leaves the view, an arrowhead at the edge points at it, its label inside the view', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  const overlay = () => page.evaluate(() => {
    const svg = document.querySelector<SVGSVGElement>('.view3d-overlay')!;
    const vb = svg.viewBox.baseVal;
    const mark = svg.querySelector<SVGPolygonElement>('.eye-offscreen');
    const label = svg.querySelector<SVGTextElement>('.eye-label');
    const lb = label?.getBBox();
    const f = svg.querySelector<SVGRectElement>('.inset-frame')?.getBBox();
    return {
      inset: f ? [f.x, f.y, f.x + f.width, f.y + f.height] : null,
      view: [vb.width, vb.height],
      mark: mark ? mark.getAttribute('points')!.split(' ').map((p) => p.split(',').map(Number)) : null,
      label: label && lb ? { text: label.textContent, box: [lb.x, lb.y, lb.x + lb.width, lb.y + lb.height] } : null,
    };
  });
  const before = await overlay();
  expect(before.mark, 'the eye is in view at first: no edge mark').toBeNull();
  expect(before.label?.text).toBe('Kamera (Auge)');
  const b = (await page.locator('.view3d-canvas').boundingBox())!;
  await page.mouse.move(b.x + b.width / 2, b.y + b.height / 2);
  for (let i = 0; i < 20 && !(await overlay()).mark; i++) {
    await page.mouse.wheel(0, -240);
    await settle(page);
  }
  const after = await overlay();
  expect(after.mark, 'an arrowhead for the eye at the edge').not.toBeNull();
  const [w, h] = after.view;
  for (const [x, y] of after.mark!) {
    expect(x).toBeGreaterThanOrEqual(0);
    expect(x).toBeLessThanOrEqual(w);
    expect(y).toBeGreaterThanOrEqual(0);
    expect(y).toBeLessThanOrEqual(h);
  }
  // neither the arrowhead nor the label lies on the camera's inset
  const [ix0, iy0, ix1, iy1] = after.inset!;
  const tip = after.mark![0];
  expect(tip[0] > ix0 && tip[0] < ix1 && tip[1] > iy0 && tip[1] < iy1, `eye mark ${tip.map(Math.round)} on the inset`).toBe(false);
  expect(after.label?.text).toMatch(/Auge/);
  const [x0, y0, x1, y1] = after.label!.box;
  expect(x0 >= -0.5 && y0 >= -0.5 && x1 <= w + 0.5 && y1 <= h + 0.5, `eye label ${after.label!.box.map(Math.round)} inside ${w}×${h}`).toBe(true);
  expect(x0 < ix1 && ix0 < x1 && y0 < iy1 && iy0 < y1, `eye label ${after.label!.box.map(Math.round)} on the inset`).toBe(false);
});

test('the scene\'s eye behind the observer is shown by an arrowhead at the edge, pointing the way to turn', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  // the observer halfway between the point and the scene's eye, a little aside, looking at the point:
  // the eye is behind it, so it has no projection
  await page.evaluate(() => {
    type Cam = { eye: number[]; target: number[]; up: number[] };
    const store = (window as unknown as { phongLab: { store: { update(f: (d: { camera: Cam; observer: Cam }) => void): void } } }).phongLab.store;
    store.update((d) => {
      const t = d.camera.target, e = d.camera.eye;
      d.observer = { eye: [0, 1, 2].map((k) => t[k] + 0.5 * (e[k] - t[k]) + [0.4, 0.25, 0][k]), target: [...t], up: [...d.camera.up] };
    });
  });
  await settle(page);
  const d = await page.evaluate(() => {
    const svg = document.querySelector<SVGSVGElement>('.view3d-overlay')!;
    const mark = svg.querySelector<SVGPolygonElement>('.eye-offscreen');
    const label = svg.querySelector<SVGTextElement>('.eye-label');
    const b = label?.getBBox();
    return {
      view: [svg.viewBox.baseVal.width, svg.viewBox.baseVal.height],
      handle: svg.querySelector('.eye-handle') !== null,
      mark: mark ? mark.getAttribute('points')!.split(' ').map((p) => p.split(',').map(Number)) : null,
      label: b ? [b.x, b.y, b.x + b.width, b.y + b.height] : null,
    };
  });
  expect(d.handle, 'the eye itself is not drawn: it is behind the observer').toBe(false);
  expect(d.mark, 'an arrowhead for the eye').not.toBeNull();
  const [w, h] = d.view;
  for (const [x, y] of d.mark!) expect(x >= 0 && x <= w && y >= 0 && y <= h, `mark corner ${x},${y} inside ${w}×${h}`).toBe(true);
  // the observer was moved to +x and +y of the line to the eye (the default camera looks along −z, so that is right
  // and up in the observer's view): the eye lies behind, to the left and below
  const tip = d.mark![0];
  expect(tip[0]).toBeLessThan(w / 2);
  expect(tip[1]).toBeGreaterThan(h / 2);
  expect(d.label).not.toBeNull();
  const [x0, y0, x1, y1] = d.label!;
  expect(x0 >= -0.5 && y0 >= -0.5 && x1 <= w + 0.5 && y1 <= h + 0.5).toBe(true);
});
