import { expect, test } from '@playwright/test';
import { spawnSync } from 'node:child_process';
import { solveScene } from '../../src/scene/solve';
import { formatNumber } from '../../src/ui/i18n';
import { sceneOf } from '../../src/ui/state';
import { appState, choosePreset, nextFrames, settle, shown } from './helpers';

test.beforeEach(async ({ page }) => {
  await page.goto('/');
  await settle(page);
});

test('dragging L in the 2D lab to 60° shows the reference values of that geometry', async ({ page }) => {
  await choosePreset(page, 'reflection');
  const svg = page.locator('svg.lab2d');
  await svg.scrollIntoViewIfNeeded();
  const box = (await svg.boundingBox())!;
  const handle = page.locator('svg.lab2d [data-handle="light"]');
  const hb = (await handle.boundingBox())!;
  // the lab's point sits at (220, 205) of its 440×300 view box, N points up the screen
  const k = box.width / 440;
  const cx = box.x + 220 * k, cy = box.y + 205 * k;
  const r = 140 * k;
  const theta = (60 * Math.PI) / 180;
  await page.mouse.move(hb.x + hb.width / 2, hb.y + hb.height / 2);
  await page.mouse.down();
  await page.mouse.move(cx + r * Math.sin(theta) * 0.5, cy - r * Math.cos(theta) * 0.5, { steps: 4 });
  await page.mouse.move(cx + r * Math.sin(theta), cy - r * Math.cos(theta), { steps: 4 });
  await page.mouse.up();
  await settle(page);

  const state = await appState(page);
  const expected = solveScene(sceneOf(state)).points[0].lights[0];
  const readout = async (key: string) => shown(await page.locator(`[data-readout="${key}"]`).textContent());
  // the light now lies 60° from N (to the drop's pixel precision)
  expect(Math.abs((await readout('theta')) - 60)).toBeLessThan(0.6);
  expect(Math.abs(Math.acos(expected.NdotL) * 180 / Math.PI - 60)).toBeLessThan(0.6);
  // every displayed number is the float64 core's, to the displayed precision
  expect(await readout('NdotL')).toBeCloseTo(expected.NdotL, 4);
  expect(await readout('diffuseFactor')).toBeCloseTo(expected.diffuseFactor, 4);
  expect(await readout('RdotV')).toBeCloseTo(expected.RdotV, 4);
  const spec = await page.locator('[data-readout="specularFactor"]').getAttribute('data-value');
  expect(Number(spec)).toBe(expected.specularFactor);
  // the table shows the same
  const row = page.locator('table.values tbody tr[data-light="0"]');
  expect(Number(await row.locator('.col-NdotL').getAttribute('data-value'))).toBe(expected.NdotL);
  expect(shown(await row.locator('.col-NdotL').textContent())).toBeCloseTo(expected.NdotL, 4);
});

