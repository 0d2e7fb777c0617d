/**
 * Throughput of the float64 evaluator: light terms per second, and whether
 * evaluating allocates (counted as garbage collections during the loop: a
 * loop that allocated even a few bytes per term would fill the young
 * generation many times over 10^7 terms).
 */
import { PerformanceObserver } from 'node:perf_hooks';
import { createLightTerm, evaluateLight, type CameraLight, type Material } from '../src/math/lighting';
import { median } from './stats';

export async function cpuThroughput(terms = 10_000_000, rounds = 9): Promise<{ termsPerSecond: number; range: [number, number]; rounds: number; gcDuringLoop: number; terms: number }> {
  const out = createLightTerm();
  const material: Material = { ka: [0.1, 0.1, 0.1], kd: [0.8, 0.4, 0.3], ks: [0.5, 0.5, 0.5], n: 32 };
  const lights: CameraLight[] = Array.from({ length: 16 }, (_, i) => ({
    position: [Math.cos(i), 1 + Math.sin(i), 2], Id: [1, 1, 1], Is: [1, 1, 1], attenuation: [1, 0.1, 0.01],
  }));
  const P: [number, number, number] = [0.1, -0.2, -3];
  const N: [number, number, number] = [0, 0, 1];
  const V: [number, number, number] = [0, 0, 1];
  const options = { specular: 'lecture', reflect: 'lecture' } as const;
  // Warm up the JIT through the measured function itself, with pauses: V8 optimises on a
  // background thread, and a loop measured while that is under way ran at whichever code was
  // ready when it was entered (a loop compiled on the stack around a not yet optimised
  // evaluateLight): one process in two at about 60 % of the speed of the other.
  for (let i = 0; i < 8; i++) {
    runTerms(100_000, out, P, N, V, lights, material, options);
    await new Promise((r) => setTimeout(r, 20));
  }
  let gcs = 0;
  const obs = new PerformanceObserver((list) => { gcs += list.getEntries().length; });
  obs.observe({ entryTypes: ['gc'] });
  await new Promise((r) => setTimeout(r, 50));
  gcs = 0;
  // in rounds with pauses between them, so that the spread is reported (this machine's speed
  // changes by up to 1.7× from one minute to the next, for old and new code alike); the median counts
  const perRound = Math.ceil(terms / rounds);
  const rates: number[] = [];
  let sink = 0;
  for (let round = 0; round < rounds; round++) {
    const t0 = process.hrtime.bigint();
    sink += runTerms(perRound, out, P, N, V, lights, material, options);
    rates.push(perRound / (Number(process.hrtime.bigint() - t0) / 1e9));
    await new Promise((r) => setTimeout(r, 200));
  }
  await new Promise((r) => setTimeout(r, 50));
  obs.disconnect();
  if (sink === -1) console.log(sink);
  return { termsPerSecond: median(rates), range: [Math.min(...rates), Math.max(...rates)], rounds, gcDuringLoop: gcs, terms: perRound * rounds };
}

function runTerms(
  terms: number, out: ReturnType<typeof createLightTerm>, P: [number, number, number], N: readonly number[], V: readonly number[],
  lights: readonly CameraLight[], material: Material, options: { specular: 'lecture'; reflect: 'lecture' },
): number {
  // The sink that keeps the work from being optimised away is a Float64Array slot: a plain
  // `let sink = 0; sink += x` loop variable was boxed by V8 on every iteration (a 16-byte heap
  // number per term, found with the sampling heap profiler), which is what the earlier reports
  // of ~20 GCs per 10^7 terms measured. The evaluator itself allocates nothing.
  const sink = new Float64Array(1);
  for (let i = 0; i < terms; i++) {
    P[0] = (i & 1023) * 1e-4;
    evaluateLight(out, P, N as [number, number, number], V as [number, number, number], 0, lights[i & 15], material, options);
    sink[0] += out.specularFactor;
  }
  return sink[0];
}
