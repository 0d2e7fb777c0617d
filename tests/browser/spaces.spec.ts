import { expect, test } from '@playwright/test';
import { spawnSync } from 'node:child_process';
import katex from 'katex';
import { normalLabNumbers } from '../../src/ui/normal-lab';
import { sceneOf } from '../../src/ui/state';
import { appState, canvasPixels, choosePreset, settle } from './helpers';

test.beforeEach(async ({ page }) => {
  await page.goto('/');
  await settle(page);
});

const lineValue = async (page: import('@playwright/test').Page, key: string) =>
  JSON.parse((await page.locator(`.normal-line[data-line="${key}"]`).getAttribute('data-value'))!);

test("the normal lab shows the lecture's numbers for T = diag(2,1,1)", async ({ page }) => {
  expect(await lineValue(page, 'V1')).toEqual([[2, 0, 0], [0, 1, 0]]);
  expect(await lineValue(page, 'TN')).toEqual({ TN: [2, 1, 0], dot: -3 });
  expect(await lineValue(page, 'correct')).toEqual({ correct: [0.5, 1, 0], dot: 0 });
  await expect(page.locator('.normal-line[data-line="correct"]')).toContainText('0,500');
  await expect(page.locator('.normal-note')).toHaveAttribute('data-note', 'normals.explain');
});

test("the normal lab's figure: every name inside the figure, and no line through a vertex's name, for the lecture's T and others", async ({ page }) => {
  const cell = (r: number, c: number) => page.locator(`.matrix-input input[data-t="${r}${c}"]`);
  await page.locator('#normals').scrollIntoViewIfNeeded();
  // the lecture's T, then (rows and columns from 1) T[2][2] = 3, T[2][2] = 0.5, T[1][2] = 1 (there the names
  // of T·N and (Tᵀ)⁻¹·N ran out at the figure's right), T[1][1] = 0.5
  for (const [r, c, value] of [[-1, -1, ''], [1, 1, '3'], [1, 1, '0,5'], [0, 1, '1'], [0, 0, '0,5']] as const) {
    if (r >= 0) {
      await cell(r, c).fill(value);
      await cell(r, c).press('Enter');
    }
    const crossings = await page.evaluate(() => {
      const svg = document.querySelector<SVGSVGElement>('#normal-lab svg.normal-figure')!;
      const lines = [...svg.querySelectorAll<SVGLineElement>('line:not(.axis)')];
      const found: string[] = [];
      // a text's box in the figure's own units (the names sit in a scaled group of their own)
      const boxOf = (text: SVGTextElement) => {
        const b = text.getBBox(), m = svg.getScreenCTM()!.inverse().multiply(text.getScreenCTM()!);
        const corners = [[b.x, b.y], [b.x + b.width, b.y + b.height]].map(([x, y]) => new DOMPoint(x, y).matrixTransform(m));
        return { x: Math.min(corners[0].x, corners[1].x), y: Math.min(corners[0].y, corners[1].y), width: Math.abs(corners[1].x - corners[0].x), height: Math.abs(corners[1].y - corners[0].y) };
      };
      for (const label of svg.querySelectorAll<SVGTextElement>('text')) {
        const b = boxOf(label);
        for (const line of lines) {
          const [x1, y1, x2, y2] = (['x1', 'y1', 'x2', 'y2'] as const).map((k) => line[k].baseVal.value);
          for (let i = 0; i <= 400; i++) {
            const x = x1 + ((x2 - x1) * i) / 400, y = y1 + ((y2 - y1) * i) / 400;
            if (x > b.x + 0.01 && x < b.x + b.width - 0.01 && y > b.y + 0.01 && y < b.y + b.height - 0.01) {
              found.push(`"${label.textContent}" crossed by the line ${line.getAttribute('class')}`);
              break;
            }
          }
        }
      }
      const view = svg.viewBox.baseVal;
      for (const label of svg.querySelectorAll<SVGTextElement>('text')) {
        const b = boxOf(label);
        if (b.x < view.x || b.y < view.y || b.x + b.width > view.x + view.width || b.y + b.height > view.y + view.height) found.push(`"${label.textContent}" out of the figure`);
      }
      return { found, labels: svg.querySelectorAll('text.vertex-label').length };
    });
    expect(crossings.labels, 'both vertices named').toBe(2);
    expect(crossings.found, `T changed at ${r},${c}`).toEqual([]);
  }
});

