import { expect, test, type Page } from '@playwright/test';
import { appState, choosePreset, settle } from './helpers';

const imageSum = (page: Page) => page.evaluate(() => {
  const r = (window as unknown as { phongLab: { view: { renderer: { readCanvas(): Uint8Array } } } }).phongLab.view.renderer;
  const px = r.readCanvas();
  let sum = 0;
  for (let i = 0; i < px.length; i += 4) sum += px[i] * 3 + px[i + 1] * 5 + px[i + 2] * 7;
  return sum;
});

test.beforeEach(async ({ page }) => {
  await page.goto('/');
  await settle(page);
});

test('the orbit turns the observer by mouse drag, zooms by wheel and by keys, and leaves the scene\'s camera alone', async ({ page }) => {
  const canvas = page.locator('.view3d-canvas');
  const b = (await canvas.boundingBox())!;
  const before = await appState(page);
  const eye0 = before.observer.eye;
  const img0 = await imageSum(page);
  await page.mouse.move(b.x + b.width * 0.2, b.y + b.height * 0.8);
  await page.mouse.down();
  await page.mouse.move(b.x + b.width * 0.5, b.y + b.height * 0.7, { steps: 5 });
  await page.mouse.up();
  await settle(page);
  const eye1 = (await appState(page)).observer.eye;
  const target = (await appState(page)).observer.target;
  expect((await appState(page)).camera).toEqual(before.camera);
  expect(eye1).not.toEqual(eye0);
  // turning keeps the distance to the target
  const dist = (e: number[]) => Math.hypot(e[0] - target[0], e[1] - target[1], e[2] - target[2]);
  expect(dist(eye1)).toBeCloseTo(dist(eye0), 9);
  expect(await imageSum(page)).not.toBe(img0);
  // the wheel zooms in
  await page.mouse.move(b.x + b.width / 2, b.y + b.height / 2);
  await page.mouse.wheel(0, -200);
  await settle(page);
  expect(dist((await appState(page)).observer.eye)).toBeLessThan(dist(eye1));
  // keyboard: arrows turn, minus zooms out
  await canvas.focus();
  const eye2 = (await appState(page)).observer.eye;
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('-');
  await settle(page);
  const eye3 = (await appState(page)).observer.eye;
  expect(eye3).not.toEqual(eye2);
  expect(dist(eye3)).toBeGreaterThan(dist(eye2));
  expect((await appState(page)).camera).toEqual(before.camera);
});

test('zooming in by keys stops outside the mesh, in the observer and through the camera', async ({ page }) => {
  await choosePreset(page, 'sphere');
  const canvas = page.locator('.view3d-canvas');
  // the sphere preset's mesh: the unit sphere about the origin (identity model)
  const distance = (e: number[]) => Math.hypot(e[0], e[1], e[2]);
  for (const viewpoint of ['observer', 'camera'] as const) {
    await page.locator('select[data-param="viewpoint"]').selectOption(viewpoint);
    await settle(page);
    await canvas.focus();
    for (let i = 0; i < 60; i++) await page.keyboard.press('+');
    await settle(page);
    const s = await appState(page);
    const { eye, target } = viewpoint === 'camera' ? s.camera : s.observer;
    // before, the eye ended 0.2 from its target, inside the sphere when the target is in it, and the view went black
    expect(distance(eye), viewpoint).toBeGreaterThan(1);
    // and it came as near as that allows: just outside the sphere (the camera looks at its centre), or beside
    // the mesh 5 % of the radius from the observer's target
    if (viewpoint === 'camera') expect(distance(eye)).toBeLessThan(1.2);
    else if (distance(target) > 1.1) expect(Math.hypot(eye[0] - target[0], eye[1] - target[1], eye[2] - target[2])).toBeLessThan(0.06);
    if (viewpoint === 'observer') continue;
    // still a lit surface in front of the eye: some pixels bright, not all background
    const lit = await page.evaluate(() => {
      const r = (window as unknown as { phongLab: { view: { renderer: { readCanvas(): Uint8Array } } } }).phongLab.view.renderer;
      const px = r.readCanvas();
      let n = 0;
      for (let i = 0; i < px.length; i += 4) if (px[i] > 60) n++;
      return n / (px.length / 4);
    });
    expect(lit, viewpoint).toBeGreaterThan(0.2);
  }
});

