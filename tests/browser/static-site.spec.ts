import { expect, test } from '@playwright/test';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, readdirSync, existsSync, statSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { createServer, type Server } from 'node:http';
import { tmpdir } from 'node:os';
import { extname, join, normalize } from 'node:path';

// The built site, served from a sub-path by a plain static server, with every
// request to another origin blocked.
let server: Server;
let base = '';
let outDir = '';
/** the server's behaviour for the offline tests: 'down' refuses every request; 'newBuild' serves a changed sw.js */
let mode: 'up' | 'down' | 'newBuild' = 'up';
/** which build the server pretends to have (a number appended to sw.js) */
let build = 1;
/** requests that reached the server while it was down */
const whileDown: string[] = [];
// the service worker is what these tests are about (the other specs' contexts block it)
test.use({ serviceWorkers: 'allow' });

test.beforeAll(async () => {
  const out = mkdtempSync(join(tmpdir(), 'phong-lab-dist-'));
  outDir = out;
  execFileSync('npx', ['vite', 'build', '--outDir', out, '--emptyOutDir', '--logLevel', 'error'], { stdio: 'inherit' });
  const types: Record<string, string> = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.svg': 'image/svg+xml', '.woff2': 'font/woff2', '.woff': 'font/woff', '.ttf': 'font/ttf', '.json': 'application/json', '.webmanifest': 'application/manifest+json' };
  server = createServer((req, res) => {
    const url = new URL(req.url ?? '/', 'http://x');
    if (mode === 'down') {
      whileDown.push(url.pathname);
      req.socket.destroy();
      return;
    }
    const prefix = '/courses/icg/phong-lab/';
    if (!url.pathname.startsWith(prefix)) {
      res.writeHead(404).end('not under the sub-path');
      return;
    }
    let file = normalize(join(out, decodeURIComponent(url.pathname.slice(prefix.length))));
    if (!file.startsWith(out)) {
      res.writeHead(403).end();
      return;
    }
    if (existsSync(file) && statSync(file).isDirectory()) file = join(file, 'index.html');
    if (!existsSync(file)) {
      res.writeHead(404).end();
      return;
    }
    let body = readFileSync(file);
    // a newer build: the service worker's bytes differ, so the browser installs it beside the running one
    if (mode === 'newBuild' && file.endsWith('sw.js')) body = Buffer.concat([body, Buffer.from(`\n// build ${build}\n`)]);
    res.writeHead(200, { 'content-type': types[extname(file)] ?? 'application/octet-stream' }).end(body);
  });
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  const address = server.address() as { port: number };
  base = `http://127.0.0.1:${address.port}/courses/icg/phong-lab/`;
});

test.afterAll(() => {
  server?.close();
});

test.afterEach(() => {
  mode = 'up';
  build = 1;
});

/** The page is up: the equation typeset in its bundled font, the 3D view drawn and the sphere's centre lit. */
async function expectPageUp(page: import('@playwright/test').Page): Promise<void> {
  await expect(page.locator('#equation .katex-display')).toBeVisible();
  await page.waitForFunction(() => {
    const r = (window as unknown as { phongLab?: { view: { renderer: { stats: { frames: number }; pending: boolean } | null } } }).phongLab?.view.renderer;
    return !!r && r.stats.frames > 0 && !r.pending;
  });
  await page.evaluate(() => document.fonts.ready);
  expect(await page.evaluate(() => document.fonts.check('20px KaTeX_Main'))).toBe(true);
  const lit = await page.evaluate(() => {
    const r = (window as unknown as { phongLab: { view: { renderer: { readCanvas(): Uint8Array; canvas: HTMLCanvasElement } } } }).phongLab.view.renderer;
    const px = r.readCanvas();
    const i = (Math.floor(r.canvas.height / 2) * r.canvas.width + Math.floor(r.canvas.width / 2)) * 4;
    return px[i] + px[i + 1] + px[i + 2];
  });
  expect(lit).toBeGreaterThan(100);
}

