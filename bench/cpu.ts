/**
 * Throughput of the float64 evaluator: light terms per second, and whether
 * evaluating allocates (counted as garbage collections during the loop: a
 * loop that allocated even a few bytes per term would fill the young
 * generation many times over 10^7 terms).
 */
import { PerformanceObserver } from 'node:perf_hooks';
import { createLightTerm, evaluateLight, type CameraLight, type Material } from '../src/math/lighting';

export async function cpuThroughput(terms = 10_000_000): Promise<{ termsPerSecond: number; gcDuringLoop: number; terms: number }> {
  const out = createLightTerm();
  const material: Material = { ka: [0.1, 0.1, 0.1], kd: [0.8, 0.4, 0.3], ks: [0.5, 0.5, 0.5], n: 32 };
  const lights: CameraLight[] = Array.from({ length: 16 }, (_, i) => ({
    position: [Math.cos(i), 1 + Math.sin(i), 2], Id: [1, 1, 1], Is: [1, 1, 1], attenuation: [1, 0.1, 0.01],
  }));
  const P: [number, number, number] = [0.1, -0.2, -3];
  const N: [number, number, number] = [0, 0, 1];
  const V: [number, number, number] = [0, 0, 1];
  const options = { specular: 'lecture', reflect: 'lecture' } as const;
  // warm up the JIT
  for (let i = 0; i < 200_000; i++) evaluateLight(out, P, N, V, 0, lights[i & 15], material, options);
  let gcs = 0;
  const obs = new PerformanceObserver((list) => { gcs += list.getEntries().length; });
  obs.observe({ entryTypes: ['gc'] });
  await new Promise((r) => setTimeout(r, 50));
  gcs = 0;
  let sink = 0;
  const t0 = process.hrtime.bigint();
  for (let i = 0; i < terms; i++) {
    P[0] = (i & 1023) * 1e-4;
    evaluateLight(out, P, N, V, 0, lights[i & 15], material, options);
    sink += out.specularFactor;
  }
  const seconds = Number(process.hrtime.bigint() - t0) / 1e9;
  await new Promise((r) => setTimeout(r, 50));
  obs.disconnect();
  if (sink === -1) console.log(sink);
  return { termsPerSecond: terms / seconds, gcDuringLoop: gcs, terms };
}