test('a light is dragged in the view, and with Shift along one axis', async ({ page }) => {
  await choosePreset(page, 'sphere');
  const canvas = page.locator('.view3d-canvas');
  const b = (await canvas.boundingBox())!;
  const gizmo = await page.evaluate(() => {
    const app = (window as unknown as { phongLab: { view: { project(p: number[]): [number, number] | null }; store: { state: { lights: { position: number[] }[] } } } }).phongLab;
    return app.view.project(app.store.state.lights[0].position);
  });
  expect(gizmo).not.toBeNull();
  const p0 = (await appState(page)).lights[0].position;
  await page.mouse.move(b.x + gizmo![0], b.y + gizmo![1]);
  await page.mouse.down();
  await page.mouse.move(b.x + gizmo![0] - 40, b.y + gizmo![1] + 30, { steps: 5 });
  await page.mouse.up();
  await settle(page);
  const p1 = (await appState(page)).lights[0].position;
  expect(p1).not.toEqual(p0);
  // the camera did not move while the light was dragged
  expect((await appState(page)).camera.eye).toEqual([0, 0.6, 5.5]);
  // Shift: only one world coordinate changes
  const g2 = await page.evaluate(() => {
    const app = (window as unknown as { phongLab: { view: { project(p: number[]): [number, number] | null }; store: { state: { lights: { position: number[] }[] } } } }).phongLab;
    return app.view.project(app.store.state.lights[0].position)!;
  });
  await page.keyboard.down('Shift');
  await page.mouse.move(b.x + g2[0], b.y + g2[1]);
  await page.mouse.down();
  await page.mouse.move(b.x + g2[0] + 50, b.y + g2[1] + 8, { steps: 5 });
  await page.mouse.up();
  await page.keyboard.up('Shift');
  await settle(page);
  const p2 = (await appState(page)).lights[0].position;
  const changed = [0, 1, 2].filter((k) => Math.abs(p2[k] - p1[k]) > 1e-12);
  expect(changed).toHaveLength(1);
});

const objWithNormals = `# two triangles
v -1 -1 0
v 1 -1 0
v 1 1 0
v -1 1 0
vn 0 0 1
f 1//1 2//1 3//1
f 1//1 3//1 4//1
`;