test('clicking a pixel of the sphere selects that point: the table matches phong-lab solve and the pixel', async ({ page }) => {
  await choosePreset(page, 'sphere');
  const canvas = page.locator('.view3d-canvas');
  const b = (await canvas.boundingBox())!;
  // a point on the sphere's side that faces the viewer, where the view shows it
  const [fx, fy] = await page.evaluate(() => {
    const app = (window as unknown as { phongLab: { view: { project(p: number[]): [number, number] | null; displayCamera(): { eye: number[] } } } }).phongLab;
    const e = app.view.displayCamera().eye;
    const q = [e[0] / Math.hypot(...e) + 0.25, e[1] / Math.hypot(...e) - 0.2, e[2] / Math.hypot(...e)];
    const len = Math.hypot(...q);
    const at = app.view.project(q.map((x) => x / len))!;
    const c = document.querySelector<HTMLCanvasElement>('.view3d-canvas')!;
    const r = c.getBoundingClientRect();
    // the centre of the device pixel there, so the pick ray and the pixel read back meet
    const px = Math.floor((at[0] / r.width) * c.width), py = Math.floor((at[1] / r.height) * c.height);
    return [(px + 0.5) / c.width, (py + 0.5) / c.height];
  });
  const x = b.x + b.width * fx, y = b.y + b.height * fy;
  await page.mouse.click(x, y);
  await settle(page);
  const state = await appState(page);
  const scene = sceneOf(state);
  // the same scene through the command-line solver
  const cli = spawnSync('npx', ['--no-install', 'phong-lab', 'solve', '-'], { input: JSON.stringify(scene), encoding: 'utf8' });
  expect(cli.status, cli.stderr).toBe(0);
  const solved = JSON.parse(cli.stdout).points[0];
  const row = page.locator('table.values tbody tr[data-light="0"]');
  for (const key of ['d', 'fatt', 'NdotL', 'diffuseFactor', 'RdotV', 'specularFactor']) {
    const v = Number(await row.locator(`.col-${key}`).getAttribute('data-value'));
    expect(Math.abs(v - solved.lights[0][key]), key).toBeLessThan(1e-6);
  }
  for (const key of ['diffuse', 'specular']) {
    const v = JSON.parse((await row.locator(`.col-${key}`).getAttribute('data-value'))!);
    for (let c = 0; c < 3; c++) expect(Math.abs(v[c] - solved.lights[0][key][c])).toBeLessThan(1e-6);
  }
  const I = JSON.parse((await page.locator('table.values tr.sum .col-I').getAttribute('data-value'))!);
  for (let c = 0; c < 3; c++) expect(Math.abs(I[c] - solved.I[c])).toBeLessThan(1e-6);
  // the rendered pixel under the click shows the same I (8-bit, within 1/255)
  const pixel = await page.evaluate(({ fx, fy }) => {
    const r = (window as unknown as { phongLab: { view: { renderer: { canvas: HTMLCanvasElement; gl: WebGL2RenderingContext } } } }).phongLab.view.renderer;
    const gl = r.gl;
    const px = Math.floor(fx * r.canvas.width), py = Math.floor((1 - fy) * r.canvas.height);
    const out = new Uint8Array(4);
    gl.readPixels(px, py, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, out);
    return Array.from(out);
  }, { fx, fy });
  for (let c = 0; c < 3; c++) expect(Math.abs(pixel[c] - Math.round(255 * Math.min(1, Math.max(0, solved.I[c]))))).toBeLessThanOrEqual(1);
  // the point in camera coordinates: the selected point lies on the unit sphere
  const p = state.point.position;
  expect(Math.hypot(p[0], p[1], p[2])).toBeCloseTo(1, 2);
});

test('k_s, n, a light position and the language update the equation, the table and the image', async ({ page }) => {
  const image = () => page.evaluate(() => {
    const r = (window as unknown as { phongLab: { view: { renderer: { readCanvas(): Uint8Array } } } }).phongLab.view.renderer;
    const px = r.readCanvas();
    let sum = 0;
    for (let i = 0; i < px.length; i += 4) sum += px[i] + px[i + 1] + px[i + 2];
    return sum;
  });
  const tableI = async () => (await page.locator('table.values tr.sum .col-I').getAttribute('data-value'))!;
  const live = async () => (await page.locator('#live-equation').textContent())!;
  const before = { img: await image(), I: await tableI(), eq: await live() };

  // k_s (red channel) by its number field
  const ks = page.locator('[data-control="ks"] [data-param="ks-0-value"]');
  await ks.fill('0,2');
  await ks.press('Enter');
  await settle(page);
  expect((await appState(page)).material.ks[0]).toBe(0.2);
  const afterKs = { img: await image(), I: await tableI(), eq: await live() };
  expect(afterKs.img).not.toBe(before.img);
  expect(afterKs.I).not.toBe(before.I);
  expect(afterKs.eq).not.toBe(before.eq);

  // n by its exact field
  const n = page.locator('[data-param="n-value"]');
  await n.fill('4');
  await n.press('Enter');
  await settle(page);
  expect((await appState(page)).material.n).toBe(4);
  expect(await live()).toContain('4');
  expect(await tableI()).not.toBe(afterKs.I);

  // a light's position
  const pos = page.locator('[data-param="pos-0-value"]');
  const beforeImg = await image();
  await pos.fill('-2');
  await pos.press('Enter');
  await settle(page);
  expect((await appState(page)).lights[0].position[0]).toBe(-2);
  expect(await image()).not.toBe(beforeImg);

  // the language: the equation's labels and numbers' decimal sign change
  await page.getByRole('button', { name: 'Switch to English' }).click();
  await settle(page);
  await expect(page.locator('#equation .katex-html')).toContainText('specular');
  await expect(page.locator('#live-heading')).toContainText('With the current numbers');
  expect(await page.locator('table.values tr.sum .col-I').textContent()).toMatch(/\d\.\d{3}/);
});

