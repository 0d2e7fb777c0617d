/**
 * `npm run bench`: runs the benchmark page in headless Chromium and writes
 * bench/results/latest.json, bench/results/pareto.svg and docs/performance.md.
 * `npm run bench -- --quick` runs a smaller set (for a first look); `--repeat N`
 * repeats the whole browser part N times and reports the spread between runs;
 * `--no-cli` leaves out the command line's part (bench/cli.ts), `--no-large` its 10⁶-point run.
 * `--only MESH` (sphere, torus, teapot) measures that mesh's 200k-triangle groups and prints them,
 * writing nothing (a first look at one change). `--report-only` writes the report again from
 * bench/results/latest.json without measuring; `--light-change-only` measures the light-count change
 * again into it.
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
import type { BenchCase, BenchResult, RoundSample } from './bench';
import { median, quantile, ratioInterval, rng, shuffle } from './stats';
import { replaceSection, writeReport } from './report';

if (process.argv.includes('--report-only')) {
  writeReport(JSON.parse(readFileSync('bench/results/latest.json', 'utf8')), false);
  process.exit(0);
}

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

// interleaved: in every round each method of a group (one mesh, one light count) draws its frames once, in an
// order shuffled per round; ratios are taken within a round and summarised over the rounds
// (7 rounds: the issue's minimum; 3 frames a round: a round's median is robust to one slow frame)
const frames = 3, warmup = 1;
/** The frames after a light-count change (bench.ts lightChange), in the page as it stands. */
const measureLightChange = () => page.evaluate((c) => (window as unknown as { bench: { lightChange(c: object): Promise<object> } }).bench.lightChange(c),
  { mesh: 'sphere', triangles: 200_000, lights: 5, frames, warmup, width, height });
// --light-change-only: the light-count change measured again into bench/results/latest.json, the report rewritten
if (process.argv.includes('--light-change-only')) {
  const last = JSON.parse(readFileSync('bench/results/latest.json', 'utf8'));
  // measured apart from the run whose other numbers the file holds: the report says so
  last.lightChange = { ...(await measureLightChange()), date: new Date().toISOString() };
  console.log('light-count change:', last.lightChange);
  await browser.close();
  await server.close();
  writeFileSync('bench/results/latest.json', `${JSON.stringify(last, null, 1)}\n`);
  writeReport(last, false);
  process.exit(0);
}
const rounds = 7, warmupRounds = 1;
const repeat = Math.max(1, Number(process.argv[process.argv.indexOf('--repeat') + 1]) || 1);
const groups: BenchCase[][] = [];
const only = process.argv.includes('--only') ? process.argv[process.argv.indexOf('--only') + 1] as BenchCase['mesh'] : null;
if (only && !['sphere', 'torus', 'teapot'].includes(only)) throw new Error(`--only: no mesh "${only}" (sphere, torus, teapot)`);
const meshes: Array<[BenchCase['mesh'], number]> = only ? [[only, 200_000]] : quick ? [['sphere', 200_000]] : [['sphere', 20_000], ['sphere', 200_000], ['torus', 200_000], ['teapot', 200_000]];
const lightCounts = tiny ? [5] : quick ? [1, 5] : [1, 5, 16];
for (const [mesh, triangles] of meshes) {
  for (const lights of lightCounts) {
    const group: BenchCase[] = [];
    for (const method of tiny ? ['fill', 'phong', 'phong-forward', 'phong-naive', 'phong-cull', 'three-phong'] as const : ['fill', 'flat', 'gouraud', 'phong', 'phong-forward', 'phong-naive', 'phong-cull', 'blinn', 'three-phong'] as const) {
      group.push({ mesh, triangles, lights, method, program: 'specialised', frames, warmup, width, height });
    }
    group.push({ mesh, triangles, lights, method: 'phong', program: 'generic', frames, warmup, width, height });
    groups.push(group);
  }
}
// what the specialised variant skips: a black light, k_s = 0, I_a = 0 (5 lights, 200k sphere), specialised and generic in the same rounds
if (!tiny && !only) {
  const group: BenchCase[] = [];
  for (const variation of ['blackLight', 'noSpecular', 'noAmbient'] as const) {
    for (const program of ['specialised', 'generic'] as const) {
      group.push({ mesh: 'sphere', triangles: 200_000, lights: 5, method: 'phong', program, variation, frames, warmup, width, height });
    }
  }
  groups.push(group);
}

type Bench = {
  sampleCase(c: BenchCase): Promise<RoundSample>;
  errorOfCase(c: BenchCase): { max: number; mean: number } | null;
  trianglesOf(c: BenchCase): number;
};
const label = (c: BenchCase) => `${c.mesh} ${c.triangles / 1000}k ${c.lights} L ${c.method}/${c.program}${c.variation ? `/${c.variation}` : ''}`;