test('an OBJ file with and without normals renders; bad files keep the old mesh', async ({ page }) => {
  await choosePreset(page, 'sphere');
  const img0 = await imageSum(page);
  const upload = (name: string, text: string) => page.locator('#obj-import').setInputFiles({ name, mimeType: 'text/plain', buffer: Buffer.from(text) });
  await upload('quad.obj', objWithNormals);
  await expect(page.locator('.message-info')).toContainText('quad.obj: 2');
  await settle(page);
  expect((await appState(page)).mesh).toBe('obj');
  const imgQuad = await imageSum(page);
  expect(imgQuad).not.toBe(img0);
  // without normals: computed from the faces
  await upload('pyramid.obj', 'v 0 1 0\nv -1 0 1\nv 1 0 1\nv 1 0 -1\nv -1 0 -1\nf 1 2 3\nf 1 3 4\nf 1 4 5\nf 1 5 2\n');
  await expect(page.locator('.message-info')).toContainText('pyramid.obj: 4');
  await expect(page.locator('.message-info')).toContainText('berechnet');
  await settle(page);
  const imgPyramid = await imageSum(page);
  expect(imgPyramid).not.toBe(imgQuad);
  // bad files: a message naming the line, and the pyramid stays
  const cases: Array<[string, string, RegExp]> = [
    ['index.obj', 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n', /index\.obj, Zeile 4: face vertex "9": vertex index 9 is out of range/],
    ['nan.obj', 'v 0 0 0\nv NaN 0 0\nv 0 1 0\nf 1 2 3\n', /nan\.obj, Zeile 2: "v" has a coordinate that is not finite/],
    ['flat.obj', 'v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n', /flat\.obj, Zeile 4: the face has zero area/],
    ['scene.obj', '{"ambient": [1,1,1]}', /scene\.obj, Zeile 1: unknown statement/],
    ['bad.obj', 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/2/3/4 2 3\n', /bad\.obj, Zeile 4: face vertex "1\/2\/3\/4" is malformed/],
  ];
  for (const [name, text, re] of cases) {
    await upload(name, text);
    await expect(page.locator('.message-error')).toContainText(re);
    await settle(page);
    expect(await imageSum(page)).toBe(imgPyramid);
  }
});

test('the mesh choice and detail change the geometry', async ({ page }) => {
  const img0 = await imageSum(page);
  await page.locator('[data-control="mesh"] select').selectOption('teapot');
  await settle(page);
  const imgTeapot = await imageSum(page);
  expect(imgTeapot).not.toBe(img0);
  await page.locator('[data-control="mesh"] select').selectOption('torus');
  await settle(page);
  expect(await imageSum(page)).not.toBe(imgTeapot);
});

test('without WebGL2 the view says so and everything else keeps working', async ({ page }) => {
  await page.addInitScript(() => {
    const original = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
      if (type === 'webgl2') return null;
      return (original as (...a: unknown[]) => unknown).call(this, type, ...rest);
    } as typeof original;
  });
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto('/');
  await expect(page.locator('.view3d-message')).toContainText('kein WebGL2');
  await expect(page.locator('table.values tbody tr[data-light]')).toHaveCount(1);
  const n = page.locator('[data-param="n-value"]');
  await n.fill('7');
  await n.press('Enter');
  await expect(page.locator('#live-equation')).toContainText('7');
  expect(errors).toEqual([]);
});

test('term views, the overexposure hatching, the normals hedgehog and back-face culling change the image', async ({ page }) => {
  await choosePreset(page, 'shinyThree');
  const select = (id: string, value: string) => page.locator(`[data-control="${id}"] select`).selectOption(value);
  const full = await imageSum(page);
  const sums: Record<string, number> = {};
  for (const v of ['ambient', 'diffuse', 'specular', 'light']) {
    await select('terms', v);
    await settle(page);
    sums[v] = await imageSum(page);
    expect(sums[v], v).not.toBe(full);
  }
  expect(new Set(Object.values(sums)).size).toBe(4);
  await select('terms', 'full');
  // overexposure: a hot scene, hatched pixels alternate between two fixed colours
  await page.locator('[data-control="Ia"] [data-param="Ia-0-value"]').fill('2');
  await page.locator('[data-control="Ia"] [data-param="Ia-0-value"]').press('Enter');
  await settle(page);
  const before = await imageSum(page);
  await page.locator('[data-control="overexposure"] input').check();
  await settle(page);
  expect(await imageSum(page)).not.toBe(before);
  const stripes = await page.evaluate(() => {
    const r = (window as unknown as { phongLab: { view: { renderer: { readCanvas(): Uint8Array } } } }).phongLab.view.renderer;
    const px = r.readCanvas();
    let magenta = 0, dark = 0;
    for (let i = 0; i < px.length; i += 4) {
      if (px[i] === 255 && px[i + 1] === 51 && px[i + 2] === 204) magenta++;
      if (px[i] === 13 && px[i + 1] === 13 && px[i + 2] === 13) dark++;
    }
    return { magenta, dark };
  });
  expect(stripes.magenta).toBeGreaterThan(100);
  expect(stripes.dark).toBeGreaterThan(100);
  await page.locator('[data-control="overexposure"] input').uncheck();
  await settle(page);
  expect(await imageSum(page)).toBe(before);
  // the hedgehog
  await page.locator('[data-control="hedgehog"] input').check();
  await settle(page);
  expect(await imageSum(page)).not.toBe(before);
  await page.locator('[data-control="hedgehog"] input').uncheck();
  // back faces of an open plane seen from below: lit (flipped normal) or culled
  await select('mesh', 'plane');
  await page.evaluate(() => {
    const app = (window as unknown as { phongLab: { store: { update(f: (d: { camera: { eye: number[] } }) => void): void } } }).phongLab;
    app.store.update((d) => { d.camera.eye = [0.5, -3, 2]; });
  });
  await settle(page);
  const flipped = await imageSum(page);
  await select('backFaces', 'cull');
  await settle(page);
  expect(await imageSum(page)).toBeLessThan(flipped);
});

test('a light gizmo is drawn where the light is on screen, even far beyond the mesh', async ({ page }) => {
  await choosePreset(page, 'sphere');
  // through the scene's camera, where a light 300 units away is still in the picture
  await page.locator('select[data-param="viewpoint"]').selectOption('camera');
  const probe = async (position: number[]) => {
    await page.evaluate((p) => {
      const app = (window as unknown as { phongLab: { store: { update(f: (d: { lights: { position: number[]; Id: number[] }[] }) => void): void } } }).phongLab;
      app.store.update((d) => { d.lights[0].position = p; d.lights[0].Id = [1, 0, 0]; });
    }, position);
    await settle(page);
    return page.evaluate((p) => {
      const app = (window as unknown as { phongLab: { view: { project(p: number[]): [number, number] | null; renderer: { canvas: HTMLCanvasElement; readCanvas(): Uint8Array } } } }).phongLab;
      const at = app.view.project(p)!;
      const c = app.view.renderer.canvas;
      const k = c.width / c.clientWidth;
      const x = Math.round(at[0] * k), y = c.height - 1 - Math.round(at[1] * k);
      const px = app.view.renderer.readCanvas();
      const i = (y * c.width + x) * 4;
      return [px[i], px[i + 1], px[i + 2]];
    }, position);
  };
  // a light well inside the frustum, and one 300 units beyond the sphere (past the far plane the mesh needs)
  for (const position of [[1.5, 1, 2], [60, 40, -300]]) {
    const [r, g, b] = await probe(position);
    expect(r, `gizmo at ${position}`).toBeGreaterThan(200);
    expect(g).toBeLessThan(80);
    expect(b).toBeLessThan(80);
  }
  // and from the observer, for the light beside the sphere
  await page.locator('select[data-param="viewpoint"]').selectOption('observer');
  const [r, g] = await probe([1.5, 1, 2]);
  expect(r).toBeGreaterThan(200);
  expect(g).toBeLessThan(80);
});

test('a light drag lays the page out about once a frame, and the overlay keeps the canvas\' size after a resize', async ({ page }) => {
  // layouts counted by the browser (the DevTools protocol's LayoutCount), not timed: the overlay,
  // drawn after each frame, once read the canvas' size after the panels and itself had changed the
  // page, which laid it out three or four times a frame
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Performance.enable');
  const layouts = async () => (await cdp.send('Performance.getMetrics')).metrics.find((m) => m.name === 'LayoutCount')!.value;
  const canvas = (await page.locator('.view3d-canvas').boundingBox())!;
  const at = await page.evaluate(() => {
    const app = (window as unknown as { phongLab: { view: { project(p: number[]): [number, number] | null }; store: { state: { lights: { position: number[]; enabled: boolean }[] } } } }).phongLab;
    const l = app.store.state.lights.find((x) => x.enabled)!;
    return app.view.project(l.position);
  });
  expect(at).not.toBeNull();
  const frames = () => page.evaluate(() => (window as unknown as { phongLab: { view: { renderer: { stats: { frames: number } } } } }).phongLab.view.renderer.stats.frames);
  const before = await appState(page);
  const f0 = await frames(), l0 = await layouts();
  const x = canvas.x + at![0], y = canvas.y + at![1];
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let i = 1; i <= 20; i++) {
    await page.mouse.move(x - (50 * i) / 20, y + (30 * i) / 20);
    await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => ok(null))));
  }
  await page.mouse.up();
  await settle(page);
  const drawn = (await frames()) - f0, laidOut = (await layouts()) - l0;
  expect((await appState(page)).lights[0].position).not.toEqual(before.lights[0].position);
  expect(drawn).toBeGreaterThanOrEqual(15);
  expect(laidOut).toBeLessThanOrEqual(1.5 * drawn + 6);
  // the size the overlay uses follows the canvas when the window changes
  for (const size of [{ width: 1920, height: 1080 }, { width: 900, height: 700 }]) {
    await page.setViewportSize(size);
    await settle(page);
    const r = await page.evaluate(() => {
      const c = document.querySelector('.view3d-canvas')!.getBoundingClientRect();
      return { canvas: [c.width, c.height], viewBox: document.querySelector('.view3d-overlay')!.getAttribute('viewBox') };
    });
    const [, , vw, vh] = r.viewBox!.split(' ').map(Number);
    expect(vw).toBeCloseTo(r.canvas[0], 1);
    expect(vh).toBeCloseTo(r.canvas[1], 1);
  }
});