test('editing T updates every number to the float64 core, and singular or mirroring T are explained', async ({ page }) => {
  const cell = (r: number, c: number) => page.locator(`.matrix-input input[data-t="${r}${c}"]`);
  await cell(1, 1).fill('3');
  await cell(1, 1).press('Enter');
  await cell(0, 1).fill('0,5');
  await cell(0, 1).press('Enter');
  const T = [2, 0, 0, 0.5, 3, 0, 0, 0, 1];
  const expected = normalLabNumbers(T);
  expect(await lineValue(page, 'TN')).toEqual({ TN: expected.TN, dot: expected.dotWrong });
  expect(await lineValue(page, 'correct')).toEqual({ correct: expected.correct, dot: expected.dotRight });
  expect(Math.abs(expected.dotRight!)).toBeLessThan(1e-15);
  expect(await lineValue(page, 'inverse')).toEqual(expected.inverseTranspose);
  // singular: a zero scale
  await cell(1, 1).fill('0');
  await cell(1, 1).press('Enter');
  await cell(0, 1).fill('0');
  await cell(0, 1).press('Enter');
  await expect(page.locator('.normal-note')).toHaveAttribute('data-note', 'normals.singular');
  await expect(page.locator('.normal-note')).toContainText('singulär');
  const singular = await lineValue(page, 'correct');
  expect(singular.correct).toBeNull();
  expect(JSON.stringify(await lineValue(page, 'TN'))).not.toContain('null');
  await expect(page.locator('#normal-lab')).not.toContainText('NaN');
  // mirroring
  await cell(1, 1).fill('1');
  await cell(1, 1).press('Enter');
  await cell(0, 0).fill('-2');
  await cell(0, 0).press('Enter');
  await expect(page.locator('.normal-note')).toHaveAttribute('data-note', 'normals.mirror');
  const mirrored = await lineValue(page, 'correct');
  expect(mirrored.correct).toEqual([-0.5, 1, 0]);
  expect(mirrored.dot).toBe(0);
  // bad entry: message, old value kept
  await cell(2, 2).fill('abc');
  await cell(2, 2).press('Enter');
  await expect(page.locator('.message-error')).toContainText('T[3][3]');
  expect((await lineValue(page, 'correct')).correct).toEqual([-0.5, 1, 0]);
});


test('normals × M changes a non-uniformly scaled sphere and leaves a uniformly scaled one unchanged', async ({ page }) => {
  // several full-canvas pixel read-backs: about 45 s on SwiftShader, more on a busy machine
  test.setTimeout(150_000);
  await choosePreset(page, 'scaled');
  const select = page.locator('#normal-controls select');
  const right = await canvasPixels(page);
  await select.selectOption('model');
  await settle(page);
  const wrong = await canvasPixels(page);
  let changed = 0;
  for (let i = 0; i < right.length; i++) if (right[i] !== wrong[i]) changed++;
  expect(changed).toBeGreaterThan(1000);
  // uniform scale 2: M·n and (M^T)^-1·n point the same way
  await select.selectOption('inverseTranspose');
  for (const axis of [0, 1, 2]) {
    const f = page.locator(`#model-controls [data-param="scale-${axis}-value"]`);
    await f.fill('2');
    await f.press('Enter');
  }
  await settle(page);
  expect((await appState(page)).model.slice(0, 11)).toEqual([2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2]);
  const uniformRight = await canvasPixels(page);
  await select.selectOption('model');
  await settle(page);
  const uniformWrong = await canvasPixels(page);
  let diff = 0;
  for (let i = 0; i < uniformRight.length; i++) diff = Math.max(diff, Math.abs(uniformRight[i] - uniformWrong[i]));
  expect(diff).toBeLessThanOrEqual(1);
  // the pitfall "not re-normalised" changes the image of the scaled one
  await select.selectOption('inverseTranspose');
  const x = page.locator('#model-controls [data-param="scale-0-value"]');
  await x.fill('0,5');
  await x.press('Enter');
  await settle(page);
  const normalised = await canvasPixels(page);
  await page.locator('#normal-controls [data-control="renormalize"] input').uncheck();
  await settle(page);
  const raw = await canvasPixels(page);
  expect(raw).not.toEqual(normalised);
});

