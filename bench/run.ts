/**
 * `npm run bench`: runs the benchmark page in headless Chromium and writes
 * bench/results/latest.json, bench/results/pareto.svg and docs/performance.md.
 * `npm run bench -- --quick` runs a smaller set (for a first look).
 * All figures are ratios measured in this one run on this machine.
 */
import { chromium } from '@playwright/test';
import { execFileSync } from 'node:child_process';
import { mkdirSync, readdirSync, readFileSync, writeFileSync, statSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { join } from 'node:path';
import { tmpdir } from 'node:os';
import { createServer } from 'vite';
import { chromiumArgs, findChromium } from '../tests/browser/find-chromium';
import type { BenchCase, BenchResult } from './bench';
import { replaceSection, writeReport } from './report';

const quick = process.argv.includes('--quick');
const tiny = process.argv.includes('--tiny');
const width = 1280, height = 720;

// no reloads while measuring: editing files must not restart the page
const server = await createServer({ server: { port: 0, host: '127.0.0.1', hmr: false, watch: { ignored: ['**/*'] } }, logLevel: 'error' });
await server.listen();
const address = server.httpServer!.address() as { port: number };
const browser = await chromium.launch({ executablePath: findChromium(), args: [...chromiumArgs, '--enable-precise-memory-info'] });
const page = await browser.newPage({ viewport: { width, height } });
page.on('pageerror', (e) => console.error('page error:', e.message));
await page.goto(`http://127.0.0.1:${address.port}/bench/bench.html`);
await page.waitForFunction(() => document.title === 'bench ready');

const frames = quick ? 6 : 15, warmup = quick ? 2 : 4;
const cases: BenchCase[] = [];
const meshes: Array<[BenchCase['mesh'], number]> = quick ? [['sphere', 200_000]] : [['sphere', 20_000], ['sphere', 200_000], ['torus', 200_000], ['teapot', 200_000]];
const lightCounts = tiny ? [5] : quick ? [1, 5] : [1, 5, 16];
for (const [mesh, triangles] of meshes) {
  for (const lights of lightCounts) {
    for (const method of tiny ? ['fill', 'phong', 'phong-naive', 'phong-cull', 'three-phong'] as const : ['fill', 'flat', 'gouraud', 'phong', 'phong-naive', 'phong-cull', 'blinn', 'three-phong'] as const) {
      cases.push({ mesh, triangles, lights, method, program: 'specialised', frames, warmup, width, height });
    }
    cases.push({ mesh, triangles, lights, method: 'phong', program: 'generic', frames, warmup, width, height });
  }
}
// what the specialised variant skips: a black light, k_s = 0, I_a = 0 (5 lights, 200k sphere)
for (const variation of tiny ? [] : ['blackLight', 'noSpecular', 'noAmbient'] as const) {
  for (const program of ['specialised', 'generic'] as const) {
    cases.push({ mesh: 'sphere', triangles: 200_000, lights: 5, method: 'phong', program, variation, frames, warmup, width, height });
  }
}

const results: BenchResult[] = [];
for (const [i, c] of cases.entries()) {
  const r = await page.evaluate((cc) => (window as unknown as { bench: { runCase(c: BenchCase): BenchResult } }).bench.runCase(cc), c);
  results.push(r);
  console.log(`${i + 1}/${cases.length} ${c.mesh} ${r.actualTriangles} tris, ${c.lights} lights, ${c.method}/${c.program}${c.variation ? `/${c.variation}` : ''}: ${r.medianMs.toFixed(1)} ms` +
    (r.maxError255 !== null ? `, error max ${r.maxError255.toExponential(2)}/255` : ''));
}
const lightChange = await page.evaluate((c) => (window as unknown as { bench: { lightChange(c: object): Promise<unknown> } }).bench.lightChange(c),
  { mesh: 'sphere', triangles: 200_000, lights: 5, frames, warmup, width, height });
console.log('light-count change:', lightChange);
await browser.close();
await server.close();

// the built app's JavaScript, gzip (fonts apart)
const dist = join(tmpdir(), `phong-lab-bench-dist-${process.pid}`);
execFileSync('npx', ['vite', 'build', '--outDir', dist, '--emptyOutDir', '--logLevel', 'error'], { stdio: 'inherit' });
let jsGzip = 0, jsRaw = 0;
for (const f of readdirSync(join(dist, 'assets'))) {
  if (!f.endsWith('.js')) continue;
  const data = readFileSync(join(dist, 'assets', f));
  jsRaw += statSync(join(dist, 'assets', f)).size;
  jsGzip += gzipSync(data, { level: 9 }).length;
}

const run = { date: new Date().toISOString(), quick, width, height, userAgent: await (async () => 'headless Chromium, SwiftShader')(), results, lightChange, bundle: { jsRaw, jsGzip } };
mkdirSync('bench/results', { recursive: true });
writeFileSync(`bench/results/${quick ? 'quick' : 'latest'}.json`, `${JSON.stringify(run, null, 1)}\n`);
writeReport(run, quick);
console.log('wrote bench/results and docs/performance.md');

// the command line's scaling with points and lights (bench/cli.ts)
const { cliBench, cliSection } = await import('./cli');
const cli = { date: new Date().toISOString(), ...(await cliBench(quick)) };
if (!quick) {
  writeFileSync('bench/results/cli.json', `${JSON.stringify(cli, null, 1)}\n`);
  replaceSection('docs/performance.md', cliSection(cli));
}
console.log(cliSection(cli));