test('dragging a tip moves the overlay\'s own elements: the page keeps them from frame to frame', async ({ page }) => {
  // the overlay was built anew every frame (and the page laid out and painted a new SVG); now each
  // frame is copied into the elements already there, so a drag only changes attributes
  await choosePreset(page, 'sphere');
  const tip = page.locator('.view3d-overlay .tip-handle[data-vector="L"]');
  const tb = (await tip.boundingBox())!;
  await page.evaluate(() => {
    const w = window as unknown as { overlayLog: { added: number; attributes: number; grabbed: Element | null } };
    const svg = document.querySelector('.view3d-overlay')!;
    w.overlayLog = { added: 0, attributes: 0, grabbed: svg.querySelector('.tip-handle[data-vector="L"]') };
    new MutationObserver((records) => {
      for (const r of records) {
        if (r.type === 'childList') w.overlayLog.added += r.addedNodes.length;
        else if (r.type === 'attributes') w.overlayLog.attributes++;
      }
    }).observe(svg, { subtree: true, childList: true, attributes: true, characterData: true });
  });
  const frames = () => page.evaluate(() => (window as unknown as { phongLab: { view: { renderer: { stats: { frames: number } } } } }).phongLab.view.renderer.stats.frames);
  const before = await appState(page);
  const f0 = await frames();
  await page.mouse.move(tb.x + tb.width / 2, tb.y + tb.height / 2);
  await page.mouse.down();
  for (let i = 1; i <= 12; i++) {
    await page.mouse.move(tb.x + tb.width / 2 - 3 * i, tb.y + tb.height / 2 + 2 * i);
    await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => ok(null))));
  }
  await page.mouse.up();
  await settle(page);
  const drawn = (await frames()) - f0;
  const log = await page.evaluate(() => {
    const w = window as unknown as { overlayLog: { added: number; attributes: number; grabbed: Element | null } };
    return { added: w.overlayLog.added, attributes: w.overlayLog.attributes, same: w.overlayLog.grabbed === document.querySelector('.view3d-overlay .tip-handle[data-vector="L"]'), connected: w.overlayLog.grabbed?.isConnected };
  });
  expect((await appState(page)).lights[0].position).not.toEqual(before.lights[0].position);
  expect(drawn).toBeGreaterThanOrEqual(8);
  // the arrows moved: their coordinates changed in place
  expect(log.attributes).toBeGreaterThan(4 * drawn);
  // the grabbed handle is the element the drag began on, still in the page
  expect(log.same).toBe(true);
  expect(log.connected).toBe(true);
  // a label may come or go as the arrows cross each other, never the whole drawing each frame
  const perFrame = await page.evaluate(() => document.querySelector('.view3d-overlay')!.querySelectorAll('*').length);
  expect(log.added).toBeLessThan(perFrame);
  // and the drag still works after the copy: a second drag from the moved handle moves the light again
  const tb2 = (await tip.boundingBox())!;
  const mid = await appState(page);
  await page.mouse.move(tb2.x + tb2.width / 2, tb2.y + tb2.height / 2);
  await page.mouse.down();
  await page.mouse.move(tb2.x + 20, tb2.y - 20, { steps: 4 });
  await page.mouse.up();
  await settle(page);
  expect((await appState(page)).lights[0].position).not.toEqual(mid.lights[0].position);
});

