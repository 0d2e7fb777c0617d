/**
 * `npm run bench:cli` (and the end of `npm run bench`): how `phong-lab solve`
 * scales with the number of points and lights, through the real binary.
 *
 * Every case is a scene file of N points (10³ … 10⁵, the limit) and L lights (1, 16),
 * solved with standard output going to /dev/null (the JSON is formatted and
 * written all the same). The cases run interleaved: each round runs every
 * case once, in an order shuffled per round, so that a slow minute of the
 * machine does not fall on one case. Reported per case: the median wall
 * time with its range over the rounds, the time per point·light, and the
 * peak resident memory (VmHWM, read from /proc while the process runs).
 * The output's size is counted once per case in a separate run of 10³
 * points, scaled by N.
 *
 * Writes bench/results/cli.json and the "command line" section of
 * docs/performance.md. `--quick`: 10³ and 10⁴ points, 2 rounds.
 */
import { spawn } from 'node:child_process';
import { closeSync, mkdtempSync, openSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { limits } from '../src/scene/types';
import { replaceSection } from './report';

export interface CliCase {
  points: number;
  lights: number;
}

export interface CliResult extends CliCase {
  /** wall seconds of each round, in round order */
  seconds: number[];
  medianSeconds: number;
  /** median seconds per point and light, after the start-up time is taken off */
  microsecondsPerPointLight: number;
  /** the largest peak resident memory over the rounds, MB */
  peakMB: number;
  /** bytes of JSON the case writes (from 10³ points, scaled) */
  outputBytes: number;
}

const binary = join(import.meta.dirname, '..', 'bin', 'phong-lab.mjs');

/** A scene of `points` points (compact JSON, so that 10⁶ fit the 50 MB limit) and `lights` lights. */
export function benchScene(points: number, lights: number): string {
  const list = Array.from({ length: lights }, (_, i) => {
    const a = (2 * Math.PI * i) / lights;
    return `{"position":[${(3 * Math.cos(a)).toFixed(3)},2,${(3 * Math.sin(a)).toFixed(3)}],"Id":[1,1,1],"Is":[1,1,1],"attenuation":[1,0.05,0.01]}`;
  });
  const parts: string[] = [];
  for (let i = 0; i < points; i++) {
    const t = i / points, u = t * 2 * Math.PI * 37;
    const z = 1 - 2 * t, r = Math.sqrt(1 - z * z);
    const x = (r * Math.cos(u)).toFixed(4), y = (r * Math.sin(u)).toFixed(4), zz = z.toFixed(4);
    parts.push(`{"position":[${x},${y},${zz}],"normal":[${x},${y},${zz}]}`);
  }
  return `{"ambient":[0.1,0.1,0.1],"material":{"ka":[1,1,1],"kd":[0.6,0.5,0.4],"ks":[0.5,0.5,0.5],"n":32},"lights":[${list.join(',')}],"camera":{"eye":[0,0,4],"target":[0,0,0],"up":[0,1,0]},"points":[${parts.join(',')}]}`;
}

/** One run of the binary: wall seconds and the peak resident memory (MB); stdout to `out` (a file descriptor) or counted. */
function solveOnce(file: string, count: boolean): Promise<{ seconds: number; peakMB: number; bytes: number }> {
  return new Promise((resolve, reject) => {
    const devNull = count ? -1 : openSync('/dev/null', 'w');
    const t0 = process.hrtime.bigint();
    const child = spawn(process.execPath, [binary, 'solve', file], { stdio: ['ignore', count ? 'pipe' : devNull, 'pipe'] });
    let bytes = 0, peak = 0, stderr = '';
    child.stdout?.on('data', (b: Buffer) => { bytes += b.length; });
    child.stderr?.on('data', (b: Buffer) => { stderr += b.toString(); });
    const sample = () => {
      try {
        const m = /VmHWM:\s+(\d+) kB/.exec(readFileSync(`/proc/${child.pid}/status`, 'utf8'));
        if (m) peak = Math.max(peak, Number(m[1]) / 1024);
      } catch { /* the process has ended */ }
    };
    const timer = setInterval(sample, 20);
    child.on('error', reject);
    child.on('exit', (code) => {
      const seconds = Number(process.hrtime.bigint() - t0) / 1e9;
      clearInterval(timer);
      if (devNull >= 0) closeSync(devNull);
      if (code !== 0) reject(new Error(`phong-lab solve exited with ${code}: ${stderr.slice(0, 300)}`));
      else resolve({ seconds, peakMB: peak, bytes });
    });
  });
}

const median = (xs: number[]) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};

function shuffle<T>(xs: T[], seed: number): T[] {
  const a = [...xs];
  let s = seed;
  for (let i = a.length - 1; i > 0; i--) {
    s = (Math.imul(s, 1664525) + 1013904223) >>> 0;
    const j = s % (i + 1);
    [a[i], a[j]] = [a[j], a[i]];
  }
  return a;
}

