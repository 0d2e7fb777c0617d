/**
 * `npm run stress`: 10^6 adversarial cases through the float64 core, the
 * CPU evaluator's throughput, and GPU stress renders in headless Chromium
 * (error tables by n and highlight strength, stable against naive power).
 * Writes bench/results/stress.json and docs/accuracy.md.
 */
import { chromium } from '@playwright/test';
import { mkdirSync, writeFileSync } from 'node:fs';
import { createServer } from 'vite';
import { chromiumArgs, findChromium } from '../tests/browser/find-chromium';
import { cpuThroughput } from './cpu';
import { runStress } from './stress';

const count = Number(process.argv.find((a) => a.startsWith('--cases='))?.slice(8) ?? 1_000_000);
const t0 = Date.now();
const core = runStress(count, 7);
console.log(`core: ${count} cases in ${((Date.now() - t0) / 1000).toFixed(1)} s, ${core.failures.length} failures`);
for (const f of core.failures) console.log('  ', f);
const cpu = await cpuThroughput();
console.log(`cpu: ${(cpu.termsPerSecond / 1e6).toFixed(1)} M light terms/s, ${cpu.gcDuringLoop} garbage collections during ${cpu.terms} terms`);

// no reloads while measuring: editing files must not restart the page
const server = await createServer({ server: { port: 0, host: '127.0.0.1', hmr: false, watch: { ignored: ['**/*'] } }, logLevel: 'error' });
await server.listen();
const port = (server.httpServer!.address() as { port: number }).port;
const browser = await chromium.launch({ executablePath: findChromium(), args: chromiumArgs });
const page = await browser.newPage();
await page.goto(`http://127.0.0.1:${port}/tests/browser/harness.html`);
await page.waitForFunction(() => document.title === 'harness ready');
type Report = { max255: number; mean255: number; nonFinite: number; pixels: number };
const measure = (cfg: object) => page.evaluate((c) => (window as unknown as { measure(c: object): Report }).measure(c), cfg);
const table: Array<{ n: number; highlight: number; stable: Report; naive: Report }> = [];
for (const n of [0, 1, 32, 1000, 10000]) {
  for (const highlight of [0.25, 1]) {
    const cfg = { n, ks: highlight, Is: 1, size: 192 };
    table.push({ n, highlight, stable: await measure(cfg), naive: await measure({ ...cfg, specularPower: 'naive' }) });
  }
}
const stressCases: Array<[string, object]> = [
  ['scale 1e-6', { scale: 1e-6, n: 200, attenuated: true }],
  ['scale 1e-3', { scale: 1e-3, n: 200, attenuated: true }],
  ['scale 1e4', { scale: 1e4, n: 200, attenuated: true }],
  ['scale 1e6', { scale: 1e6, n: 200, attenuated: true }],
  ['n = 10000, hot', { n: 10000, ks: 1, Is: 1 }],
  ['16 lights, n = 10000', { lights: 16, n: 10000, ks: 1 }],
  ['torus (grazing silhouettes)', { mesh: 'torus', n: 64 }],
];
const gpuStress: Array<{ name: string; report: Report }> = [];
for (const [name, cfg] of stressCases) gpuStress.push({ name, report: await measure({ size: 192, ...cfg }) });
await browser.close();
await server.close();

mkdirSync('bench/results', { recursive: true });
writeFileSync('bench/results/stress.json', `${JSON.stringify({ date: new Date().toISOString(), core, cpu, table, gpuStress }, null, 1)}\n`);
const e = (x: number) => (x === 0 ? '0' : x.toExponential(2));
const md = `# Accuracy and numerical stability

Measured by \`npm run stress\` on ${new Date().toISOString().slice(0, 10)}; raw numbers in \`bench/results/stress.json\`.
\`npm test\` runs the same core stress with 10^4 cases (\`tests/unit/math/stress.test.ts\`) and asserts the GPU bounds
in \`tests/browser/renderer-accuracy.spec.ts\`.

## The float64 core: ${count.toLocaleString('en')} adversarial cases

Random and crafted N, L, V; positions from 1e-30 to 1e30; lights and the eye at the point; n = 0, 1, 7.5, 32, 10000;
N·L at ±0 and ±1e-17; zero and non-finite vectors; singular, nearly singular (1e-300, 1e-12) and mirroring model
matrices; zero attenuation denominators; both specular modes, both R formulas, Phong and Blinn-Phong.

- failures: **${core.failures.length}**${core.failures.length ? ` (${core.failures.slice(0, 5).join('; ')})` : ''}
- worst disagreement of R = 2N(N·L) − L and reflect(−L, N): **${e(core.worstReflectDisagreement.value)}** (${core.worstReflectDisagreement.case})
- worst deviation of a unit vector (N, V, R) from length 1: **${e(core.worstUnitError.value)}** (${core.worstUnitError.case})
- flags raised: ${Object.entries(core.flagCounts).map(([k, v]) => `${k} ${v.toLocaleString('en')}`).join(', ')}

## The CPU evaluator's throughput (Node ${process.version})

**${(cpu.termsPerSecond / 1e6).toFixed(1)} million light terms per second** (target: at least 10 million: ${cpu.termsPerSecond >= 1e7 ? 'met' : '**not met** on this machine'}), and
**${cpu.gcDuringLoop}** garbage collections during ${cpu.terms.toLocaleString('en')} terms: ${cpu.gcDuringLoop <= 1
  ? 'evaluation allocates nothing (the sampling heap profiler, counting objects that minor GCs collect, finds none in `evaluateLight`; an earlier report of ~20 collections came from the benchmark loop\'s own boxed accumulator).'
  : `something in the loop allocates (young-generation collections of about 2 MB each: roughly ${((cpu.gcDuringLoop * 2e6) / cpu.terms).toFixed(1)} bytes per term on average). Find it with the inspector's \`HeapProfiler.startSampling\` and \`includeObjectsCollectedByMinorGC\`. **Target not met.**`}

## GPU error by n and highlight strength (per-fragment Phong, float G-buffer, interior pixels, in 1/255)

| n | I_s·k_s | stable max | stable mean | naive pow max | naive pow mean |
|---|---|---|---|---|---|
${table.map((r) => `| ${r.n} | ${r.highlight} | ${e(r.stable.max255)} | ${e(r.stable.mean255)} | ${e(r.naive.max255)} | ${e(r.naive.mean255)} |`).join('\n')}

The stable form computes 1 − cos α as |R − V|²/2 and log(1 − s) by a series, so its error stays flat as n grows;
the plain \`pow(dot(R, V), n)\` multiplies the rounding of R·V near 1 by n.

## GPU stress renders

| case | max error (1/255) | mean | NaN/Inf pixels |
|---|---|---|---|
${gpuStress.map((g) => `| ${g.name} | ${e(g.report.max255)} | ${e(g.report.mean255)} | ${g.report.nonFinite} |`).join('\n')}

Scales 1e-3 and 1e4 are asserted (0.01/255) in the browser tests; 1e-6 and 1e6 are reported: there float32
positions themselves round by a relative 6e-8, which the error above includes.
`;
mkdirSync('docs', { recursive: true });
writeFileSync('docs/accuracy.md', md);
console.log('wrote docs/accuracy.md');
if (core.failures.length) process.exitCode = 1;
