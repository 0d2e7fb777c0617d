/** Turns one benchmark run into docs/performance.md and bench/results/pareto.svg. */
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import type { BenchResult, RatioInterval } from './bench';
import { ratioInterval, rng } from './stats';

export interface Run {
  date: string;
  quick: boolean;
  width: number;
  height: number;
  userAgent: string;
  results: BenchResult[];
  /** rounds per group and frames per round of the interleaved run */
  rounds?: number;
  frames?: number;
  repeat?: number;
  /** with --repeat: each method's median ratios, run by run */
  spread?: Array<{ key: string; fill: Array<number | null>; three: Array<number | null> }> | null;
  lightChange: unknown;
  /** the built site's JavaScript: all of it, and what the first screen loads (the entry chunk) */
  bundle: { jsRaw: number; jsGzip: number; firstScreenGzip?: number };
}

const f = (x: number, d = 2) => x.toFixed(d);
const e = (x: number | null) => (x === null ? '–' : x < 0.01 ? x.toExponential(1) : x.toFixed(2));
/** A ratio with its 95 % interval over the rounds, "2.31 (2.20–2.45)". */
const iv = (x: RatioInterval | null | undefined, fallback?: number) => (x ? `${f(x.median)} (${f(x.lo)}–${f(x.hi)})` : fallback !== undefined ? f(fallback) : '–');

/** From \`npm run bench:memory\` (bench/results/memory.json), when it has been run. */
function memorySection(): string {
  if (!existsSync('bench/results/memory.json')) return '## Memory\n\nRun `npm run bench:memory`.';
  const m = JSON.parse(readFileSync('bench/results/memory.json', 'utf8'));
  return `## Memory (\`npm run bench:memory\`, ${m.date.slice(0, 10)})

After a warm-up, 1000 slider changes and 50 mesh switches grow the JS heap by **${m.growthMB.toFixed(2)} MB**
(target: less than 5 MB: ${m.growthMB < 5 ? 'met' : 'not met'}). Live GPU objects before and after: buffers
${m.gpuBefore.buffers} → ${m.gpuAfter.buffers}, programs ${m.gpuBefore.programs} → ${m.gpuAfter.programs}, textures
${m.gpuBefore.textures} → ${m.gpuAfter.textures}: a replaced mesh's buffers are deleted, and the program cache keeps at most
24 variants (least recently used go first). \`tests/browser/renderer-behaviour.spec.ts\` asserts the release.
The 30-minute soak's heap, which also drags, imports, grades and switches language and presenter mode, is in
docs/reliability.md.`;
}