/** The in-memory case past the file limit (bench/cli-large.ts): one run, its own time, bytes and peak memory. */
export interface CliLarge {
  points: number;
  lights: number;
  seconds: number;
  bytes: number;
  maxRssMB: number;
}

function solveLarge(points: number, lights: number): Promise<CliLarge> {
  return new Promise((resolve, reject) => {
    const devNull = openSync('/dev/null', 'w');
    const child = spawn(process.execPath, ['--import', 'tsx', join(import.meta.dirname, 'cli-large.ts'), String(points), String(lights)], { stdio: ['ignore', devNull, 'pipe'] });
    let stderr = '';
    child.stderr?.on('data', (b: Buffer) => { stderr += b.toString(); });
    child.on('error', reject);
    child.on('exit', (code) => {
      closeSync(devNull);
      const line = stderr.trim().split('\n').pop() ?? '';
      if (code !== 0) reject(new Error(`bench/cli-large.ts exited with ${code}: ${stderr.slice(0, 300)}`));
      else resolve(JSON.parse(line) as CliLarge);
    });
  });
}

export async function cliBench(quick: boolean): Promise<{ startupSeconds: number; results: CliResult[]; rounds: number; large?: CliLarge }> {
  const dir = mkdtempSync(join(tmpdir(), 'phong-lab-cli-bench-'));
  try {
    // 10⁶ points do not fit a scene file: at about 68 bytes a point (four decimals) they are 68 MB, over the 50 MB limit
    const sizes = quick ? [1e3, 1e4] : [1e3, 1e4, 1e5].filter((n) => n <= limits.maxPoints);
    const lightCounts = [1, 16];
    const rounds = quick ? 2 : 3;
    const cases: CliCase[] = sizes.flatMap((points) => lightCounts.map((lights) => ({ points, lights })));
    const files = new Map<string, string>();
    const key = (c: CliCase) => `${c.points}x${c.lights}`;
    for (const c of [...cases, { points: 1, lights: 1 }, ...lightCounts.map((lights) => ({ points: 1000, lights }))]) {
      if (files.has(key(c))) continue;
      const file = join(dir, `${key(c)}.json`);
      writeFileSync(file, benchScene(c.points, c.lights));
      files.set(key(c), file);
    }
    // bytes of output per point, per light count (a counted run of 10³ points)
    const bytesPerPoint = new Map<number, number>();
    for (const lights of lightCounts) bytesPerPoint.set(lights, (await solveOnce(files.get(`1000x${lights}`)!, true)).bytes / 1000);
    const times = new Map<string, number[]>(), peaks = new Map<string, number>();
    const startup: number[] = [];
    for (let round = 0; round < rounds; round++) {
      // the start-up (tsx compiling the CLI, one point) is a case of each round too
      for (const c of shuffle([...cases, { points: 1, lights: 1 }], round + 1)) {
        const r = await solveOnce(files.get(key(c))!, false);
        if (c.points === 1) {
          startup.push(r.seconds);
          continue;
        }
        times.set(key(c), [...(times.get(key(c)) ?? []), r.seconds]);
        peaks.set(key(c), Math.max(peaks.get(key(c)) ?? 0, r.peakMB));
        console.log(`round ${round + 1}/${rounds}: ${c.points} points × ${c.lights} lights: ${r.seconds.toFixed(2)} s, peak ${r.peakMB.toFixed(0)} MB`);
      }
    }
    const startupSeconds = median(startup);
    const results = cases.map((c): CliResult => {
      const seconds = times.get(key(c))!;
      const m = median(seconds);
      return {
        ...c, seconds, medianSeconds: m,
        microsecondsPerPointLight: (Math.max(0, m - startupSeconds) / (c.points * c.lights)) * 1e6,
        peakMB: peaks.get(key(c))!,
        outputBytes: Math.round(bytesPerPoint.get(c.lights)! * c.points),
      };
    });
    // past the file limit, once: the solver and the streamed writer for 10⁶ points × 16 lights (minutes)
    let large: CliLarge | undefined;
    if (!quick && !process.argv.includes('--no-large')) {
      large = await solveLarge(1e6, limits.maxLights);
      console.log(`in memory: ${large.points} points × ${large.lights} lights: ${large.seconds.toFixed(1)} s, ${size(large.bytes)}, peak ${large.maxRssMB.toFixed(0)} MB`);
    }
    return { startupSeconds, results, rounds, large };
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

const fmt = (x: number, d = 2) => x.toFixed(d);
const size = (bytes: number) => (bytes >= 1e9 ? `${fmt(bytes / 1e9, 1)} GB` : `${fmt(bytes / 1e6, bytes >= 1e7 ? 0 : 1)} MB`);

export function cliSection(run: { date: string; startupSeconds: number; results: CliResult[]; rounds: number; large?: CliLarge }): string {
  const large = run.large;
  const sameLights = large ? run.results.filter((r) => r.lights === large.lights).sort((a, b) => b.points - a.points)[0] : undefined;
  const largeText = large
    ? ` Past the file limit, the solver and the streamed writer alone (\`bench/cli-large.ts\`: the scene checked as a file, then given its points in memory, one run): ${large.points.toLocaleString('en')} points × ${large.lights} lights wrote ${size(large.bytes)} of JSON in ${fmt(large.seconds, 0)} s with a peak of ${fmt(large.maxRssMB, 0)} MB resident, ${fmt((large.seconds / (large.points * large.lights)) * 1e6)} µs per point·light${sameLights ? ` (the CLI at ${sameLights.points.toLocaleString('en')} points: ${fmt(sameLights.microsecondsPerPointLight)})` : ''}.`
    : '';
  const rows = [...run.results].sort((a, b) => a.lights - b.lights || a.points - b.points).map((r) => {
    const lo = Math.min(...r.seconds), hi = Math.max(...r.seconds);
    const spread = r.seconds.length > 1 ? `(${fmt(lo)}–${fmt(hi)})` : '(one run)';
    return `| ${r.points.toLocaleString('en')} | ${r.lights} | ${fmt(r.medianSeconds)} s ${spread} | ${fmt(r.microsecondsPerPointLight)} | ${fmt(r.peakMB, 0)} MB | ${size(r.outputBytes)} |`;
  });
  // linearity: from the second-largest to the largest size of each light count, the time after start-up against the points
  const notes: string[] = [];
  for (const lights of [...new Set(run.results.map((r) => r.lights))]) {
    const rs = run.results.filter((r) => r.lights === lights).sort((a, b) => a.points - b.points);
    if (rs.length < 2) continue;
    const a = rs[rs.length - 2], b = rs[rs.length - 1];
    const work = (r: CliResult) => Math.max(1e-9, r.medianSeconds - run.startupSeconds);
    notes.push(`with ${lights} light${lights > 1 ? 's' : ''}, ${fmt(b.points / a.points, 0)}× the points (${a.points.toLocaleString('en')} → ${b.points.toLocaleString('en')}) took ${fmt(work(b) / work(a), 1)}× the time after start-up, and the peak memory went from ${fmt(a.peakMB, 0)} to ${fmt(b.peakMB, 0)} MB while the output grew from ${size(a.outputBytes)} to ${size(b.outputBytes)}`);
  }
  return [
    '## The command line (`npm run bench:cli`)',
    '',
    `Measured on ${run.date.slice(0, 10)}: \`phong-lab solve scene.json > /dev/null\` through the real binary (tsx, Node ${process.versions.node}), ${run.rounds} rounds with every case in each round, the order shuffled per round. Time is wall time (median, range over the rounds in brackets); µs per point·light after the start-up (${fmt(run.startupSeconds)} s for one point: Node, tsx compiling the CLI) is taken off; peak memory is VmHWM read from /proc while the process runs; the output's size is counted from a run of 10³ points and scaled. Scene files hold at most ${limits.maxPoints.toLocaleString('en')} points and ${limits.maxLights} lights.`,
    '',
    'Rerun: `npm run bench:cli` (a smaller set: `-- --quick`). Raw numbers: `bench/results/cli.json`.',
    '',
    '| points | lights | time | µs per point·light | peak memory | JSON written |',
    '|---|---|---|---|---|---|',
    ...rows,
    '',
    `What the table says: ${notes.join('; ')}. The time grows linearly once the JIT has warmed up (the small cases pay for the warm-up, which is why their time per point·light is higher). The memory grows with the input, not with the output: the parsed and checked scene of 10⁵ points is held (about 1.5 kB a point), while the result is written point by point in 64 KiB pieces (\`writeSolutionJson\`). 10⁶ points do not fit a scene file: at about 68 bytes a point they would be 68 MB, over the 50 MB limit.${largeText}`,
    '',
  ].join('\n');
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  const quick = process.argv.includes('--quick');
  // --report: the section again from the last run's numbers, without measuring
  const run = process.argv.includes('--report')
    ? JSON.parse(readFileSync('bench/results/cli.json', 'utf8')) as { date: string; startupSeconds: number; results: CliResult[]; rounds: number; large?: CliLarge }
    : { date: new Date().toISOString(), ...(await cliBench(quick)) };
  if (!quick) {
    writeFileSync('bench/results/cli.json', `${JSON.stringify(run, null, 1)}\n`);
    replaceSection('docs/performance.md', cliSection(run));
  }
  console.log(cliSection(run));
}