test('removing a light removes its row and its term', async ({ page }) => {
  await choosePreset(page, 'shinyThree');
  await expect(page.locator('table.values tbody tr[data-light]')).toHaveCount(3);
  const I3 = JSON.parse((await page.locator('table.values tr.sum .col-I').getAttribute('data-value'))!);
  await page.locator('.light-chip[data-light="1"]').click();
  await page.getByRole('button', { name: 'Entfernen' }).click();
  await settle(page);
  await expect(page.locator('table.values tbody tr[data-light]')).toHaveCount(2);
  const state = await appState(page);
  expect(state.lights.map((l) => l.name)).toEqual(['Rot', 'Blau']);
  const I2 = JSON.parse((await page.locator('table.values tr.sum .col-I').getAttribute('data-value'))!);
  const expected = solveScene(sceneOf(state)).points[0].I;
  expect(I2).toEqual(expected);
  expect(I2).not.toEqual(I3);
});

test('keyboard only: select a light, move it, change a slider', async ({ page }) => {
  await choosePreset(page, 'shinyThree');
  // Tab reaches the controls; the light chips are buttons
  const chip = page.locator('.light-chip[data-light="2"]');
  await chip.focus();
  await page.keyboard.press('Enter');
  await settle(page);
  expect((await appState(page)).selectedLight).toBe(2);
  const before = (await appState(page)).lights[2].position;
  // the 2D lab's light handle moves with the arrow keys
  const handle = page.locator('svg.lab2d [data-handle="light"]');
  await handle.focus();
  await page.keyboard.press('ArrowUp');
  await page.keyboard.press('ArrowUp');
  await page.keyboard.press('ArrowRight');
  await settle(page);
  const after = (await appState(page)).lights[2].position;
  const moved = Math.hypot(after[0] - before[0], after[1] - before[1], after[2] - before[2]);
  expect(moved).toBeCloseTo(Math.hypot(0.1, 0.05), 6);
  await expect(handle).toBeFocused();
  // a slider: n with the arrow keys
  const slider = page.locator('[data-param="n"]');
  await slider.focus();
  const n0 = (await appState(page)).material.n;
  for (let i = 0; i < 30; i++) await page.keyboard.press('ArrowRight');
  await settle(page);
  expect((await appState(page)).material.n).toBeGreaterThan(n0);
  // focus is visible: the focused slider has an outline
  const outline = await slider.evaluate((el) => getComputedStyle(el).outlineStyle);
  expect(outline).not.toBe('none');
});

