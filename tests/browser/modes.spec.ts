/**
 * The numbers follow the mode: with Blinn-Phong the table and the equation
 * read the highlight from N·H (and H is drawn); with normals × M and without
 * re-normalisation they show the normal actually used. In every mode the table equals the float64
 * evaluation of that mode, and the pixel at the selected point equals its I.
 */
import { expect, test, type Page } from '@playwright/test';
import { solveScene, type SolveView } from '../../src/scene/solve';
import type { Scene } from '../../src/scene/types';
import { sceneOf } from '../../src/ui/state';
import { appState, canvasPixels, choosePreset, settle } from './helpers';

async function pixelAtPoint(page: Page): Promise<number[]> {
  return page.evaluate(() => {
    const app = (window as unknown as { phongLab: { store: { state: { model: number[]; point: { position: number[] } } }; view: { project(p: number[]): [number, number] | null; renderer: { canvas: HTMLCanvasElement; readCanvas(): Uint8Array } } } }).phongLab;
    const m = app.store.state.model, p = app.store.state.point.position;
    const P = [0, 1, 2].map((r) => m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r]);
    const at = app.view.project(P)!;
    const c = app.view.renderer.canvas;
    const k = c.width / c.clientWidth;
    const x = Math.floor(at[0] * k), y = c.height - 1 - Math.floor(at[1] * k);
    const px = app.view.renderer.readCanvas();
    const i = (y * c.width + x) * 4;
    return [px[i], px[i + 1], px[i + 2]];
  });
}

/**
 * The unit-sphere point facing the camera with the largest specular factor
 * that leaves red below 0.95 (the preset's blue saturates first), among those
 * whose transformed normal is at least 10 % away from unit length (where not
 * normalising changes the picture).
 */
function highlightPoint(scene: Scene, view: SolveView): number[] {
  let best = [0, 0, 1], factor = -1;
  for (let i = 0; i <= 60; i++) {
    for (let j = 0; j < 120; j++) {
      const theta = (Math.PI * i) / 60, phi = (2 * Math.PI * j) / 120;
      const p = [Math.sin(theta) * Math.cos(phi), Math.cos(theta), Math.sin(theta) * Math.sin(phi)];
      const solved = solveScene({ ...scene, points: [{ position: p, normal: p }] } as Scene, view).points[0];
      const f = solved.lights[0].specularFactor;
      const len = Math.hypot(...solved.N);
      const facing = (solved.N[0] * solved.V[0] + solved.N[1] * solved.V[1] + solved.N[2] * solved.V[2]) / len;
      if (f > factor && facing > 0.3 && solved.I[0] < 0.95 && Math.abs(len - 1) > 0.1) { best = p; factor = f; }
    }
  }
  return best;
}

const modes: Array<{ name: string; select: Record<string, string>; uncheck?: string[]; view: SolveView; dot: 'RdotV' | 'NdotH' }> = [
  { name: 'Phong', select: {}, view: {}, dot: 'RdotV' },
  { name: 'Blinn-Phong', select: { model: 'blinn' }, view: { highlight: 'blinn' }, dot: 'NdotH' },
  { name: 'normals × M', select: { normalMatrix: 'model' }, view: { normals: 'model' }, dot: 'RdotV' },
  { name: 'not re-normalised', select: {}, uncheck: ['renormalize'], view: { renormalize: false }, dot: 'RdotV' },
  { name: 'not re-normalised, Blinn-Phong', select: { model: 'blinn' }, uncheck: ['renormalize'], view: { renormalize: false, highlight: 'blinn' }, dot: 'NdotH' },
];