test('a slider held on the material (n) draws the mesh anew but leaves the overlay untouched; moving the light does not', async ({ page }) => {
  // the overlay shows vectors, the eye and the lights, none of which n changes: it was drawn again after every frame
  await choosePreset(page, 'sphere');
  await page.evaluate(() => {
    const w = window as unknown as { overlayMutations: number };
    w.overlayMutations = 0;
    new MutationObserver((records) => { w.overlayMutations += records.length; })
      .observe(document.querySelector('.view3d-overlay')!, { subtree: true, childList: true, attributes: true, characterData: true });
  });
  const frames = () => page.evaluate(() => (window as unknown as { phongLab: { view: { renderer: { stats: { frames: number } } } } }).phongLab.view.renderer.stats.frames);
  const mutations = () => page.evaluate(() => (window as unknown as { overlayMutations: number }).overlayMutations);
  const builds = () => page.evaluate(() => (window as unknown as { phongLab: { view: { overlayView: { builds: number } } } }).phongLab.view.overlayView.builds);
  // the painter is loaded after the first screen
  await expect(page.locator('.view3d-overlay-paint')).toHaveCount(1);
  const paints = () => page.evaluate(() => (window as unknown as { phongLab: { view: { overlayView: { painter: { paints: number } } } } }).phongLab.view.overlayView.painter.paints);
  const b0 = await builds();
  const p0 = await paints();
  const f0 = await frames();
  const n0 = (await appState(page)).material.n;
  const slider = page.locator('#controls input[type="range"][data-param="n"]');
  await slider.focus();
  for (let i = 0; i < 8; i++) await page.keyboard.press('ArrowRight');
  await settle(page);
  expect((await appState(page)).material.n).toBeGreaterThan(n0);
  expect((await frames()) - f0, 'the mesh was drawn with the new n').toBeGreaterThan(0);
  expect(await mutations(), 'overlay changes while n was held').toBe(0);
  expect(await builds(), 'overlay built while n was held').toBe(b0);
  expect(await paints(), 'overlay painted while n was held').toBe(p0);
  // a light moved by its number field moves its arrows: the overlay follows
  const x = page.locator('#controls input[data-param="pos-0-value"]');
  await x.fill('1.5');
  await x.press('Enter');
  await settle(page);
  expect(await mutations(), 'overlay changes after the light moved').toBeGreaterThan(0);
  expect(await builds()).toBeGreaterThan(b0);
  expect((await paints()) - p0, 'one painting per build').toBe((await builds()) - b0);
});