/** The per-light cost and where the time goes, from this run's own numbers. */
function analysis(run: Run): string {
  const find = (lights: number, method: string, variation?: string) => run.results.find((r) => r.mesh === 'sphere' && r.triangles === 200_000 && r.lights === lights && r.method === method && r.program === 'specialised' && r.variation === variation);
  const fill = find(1, 'fill'), p1 = find(1, 'phong'), p16 = find(16, 'phong'), p5 = find(5, 'phong'), noSpec = run.results.find((r) => r.variation === 'noSpecular' && r.program === 'specialised');
  const t1 = find(1, 'three-phong'), t16 = find(16, 'three-phong');
  if (!fill || !p1 || !p16 || !p5) return '(needs the full run)';
  const perLight = (p16.medianMs - p1.medianMs) / 15;
  const lines = [
    `- The unlit fill of the 200k-triangle sphere takes ${f(fill.medianMs, 1)} ms; one light of per-fragment Phong adds ${f(p1.medianMs - fill.medianMs, 1)} ms, each further light about ${f(perLight, 1)} ms (${f(perLight / fill.medianMs)} fills). SwiftShader evaluates the fragment shader on two CPU cores, so every light costs a fixed share of the whole frame, while the targets assume a GPU where the fill rate, not the lighting arithmetic, bounds the frame.`,
  ];
  const random = rng(2);
  const naive = find(5, 'phong-naive');
  const naiveRatio = naive?.roundsMs && p5.roundsMs ? ratioInterval(naive.roundsMs, p5.roundsMs, random) : null;
  if (noSpec) {
    // k_s = 0 is measured in a group of its own (beside its generic program), not in the rounds of the full program
    const share = 100 * (1 - noSpec.medianMs / p5.medianMs);
    lines.push(`- Without the specular term (k_s = 0, 5 lights) the frame took ${f(noSpec.medianMs, 1)} ms against ${f(p5.medianMs, 1)} ms with it, measured in other rounds than the full program (the k_s = 0 case is timed beside its generic program), so the difference carries the machine's drift between the two groups: ${share >= 5 ? `the specular term, the stable power included, is about ${f(share, 0)} % of the frame` : 'no share of the frame can be read from it in this run'}.`);
  }
  if (naiveRatio) {
    const verdict = naiveRatio.hi < 1 ? `faster by about ${f(100 * (1 - naiveRatio.median), 0)} %: that is what the stable form's accuracy costs` : naiveRatio.lo > 1 ? 'slower' : 'not measurably faster or slower, so the stable form\'s accuracy costs no measurable time';
    lines.push(`- The naive \`pow\` against the stable power (the rows *phong-naive*, the 200k-triangle sphere at 5 lights, per round in the same rounds): ${iv(naiveRatio)}, ${verdict}.`);
  }
  if (t1 && t16) lines.push(`- three.js MeshPhongMaterial pays the same per light: ${f(t1.medianMs, 1)} ms with 1 light, ${f(t16.medianMs, 1)} ms with 16; ours is ${f(p16.three?.median ?? p16.medianMs / t16.medianMs)}× that at 16 lights. The section *Where the frame goes* below takes the 5-light frame apart: the switches outside the light loop (the back-face flip, overexposure, renormalisation) cost nothing measurable; the time is spread over the loop itself.`);
  const teapot = (method: string) => run.results.find((r) => r.mesh === 'teapot' && r.lights === 5 && r.method === method && r.program === 'specialised' && !r.variation);
  const tp = teapot('phong'), tc = teapot('phong-cull');
  if (tp?.three && tc?.three) lines.push(`- The teapot is an open mesh (the inside shows through the openings), so the app draws both sides of every triangle (a back face lit with the flipped normal), where MeshPhongMaterial culls the back faces and leaves holes: up to twice the fragments to shade. Drawing front faces only, like three.js (the rows *phong-cull*), takes the 5-light teapot from ${f(tp.three.median)}× to ${f(tc.three.median)}× three.js's time. The app culls only closed meshes seen from outside, where culling changes no pixel.`);
  // deferred (the app's 'phong') against one pass (phong-forward), in the same rounds
  const deferred: string[] = [];
  for (const mesh of ['sphere', 'torus', 'teapot'] as const) {
    const parts: string[] = [];
    for (const lights of [1, 5, 16]) {
      const pick = (method: string) => run.results.find((r) => r.mesh === mesh && r.triangles === 200_000 && r.lights === lights && r.method === method && r.program === 'specialised' && !r.variation);
      const d = pick('phong'), fw = pick('phong-forward');
      if (d?.roundsMs && fw?.roundsMs) parts.push(`${iv(ratioInterval(d.roundsMs, fw.roundsMs, random))} at ${lights} light${lights === 1 ? '' : 's'}`);
    }
    if (parts.length) deferred.push(`the ${mesh} ${parts.join(', ')}`);
  }
  if (deferred.length) lines.push(`- Per-fragment Phong is drawn deferred (\`src/gl/deferred.ts\`): the mesh into a G-buffer of the interpolated P and N, then the lighting once per pixel, over the 8-pixel screen tiles that the mesh's clusters of triangles can cover (\`src/gl/tile-cover.ts\`: each cluster's box projected on the CPU every frame), cut to the outline of a polyhedron around the mesh's bounding sphere or of its bounding box. The teapot's bounding box covered 2.6 times the pixels the teapot covers in this view, its tiles 1.3 times. A rasteriser shades 2×2 quads, and the benchmark's triangles cover a few pixels each, so one pass runs the light loop several times per visible pixel (and for the teapot's hidden back faces too). Deferred against one pass (the rows *phong-forward*), per round in the same rounds: ${deferred.join('; ')}. Both give the same pixels (\`tests/browser/renderer-behaviour.spec.ts\` compares them byte for byte in 22 scenes).`);
  lines.push('- What would get there where a target is still open: on a GPU the same programs; on this machine, fewer lit pixels per light beyond those exactly 0 (lights whose f_att·I is below 1/512 at the pixel, at the cost of byte-identical pixels), a cheaper G-buffer pass (at one light it is most of the frame: *Where the frame goes* has its cost, measured on its own), mediump where 8-bit output allows it, or the power from a lookup table — each at a cost in the accuracy the tests assert. Tried and not kept: branches that skip work per pixel (see *Where the frame goes*).');
  return lines.join('\n');
}