test('the built site works from a sub-path with no request to any other origin', async ({ page }) => {
  const blocked: string[] = [];
  const failed: string[] = [];
  const origin = new URL(base).origin;
  await page.route('**/*', (route) => {
    const url = new URL(route.request().url());
    if (url.origin !== origin && url.protocol !== 'data:' && url.protocol !== 'blob:') {
      blocked.push(url.href);
      return route.abort();
    }
    return route.continue();
  });
  page.on('requestfailed', (r) => failed.push(r.url()));
  page.on('response', (r) => { if (r.status() >= 400) failed.push(`${r.status()} ${r.url()}`); });
  const errors: string[] = [];
  await page.addInitScript(() => {
    const v: string[] = [];
    (window as unknown as { cspViolations: string[] }).cspViolations = v;
    document.addEventListener('securitypolicyviolation', (e) => v.push(`${e.violatedDirective} ${e.blockedURI}`));
  });
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  await page.goto(base);
  await expectPageUp(page);
  // a tour under the Content Security Policy: the shader lab compiles, the exercise grades, presenter mode
  await page.locator('.lab-tools [data-action="compile"]').click();
  // graded (the untouched starting code is graded into the neutral state)
  await expect(page.locator('.lab-status')).toHaveClass(/lab-status-(pass|fail|neutral)/);
  await page.locator('[data-action="check"]').click();
  await page.keyboard.press('p');
  await expect(page.locator('body')).toHaveClass(/presenter/);
  await page.keyboard.press('p');
  // an OBJ file is read by the import worker (a module worker from the sub-path, allowed by script-src 'self')
  await page.locator('#obj-import').setInputFiles({ name: 'tri.obj', mimeType: 'text/plain', buffer: Buffer.from('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n') });
  await expect(page.locator('.message-info')).toContainText('tri.obj: 1 Dreiecke geladen.');
  expect(await page.evaluate(() => (window as unknown as { phongLab: { fileImport: { lastReader: string } } }).phongLab.fileImport.lastReader)).toBe('worker');
  const csp = await page.evaluate(() => document.querySelector('meta[http-equiv="Content-Security-Policy"]')?.getAttribute('content') ?? '');
  expect(csp).toContain("script-src 'self'");
  expect(csp).not.toContain('unsafe-eval');
  expect(await page.evaluate(() => (window as unknown as { cspViolations: string[] }).cspViolations)).toEqual([]);
  expect(blocked).toEqual([]);
  expect(failed).toEqual([]);
  expect(errors).toEqual([]);
  // every asset reference in the built page is relative
  const html = await (await page.request.get(base)).text();
  expect(html).not.toMatch(/(src|href)="\/(?!\/)/);
});

test('the first screen loads at most 150 KB of JavaScript (gzip); the shader lab is a chunk of its own that a cold link opens', async ({ page }) => {
  const html = readFileSync(join(outDir, 'index.html'), 'utf8');
  const entry = /<script type="module" crossorigin src="\.\/([^"]+\.js)"/.exec(html)?.[1];
  expect(entry, 'the entry script').toBeTruthy();
  const code = readFileSync(join(outDir, entry!));
  expect(gzipSync(code, { level: 9 }).length).toBeLessThanOrEqual(150 * 1024);
  // CodeMirror is not in it (its editor class names are), nor the normal lab (a chunk loaded with the exercise), nor the
  // 2D lab (below the first screen, loaded right after it), nor the deferred pass's tile cover (loaded by the first deferred frame)
  expect(code.toString('utf8')).not.toContain('cm-gutters');
  expect(code.toString('utf8')).not.toContain('normal-figure');
  expect(code.toString('utf8')).not.toContain('surface-hatch');
  for (const chunk of ['normal-lab', 'lab2d', 'tile-cover']) expect(readdirSync(join(outDir, 'assets')).some((f) => f.startsWith(chunk) && f.endsWith('.js')), chunk).toBe(true);
  const labChunk = readdirSync(join(outDir, 'assets')).find((f) => f.startsWith('shader-lab') && f.endsWith('.js'));
  expect(labChunk).toBeTruthy();
  // a cold page opened on a stage link loads the lab and compiles that stage
  await page.goto(`${base}?stage=2#shader-lab`);
  await expect(page.locator('.lab-editor .cm-editor')).toBeVisible();
  await expect(page.locator('.lab-stages [data-stage="2"]')).toHaveAttribute('aria-pressed', 'true');
  await expect(page.locator('.lab-status')).toHaveClass(/lab-status-(pass|fail|neutral)/);
  await expect(page.locator('.message-error')).toHaveCount(0);
});

/** Waits until the 2D lab has drawn and the 3D view has lit a frame over the mesh's tiles (both chunks load after the first screen). */
async function untilLabAndTiles(page: import('@playwright/test').Page): Promise<void> {
  await expect(page.locator('#lab2d svg .surface-hatch')).toHaveCount(1);
  await page.waitForFunction(() => /^tiles/.test((window as unknown as { phongLab: { view: { renderer: { stats: { lightingOutline?: string } } } } }).phongLab.view.renderer.stats.lightingOutline ?? ''));
}

/** Waits until the service worker has precached the build (the app's onOfflineReady). */
async function untilOfflineReady(page: import('@playwright/test').Page): Promise<void> {
  await page.waitForFunction(() => (window as unknown as { phongLab?: { offline: { ready: boolean } | null } }).phongLab?.offline?.ready === true, null, { timeout: 30_000 });
}