test('a bad scene file shows its problems and keeps the current scene', async ({ page }) => {
  await choosePreset(page, 'shinyThree');
  const before = await appState(page);
  const bad = {
    ambient: [0.1, 0.1],
    material: { ka: [1, 1, 1], kd: [1, 1, 1], ks: [1, 1, 1], n: -3 },
    lights: [{ position: [0, 1, 0], Id: [1, 1, -0.5], Is: [1, 1, 1] }],
    camera: { eye: [0, 0, 0], target: [0, 0, 0], up: [0, 1, 0] },
    points: [{ position: [0, 0, 0], normal: [0, 1, 0] }],
    colour: 'red',
  };
  await page.locator('#scene-import').setInputFiles({ name: 'broken.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(bad)) });
  const msg = page.locator('.message-error');
  await expect(msg).toContainText('broken.json: ambient: must be an array of 3 numbers');
  await expect(msg).toContainText('material.n: must be a finite number >= 0, got -3');
  await expect(msg).toContainText('lights[0].Id[2]: must be a finite number >= 0, got -0.5');
  await expect(msg).toContainText('camera.target: must differ from camera.eye');
  await expect(msg).toContainText('colour: unknown key');
  expect(await appState(page)).toEqual(before);
  // not JSON at all
  await page.locator('#scene-import').setInputFiles({ name: 'notes.txt', mimeType: 'text/plain', buffer: Buffer.from('<script>alert(1)</script>') });
  await expect(msg).toContainText('is not valid JSON');
  expect(await page.locator('.message-error script').count()).toBe(0);
  expect(await appState(page)).toEqual(before);
  // a good file is loaded
  const good = { ...bad, ambient: [0.1, 0.1, 0.1], material: { ...bad.material, n: 5 }, lights: [{ position: [0, 1, 0], Id: [1, 1, 1], Is: [1, 1, 1] }], camera: { eye: [0, 0, 3], target: [0, 0, 0], up: [0, 1, 0] } } as Record<string, unknown>;
  delete good.colour;
  await page.locator('#scene-import').setInputFiles({ name: 'good.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(good)) });
  await expect(page.locator('.message-info')).toContainText('good.json');
  expect((await appState(page)).material.n).toBe(5);
});

test('a scene exported from the app is the solve format and loads back unchanged', async ({ page }) => {
  await choosePreset(page, 'fiveLights');
  const download = page.waitForEvent('download');
  await page.locator('#scene-export').click();
  const file = await download;
  const text = await (await file.createReadStream()).toArray();
  const json = Buffer.concat(text.map((c) => Buffer.from(c))).toString('utf8');
  const cli = spawnSync('npx', ['--no-install', 'phong-lab', 'solve', '-'], { input: json, encoding: 'utf8' });
  expect(cli.status, cli.stderr).toBe(0);
  const before = await appState(page);
  await page.locator('#scene-import').setInputFiles({ name: 'exported.json', mimeType: 'application/json', buffer: Buffer.from(json) });
  await expect(page.locator('.message-info')).toContainText('exported.json');
  const after = await appState(page);
  expect(sceneOf(after)).toEqual(sceneOf(before));
});

test('3D vector mode: dragging the tips of N and L over their sphere of directions updates R and every factor', async ({ page }) => {
  await choosePreset(page, 'sphere');
  const canvas = page.locator('.view3d-canvas');
  const b = (await canvas.boundingBox())!;
  const before = await appState(page);
  const tip = page.locator('.view3d-overlay .tip-handle[data-vector="L"]');
  const tb = (await tip.boundingBox())!;
  await page.mouse.move(tb.x + tb.width / 2, tb.y + tb.height / 2);
  await page.mouse.down();
  await page.mouse.move(tb.x - 30, tb.y + 25, { steps: 5 });
  await page.mouse.up();
  await settle(page);
  const afterL = await appState(page);
  expect(afterL.lights[0].position).not.toEqual(before.lights[0].position);
  expect(afterL.camera).toEqual(before.camera);
  // the light keeps its distance to the point; the numbers follow the core
  const P = afterL.point.position;
  const dist = (l: number[]) => Math.hypot(l[0] - P[0], l[1] - P[1], l[2] - P[2]);
  expect(dist(afterL.lights[0].position)).toBeCloseTo(dist(before.lights[0].position), 9);
  const expected = solveScene(sceneOf(afterL)).points[0].lights[0];
  const row = page.locator('table.values tbody tr[data-light="0"]');
  expect(Number(await row.locator('.col-NdotL').getAttribute('data-value'))).toBe(expected.NdotL);
  expect(Number(await row.locator('.col-RdotV').getAttribute('data-value'))).toBe(expected.RdotV);
  // N's tip
  const nTip = page.locator('.view3d-overlay .tip-handle[data-vector="N"]');
  const nb = (await nTip.boundingBox())!;
  await page.mouse.move(nb.x + nb.width / 2, nb.y + nb.height / 2);
  await page.mouse.down();
  await page.mouse.move(nb.x + 40, nb.y - 10, { steps: 5 });
  await page.mouse.up();
  await settle(page);
  const afterN = await appState(page);
  expect(afterN.point.normal).not.toEqual(afterL.point.normal);
  expect(afterN.point.position).toEqual(afterL.point.position);
  const e2 = solveScene(sceneOf(afterN)).points[0].lights[0];
  expect(Number(await row.locator('.col-diffuseFactor').getAttribute('data-value'))).toBe(e2.diffuseFactor);
  void b;
});

test('hovering or focusing a symbol highlights it in the equation, the lab and the controls', async ({ page }) => {
  const chip = page.locator('.sym-chip.sym-N');
  await chip.focus();
  await expect(page.locator('body')).toHaveClass(/hl-N/);
  const weight = await page.locator('#equation .sym-N').first().evaluate((el) => getComputedStyle(el).fontWeight);
  expect(Number(weight)).toBeGreaterThanOrEqual(800);
  const dimmed = await page.locator('#equation .sym-L').first().evaluate((el) => getComputedStyle(el).opacity);
  expect(Number(dimmed)).toBeLessThan(1);
  await chip.blur();
  await expect(page.locator('body')).not.toHaveClass(/hl-N/);
  await page.locator('svg.lab2d .arrow-label.sym-R').hover();
  await expect(page.locator('body')).toHaveClass(/hl-R/);
});

test('the camera position by numbers, refusing a degenerate camera', async ({ page }) => {
  const eyeX = page.locator('[data-param="eye-0-value"]');
  await eyeX.fill('1,5');
  await eyeX.press('Enter');
  await settle(page);
  expect((await appState(page)).camera.eye[0]).toBe(1.5);
  // eye straight above the target (parallel to up): refused with a message, old value kept
  await page.locator('[data-param="eye-0-value"]').fill('0');
  await page.locator('[data-param="eye-0-value"]').press('Enter');
  await page.locator('[data-param="eye-2-value"]').fill('0');
  await page.locator('[data-param="eye-2-value"]').press('Enter');
  await expect(page.locator('.message-error')).toContainText('Kameraposition');
  const eye = (await appState(page)).camera.eye;
  expect(eye[2]).not.toBe(0);
});

test('the table is updated in place while the lights stay the same, and rebuilt when they change', async ({ page }) => {
  await choosePreset(page, 'sphere');
  await page.evaluate(() => { (window as unknown as { firstTable: Element }).firstTable = document.querySelector('table.values')!; });
  const specular = () => page.locator('table.values tbody tr[data-light="0"] .col-specularFactor').getAttribute('data-value');
  const before = await specular();
  const slider = page.locator('[data-param="n"]');
  await slider.focus();
  for (let i = 0; i < 5; i++) await page.keyboard.press('ArrowRight');
  await settle(page);
  const after = await specular();
  expect(after).not.toBe(before);
  // the same element, with the float64 value of the new state
  expect(await page.evaluate(() => document.querySelector('table.values') === (window as unknown as { firstTable: Element }).firstTable)).toBe(true);
  const state = await appState(page);
  expect(Number(after)).toBe(solveScene(sceneOf(state)).points[0].lights[0].specularFactor);
  // another light: a new row, so a new table
  await page.locator('#controls .light-actions button').first().click();
  await settle(page);
  await expect(page.locator('table.values tbody tr[data-light]')).toHaveCount(state.lights.length + 1);
});

test('selecting another light patches the live lines\' digits, light number included, instead of typesetting them again', async ({ page }) => {
  await choosePreset(page, 'shinyThree');
  const chip = (i: number) => page.locator(`.light-chip[data-light="${i}"]`);
  await chip(0).click();
  await settle(page);
  await page.evaluate(() => {
    (window as unknown as { liveBoxes: Element[] }).liveBoxes = [...document.querySelectorAll('#live-equation .live-line .katex')];
  });
  await chip(2).click();
  await settle(page);
  const state = await appState(page);
  expect(state.selectedLight).toBe(2);
  // the same typeset boxes as before
  const same = await page.evaluate(() => {
    const before = (window as unknown as { liveBoxes: Element[] }).liveBoxes;
    const now = [...document.querySelectorAll('#live-equation .live-line .katex')];
    return before.length === 5 && now.length === 5 && now.every((k, i) => k === before[i]);
  });
  expect(same).toBe(true);
  // showing light 3's numbers: its subscript in the visible lines and in the MathML, its f_att and N·L
  const term = solveScene(sceneOf(state)).points[0].lights[2];
  const lines = page.locator('#live-equation .live-line');
  const visible = (await lines.nth(1).locator('.katex-html').textContent())!;
  expect(visible).toContain(formatNumber(term.fatt, 'de'));
  expect(await lines.nth(1).locator('.katex-mathml annotation').textContent()).toContain('\\text{3}');
  expect(await lines.nth(1).locator('.katex-mathml msub mtext').first().textContent()).toBe('3');
  expect((await lines.nth(2).locator('.katex-html').textContent())!).toContain(formatNumber(term.NdotL, 'de').replace('-', '\u2212'));
  // and back: light 1's subscript again
  await chip(0).click();
  await settle(page);
  expect(await lines.nth(1).locator('.katex-mathml msub mtext').first().textContent()).toBe('1');
});

test('new numbers change the live lines\' text in place: no node added or removed, no attribute written', async ({ page }) => {
  await choosePreset(page, 'shinyThree');
  await settle(page);
  await page.evaluate(() => {
    const w = window as unknown as { liveMutations: Record<string, number> };
    w.liveMutations = { childList: 0, attributes: 0, characterData: 0 };
    new MutationObserver((records) => { for (const r of records) w.liveMutations[r.type]++; })
      .observe(document.getElementById('live-equation')!, { subtree: true, childList: true, attributes: true, characterData: true });
  });
  const specular = page.locator('#live-equation .live-line[data-term="specular"]');
  const before = (await specular.textContent())!;
  const slider = page.locator('#controls input[type="range"][data-param="n"]');
  await slider.focus();
  for (let i = 0; i < 3; i++) await page.keyboard.press('ArrowRight');
  await settle(page);
  const after = (await specular.textContent())!;
  expect(after, 'the specular line shows the new n').not.toBe(before);
  const counts = await page.evaluate(() => (window as unknown as { liveMutations: Record<string, number> }).liveMutations);
  expect(counts.characterData, 'digits changed as text').toBeGreaterThan(0);
  expect(counts.childList, 'nodes added or removed').toBe(0);
  expect(counts.attributes, 'attributes written').toBe(0);
});

test('each arrow key on the logarithmic n slider changes n by at least 1, pressed one at a time', async ({ page }) => {
  // one slider step is a factor of 1.0093 in n + 1: below n ≈ 50 it rounded back to the same n, and the key was lost
  const slider = page.locator('#controls input[type="range"][data-param="n"]');
  const field = page.locator('#controls input[data-param="n-value"]');
  for (const start of [1, 32, 2000]) {
    await field.fill(String(start));
    await field.press('Enter');
    await settle(page);
    let n = (await appState(page)).material.n;
    expect(n).toBe(start);
    await slider.focus();
    for (const [key, sign] of [['ArrowRight', 1], ['ArrowUp', 1], ['ArrowRight', 1], ['ArrowLeft', -1], ['ArrowDown', -1]] as const) {
      await page.keyboard.press(key);
      await settle(page);
      const next = (await appState(page)).material.n;
      expect(sign * (next - n), `${key} at n = ${n}`).toBeGreaterThanOrEqual(1);
      n = next;
    }
  }
});

test('n between 0 and 1 is refused in the number field with its reason; 0 and 1 are taken', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  const field = page.locator('[data-param="n-value"]');
  const before = (await appState(page)).material.n;
  await field.fill('0,5');
  await field.press('Enter');
  await expect(page.locator('.message-error')).toContainText('mindestens 1');
  await expect(page.locator('.message-error')).toContainText('„0,5“');
  await expect(field).toHaveAttribute('aria-invalid', 'true');
  expect((await appState(page)).material.n).toBe(before);
  for (const [typed, n] of [['0', 0], ['1', 1]] as const) {
    await field.fill(typed);
    await field.press('Enter');
    await expect.poll(async () => (await appState(page)).material.n).toBe(n);
    await expect(field).not.toHaveAttribute('aria-invalid', 'true');
  }
});

test('while a key is held on a slider the equation\'s and the table\'s numbers change ten times a second, and show the last state once it stops', async ({ page }) => {
  await page.evaluate(() => {
    const w = window as unknown as { numberTimes: Record<string, number[]> };
    w.numberTimes = { equation: [], table: [] };
    for (const [name, id] of [['equation', 'live-equation'], ['table', 'table']]) {
      new MutationObserver(() => { w.numberTimes[name].push(performance.now()); })
        .observe(document.getElementById(id)!, { subtree: true, childList: true, characterData: true, attributes: true });
    }
  });
  const slider = page.locator('#controls input[type="range"][data-param="n"]');
  await slider.focus();
  // Both panels on screen: an off-screen panel is rightly drawn only once the keys pause. Where focus()
  // leaves the page depends on the sticky controls column, so the table is brought into view explicitly
  // (the keys still go to the focused slider) and the test waits until both are seen.
  await page.locator('#table').evaluate((el) => el.scrollIntoView({ block: 'nearest' }));
  const onScreen = () => page.evaluate(() => ['live-equation', 'table'].map((id) => {
    const b = document.getElementById(id)!.getBoundingClientRect();
    return `${id} ${Math.round(b.top)}–${Math.round(b.bottom)} in 0–${innerHeight}: ${b.top < innerHeight && b.bottom > 0}`;
  }).join(', '));
  await expect.poll(onScreen).not.toContain('false');
  await nextFrames(page);
  await expect(slider).toBeFocused();
  const n0 = (await appState(page)).material.n;
  const t0 = await page.evaluate(() => performance.now());
  for (let i = 0; i < 40; i++) await page.keyboard.press('ArrowRight', { delay: 8 });
  const t1 = await page.evaluate(() => performance.now());
  await settle(page);
  const state = await appState(page);
  expect(state.material.n, 'the keys moved n').toBeGreaterThan(n0);
  const times = await page.evaluate(() => (window as unknown as { numberTimes: Record<string, number[]> }).numberTimes);
  for (const [name, all] of Object.entries(times)) {
    // one draw a frame at most changes many nodes: the draws are the distinct moments
    const draws = all.filter((t, i) => i === 0 || t - all[i - 1] > 5);
    const during = draws.filter((t) => t < t1);
    expect(during.length, `${name}: redrawn while the keys came (${(t1 - t0).toFixed(0)} ms; ${await onScreen()})`).toBeGreaterThan(1);
    // 40 changes in that time; drawn at most once per 100 ms (a timer fires no earlier than asked)
    expect(during.length, `${name}: draws during the keys`).toBeLessThanOrEqual(Math.ceil((t1 - t0) / 100) + 1);
    // The throttle holds the starts of two draws 100 ms apart; a MutationObserver reports the end of the
    // task that drew. A draw in a frame's task also draws the other panel after this one (several ms on a
    // busy machine: 92 ms was seen), a draw by the timer only this one, so the times seen can be closer by
    // that much. Drawn every frame, as without the throttle, they would be 17–50 ms apart.
    for (let i = 1; i < draws.length; i++) expect(draws[i] - draws[i - 1], `${name}: time between two draws`).toBeGreaterThanOrEqual(75);
  }
  // and once the keys stop, the numbers of the last state: the sum row is the float64 evaluator's
  const solved = solveScene(sceneOf(state)).points[0];
  const I = JSON.parse((await page.locator('table.values tr.sum .col-I').getAttribute('data-value'))!);
  for (let c = 0; c < 3; c++) expect(Math.abs(I[c] - solved.I[c])).toBeLessThan(1e-12);
  const spec = Number(await page.locator('table.values tbody tr[data-light="0"] .col-specularFactor').getAttribute('data-value'));
  expect(Math.abs(spec - solved.lights[0].specularFactor)).toBeLessThan(1e-12);
  // the specular line: max(0, R·V)^n = f_att·I_s·k_s·(…) of the last state
  const line = (await page.locator('#live-equation .live-line[data-term="specular"] .katex-html').textContent())!;
  expect(line).toContain(`${formatNumber(solved.lights[0].RdotV, 'de')})${state.material.n}`);
  expect(line).toContain(`=(${solved.lights[0].specular.map((x) => formatNumber(x, 'de')).join(';')})`);
});