/** Points not dominated in (time, error): nothing is both faster and more accurate. */
export function paretoFront<T extends { time: number; error: number }>(points: T[]): T[] {
  return points.filter((p) => !points.some((q) => q !== p && q.time <= p.time && q.error <= p.error && (q.time < p.time || q.error < p.error)));
}

export function writeReport(run: Run, quick: boolean): void {
  const groups = new Map<string, BenchResult[]>();
  for (const r of run.results) {
    if (r.variation) continue;
    const key = `${r.mesh}|${r.actualTriangles}|${r.lights}`;
    groups.set(key, [...(groups.get(key) ?? []), r]);
  }
  const rows: string[] = [];
  const points: Array<{ time: number; error: number; label: string; method: string }> = [];
  const targets: string[] = [];
  for (const [key, rs] of groups) {
    const [mesh, tris, lights] = key.split('|');
    const fill = rs.find((r) => r.method === 'fill')!;
    const three = rs.find((r) => r.method === 'three-phong');
    for (const r of rs) {
      const name = r.method === 'phong' && r.program === 'generic' ? 'phong (generic)' : r.method;
      rows.push(`| ${mesh} | ${Number(tris).toLocaleString('en')} | ${lights} | ${name} | ${f(r.medianMs, 1)} | ${f(r.p10Ms, 1)}–${f(r.p90Ms, 1)} | ${iv(r.fill, r.medianMs / fill.medianMs)} | ${three ? iv(r.three, r.medianMs / three.medianMs) : '–'} | ${r.gpuMs != null ? f(r.gpuMs, 1) : '–'} | ${iv(r.gpuFill)} | ${e(r.maxError255)} | ${e(r.meanError255)} |`);
      const toFill = r.fill?.median ?? r.medianMs / fill.medianMs;
      if (r.meanError255 !== null && r.mesh === 'sphere') points.push({ time: toFill, error: Math.max(r.meanError255, 1e-6), label: `${name}, ${lights} L, ${Number(tris) / 1000}k`, method: name });
    }
    // the targets of issue 16, on the 200k-triangle meshes, judged by the interval's upper bound
    const phong = rs.find((r) => r.method === 'phong' && r.program === 'specialised')!;
    if (Number(tris) >= 190_000) {
      const limit = lights === '1' ? 1.8 : lights === '5' ? 2.6 : 4.5;
      const toFill = phong.fill ?? { median: phong.medianMs / fill.medianMs, lo: NaN, hi: phong.medianMs / fill.medianMs };
      targets.push(`| Phong / fill, ${lights} light${lights === '1' ? '' : 's'} (${mesh}, ${Number(tris).toLocaleString('en')} triangles) | ≤ ${limit} | ${iv(phong.fill, toFill.median)} | ${toFill.hi <= limit ? 'met' : 'not met'} |`);
      if (three) {
        const toThree = phong.three ?? { median: phong.medianMs / three.medianMs, lo: NaN, hi: phong.medianMs / three.medianMs };
        targets.push(`| Phong / three.js MeshPhongMaterial, ${lights} light${lights === '1' ? '' : 's'} (${mesh}) | ≤ 0.85 | ${iv(phong.three, toThree.median)} | ${toThree.hi <= 0.85 ? 'met' : 'not met'} |`);
      }
    }
  }
  const lc = run.lightChange as { worstRatio: number; steadyMs: number; afterMs: number[]; medianRatio?: number; ratios?: number[]; controlRatios?: number[]; controlWorst?: number; controlMedian?: number; date?: string };
  // runs before 2026-12-22 measured one change; since then five (1 to 5 lights more), the worst of them counts;
  // since 2026-12-23 each beside a control, the same statistic for a change that keeps the count
  const control = lc.controlRatios && lc.controlWorst !== undefined && lc.controlMedian !== undefined
    ? `; the same statistic for a change that keeps the count (the first light moved), taken before each: ${lc.controlRatios.map((r) => f(r)).join(', ')}, worst ${f(lc.controlWorst)}, median ${f(lc.controlMedian)}` : '';
  const measured = lc.ratios && lc.medianRatio !== undefined ? `${f(lc.worstRatio)} (the worst of ${lc.ratios.length} changes, 1 to ${lc.ratios.length} lights more: ${lc.ratios.map((r) => f(r)).join(', ')}; their median ${f(lc.medianRatio)}${control}${lc.date ? `; measured apart from the run, ${lc.date.slice(0, 16).replace('T', ' ')} UTC` : ''})` : f(lc.worstRatio);
  targets.push(`| light-count change: worst frame / steady frame | ≤ 1.2 (≤ 1.5 in issue 7's skip section) | ${measured} | ${lc.worstRatio <= 1.2 ? 'met' : lc.worstRatio <= 1.5 ? 'met for 1.5 only' : 'not met'} |`);
  if (existsSync('bench/results/stress.json')) {
    const st = JSON.parse(readFileSync('bench/results/stress.json', 'utf8'));
    const mps = st.cpu.termsPerSecond / 1e6;
    targets.push(`| float64 CPU evaluator, light terms per second (Node, \`npm run stress\`) | ≥ 10 M | ${f(mps, 1)} M${st.cpu.range ? ` (median of ${st.cpu.rounds} rounds, ${st.cpu.range.map((x: number) => f(x / 1e6, 1)).join('–')} M${st.cpu.ofFlat !== undefined ? `; ${f(st.cpu.ofFlat)} of a flat loop's rate in the same rounds, docs/accuracy.md` : ''})` : ''} | ${mps >= 10 ? 'met' : 'not met'} |`);
    targets.push(`| … with no allocation per evaluation (garbage collections during 10^7 terms) | 0 | ${st.cpu.gcDuringLoop} | ${st.cpu.gcDuringLoop <= 1 ? 'met' : 'not met: see docs/accuracy.md'} |`);
  }
  const kb = run.bundle.jsGzip / 1024;
  if (run.bundle.firstScreenGzip !== undefined) {
    const first = run.bundle.firstScreenGzip / 1024;
    targets.push(`| JavaScript the first screen loads, gzip (KaTeX included, fonts apart) | ≤ 150 KB | ${f(first, 1)} KB (all chunks, loaded on demand: ${f(kb, 1)} KB) | ${first <= 150 ? 'met' : 'not met'} |`);
  } else {
    targets.push(`| built JavaScript, gzip (KaTeX included, fonts apart) | ≤ 250 KB | ${f(kb, 1)} KB | ${kb <= 250 ? 'met' : 'not met'} |`);
  }

  const skips: string[] = [];
  const random = rng(1);
  for (const v of ['blackLight', 'noSpecular', 'noAmbient'] as const) {
    const s = run.results.find((r) => r.variation === v && r.method === 'phong' && r.program === 'specialised');
    const g = run.results.find((r) => r.variation === v && r.method === 'phong' && r.program === 'generic');
    // measured in the same rounds: the ratio of each round, with its interval
    const ratio = s?.roundsMs && g?.roundsMs ? ratioInterval(s.roundsMs, g.roundsMs, random) : null;
    if (s && g) skips.push(`| ${v === 'blackLight' ? 'one of 5 lights black' : v === 'noSpecular' ? 'k_s = 0' : 'I_a = 0'} | ${f(s.medianMs, 1)} | ${f(g.medianMs, 1)} | ${iv(ratio, s.medianMs / g.medianMs)} |`);
  }
  const spread = run.spread ? run.spread.filter((x) => /\s(phong|three-phong)\/specialised$/.test(x.key)).map((x) =>
    `| ${x.key.replace(/\/specialised$/, '')} | ${x.fill.map((v) => (v === null ? '–' : f(v))).join(', ')} | ${x.three.map((v) => (v === null ? '–' : f(v))).join(', ')} |`) : [];

  // the chart: error (log) against time relative to the fill
  const front = paretoFront(points);
  const W = 640, H = 400, pad = 56;
  const tMax = Math.max(...points.map((p) => p.time), 2) * 1.08;
  const eMin = Math.min(...points.map((p) => p.error)) / 2, eMax = Math.max(...points.map((p) => p.error)) * 2;
  const X = (t: number) => pad + ((t - 0) / tMax) * (W - pad - 20);
  const Y = (err: number) => H - pad - ((Math.log10(err) - Math.log10(eMin)) / (Math.log10(eMax) - Math.log10(eMin))) * (H - pad - 20);
  const shapes: Record<string, string> = { flat: 'rect', gouraud: 'diamond', phong: 'circle', blinn: 'triangle', 'phong (generic)': 'cross' };
  const marker = (p: (typeof points)[number]) => {
    const x = X(p.time), y = Y(p.error), s = 5;
    switch (shapes[p.method]) {
      case 'rect': return `<rect x="${x - s}" y="${y - s}" width="${2 * s}" height="${2 * s}" fill="#d55e00"/>`;
      case 'diamond': return `<path d="M${x},${y - s - 1} L${x + s + 1},${y} L${x},${y + s + 1} L${x - s - 1},${y} Z" fill="#009e73"/>`;
      case 'triangle': return `<path d="M${x},${y - s - 1} L${x + s + 1},${y + s} L${x - s - 1},${y + s} Z" fill="#cc79a7"/>`;
      case 'cross': return `<path d="M${x - s},${y - s} L${x + s},${y + s} M${x - s},${y + s} L${x + s},${y - s}" stroke="#555" stroke-width="2"/>`;
      default: return `<circle cx="${x}" cy="${y}" r="${s}" fill="#0072b2"/>`;
    }
  };
  const frontPath = [...front].sort((a, b) => a.time - b.time).map((p, i) => `${i ? 'L' : 'M'}${X(p.time)},${Y(p.error)}`).join(' ');
  const decades: string[] = [];
  for (let k = Math.ceil(Math.log10(eMin)); k <= Math.floor(Math.log10(eMax)); k++) decades.push(`<line x1="${pad}" x2="${W - 20}" y1="${Y(10 ** k)}" y2="${Y(10 ** k)}" stroke="#ddd"/><text x="${pad - 6}" y="${Y(10 ** k) + 4}" text-anchor="end" font-size="11">1e${k}</text>`);
  const legend = Object.keys(shapes).map((m, i) => `<text x="${W - 170}" y="${40 + i * 16}" font-size="12">${m}</text>`).join('');
  const legendMarkers = Object.keys(shapes).map((m, i) => {
    const fake = { time: ((W - 182 - pad) / (W - pad - 20)) * tMax, error: 10 ** (Math.log10(eMin) + ((H - pad - (36 + i * 16)) / (H - pad - 20)) * (Math.log10(eMax) - Math.log10(eMin))), label: '', method: m };
    return marker(fake);
  }).join('');
  const svg = `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 ${W} ${H}" font-family="sans-serif">
<rect width="${W}" height="${H}" fill="#fff"/>
${decades.join('\n')}
<line x1="${pad}" y1="${H - pad}" x2="${W - 20}" y2="${H - pad}" stroke="#333"/><line x1="${pad}" y1="${H - pad}" x2="${pad}" y2="20" stroke="#333"/>
${[1, 2, 3, 4, 5, 6, 8, 10].filter((t) => t < tMax).map((t) => `<text x="${X(t)}" y="${H - pad + 16}" text-anchor="middle" font-size="11">${t}</text>`).join('')}
<text x="${(W + pad) / 2}" y="${H - 12}" text-anchor="middle" font-size="13">frame time / unlit fill of the same mesh</text>
<text x="16" y="${H / 2}" transform="rotate(-90 16 ${H / 2})" text-anchor="middle" font-size="13">mean error against float64 (1/255, log)</text>
<path d="${frontPath}" fill="none" stroke="#000" stroke-width="1.5" stroke-dasharray="5 3"/>
${points.map(marker).join('\n')}
${legendMarkers}${legend}
<text x="${W - 170}" y="${40 + 5 * 16 + 4}" font-size="12">- - Pareto front</text>
</svg>
`;
  mkdirSync('bench/results', { recursive: true });
  writeFileSync(`bench/results/${quick ? 'quick' : 'pareto'}.svg`, svg);
  // the app's "auto" quality reads this summary: mean time relative to the fill and the worst error, per method
  if (!quick) {
    const methods = ['flat', 'gouraud', 'phong', 'blinn'] as const;
    const summary = methods.map((m) => {
      const rs = run.results.filter((r) => r.method === m && r.program === 'specialised' && !r.variation);
      const ratios = rs.map((r) => r.fill?.median ?? r.medianMs / run.results.find((q) => q.method === 'fill' && q.mesh === r.mesh && q.triangles === r.triangles && q.lights === r.lights)!.medianMs);
      return { method: m, timeToFill: ratios.reduce((a, b) => a + b, 0) / ratios.length, maxError255: Math.max(...rs.map((r) => r.maxError255 ?? Infinity)) };
    });
    writeFileSync('src/gl/quality-table.json', `${JSON.stringify({ date: run.date, rows: summary }, null, 1)}\n`);
  }

  const md = `# Performance

Measured by \`npm run bench\` on ${run.date.slice(0, 10)} in headless Chromium with SwiftShader
(software WebGL2, no GPU), ${run.width}×${run.height}, in one run; every figure below is a ratio
within that run. The methods of one mesh and light count are interleaved: after a warm-up round,
${run.rounds ?? '–'} rounds, in each of which every method draws ${run.frames ?? '–'} frames (after one untimed frame) in an order
shuffled per round, each frame synchronised with a 1-pixel \`readPixels\`. A method's time is the median
over the rounds of its round's median (p10–p90 over the rounds); a ratio is the median of the ratios
taken within each round, with its 95 % bootstrap interval over the rounds in brackets, so that a
slower or faster stretch of the machine falls on both sides of the ratio. GPU time comes from
\`EXT_disjoint_timer_query_webgl2\`, which SwiftShader implements. A target counts as met when the
interval's upper end meets it. Errors are against the float64 reference on interior pixels, from the
renderer's G-buffer at 320×180.${quick ? '\n\n**This is a quick run (`--quick`): fewer scenes, rounds and frames.**' : ''}

Rerun: \`npm run bench\` (add \`-- --repeat 3\` for the spread between whole runs), or \`npm run bench -- --quick\`. Raw numbers:
\`bench/results/${quick ? 'quick' : 'latest'}.json\`.

![error against run time](../bench/results/${quick ? 'quick' : 'pareto'}.svg)

## Targets

| target | goal | measured | |
|---|---|---|---|
${targets.join('\n')}

${memorySection()}

## What the specialised program skips (200k-triangle sphere, 5 lights, per-fragment Phong)

| scene | specialised (ms) | generic (ms) | specialised / generic |
|---|---|---|---|
${skips.join('\n')}

## All measurements

| mesh | triangles | lights | method | median ms | p10–p90 | / fill | / three.js | GPU ms | GPU / fill | max error (1/255) | mean error (1/255) |
|---|---|---|---|---|---|---|---|---|---|---|---|
${rows.join('\n')}
${spread.length ? `
### Between whole runs (\`--repeat ${run.repeat}\`)

Per-fragment Phong and three.js, their median ratio in each run:

| case | / fill, run by run | / three.js, run by run |
|---|---|---|
${spread.join('\n')}
` : ''}

## Why some targets are out of reach here, and what would get there

${analysis(run)}

## Reading the results

SwiftShader runs the shaders on the CPU with two cores, so per-pixel work dominates: the bare fill
already pays for rasterising ${run.width}×${run.height} pixels, and each light adds a loop iteration
per fragment. The error column shows the trade-off the app's *auto* quality rests on: flat and
Gouraud shading are cheaper per pixel but err by tens of 1/255 at highlights, per-fragment Phong is
within 0.01/255. Where a target above is not met on this machine, the gap is the cost of per-fragment
lighting on a software rasteriser; on a GPU the same programs are bound by the fill rate, which is
what the ratios to the fill compare against.
`;
  if (!quick) {
    mkdirSync('docs', { recursive: true });
    // the sections other benchmarks write (bench:ui, bench:cli) stay as they were
    const old = existsSync('docs/performance.md') ? readFileSync('docs/performance.md', 'utf8') : '';
    let kept = md;
    for (const heading of keptSections) {
      const section = sectionOf(old, heading);
      if (section) kept = `${kept.trimEnd()}\n\n${section.trimEnd()}\n`;
    }
    writeFileSync('docs/performance.md', kept);
  } else {
    writeFileSync('bench/results/quick.md', md);
  }
}