test('after the first visit the site works offline: the page, its fonts, the 3D view and the lazily loaded parts', async ({ page, context }) => {
  await page.goto(base);
  await untilOfflineReady(page);
  const manifest = await page.evaluate(() => document.querySelector('link[rel="manifest"]')?.getAttribute('href'));
  expect(manifest).toBe('./manifest.webmanifest');
  // the first visit ends with its own lazy loads: this page is not controlled by the worker, so a chunk it
  // fetched after the server went down would reach the server (and be counted below) without being the
  // offline page's request
  await page.waitForFunction(() => (window as unknown as { phongLab: { exercise: unknown } }).phongLab.exercise !== null);
  await page.evaluate(() => (window as unknown as { phongLab: { loadShaderLab(): Promise<unknown> } }).phongLab.loadShaderLab());
  await untilLabAndTiles(page);
  // no network at all: the browser is offline and the server refuses every connection
  await context.setOffline(true);
  whileDown.length = 0;
  mode = 'down';
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.reload();
  await expectPageUp(page);
  expect(await page.evaluate(() => navigator.serviceWorker.controller !== null)).toBe(true);
  // the exercise chunk came from the cache, the 2D lab's and the tile cover's too (the 3D view lights over the mesh's tiles),
  // and a stage link (a navigation with a query) opens the lazily loaded shader lab
  await page.waitForFunction(() => (window as unknown as { phongLab: { exercise: unknown } }).phongLab.exercise !== null);
  await untilLabAndTiles(page);
  await page.goto(`${base}?stage=2#shader-lab`);
  await expect(page.locator('.lab-editor .cm-editor')).toBeVisible();
  await expect(page.locator('.lab-status')).toHaveClass(/lab-status-(pass|fail|neutral)/);
  // the import worker and the OBJ reader it loads come from the cache as well
  await page.locator('#obj-import').setInputFiles({ name: 'tri.obj', mimeType: 'text/plain', buffer: Buffer.from('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n') });
  await expect(page.locator('.message-info')).toContainText('tri.obj: 1 Dreiecke geladen.');
  expect(await page.evaluate(() => (window as unknown as { phongLab: { fileImport: { lastReader: string } } }).phongLab.fileImport.lastReader)).toBe('worker');
  expect(errors).toEqual([]);
  // what reached the server while it was down: at most the browser's own update checks of the service worker
  expect(whileDown.filter((p) => !p.endsWith('/sw.js'))).toEqual([]);
  await context.setOffline(false);
});

test('a newer build is announced and used only when the user reloads; the scene stays', async ({ page }) => {
  await page.goto(base);
  await untilOfflineReady(page);
  // a scene of the user's own: n = 77, kept in the link
  const before = await page.evaluate(() => location.hash);
  await page.locator('[data-param="n-value"]').fill('77');
  await page.locator('[data-param="n-value"]').press('Enter');
  await expect.poll(() => page.evaluate(() => location.hash)).not.toBe(before);
  await expect(page.locator('.update-banner')).toHaveCount(0);
  const n = () => page.evaluate(() => (window as unknown as { phongLab: { store: { state: { material: { n: number } } } } }).phongLab.store.state.material.n);
  // twice: first on the first visit's page (not yet controlled by the worker), then on a page the worker controls
  mode = 'newBuild';
  for (const next of [2, 3]) {
    build = next;
    const controlled = await page.evaluate(() => navigator.serviceWorker.controller !== null);
    expect(controlled, `build ${next}`).toBe(next === 3);
    await page.evaluate(async () => { await (await navigator.serviceWorker.getRegistration())!.update(); });
    const banner = page.locator('.update-banner');
    await expect(banner).toBeVisible({ timeout: 20_000 });
    await expect(banner).toContainText('neuere Version');
    // nothing reloads by itself: the page stays the same document while the banner waits
    await page.evaluate(() => { (window as unknown as { marker: number }).marker = 1; });
    await page.waitForTimeout(500);
    expect(await page.evaluate(() => (window as unknown as { marker?: number }).marker)).toBe(1);
    // by keyboard: focus the reload button and press Enter
    await banner.locator('[data-action="update-reload"]').focus();
    await Promise.all([page.waitForEvent('load'), page.keyboard.press('Enter')]);
    await page.waitForFunction(() => (window as unknown as { phongLab?: unknown }).phongLab);
    expect(await page.evaluate(() => (window as unknown as { marker?: number }).marker)).toBeUndefined();
    await expect(page.locator('.update-banner')).toHaveCount(0);
    expect(await n()).toBe(77);
  }
  expect(await page.evaluate(() => navigator.serviceWorker.controller !== null)).toBe(true);
});
