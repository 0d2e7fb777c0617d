import { expect, test, type Page } from '@playwright/test';
import { closeSync, openSync, writeFileSync, ftruncateSync } from 'node:fs';
import { appState, settle } from './helpers';
import { chromiumArgs, findChromium } from './find-chromium';

// The page's longest tasks are measured here: composited on the GPU path, as on a student's machine with
// a GPU. Composited in software (the other specs' flags), the main thread also waits for each WebGL
// frame to be drawn by SwiftShader, and those waits (about 80 ms here) would be counted as the page's.
test.use({ launchOptions: { executablePath: findChromium(), args: chromiumArgs } });

// Scene files and OBJ meshes are read in a worker (src/ui/file-import.ts): the page keeps answering while a
// file of tens of megabytes is read, shows how far it is, can cancel, and changes nothing until the file is in.

type Win = {
  phongLab: {
    shaderLab: { hasContext: boolean } | null;
    loadShaderLab(): Promise<unknown>;
    fileImport: { lastReader: 'worker' | 'page' | null } | null;
  };
  longTasks: number[];
};

/** The page after its start-up work, the shader lab loaded (off screen it holds no WebGL context). */
async function quietPage(page: Page): Promise<void> {
  await page.goto('/');
  await settle(page);
  await page.evaluate(() => (window as unknown as Win).phongLab.loadShaderLab());
  await page.waitForFunction(() => (window as unknown as Win).phongLab.shaderLab?.hasContext === false, null, { timeout: 20_000 });
}

/** Collects the page's main-thread tasks over 50 ms (their durations) from now on. */
async function watchLongTasks(page: Page): Promise<void> {
  await page.evaluate(() => {
    const w = window as unknown as Win;
    w.longTasks = [];
    new PerformanceObserver((list) => { for (const e of list.getEntries()) w.longTasks.push(e.duration); }).observe({ type: 'longtask' });
  });
}

const longest = (page: Page) => page.evaluate(() => Math.max(0, ...(window as unknown as Win).longTasks));

/** A scene with 10⁵ points, printed with wide indentation: about 44 MB (a file may hold 50 MB). */
function bigScene(): { text: string; first: number[] } {
  const points = [];
  for (let i = 0; i < 100_000; i++) {
    const a = i * 1e-3;
    points.push({ position: [Math.cos(a) * Math.PI, Math.sin(a) / 3, 1 / (i + 7)], normal: [Math.cos(a), Math.sin(a), 0.25] });
  }
  const scene = {
    ambient: [0.1, 0.1, 0.1],
    material: { ka: [1, 1, 1], kd: [0.5, 0.4, 0.3], ks: [0.5, 0.5, 0.5], n: 41 },
    lights: [{ position: [1, 2, 3], Id: [1, 1, 1], Is: [1, 1, 1] }],
    camera: { eye: [0, 0, 4], target: [0, 0, 0], up: [0, 1, 0] },
    points,
  };
  return { text: JSON.stringify(scene, null, 8), first: points[0].position };
}

/** A k×k grid of vertices with 2(k−1)² triangles and no normals (the reader computes them). */
function gridObj(k: number): string {
  const parts: string[] = [];
  for (let i = 0; i < k; i++) for (let j = 0; j < k; j++) parts.push(`v ${(i / k).toFixed(6)} ${(j / k).toFixed(6)} ${(Math.sin(i * 0.1) * 0.1).toFixed(6)}\n`);
  for (let i = 0; i < k - 1; i++) {
    for (let j = 0; j < k - 1; j++) {
      const a = i * k + j + 1;
      parts.push(`f ${a} ${a + 1} ${a + k}\nf ${a + 1} ${a + k + 1} ${a + k}\n`);
    }
  }
  return parts.join('');
}

test('a 44 MB scene file is read in a worker: a progress bar, no task over 200 ms, the scene unchanged until the file is in', async ({ page }, info) => {
  const { text, first } = bigScene();
  expect(text.length).toBeGreaterThan(40e6);
  const path = info.outputPath('big-scene.json');
  writeFileSync(path, text);
  await quietPage(page);
  const before = await appState(page);
  expect(before.material.n).not.toBe(41);
  await watchLongTasks(page);
  await page.locator('#scene-import').setInputFiles(path);
  const progress = page.locator('.message-progress');
  await expect(progress).toBeVisible();
  await expect(progress).toContainText(/(Lese|Prüfe) big-scene\.json … \d+ %/);
  await expect(progress.locator('progress')).toHaveAttribute('aria-label', /big-scene\.json/);
  // while the file is read, the scene on screen is the old one
  expect((await appState(page)).material.n).toBe(before.material.n);
  await expect(page.locator('.message-info').filter({ hasText: 'Szene geladen: big-scene.json' })).toBeVisible({ timeout: 30_000 });
  await expect(page.locator('.message-info')).toContainText('100.000 Punkte');
  await expect(progress).toHaveCount(0);
  await settle(page);
  const after = await appState(page);
  expect(after.material.n).toBe(41);
  expect(after.point.position).toEqual(first);
  expect(await page.evaluate(() => (window as unknown as Win).phongLab.fileImport?.lastReader)).toBe('worker');
  expect(await longest(page), 'the longest main-thread task while the file was read and applied (ms)').toBeLessThan(200);
});