test('the overlay is painted on a canvas by the CPU: each arrow in its colour along its shaft, each label, the selected light underlined; the SVG is transparent and still takes the pointer', async ({ page }) => {
  await choosePreset(page, 'sphere');
  await expect(page.locator('.view3d-overlay-paint')).toHaveCount(1);
  const seen = await page.evaluate(() => {
    const svg = document.querySelector<SVGSVGElement>('.view3d-overlay')!;
    const canvas = document.querySelector<HTMLCanvasElement>('.view3d-overlay-paint')!;
    const dpr = canvas.width / svg.getBoundingClientRect().width;
    const data = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
    const at = (x: number, y: number) => { const i = (Math.round(y * dpr) * canvas.width + Math.round(x * dpr)) * 4; return [data[i], data[i + 1], data[i + 2], data[i + 3]]; };
    const rgb = (c: string) => (c.match(/[\d.]+/g) ?? []).slice(0, 3).map(Number);
    const near = (p: number[], c: number[], tol: number) => p[3] > 200 && c.every((v, k) => Math.abs(p[k] - v) <= tol);
    // along each arrow's shaft, from 40 % to 90 % of its length: how many pixels show its colour
    const arrows = [...svg.querySelectorAll<SVGLineElement>('line.arrow')].map((l) => {
      const [x1, y1, x2, y2] = ['x1', 'y1', 'x2', 'y2'].map((a) => Number(l.getAttribute(a)));
      const colour = rgb(getComputedStyle(l).stroke);
      let hits = 0, samples = 0;
      for (let t = 0.4; t <= 0.9; t += 0.02) { samples++; if (near(at(x1 + (x2 - x1) * t, y1 + (y2 - y1) * t), colour, 30)) hits++; }
      return { vector: l.dataset.vector, hits, samples };
    });
    // inside each arrow label's box, pixels of its fill colour
    const labels = [...svg.querySelectorAll<SVGTextElement>('text.arrow-label')].map((t) => {
      const b = t.getBBox();
      const colour = rgb(getComputedStyle(t).fill);
      let hits = 0;
      for (let y = b.y; y < b.y + b.height; y += 1) for (let x = b.x; x < b.x + b.width; x += 1) if (near(at(x, y), colour, 30)) hits++;
      return { text: t.textContent, hits };
    });
    // the selected light's number: a row of its dark fill below the baseline, where the digit has no ink
    const selected = svg.querySelector<SVGTextElement>('text.light-label.selected')!;
    const b = selected.getBBox(), y = Number(selected.getAttribute('y')), size = parseFloat(getComputedStyle(selected).fontSize);
    const dark = rgb(getComputedStyle(selected).fill);
    let under = 0, across = 0;
    for (let x = b.x + 2; x < b.x + b.width - 2; x += 1) { across++; if (near(at(x, y + size * 0.16), dark, 30)) under++; }
    // the corner of the view shows nothing: the canvas is clear where the SVG draws nothing
    const corner = at(2, 2)[3];
    return { arrows, labels, under, across, corner, svgOpacity: getComputedStyle(svg).opacity, dpr };
  });
  expect(seen.svgOpacity).toBe('0');
  expect(seen.arrows.map((a) => a.vector).sort()).toEqual(['L', 'N', 'R', 'V']);
  // V and R are dashed (2 on, 3 off; 6 on, 3 off): a share of the shaft as large as the dashes, less the anti-aliased ends
  const share: Record<string, number> = { N: 0.8, L: 0.8, V: 0.08, R: 0.4 };
  for (const a of seen.arrows) expect(a.hits, `${a.vector}: pixels of its colour along the shaft`).toBeGreaterThanOrEqual(a.samples * share[a.vector!]);
  for (const l of seen.labels) expect(l.hits, `label ${l.text}`).toBeGreaterThanOrEqual(15);
  expect(seen.under, 'the selected light is underlined').toBeGreaterThanOrEqual(seen.across * 0.6);
  expect(seen.corner).toBe(0);
  // the transparent SVG still takes the pointer: a drag on N's tip turns N
  const before = (await appState(page)).point;
  const tip = page.locator('.view3d-overlay .tip-handle[data-vector="N"]');
  const box = (await tip.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  for (let i = 1; i <= 5; i++) await page.mouse.move(box.x + box.width / 2 + i * 8, box.y + box.height / 2 + i * 4);
  await page.mouse.up();
  await settle(page);
  expect((await appState(page)).point).not.toEqual(before);
});