test('the pipeline stepper reveals step by step, asks where the camera is, and matches phong-lab solve', async ({ page }) => {
  await choosePreset(page, 'shinyThree');
  const next = page.locator('.stepper-nav [data-action="next"]');
  await expect(page.locator('.step')).toHaveCount(1);
  for (let i = 0; i < 5; i++) await next.click();
  await expect(page.locator('.step')).toHaveCount(6);
  // V is only shown after the guess
  await expect(page.locator('.step-line[data-vector="V"]')).toHaveCount(0);
  await page.locator('.guess input[data-guess="x"]').fill('1');
  await page.locator('.guess input[data-guess="y"]').fill('0');
  await page.locator('.guess input[data-guess="z"]').fill('0');
  await page.locator('.guess button').click();
  await expect(page.locator('.feedback')).toHaveClass(/feedback-wrong/);
  await page.locator('.guess input[data-guess="x"]').fill('0');
  await page.locator('.guess button').click();
  await expect(page.locator('.feedback')).toHaveClass(/feedback-right/);
  await next.click();
  await next.click();
  await expect(page.locator('.step')).toHaveCount(8);

  const state = await appState(page);
  const cli = spawnSync('npx', ['--no-install', 'phong-lab', 'solve', '-'], { input: JSON.stringify(sceneOf(state)), encoding: 'utf8' });
  expect(cli.status, cli.stderr).toBe(0);
  const solved = JSON.parse(cli.stdout).points[0];
  const vector = async (name: string) => JSON.parse((await page.locator(`.step-line[data-vector="${name}"]`).first().getAttribute('data-value'))!);
  const close = (a: number[], b: number[]) => a.forEach((x, i) => expect(Math.abs(x - b[i])).toBeLessThan(1e-9));
  close(await vector('P'), solved.position);
  close(await vector('N'), solved.N);
  close(await vector('V'), solved.V);
  for (let i = 0; i < 3; i++) {
    close(await vector(`L${i}`), solved.lights[i].L);
    close(await vector(`R${i}`), solved.lights[i].R);
  }
  // the lecture's notation: the view matrix is "View" (V is the view vector), the normal goes by (T^T)^-1, nothing abbreviated
  const sources = await page.locator('.step annotation[encoding="application/x-tex"]').allTextContents();
  expect(sources.length).toBeGreaterThan(8);
  for (const src of sources) {
    expect(src).not.toMatch(/V_\{\\text\{View\}\}|\\dots|\\ldots|…/);
  }
  expect(sources.some((src) => src.includes('P = \\text{View} \\cdot M \\cdot v_{\\text{obj}}'))).toBe(true);
  expect(sources.some((src) => /N = \\frac\{\(T\^T\)\^\{-1\} \\cdot n_\{\\text\{obj\}\}\}/.test(src))).toBe(true);
  // rigid View: world and camera coordinates agree; a stretched View does not
  const check = JSON.parse((await page.locator('.step-line[data-check="0"]').getAttribute('data-value'))!);
  expect(Math.abs(check.world[0] - check.camera[0])).toBeLessThan(1e-12);
  expect(Math.abs(check.world[1] - check.camera[1])).toBeLessThan(1e-12);
  expect(Math.abs(check.stretched[0] - check.camera[0]) + Math.abs(check.stretched[1] - check.camera[1])).toBeGreaterThan(1e-3);
});

test('a zero or negative model scale gives finite numbers and an explanation in the stepper', async ({ page }) => {
  await page.locator('.stepper-nav button', { hasText: 'Alle Schritte' }).click();
  // all steps at once without a guess: the answer is given, with no verdict on a guess nobody made
  await expect(page.locator('.feedback')).toHaveClass(/feedback-shown/);
  await expect(page.locator('.feedback')).toContainText('Ursprung (0, 0, 0)');
  const scale = (axis: number, v: string) => page.locator(`#model-controls [data-param="scale-${axis}-value"]`).fill(v).then(() => page.locator(`#model-controls [data-param="scale-${axis}-value"]`).press('Enter'));
  await scale(1, '0');
  await settle(page);
  await expect(page.locator('.step-N')).toContainText('singulär');
  await expect(page.locator('#stepper')).not.toContainText('NaN');
  await expect(page.locator('table.values')).toContainText('Normale ohne Richtung');
  await scale(1, '-1');
  await settle(page);
  await expect(page.locator('.step-N')).toContainText('spiegelt');
  const N = JSON.parse((await page.locator('.step-line[data-vector="N"]').getAttribute('data-value'))!);
  expect(N.every((x: number) => Number.isFinite(x))).toBe(true);
  expect(Math.hypot(...N)).toBeCloseTo(1, 12);
  // near-zero scale: still finite and unit
  await scale(1, '0,000001');
  await settle(page);
  const N2 = JSON.parse((await page.locator('.step-line[data-vector="N"]').getAttribute('data-value'))!);
  expect(Math.hypot(...N2)).toBeCloseTo(1, 12);
});

test('the axes of the chosen space are drawn in the 3D view', async ({ page }) => {
  for (const [value, label] of [['world', 'x_welt'], ['object', 'x_obj'], ['camera', 'x_cam']] as const) {
    await page.locator('#axes').selectOption(value);
    await settle(page);
    await expect(page.locator('.view3d-overlay .axis-label').first()).toHaveText(label);
  }
  await page.locator('#axes').selectOption('none');
  await settle(page);
  await expect(page.locator('.view3d-overlay .axis-label')).toHaveCount(0);
});

