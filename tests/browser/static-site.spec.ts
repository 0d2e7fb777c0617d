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

test.beforeAll(async () => {
  const out = mkdtempSync(join(tmpdir(), 'phong-lab-dist-'));
  outDir = out;
  execFileSync('npx', ['vite', 'build', '--outDir', out, '--emptyOutDir', '--logLevel', 'error'], { stdio: 'inherit' });
  const types: Record<string, string> = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.svg': 'image/svg+xml', '.woff2': 'font/woff2', '.woff': 'font/woff', '.ttf': 'font/ttf', '.json': 'application/json' };
  server = createServer((req, res) => {
    const url = new URL(req.url ?? '/', 'http://x');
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
    res.writeHead(200, { 'content-type': types[extname(file)] ?? 'application/octet-stream' }).end(readFileSync(file));
  });
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  const address = server.address() as { port: number };
  base = `http://127.0.0.1:${address.port}/courses/icg/phong-lab/`;
});

test.afterAll(() => {
  server?.close();
});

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
  await expect(page.locator('#equation .katex-display')).toBeVisible();
  await page.waitForFunction(() => {
    const r = (window as unknown as { phongLab?: { view: { renderer: { stats: { frames: number }; pending: boolean } | null } } }).phongLab?.view.renderer;
    return !!r && r.stats.frames > 0 && !r.pending;
  });
  await page.evaluate(() => document.fonts.ready);
  expect(await page.evaluate(() => document.fonts.check('20px KaTeX_Main'))).toBe(true);
  // the sphere is drawn: the canvas centre is lit
  const lit = await page.evaluate(() => {
    const r = (window as unknown as { phongLab: { view: { renderer: { readCanvas(): Uint8Array; canvas: HTMLCanvasElement } } } }).phongLab.view.renderer;
    const px = r.readCanvas();
    const i = (Math.floor(r.canvas.height / 2) * r.canvas.width + Math.floor(r.canvas.width / 2)) * 4;
    return px[i] + px[i + 1] + px[i + 2];
  });
  expect(lit).toBeGreaterThan(100);
  // a tour under the Content Security Policy: the shader lab compiles, the exercise grades, presenter mode
  await page.locator('.lab-tools [data-action="compile"]').click();
  // graded (the untouched starting code is graded into the neutral state)
  await expect(page.locator('.lab-status')).toHaveClass(/lab-status-(pass|fail|neutral)/);
  await page.locator('[data-action="check"]').click();
  await page.keyboard.press('p');
  await expect(page.locator('body')).toHaveClass(/presenter/);
  await page.keyboard.press('p');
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
  // CodeMirror is not in it (its editor class names are)
  expect(code.toString('utf8')).not.toContain('cm-gutters');
  const labChunk = readdirSync(join(outDir, 'assets')).find((f) => f.startsWith('shader-lab') && f.endsWith('.js'));
  expect(labChunk).toBeTruthy();
  // a cold page opened on a stage link loads the lab and compiles that stage
  await page.goto(`${base}?stage=2#shader-lab`);
  await expect(page.locator('.lab-editor .cm-editor')).toBeVisible();
  await expect(page.locator('.lab-stages [data-stage="2"]')).toHaveAttribute('aria-pressed', 'true');
  await expect(page.locator('.lab-status')).toHaveClass(/lab-status-(pass|fail|neutral)/);
  await expect(page.locator('.message-error')).toHaveCount(0);
});