/** One whole run: every group's rounds, then each method's error once (not timed). */
async function measure(run: number): Promise<BenchResult[]> {
  const random = rng(20261216 + run);
  const results: BenchResult[] = [];
  for (const [g, group] of groups.entries()) {
    const wall = group.map(() => [] as number[]);
    const gpu = group.map(() => [] as Array<number | null>);
    for (let r = 0; r < warmupRounds + rounds; r++) {
      for (const i of shuffle(group.map((_, k) => k), random)) {
        const sample = await page.evaluate((cc) => (window as unknown as { bench: Bench }).bench.sampleCase(cc), group[i]);
        if (r >= warmupRounds) {
          wall[i].push(sample.wallMs);
          gpu[i].push(sample.gpuMs);
        }
      }
    }
    const fillIndex = group.findIndex((c) => c.method === 'fill');
    const threeIndex = group.findIndex((c) => c.method === 'three-phong');
    const gpuOf = (i: number) => (gpu[i].every((x) => x !== null) ? (gpu[i] as number[]) : null);
    for (const [i, c] of group.entries()) {
      const error = await page.evaluate((cc) => (window as unknown as { bench: Bench }).bench.errorOfCase(cc), c);
      const actualTriangles = await page.evaluate((cc) => (window as unknown as { bench: Bench }).bench.trianglesOf(cc), c);
      const gi = gpuOf(i), gf = fillIndex >= 0 ? gpuOf(fillIndex) : null;
      const res: BenchResult = {
        ...c, actualTriangles, medianMs: median(wall[i]), p10Ms: quantile(wall[i], 0.1), p90Ms: quantile(wall[i], 0.9),
        maxError255: error?.max ?? null, meanError255: error?.mean ?? null, roundsMs: wall[i],
        gpuMs: gi ? median(gi) : null,
        fill: fillIndex >= 0 ? ratioInterval(wall[i], wall[fillIndex], random) : undefined,
        three: threeIndex >= 0 ? ratioInterval(wall[i], wall[threeIndex], random) : undefined,
        gpuFill: gi && gf ? ratioInterval(gi, gf, random) : null,
      };
      results.push(res);
      const iv = (x?: { median: number; lo: number; hi: number } | null) => (x ? `${x.median.toFixed(2)} [${x.lo.toFixed(2)}, ${x.hi.toFixed(2)}]` : '–');
      console.log(`run ${run + 1}/${repeat}, group ${g + 1}/${groups.length}: ${label(c)}: ${res.medianMs.toFixed(1)} ms (GPU ${res.gpuMs?.toFixed(1) ?? '–'}), / fill ${iv(res.fill)}, / three.js ${iv(res.three)}` +
        (res.maxError255 !== null ? `, error max ${res.maxError255.toExponential(2)}/255` : ''));
    }
  }
  return results;
}

const runs: BenchResult[][] = [];
for (let k = 0; k < repeat; k++) runs.push(await measure(k));
const results = runs[runs.length - 1];
if (only) {
  await browser.close();
  await server.close();
  process.exit(0);
}
/** Across whole runs (--repeat): each method's ratio to the fill and to three.js, run by run. */
const spread = repeat > 1 ? results.map((r, i) => ({ key: label(r), fill: runs.map((rs) => rs[i].fill?.median ?? null), three: runs.map((rs) => rs[i].three?.median ?? null) })) : null;
const lightChange = await measureLightChange();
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
// what the first screen loads: the entry script of index.html (the shader lab, the panels and the import worker come later)
const entry = /<script type="module"[^>]*src="\.\/(assets\/[^"]+\.js)"/.exec(readFileSync(join(dist, 'index.html'), 'utf8'))?.[1];
const firstScreenGzip = entry ? gzipSync(readFileSync(join(dist, entry)), { level: 9 }).length : NaN;

const run = { date: new Date().toISOString(), quick, width, height, userAgent: 'headless Chromium, SwiftShader', rounds, frames, repeat, results, spread, lightChange, bundle: { jsRaw, jsGzip, firstScreenGzip } };
mkdirSync('bench/results', { recursive: true });
writeFileSync(`bench/results/${quick ? 'quick' : 'latest'}.json`, `${JSON.stringify(run, null, 1)}\n`);
writeReport(run, quick);
console.log(quick ? 'wrote bench/results (quick.json, quick.md, quick.svg)' : 'wrote bench/results and docs/performance.md');

// the command line's scaling with points and lights (bench/cli.ts); --no-cli keeps the last measurement
if (process.argv.includes('--no-cli')) process.exit(0);
const { cliBench, cliSection } = await import('./cli');
const cli = { date: new Date().toISOString(), ...(await cliBench(quick)) };
if (!quick) {
  writeFileSync('bench/results/cli.json', `${JSON.stringify(cli, null, 1)}\n`);
  replaceSection('docs/performance.md', cliSection(cli));
}
console.log(cliSection(cli));