test('side by side: the left half is lit with normals × M, the right half with (M^T)^-1', async ({ page }) => {
  await choosePreset(page, 'scaled');
  // the camera's own image, split down the middle
  await page.locator('select[data-param="viewpoint"]').selectOption('camera');
  await settle(page);
  const halves = async () => page.evaluate(() => {
    const r = (window as unknown as { phongLab: { view: { renderer: { readCanvas(): Uint8Array; canvas: HTMLCanvasElement } } } }).phongLab.view.renderer;
    const px = r.readCanvas();
    const w = r.canvas.width, h = r.canvas.height;
    const left: number[] = [], right: number[] = [];
    for (let y = 0; y < h; y += 3) for (let x = 0; x < w; x += 3) {
      const i = (y * w + x) * 4;
      if (x < w / 2 - 4) left.push(px[i], px[i + 1], px[i + 2]);
      else if (x > w / 2 + 4) right.push(px[i], px[i + 1], px[i + 2]);
    }
    return { left, right };
  });
  const select = page.locator('#normal-controls select');
  const right = await halves();
  await select.selectOption('model');
  await settle(page);
  const wrong = await halves();
  await select.selectOption('inverseTranspose');
  await page.locator('#normal-controls [data-control="splitNormals"] input').check();
  await settle(page);
  const split = await halves();
  expect(split.left).toEqual(wrong.left);
  expect(split.right).toEqual(right.right);
  expect(split.left).not.toEqual(right.left);
  await expect(page.locator('.view3d-overlay .split-label').first()).toContainText('falsch');
});

test("numbers patched into a typeset formula read as the same TeX typeset anew: the stepper's matrices and the live equation, after the camera moved", async ({ page }) => {
  await page.locator('#spaces').scrollIntoViewIfNeeded();
  await page.getByRole('button', { name: 'Alle Schritte' }).click();
  await settle(page);
  // the camera moved by the keys on the 2D lab's eye: View changes, and it is not symmetric
  const eye = page.locator('svg.lab2d g.handle[data-handle="eye"]');
  await eye.scrollIntoViewIfNeeded();
  await eye.focus();
  for (let i = 0; i < 6; i++) await eye.press('ArrowLeft');
  await page.locator('#spaces').scrollIntoViewIfNeeded();
  await settle(page);
  const shown = await page.evaluate(() => [...document.querySelectorAll('#spaces .step-line, #live-equation .live-line')].flatMap((line) =>
    [...line.querySelectorAll('.katex')].map((k) => ({ tex: k.querySelector('.katex-mathml annotation')!.textContent!, text: k.querySelector('.katex-html')!.textContent! }))));
  const matrices = shown.filter((f) => f.tex.includes('bmatrix'));
  expect(matrices.length, 'the stepper shows its matrices').toBeGreaterThanOrEqual(2);
  const fresh = await page.evaluate((htmls) => htmls.map((h) => new DOMParser().parseFromString(h, 'text/html').querySelector('.katex-html')!.textContent),
    shown.map((f) => katex.renderToString(f.tex, { output: 'html', trust: (c: { command: string }) => c.command === '\\htmlClass', strict: false, throwOnError: false })));
  shown.forEach((f, i) => expect(f.text, f.tex).toBe(fresh[i]));
  // the keys moved the camera, so these formulas were patched, not typeset anew (their shapes did not change)
  expect((await appState(page)).camera.eye).not.toEqual([0, 0.6, 5.5]);
});

test("the stepper's last step keeps each label with its numbers when its line wraps, also in presenter mode", async ({ page }) => {
  await page.locator('#spaces').scrollIntoViewIfNeeded();
  await page.getByRole('button', { name: 'Alle Schritte' }).click();
  await settle(page);
  // KaTeX puts each piece of a line between two places where it may wrap in a span of its own
  const pieces = () => page.locator('#spaces .step-line[data-check] .katex-html').evaluateAll((lines) =>
    lines.map((l) => [...l.querySelectorAll(':scope > .katex-base, :scope > .base')].map((b) => ({ text: b.textContent!.replace(/\u200b/g, '').trim(), top: Math.round(b.getBoundingClientRect().top) }))));
  for (const mode of ['page', 'presenter']) {
    if (mode === 'presenter') {
      await page.locator('#presenter-toggle').click();
      await expect(page.locator('body.presenter')).toHaveCount(1);
      // to the stepper's part, whose lines are wider in large type
      for (let i = 0; i < 40 && !(await page.locator('#spaces .step-line[data-check]').first().isVisible()); i++) await page.keyboard.press('PageDown');
      await settle(page);
    }
    const lines = await pieces();
    expect(lines.length).toBeGreaterThan(0);
    // no piece may end with a label's colon, which would leave the label at a line's end
    for (const bases of lines) for (const b of bases) expect(b.text, `${mode}: ${bases.map((x) => x.text).join(' | ')}`).not.toMatch(/:$/);
    // in large type the line does wrap, so the pieces are what the reader sees
    if (mode === 'presenter') expect(lines.some((bases) => new Set(bases.map((b) => b.top)).size > 1), `presenter mode wraps: ${JSON.stringify(lines)}`).toBe(true);
  }
});
