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
import { runStress } from '../tests/fuzz/stress';

const count = Number(process.argv.find((a) => a.startsWith('--cases='))?.slice(8) ?? 1_000_000);
// throughput first: the stress's garbage would otherwise be collected during its loop and counted there
const cpu = await cpuThroughput();
/** the rounds' range of terms per second, in millions */
const cpuRange = cpu.range.map((x) => (x / 1e6).toFixed(1)).join('–');
console.log(`cpu: ${(cpu.termsPerSecond / 1e6).toFixed(1)} M light terms/s (rounds ${cpuRange}), ${cpu.ofFlat.toFixed(2)} of the flat loop's ${(cpu.flatTermsPerSecond / 1e6).toFixed(1)} M, ${cpu.gcDuringLoop} garbage collections during ${cpu.terms} terms`);
const t0 = Date.now();
const core = runStress(count, 7);
console.log(`core: ${count} cases in ${((Date.now() - t0) / 1000).toFixed(1)} s, ${core.failures.length} failures`);
for (const f of core.failures) console.log('  ', f);

// no reloads while measuring: editing files must not restart the page
const server = await createServer({ server: { port: 0, host: '127.0.0.1', hmr: false, watch: { ignored: ['**/*'] } }, logLevel: 'error' });
await server.listen();
const port = (server.httpServer!.address() as { port: number }).port;
const browser = await chromium.launch({ executablePath: findChromium(), args: chromiumArgs });
const page = await browser.newPage();
await page.goto(`http://127.0.0.1:${port}/tests/browser/harness.html`);
await page.waitForFunction(() => document.title === 'harness ready');
type Report = { max255: number; mean255: number; nonFinite: number; pixels: number; highlight: { pixels: number; peakFactor: number; max255: number } };
type Errors = { position: number; normal: number; color255: number };
type EndToEnd = { samples: number; alongRay: Errors; pixelCentre: Errors };
const measure = (cfg: object) => page.evaluate((c) => (window as unknown as { measure(c: object): Report }).measure(c), cfg);
const endToEnd = (cfg: object) => page.evaluate((c) => (window as unknown as { measureEndToEnd(c: object): EndToEnd }).measureEndToEnd(c), cfg);

// the highlight densely sampled: the camera at its peak, a field of view that holds the factor ≥ 0.01 region
const denseSize = Number(process.argv.find((a) => a.startsWith('--size='))?.slice(7) ?? 1024);
type Row = { n: number; model: 'phong' | 'blinn'; specular: 'lecture' | 'gated'; highlight: number; stable: Report; naive: Report };
const table: Row[] = [];
for (const n of [0, 1, 32, 1000, 10000, 100000, 1000000]) {
  for (const model of ['phong', 'blinn'] as const) {
    for (const specular of ['lecture', 'gated'] as const) {
      for (const highlight of [0.25, 1]) {
        const cfg = { n, ks: highlight, Is: 1, size: denseSize, aim: 'highlight', reflectionModel: model, specular };
        table.push({ n, model, specular, highlight, stable: await measure(cfg), naive: await measure({ ...cfg, specularPower: 'naive' }) });
      }
    }
  }
  console.log(`dense highlight, n = ${n}: done`);
}
// one case in both conventions: against the GPU's own float32 inputs, and against the float64 scene
const conventionCases: Array<[string, object]> = [
  ['n = 10⁴, highlight, eye 3.2 away', { n: 10000, ks: 1, aim: 'highlight' }],
  ['n = 10⁵, highlight, eye 3.2 away', { n: 100000, ks: 1, aim: 'highlight' }],
  ['n = 10⁴, highlight, eye 10³ away', { n: 10000, ks: 1, aim: 'highlight', eye: [0, 0, 1000] }],
  ['n = 10⁴, highlight, eye 10⁴ away', { n: 10000, ks: 1, aim: 'highlight', eye: [0, 0, 10000] }],
  ['n = 64, whole sphere, scale 10¹⁰⁰ (conditioned)', { n: 64, scale: 1e100, attenuated: true }],
  ['n = 64, whole sphere, a light 10³⁹ away (moved closer)', { n: 64, farLight: 1e39 }],
];
const conventions: Array<{ name: string; inputs: Report; scene: EndToEnd }> = [];
for (const [name, cfg] of conventionCases) {
  conventions.push({ name, inputs: await measure({ size: 512, ...cfg }), scene: await endToEnd({ size: 512, stride: 4, ...cfg }) });
}
const stressCases: Array<[string, object]> = [
  ['scale 1e-6', { scale: 1e-6, n: 200, attenuated: true }],
  ['scale 1e-3', { scale: 1e-3, n: 200, attenuated: true }],
  ['scale 1e4', { scale: 1e4, n: 200, attenuated: true }],
  ['scale 1e6', { scale: 1e6, n: 200, attenuated: true }],
  ['16 lights, n = 10000', { lights: 16, n: 10000, ks: 1 }],
  ['torus (grazing silhouettes)', { mesh: 'torus', n: 64 }],
];
const gpuStress: Array<{ name: string; report: Report }> = [];
for (const [name, cfg] of stressCases) gpuStress.push({ name, report: await measure({ size: 384, ...cfg }) });
await browser.close();
await server.close();