for (const mode of modes) {
  test(`${mode.name}: the table, the equation and the pixel are the float64 numbers of that mode`, async ({ page }) => {
    await page.goto('/');
    await settle(page);
    await choosePreset(page, 'scaled');
    await page.locator('select[data-param="viewpoint"]').selectOption('camera');
    // a point off the axes, where × M and (M^T)^-1 disagree
    // without re-normalisation: n = 3, as the shortened N of n = 48 leaves no highlight to compare, and a
    // point inside the highlight, where the length of N changes max(0, R·V)^n most
    const raw = mode.view.renormalize === false;
    const exponent = raw ? 3 : (await appState(page)).material.n;
    const n = raw ? highlightPoint({ ...sceneOf(await appState(page)), material: { ...sceneOf(await appState(page)).material, n: exponent } }, mode.view) : [0.5, 0.45, 0.74];
    await page.evaluate(([n, exponent]) => {
      const app = (window as unknown as { phongLab: { store: { update(f: (d: { point: { position: number[]; normal: number[] }; material: { n: number }; render: { shading: string } }) => void): void } } }).phongLab;
      const len = Math.hypot(...n);
      app.store.update((d) => { d.point = { position: n.map((x) => x / len), normal: n.map((x) => x / len) }; d.material.n = exponent; d.render.shading = 'phong'; });
    }, [n, exponent] as const);
    for (const [param, value] of Object.entries(mode.select)) await page.locator(`select[data-param="${param}"]`).first().selectOption(value);
    for (const id of mode.uncheck ?? []) await page.locator(`#normal-controls [data-control="${id}"] input`).uncheck();
    await settle(page);
    const state = await appState(page);
    const expected = solveScene(sceneOf(state), mode.view).points[0];
    const row = page.locator('table.values tbody tr[data-light="0"]');
    await expect(row.locator(`.col-${mode.dot}`)).toHaveCount(1);
    const shown = Number(await row.locator(`.col-${mode.dot}`).getAttribute('data-value'));
    expect(shown).toBeCloseTo((expected.lights[0] as unknown as Record<string, number>)[mode.dot], 12);
    expect(Number(await row.locator('.col-specularFactor').getAttribute('data-value'))).toBeCloseTo(expected.lights[0].specularFactor, 12);
    const N = JSON.parse((await page.locator('#table .vectors').getAttribute('data-n'))!);
    for (let i = 0; i < 3; i++) expect(N[i]).toBeCloseTo(expected.N[i], 12);
    // the scaled preset's normal is not unit unless it is normalised: the table shows the one used
    expect(Math.abs(Math.hypot(...N) - 1) > 0.05).toBe(mode.view.renormalize === false);
    const I = JSON.parse((await page.locator('table.values tr.sum .col-I').getAttribute('data-value'))!);
    for (let i = 0; i < 3; i++) expect(I[i]).toBeCloseTo(expected.I[i], 12);
    // the equation names what it uses
    const live = (await page.locator('#live-equation').textContent())!;
    if (mode.dot === 'NdotH') {
      expect(live).toContain('H');
      await expect(page.locator('.view3d-overlay line.arrow.sym-H')).toHaveCount(1);
    }
    // the pixel at the selected point shows this I
    if (mode.view.renormalize === false) expect(expected.lights[0].specularFactor).toBeGreaterThan(0.1);
    const px = await pixelAtPoint(page);
    for (let c = 0; c < 3; c++) expect(Math.abs(px[c] - Math.round(255 * Math.min(1, Math.max(0, expected.I[c])))), `channel ${c}`).toBeLessThanOrEqual(1);
  });
}

test('Blinn-Phong draws H in the 3D view and the 2D lab', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  await choosePreset(page, 'reflection');
  await page.locator('select[data-param="model"]').first().selectOption('blinn');
  await settle(page);
  await expect(page.locator('.view3d-overlay line.arrow.sym-H')).toHaveCount(1);
  await page.locator('#lab2d').scrollIntoViewIfNeeded();
  await settle(page);
  await expect(page.locator('svg.lab2d line.arrow.sym-H')).toHaveCount(1);
  await expect(page.locator('.readouts [data-readout="NdotH"]')).toHaveCount(1);
});

for (const [compare, param, value] of [['gouraud', 'shading', 'gouraud'], ['blinn', 'model', 'blinn']] as const) {
  test(`side by side with ${compare}: each half is that method's own image, and the largest difference is written beside it`, async ({ page }) => {
    await page.goto('/');
    await settle(page);
    await choosePreset(page, 'sphere');
    await page.locator('select[data-param="viewpoint"]').selectOption('camera');
    await page.locator('select[data-param="shading"]').selectOption('phong');
    await settle(page);
    const read = () => canvasPixels(page);
    const width = await page.evaluate(() => (window as unknown as { phongLab: { view: { renderer: { canvas: HTMLCanvasElement } } } }).phongLab.view.renderer.canvas.width);
    const phong = await read();
    await page.locator(`select[data-param="${param}"]`).first().selectOption(value);
    await settle(page);
    const other = await read();
    await page.locator(`select[data-param="${param}"]`).first().selectOption(param === 'shading' ? 'phong' : 'phong');
    await page.locator('select[data-param="compare"]').selectOption(compare);
    await settle(page);
    const split = await read();
    const half = Math.floor(width / 2);
    let leftBad = 0, rightBad = 0, worst = 0;
    for (let i = 0; i < split.length; i += 4) {
      const x = (i / 4) % width;
      for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(phong[i + c] - other[i + c]));
      if (x < half - 1) { for (let c = 0; c < 3; c++) if (split[i + c] !== phong[i + c]) leftBad++; }
      else if (x > half + 3) { for (let c = 0; c < 3; c++) if (split[i + c] !== other[i + c]) rightBad++; }
    }
    expect(leftBad, 'left half = the chosen method').toBe(0);
    expect(rightBad, `right half = ${compare}`).toBe(0);
    expect(worst, 'the two methods differ here').toBeGreaterThan(2);
    const diff = page.locator('.view3d-overlay .compare-diff');
    await expect(diff).toHaveCount(1);
    const reported = Number(await diff.getAttribute('data-value'));
    expect(Math.abs(reported - worst), `reported ${reported}/255, 8-bit images ${worst}/255`).toBeLessThanOrEqual(1);
    await expect(diff).toContainText('/255');
  });
}