test('a big OBJ can be cancelled by keyboard; a newer file replaces one still read; limits are named', async ({ page }, info) => {
  const big = info.outputPath('grid.obj');
  writeFileSync(big, gridObj(867)); // 1.5·10⁶ triangles, 56 MB: seconds of parsing
  await quietPage(page);
  const before = await appState(page);
  await watchLongTasks(page);
  await page.locator('#obj-import').setInputFiles(big);
  const cancel = page.locator('.message-progress [data-action="cancel-import"]');
  await expect(cancel).toHaveText('Abbrechen');
  await expect(page.locator('.message-progress')).toContainText(/Prüfe grid\.obj … \d+ %/, { timeout: 20_000 });
  await cancel.press('Enter');
  await expect(page.locator('.message-info')).toContainText('Laden von grid.obj abgebrochen; die aktuelle Szene bleibt.');
  // the cancelled file never arrives
  await page.waitForTimeout(1500);
  await expect(page.locator('#messages')).not.toContainText('Dreiecke geladen');
  expect((await appState(page)).mesh).toBe(before.mesh);
  expect(await longest(page), 'the longest task while the OBJ was read (ms)').toBeLessThan(200);

  // a file changed on disk while it is read: the browser refuses to go on, and the message says so
  const changing = info.outputPath('changing.obj');
  writeFileSync(changing, gridObj(867));
  await page.locator('#obj-import').setInputFiles(changing);
  writeFileSync(changing, 'v 0 0 0\n');
  await expect(page.locator('.message-error')).toContainText(/changing\.obj ließ sich nicht zu Ende lesen: die Datei wurde verändert, .+\. Die aktuelle Szene bleibt\./);
  expect((await appState(page)).mesh).toBe(before.mesh);

  // a file chosen while another is read replaces it, without a word about the first
  const small = info.outputPath('small.obj');
  writeFileSync(small, gridObj(101)); // 20 000 triangles
  await page.locator('#obj-import').setInputFiles(big);
  await expect(page.locator('.message-progress')).toBeVisible();
  await page.locator('#obj-import').setInputFiles(small);
  await expect(page.locator('.message-info')).toContainText('small.obj: 20.000 Dreiecke geladen.');
  await page.waitForTimeout(1500);
  await expect(page.locator('#messages')).not.toContainText('grid.obj');
  await settle(page);
  expect((await appState(page)).mesh).toBe('obj');

  // one polygon over the triangle limit: named with its line, as soon as that line is read
  await page.locator('#obj-import').setInputFiles({ name: 'fan.obj', mimeType: 'text/plain', buffer: Buffer.from(`v 0 0 0\nf ${'1 '.repeat(2_000_003)}\n`) });
  await expect(page.locator('.message-error')).toContainText('fan.obj, Zeile 2: the mesh has more than 2,000,000 triangles (the limit)');
  // a scene over 50 MB is refused before it is read (a sparse file: its size is all that is looked at)
  const huge = info.outputPath('huge.json');
  const fd = openSync(huge, 'w');
  ftruncateSync(fd, 51 * 1024 * 1024);
  closeSync(fd);
  await page.locator('#scene-import').setInputFiles(huge);
  await expect(page.locator('.message-error')).toContainText('huge.json wurde nicht gelesen: 51,0 MB, höchstens 50,0 MB. Die aktuelle Szene bleibt.');
  await expect(page.locator('.message-progress')).toHaveCount(0);
  expect((await appState(page)).mesh).toBe('obj');
});

test('without a worker (a copy opened from the file system) the page reads the file itself', async ({ page }) => {
  await page.addInitScript(() => {
    (window as unknown as { Worker: unknown }).Worker = class { constructor() { throw new DOMException('no workers here', 'SecurityError'); } };
  });
  await page.goto('/');
  await settle(page);
  const scene = {
    ambient: [0.2, 0.2, 0.2],
    material: { ka: [1, 1, 1], kd: [0.5, 0.5, 0.5], ks: [0.5, 0.5, 0.5], n: 57 },
    lights: [{ position: [1, 2, 3], Id: [1, 1, 1], Is: [1, 1, 1] }],
    camera: { eye: [0, 0, 4], target: [0, 0, 0], up: [0, 1, 0] },
    points: [{ position: [0, 0, 1], normal: [0, 0, 1] }],
  };
  await page.locator('#scene-import').setInputFiles({ name: 'plain.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(scene)) });
  await expect(page.locator('.message-info')).toContainText('Szene geladen: plain.json');
  await settle(page);
  expect((await appState(page)).material.n).toBe(57);
  expect(await page.evaluate(() => (window as unknown as Win).phongLab.fileImport?.lastReader)).toBe('page');
  // and a refusal still names the file and the problem
  await page.locator('#scene-import').setInputFiles({ name: 'bad.json', mimeType: 'application/json', buffer: Buffer.from('{"n": 1, "n": 2}') });
  await expect(page.locator('.message-error')).toContainText('bad.json: n: is given twice');
  expect((await appState(page)).material.n).toBe(57);
  // a file name with a line break and a terminal escape is quoted and escaped, never shown as it is
  await page.locator('#scene-import').setInputFiles({ name: 'two\nlines\u001b[31m.json', mimeType: 'application/json', buffer: Buffer.from('{"n": 1, "n": 2}') });
  await expect(page.locator('.message-error')).toContainText('"two\\nlines\\x1b[31m.json" wurde nicht geladen');
});