mkdirSync('bench/results', { recursive: true });
writeFileSync('bench/results/stress.json', `${JSON.stringify({ date: new Date().toISOString(), denseSize, core, cpu, table, conventions, gpuStress }, null, 1)}\n`);
const e = (x: number) => (x === 0 ? '0' : x.toExponential(2));
const worst = (rows: Row[], form: 'stable' | 'naive') => Math.max(...rows.map((r) => r[form].highlight.max255));
const at = (n: number) => table.filter((r) => r.n === n);
const fewest = Math.min(...table.map((r) => r.stable.highlight.pixels));
const far = conventions.filter((c) => /10[³⁴] away/.test(c.name));
const md = `# Accuracy and numerical stability

Measured by \`npm run stress\` on ${new Date().toISOString().slice(0, 10)} in headless Chromium (SwiftShader); raw numbers in
\`bench/results/stress.json\`. \`npm test\` runs the same core stress with 10^4 cases (\`tests/unit/math/stress.test.ts\`),
the dense highlight cases at 384² (\`tests/browser/renderer-accuracy.spec.ts\`) and the end-to-end comparison
(\`tests/browser/end-to-end.spec.ts\`), and asserts the bounds named below.

## Two references, each named

- **Against the GPU's own inputs** (\`compareWithReference\`, src/gl/accuracy.ts): every covered interior pixel is lit
  again in float64 from exactly the float32 values the shader's lighting received: the fragment's camera-space P and
  N as written to the G-buffer, and the uniforms as uploaded (light positions and attenuation after the conditioning
  of src/gl/conditioning.ts, I_a, k_a, k_d, k_s, n, I_d, I_s, each rounded to float32: \`GBuffer.inputs\`). This is
  the error of the shader's arithmetic alone.
- **Against the float64 scene** (\`compareEndToEnd\`): rays in float64 against the mesh's own vertices taken to camera
  coordinates by Model·View, N interpolated there by (Tᵀ)⁻¹, the lights by View, everything from the scene in float64.
  This adds the rounding of the scene to float32, the transforms and the conditioning.

The view draws per-fragment Phong deferred (src/gl/deferred.ts: P and N rasterised into float32 targets, then the
same shader lights each pixel once); the G-buffer read back here is drawn in one pass. The two give the same 8-bit
image byte for byte, which \`tests/browser/renderer-behaviour.spec.ts\` asserts in 16 scenes, so the bounds below hold
for what the view shows.

An earlier version mixed the two (P and N from the G-buffer, lights and materials from the float64 scene) and reported
0.045–0.077/255 with the eye 10³–10⁴ units away, where the shader's own error is 0.002/255 (table below).

## The float64 core: ${count.toLocaleString('en')} adversarial cases

Random and crafted N, L, V; positions from 1e-30 to 1e30; lights and the eye at the point; n = 0, 1, 7.5, 32, 10000;
N·L at ±0 and ±1e-17; zero and non-finite vectors; singular, nearly singular (1e-300, 1e-12) and mirroring model
matrices; zero attenuation denominators; both specular modes, both R formulas, Phong and Blinn-Phong.

- failures: **${core.failures.length}**${core.failures.length ? ` (${core.failures.slice(0, 5).join('; ')})` : ''}
- worst disagreement of R = 2N(N·L) − L and reflect(−L, N): **${e(core.worstReflectDisagreement.value)}** (${core.worstReflectDisagreement.case})
- worst deviation of a unit vector (N, V, R) from length 1: **${e(core.worstUnitError.value)}** (${core.worstUnitError.case})
- flags raised: ${Object.entries(core.flagCounts).map(([k, v]) => `${k} ${v.toLocaleString('en')}`).join(', ')}

## The CPU evaluator's throughput (Node ${process.version})

**${(cpu.termsPerSecond / 1e6).toFixed(1)} million light terms per second** (the median of ${cpu.rounds} rounds of ${(cpu.terms / cpu.rounds).toLocaleString('en')} terms, n = 32, 16 lights; the rounds ${cpuRange} M; target: at least 10 million: ${cpu.termsPerSecond >= 1e7 ? 'met' : '**not met** on this machine'}), that is
**${cpu.ofFlat.toFixed(2)}** of a flat loop's rate measured in the same rounds (the median of the rounds' ratios, ${cpu.ofFlatRange.map((x) => x.toFixed(2)).join('–')}; the flat loop ${(cpu.flatTermsPerSecond / 1e6).toFixed(1)} M terms per second): the same term at the same points written over typed arrays without the degenerate cases, the flags and the result object (\`flatTerms\` in bench/cpu.ts), timed before or after the evaluator in alternating order. This machine runs for minutes at a time at about 0.55 of its speed, the flat loop and the evaluator alike (9.5 and 18.5 M terms per second for the same code within the hour), so the ratio is what compares two versions of the code; the absolute rate depends on the minute it was measured in.

**${cpu.gcDuringLoop}** garbage collections during ${cpu.terms.toLocaleString('en')} terms of each loop: ${cpu.gcDuringLoop <= 1
  ? 'evaluation allocates nothing (the sampling heap profiler, counting objects that minor GCs collect, finds none in `evaluateLight`; an earlier report of ~20 collections came from the benchmark loop\'s own boxed accumulator).'
  : `something in the loop allocates (young-generation collections of about 2 MB each: roughly ${((cpu.gcDuringLoop * 2e6) / cpu.terms).toFixed(1)} bytes per term on average). Find it with the inspector's \`HeapProfiler.startSampling\` and \`includeObjectsCollectedByMinorGC\`. **Target not met.**`}

