/**
 * Throughput of the float64 evaluator: light terms per second, and whether
 * evaluating allocates (counted as garbage collections during the loop: a
 * loop that allocated even a few bytes per term would fill the young
 * generation many times over 10^7 terms).
 */
import { PerformanceObserver } from 'node:perf_hooks';
import { createLightTerm, evaluateLight, type CameraLight, type Material } from '../src/math/lighting';
import { median } from './stats';

export async function cpuThroughput(terms = 10_000_000, rounds = 9): Promise<{ termsPerSecond: number; range: [number, number]; rounds: number; gcDuringLoop: number; terms: number; flatTermsPerSecond: number; ofFlat: number; ofFlatRange: [number, number] }> {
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
  // Short calls first, so that the whole of runTerms (its return too) has type feedback before
  // it is optimised: a loop optimised on the stack during its first long call had none for the
  // code after the loop, was thrown away when that code ran, and the rounds then ran in whichever
  // tier V8 had got to (measured: about 11 against 18 M terms/s, from one process to the next).
  for (let i = 0; i < 400; i++) {
    runTerms(250, out, P, N, V, lights, material, options);
    flatTerms(250, flatLights, flatOut);
  }
  for (let i = 0; i < 8; i++) {
    runTerms(100_000, out, P, N, V, lights, material, options);
    flatTerms(100_000, flatLights, flatOut);
    await new Promise((r) => setTimeout(r, 20));
  }
  let gcs = 0;
  const obs = new PerformanceObserver((list) => { gcs += list.getEntries().length; });
  obs.observe({ entryTypes: ['gc'] });
  await new Promise((r) => setTimeout(r, 50));
  gcs = 0;
  // in rounds with pauses between them, so that the spread is reported (this machine's speed
  // changes by up to 1.7× from one minute to the next, for old and new code alike); the median counts
  // Each round also times the flat loop (below), in alternating order: this machine runs for
  // minutes at a time at about 0.55 of its speed, flat loop and evaluator alike, and the ratio of
  // the two in the same round tells slower code from a slower machine.
  const perRound = Math.ceil(terms / rounds);
  const rates: number[] = [], flatRates: number[] = [], ofFlat: number[] = [];
  let sink = 0;
  const timed = (run: () => number) => {
    const t0 = process.hrtime.bigint();
    sink += run();
    return perRound / (Number(process.hrtime.bigint() - t0) / 1e9);
  };
  for (let round = 0; round < rounds; round++) {
    let rate = 0, flat = 0;
    for (const which of round % 2 ? ['flat', 'evaluator'] : ['evaluator', 'flat']) {
      if (which === 'flat') flat = timed(() => flatTerms(perRound, flatLights, flatOut));
      else rate = timed(() => runTerms(perRound, out, P, N, V, lights, material, options));
      await new Promise((r) => setTimeout(r, 100));
    }
    rates.push(rate);
    flatRates.push(flat);
    ofFlat.push(rate / flat);
  }
  await new Promise((r) => setTimeout(r, 50));
  obs.disconnect();
  if (sink === -1) console.log(sink);
  return {
    termsPerSecond: median(rates), range: [Math.min(...rates), Math.max(...rates)], rounds, gcDuringLoop: gcs, terms: perRound * rounds,
    flatTermsPerSecond: median(flatRates), ofFlat: median(ofFlat), ofFlatRange: [Math.min(...ofFlat), Math.max(...ofFlat)],
  };
}

/** The benchmark's 16 lights for the flat loop: position, I_d, I_s and (c1, c2, c3), 12 numbers each. */
const flatLights = new Float64Array(16 * 12);
for (let i = 0; i < 16; i++) flatLights.set([Math.cos(i), 1 + Math.sin(i), 2, 1, 1, 1, 1, 1, 1, 1, 0.1, 0.01], i * 12);
const flatOut = new Float64Array(2);
/** N and V, as in the evaluator's loop */
const normalAndEye = new Float64Array([0, 0, 1, 0, 0, 1]);

/**
 * The same light term at the same points, as a flat loop over typed arrays: f_att, max(0, N·L)
 * and max(0, R·V)^32 by squaring, without the degenerate cases, the flags and the result object.
 * Not the app's code: the machine's ceiling for this arithmetic in JavaScript, the yardstick the
 * evaluator's rate is divided by.
 */
function flatTerms(terms: number, lightData: Float64Array, result: Float64Array): number {
  const sink = new Float64Array(1);
  for (let i = 0; i < terms; i++) {
    const o = (i & 15) * 12;
    let lx = lightData[o] - (i & 1023) * 1e-4, ly = lightData[o + 1] + 0.2, lz = lightData[o + 2] + 3;
    const d = Math.sqrt(lx * lx + ly * ly + lz * lz);
    lx /= d; ly /= d; lz /= d;
    const denominator = lightData[o + 9] + lightData[o + 10] * d + lightData[o + 11] * d * d;
    const fatt = denominator > 0 ? Math.min(1, 1 / denominator) : 1;
    const nx = normalAndEye[0], ny = normalAndEye[1], nz = normalAndEye[2];
    const NdotL = nx * lx + ny * ly + nz * lz;
    const rx = 2 * NdotL * nx - lx, ry = 2 * NdotL * ny - ly, rz = 2 * NdotL * nz - lz;
    const RdotV = rx * normalAndEye[3] + ry * normalAndEye[4] + rz * normalAndEye[5];
    let c = RdotV > 0 ? RdotV : 0, power = 1, e = 32;
    for (;;) { if (e & 1) power *= c; e >>= 1; if (!e) break; c *= c; }
    result[0] = fatt * Math.max(0, NdotL);
    result[1] = fatt * power;
    sink[0] += result[1];
  }
  return sink[0];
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
