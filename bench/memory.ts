/**
 * `npm run bench:memory`: the app's JS heap over 1000 slider changes and 50
 * mesh switches (after a warm-up), and the GPU objects alive before and after,
 * in headless Chromium. Writes bench/results/memory.json.
 */
import { chromium } from '@playwright/test';
import { mkdirSync, writeFileSync } from 'node:fs';
import { createServer } from 'vite';
import { chromiumArgs, findChromium } from '../tests/browser/find-chromium';

const server = await createServer({ server: { port: 0, host: '127.0.0.1', hmr: false, watch: { ignored: ['**/*'] } }, logLevel: 'error' });
await server.listen();
const port = (server.httpServer!.address() as { port: number }).port;
const browser = await chromium.launch({ executablePath: findChromium(), args: [...chromiumArgs, '--enable-precise-memory-info', '--js-flags=--expose-gc'] });
const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
// tsx (esbuild) names inner functions with a __name helper; the page needs it too
await page.addInitScript({ content: 'window.__name = (f) => f;' });
await page.addInitScript(() => {
  const live = { buffers: 0, programs: 0, textures: 0 };
  (window as unknown as { live: typeof live }).live = live;
  const p = WebGL2RenderingContext.prototype as unknown as Record<string, (...a: unknown[]) => unknown>;
  for (const [c, d, k] of [['createBuffer', 'deleteBuffer', 'buffers'], ['createProgram', 'deleteProgram', 'programs'], ['createTexture', 'deleteTexture', 'textures']] as const) {
    const create = p[c], del = p[d];
    p[c] = function (this: unknown, ...a: unknown[]) { live[k]++; return create.apply(this, a); };
    p[d] = function (this: unknown, ...a: unknown[]) { if (a[0]) live[k]--; return del.apply(this, a); };
  }
});
await page.goto(`http://127.0.0.1:${port}/`);
await page.waitForFunction(() => (window as unknown as { phongLab?: unknown }).phongLab !== undefined);
const result = await page.evaluate(async () => {
  type Draft = { material: { n: number; ks: number[] }; mesh: string; detail: number };
  const app = (window as unknown as { phongLab: { store: { update(f: (d: Draft) => void): void } } }).phongLab;
  const live = (window as unknown as { live: Record<string, number> }).live;
  const frame = () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
  const gc = (window as unknown as { gc?: () => void }).gc;
  const heap = async () => {
    gc?.();
    await frame();
    gc?.();
    return (performance as unknown as { memory: { usedJSHeapSize: number } }).memory.usedJSHeapSize;
  };
  const meshes = ['uvSphere', 'torus', 'cube', 'icoSphere', 'plane', 'teapot'];
  const round = async (sliders: number, switches: number) => {
    for (let i = 0; i < sliders; i++) {
      app.store.update((d) => { d.material.n = 1 + (i % 200); d.material.ks = [((i % 10) / 10), 0.5, 0.5]; });
      if (i % 10 === 0) await frame();
    }
    for (let i = 0; i < switches; i++) {
      app.store.update((d) => { d.mesh = meshes[i % meshes.length]; d.detail = 1 + (i % 3); });
      await frame();
    }
    app.store.update((d) => { d.mesh = 'uvSphere'; d.detail = 3; });
    await frame();
  };
  await round(200, 12); // warm-up: every mesh and variant once
  const before = await heap();
  const gpuBefore = { ...live };
  await round(1000, 50);
  const after = await heap();
  return { heapBefore: before, heapAfter: after, growthMB: (after - before) / 1e6, gpuBefore, gpuAfter: { ...live } };
});
await browser.close();
await server.close();
console.log(result);
mkdirSync('bench/results', { recursive: true });
writeFileSync('bench/results/memory.json', `${JSON.stringify({ date: new Date().toISOString(), target: 'heap growth < 5 MB over 1000 slider changes and 50 mesh switches', ...result }, null, 1)}\n`);