Math.pow took more than half of a term's time. An integer n up to 1024 is raised by repeated squaring
(\`powInteger\` in src/math/specular.ts), within (n − 1)·2⁻⁵³ of the exact power, which its test measures against
integer arithmetic; any other n by Math.pow, within about one unit in the last place. In a throwaway loop of the same
terms, Math.pow and the squaring interleaved in 6 rounds (2026-12-22): 1.6–2.4 times the time per term with
Math.pow, median 1.8.

Two changes of 2026-12-23, measured with this benchmark in 4 pairs of processes, the old code and the new one
alternating: the evaluator at 0.30–0.32 of the flat loop before, 0.33–0.37 after (about 1.14 times the rate).
(1) L and its length without the scaling by the largest component where |light − P|² lies between 2^−900 and 2^900
(distances from 2^−450 to 2^450; the scaled path remains for the rest, such as the 10¹⁵⁰ coordinates a scene may have; \`unscaledMin\` in src/math/lighting.ts, whose test crosses both ends), three divisions
fewer per term, as exact (\`vec3.normalize\` keeps its scaling: its quotients of proportional inputs are the same at every scale, which the view basis of a scene drawn at 10¹⁰⁰ relies on). (2) \`evaluateLight\` keeps L, R and the dot products in local numbers and writes its result
once, instead of calling \`dot\` and the reflection on arrays: those helpers are shared with every other caller, and their
mixed arrays sent the optimised code back to the interpreter once per process ("wrong map"); a unit test holds the
local arithmetic to the helpers bit for bit. The benchmark itself gave one process in two at about 0.6 of the other's
rate: its loop was optimised during its first long call, before the code after the loop had run, and thrown away when
that code ran; short calls first give the whole loop its type feedback (8 of 8 processes at the same rate after it).

## The highlight, densely sampled (against the GPU's inputs, in 1/255)

The camera looks at the first light's highlight peak on the sphere (where N bisects L and V, so R = V and N = H), with
a field of view that just holds the region where the factor is at least 0.01, on a ${denseSize}² G-buffer. "samples"
counts the interior pixels inside that region (a light's float64 factor ≥ 0.01; fewest in any row:
${fewest.toLocaleString('en')}), "peak" the largest factor among them (the peak is sampled when it is near 1), "max" the
largest error over those samples and "mean" the mean over the whole image. A whole-sphere view at 128², as used before,
holds 2 such pixels at n = 10⁴ and misses the peak; it reported the naive form 93× too small.

| n | model | specular | I_s·k_s | samples | peak | stable max | stable mean | naive pow max |
|---|---|---|---|---|---|---|---|---|
${table.map((r) => `| ${r.n} | ${r.model === 'blinn' ? 'Blinn-Phong' : 'Phong'} | ${r.specular} | ${r.highlight} | ${r.stable.highlight.pixels.toLocaleString('en')} | ${r.stable.highlight.peakFactor.toFixed(6)} | ${e(r.stable.highlight.max255)} | ${e(r.stable.mean255)} | ${e(r.naive.highlight.max255)} |`).join('\n')}

Worst over each n: ${[0, 1, 32, 1000, 10000, 100000, 1000000].map((n) => `n = ${n}: stable ${e(worst(at(n), 'stable'))}, naive ${e(worst(at(n), 'naive'))}`).join('; ')}.
The browser tests assert the stable form within **0.01/255** for n ≤ 10⁵ at 384²; n = 10⁶ is reported.

**Why the plain power fails.** \`pow(R·V, n)\` is exp2(n·log2(R·V)). float32 knows R·V near 1 only to about
6·10⁻⁸, and the factor's derivative there is n·(R·V)^(n−1), so near the peak the error is n·6·10⁻⁸ times I_s·k_s:
${e(worst(at(10000), 'naive'))}/255 at n = 10⁴ with I_s·k_s = 1 (I_s·k_s·255 ≈ 255 steps of the 8-bit image, so about one
step). The app lets you switch between the two forms (Parameter → "Potenz auf der GPU") and measures both on the student's
own GPU (Parameter → "Numerik: pow(R·V, n) gegen die stabile Form": the error images at n = 10⁴ on one logarithmic
scale, with the figures measured there).

**What the stable form does.** 1 − R·V is computed from parts that are small at the peak, never from R·V itself:
with S = L + V and D = L − V, R − V = (N̂·D)·N̂ − S⊥, where S⊥ is S without its part along N̂, so
1 − R·V = ((N̂·D)² + |S⊥|²)/2. Then (1 − s)^n = exp(n·log(1 − s)) with log(1 − s) = −2·atanh(s/(2 − s)) from a short
series for small s. Two things made it err by 0.013/255 at n = 10⁵ before: float32's normalize leaves |N| = 1 ± 2·10⁻⁷,
and 2N(N·L) − L then turns R away from the reflection by up to about 4·10⁻⁷ rad (R is now the reflection about N's
direction: N·L divided by N·N, for both formulas); and forming R − V where R ≈ V rounded its components. What is left
comes from the rounding of L and V themselves (about 6·10⁻⁸ per component): at the factor's steepest point, α = 1/√n,
the factor's slope in α is about 0.6·√n, so the error grows like √n.

## Against the GPU's inputs and against the float64 scene

The same G-buffer in both conventions (512², the end-to-end comparison on every 4th pixel along the GPU's own ray;
pixels turned more than 70° from the eye are left out there).

| case | pixels compared (inputs) | max vs GPU inputs | rays (scene) | colour max vs float64 scene | P rel. | N (rad) |
|---|---|---|---|---|---|---|
${conventions.map((c) => `| ${c.name} | ${c.inputs.pixels.toLocaleString('en')} | ${e(c.inputs.max255)} | ${c.scene.samples.toLocaleString('en')} | ${e(c.scene.alongRay.color255)} | ${e(c.scene.alongRay.position)} | ${e(c.scene.alongRay.normal)} |`).join('\n')}

**The eye far away.** Camera coordinates put the origin at the eye. With the eye 10⁴ units from the sphere, P is
about 10⁴ long and float32 rounds it by about 6·10⁻⁴ (absolute): L = light − P turns by up to 10⁻⁴ rad, and near the
peak at n = 10⁴ the factor changes by about 0.6·√n ≈ 60 per radian. Lit from such positions the highlight was
0.38/255 (eye 10³ away) and 6.5/255 (10⁴) off the scene, while the shader's error on its inputs stayed at 0.002/255.
The renderer now hands the GPU positions relative to the mesh's centre (Frame.origin, in the camera's axes): P, L and
the lights stay small, V = normalize(eye − P) with the eye at −origin, whose rounding turns V by at most 6·10⁻⁸ rad.
N, L, V and R are the same vectors as in camera coordinates. With the eye ${far.map((c) => c.name.replace(/.*eye /, '').replace(' away', '')).join(' and ')} away the
error against the scene is now ${far.map((c) => e(c.scene.alongRay.color255)).join(' and ')}/255 (the end-to-end test asserts the 10⁴ case within
0.01/255). At n = 10⁵ the error against the scene (${e(conventions[1].scene.alongRay.color255)}/255) exceeds the shader's own
(${e(conventions[1].inputs.max255)}/255): the normal matrix and a_normal are float32, which turns N by about 2·10⁻⁷ rad and R by twice
that, and the factor's slope there is about 190 per radian.

Against the float64 scene the rounding of P to float32 (a relative 6·10⁻⁸ of |P|) and of the vertex data enter, and
so does the conditioning: a light farther than 2²⁰ mesh extents is moved closer along its line (direction error below
2⁻²⁰ rad, f_att frozen at the mesh centre's value). \`tests/browser/end-to-end.spec.ts\` asserts, along the GPU's ray,
P within 5·10⁻⁶ of |P|, N within 2·10⁻⁵ rad and the colour within 0.01/255 under rotation, non-uniform scale, mirroring
and moved cameras, and through the pixel centre (which adds SwiftShader's sub-pixel sampling, about 0.03 px) P within
3·10⁻³. The pitfall "normals × M" fails it (N off by more than 0.1 rad). It found mirrored models drawn inside out
(culled by the wrong winding), now fixed.

## Whole-sphere stress renders (against the GPU's inputs, 384²)

| case | pixels | max error (1/255) | mean | NaN/Inf pixels |
|---|---|---|---|---|
${gpuStress.map((g) => `| ${g.name} | ${g.report.pixels.toLocaleString('en')} | ${e(g.report.max255)} | ${e(g.report.mean255)} | ${g.report.nonFinite} |`).join('\n')}

## Where the range of n ends: 0, or n ≥ 1

The factor x^n with x = max(0, R·V) has the derivative n·x^(n−1). float32 knows R·V only to about 6·10⁻⁸, so the
factor's error is about n·x^(n−1)·6·10⁻⁸: for n ≥ 1 at most n·6·10⁻⁸ (largest at the peak, where the stable form takes
over), but for 0 < n < 1 it grows without bound as x → 0⁺, along the highlight's edge, which for such n covers the whole
lit side. Measured: 0.1–0.31/255 at the app's framing and up to 43/255 zoomed onto the R·V = 0 contour, for both forms.
No float32 evaluation can do better without R·V in more than float32. So n is 0 (the factor is 1) or at least 1: scene
files, permalinks and the number field refuse 0 < n < 1 with this reason (\`limits.minPositiveExponent\`; the slider
only takes whole numbers). The renderer still gives a defined, finite result for such n from code that bypasses
validation.

## Naive pow at R·V ≤ 0

\`pow(0, n)\` is \`exp2(n·log2(0))\`, and SwiftShader's \`log2(0)\` is −127, not −∞: the naive form drew a highlight of
2^(−127·n) where R·V ≤ 0 (84.6/255 off at n = 0.01). It now returns 0 there explicitly (tested at n = 0.01 and 0.5,
specialised and generic programs).

## Gated mode at the terminator

With "specular only where N·L > 0" the specular term jumps from I_s·k_s·factor to 0 where N·L crosses 0. float32
knows N·L to about 3·10⁻⁸ there, so in a band that narrow around the terminator float32 and float64 can disagree on
the sign, and such a pixel differs from the reference by the whole jump, I_s·k_s·max(0, R·V)^n. This is the
discontinuity of the gated equation, not an error of its arithmetic: a pixel's centre falls into the band only under
extreme zoom (at the app's framing the band is about 10⁻⁶ px wide), and no rounding can decide a sign that the inputs
do not determine. The ungated lecture form is continuous there. The measurements above contain no such pixel; the
gated rows equal the ungated ones because the highlight's peak lies far from the terminator.
`;
mkdirSync('docs', { recursive: true });
writeFileSync('docs/accuracy.md', md);
console.log('wrote docs/accuracy.md');
if (core.failures.length) process.exitCode = 1;
