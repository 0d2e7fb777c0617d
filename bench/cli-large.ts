/**
 * The solver and the streamed writer alone, past the scene file's limit:
 * 10⁶ points × 16 lights (about 9.5 GB of JSON) solved and written to
 * standard output, as `phong-lab solve` writes them. Run by bench/cli.ts in a
 * process of its own, with standard output going to /dev/null; it prints its
 * time and peak resident memory to standard error as one JSON line.
 *
 * The scene is checked as a file of 10³ points would be, then given 10⁶
 * points in memory: no file of 10⁶ points fits the 50 MB limit, but the
 * claim tested here is about the output, which does not depend on how the
 * points came in.
 */
import { writeAll } from '../src/cli/io';
import { writeSolutionJson } from '../src/cli/main';
import { parseSceneText } from '../src/scene/validate';
import { benchScene } from './cli';

const points = Number(process.argv[2] ?? 1e6), lights = Number(process.argv[3] ?? 16);
const parsed = parseSceneText(benchScene(1000, lights));
if (!parsed.ok) throw new Error(JSON.stringify(parsed.problems));
const scene = parsed.scene;
scene.points = Array.from({ length: points }, (_, i) => {
  const t = i / points, u = t * 2 * Math.PI * 37;
  const z = 1 - 2 * t, r = Math.sqrt(1 - z * z);
  const p: [number, number, number] = [r * Math.cos(u), r * Math.sin(u), z];
  return { position: p, normal: [...p] as [number, number, number] };
});
const t0 = process.hrtime.bigint();
let bytes = 0;
writeSolutionJson(scene, (text) => {
  bytes += Buffer.byteLength(text);
  writeAll(1, text);
});
const seconds = Number(process.hrtime.bigint() - t0) / 1e9;
process.stderr.write(`${JSON.stringify({ points, lights, seconds, bytes, maxRssMB: process.resourceUsage().maxRSS / 1024 })}\n`);