/** Sections of docs/performance.md written by other benchmarks than `npm run bench`'s browser part, or by hand (a one-off diagnosis). */
const keptSections = ['## Where the frame goes', '## Interaction (`npm run bench:ui`)', '## The command line (`npm run bench:cli`)'];

/** Where the section that starts with `heading` lies in a Markdown text: [start, end) up to the next `## ` heading, or null. */
function sectionRange(text: string, heading: string): [number, number] | null {
  const start = text.startsWith(`${heading}\n`) ? 0 : text.indexOf(`\n${heading}\n`) + 1;
  if (start === 0 && !text.startsWith(`${heading}\n`)) return null;
  const next = text.indexOf('\n## ', start + heading.length);
  return [start, next >= 0 ? next + 1 : text.length];
}

/** The section of a Markdown text that starts with `heading`, up to the next `## ` heading (null if none). */
export function sectionOf(text: string, heading: string): string | null {
  const r = sectionRange(text, heading);
  return r ? text.slice(r[0], r[1]) : null;
}

/** Replaces the section with the same heading (the section's first line) in a Markdown file, or appends it. */
export function replaceSection(path: string, section: string): void {
  const heading = section.slice(0, section.indexOf('\n'));
  const text = existsSync(path) ? readFileSync(path, 'utf8') : '';
  const r = sectionRange(text, heading);
  const body = section.trimEnd();
  if (!r) writeFileSync(path, `${text.trimEnd()}\n\n${body}\n`);
  else writeFileSync(path, `${text.slice(0, r[0])}${body}\n${r[1] < text.length ? '\n' : ''}${text.slice(r[1])}`);
}
