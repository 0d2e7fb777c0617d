/**
 * Wavefront OBJ reader: positions (`v`), normals (`vn`) and faces (`f`) with
 * any polygon size (fan-triangulated) and every index form (`v`, `v/vt`,
 * `v//vn`, `v/vt/vn`, negative = relative). Other statements (groups,
 * materials, texture coordinates, lines) are skipped. Missing normals are
 * computed from the faces (area-weighted). The mesh comes centred and scaled
 * to radius 1, done in float64 before float32 (fitPositions).
 *
 * Every problem is reported with its line number; a bad file yields no mesh,
 * so the caller keeps the one it had.
 */
import { boundingSphere, type Mesh } from './types';

export { fitToUnitSphere } from './types';

export interface ObjProblem {
  line: number;
  message: string;
}

export type ObjResult =
  | {
      ok: true;
      /** positions centred and scaled to radius 1 (in float64, then stored as float32): p_file = fit.center + p / fit.scale */
      mesh: Mesh;
      triangles: number;
      computedNormals: boolean;
      fit: { center: [number, number, number]; scale: number };
    }
  | { ok: false; problems: ObjProblem[] };

export const objLimits = { maxTriangles: 2_000_000, maxProblems: 20, maxCoordinate: 1e30 } as const;

const numberToken = /^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/;
const nonFiniteToken = /^[-+]?(inf(inity)?|nan)$/i;

function fail(problems: ObjProblem[]): ObjResult {
  return { ok: false, problems };
}

/**
 * `onProgress` (optional) is told the fraction of the text read so far, every
 * 65 536 lines: the app's import worker turns it into its progress bar.
 *
 * One function on purpose: it is a single pass over files of up to 2·10⁶
 * triangles, and its line loop keeps the counts, the limit and the arrays in
 * locals (helpers per line cost measurably at that size).
 */
export function parseObj(text: string, maxTriangles: number = objLimits.maxTriangles, onProgress?: (fraction: number) => void): ObjResult {
  if (text.includes('\u0000')) return fail([{ line: 1, message: 'this is a binary file, not a text OBJ file' }]);
  const positions: number[] = [];
  const normals: number[] = [];
  // faces as flat lists of (position index, normal index or −1), with the line they came from
  const corners: number[] = [];
  const faceStarts: number[] = [];
  const faceLines: number[] = [];
  const problems: ObjProblem[] = [];
  let triangles = 0;
  let statements = 0;
  const report = (line: number, message: string) => {
    if (problems.length < objLimits.maxProblems) problems.push({ line, message });
  };

  let lineNo = 0;
  let start = 0;
  while (start <= text.length) {
    let end = text.indexOf('\n', start);
    if (end === -1) end = text.length;
    lineNo++;
    if (onProgress && (lineNo & 0xffff) === 0) onProgress(start / text.length);
    const raw = text.slice(start, end);
    start = end + 1;
    const hash = raw.indexOf('#');
    const line = (hash >= 0 ? raw.slice(0, hash) : raw).trim();
    if (line === '') {
      if (end === text.length) break;
      continue;
    }
    const parts = line.split(/\s+/);
    const keyword = parts[0];
    if (keyword === 'v' || keyword === 'vn') {
      statements++;
      if (parts.length < 4) {
        report(lineNo, `"${keyword}" needs 3 numbers, got ${parts.length - 1}`);
        continue;
      }
      const tokens = parts.slice(1, 4);
      if (tokens.some((t) => nonFiniteToken.test(t))) {
        report(lineNo, `"${keyword}" has a coordinate that is not finite: "${tokens.join(' ')}"`);
        continue;
      }
      if (!tokens.every((t) => numberToken.test(t))) {
        report(lineNo, `"${keyword}" needs 3 numbers, got "${tokens.join(' ').slice(0, 60)}"`);
        continue;
      }
      const xyz = tokens.map(Number);
      if (xyz.some((x) => !Number.isFinite(x))) {
        report(lineNo, `"${keyword}" has a coordinate that is not finite: "${tokens.join(' ')}"`);
        continue;
      }
      // the GPU stores coordinates as float32: keep well inside its range
      if (xyz.some((x) => Math.abs(x) > objLimits.maxCoordinate)) {
        report(lineNo, `"${keyword}" has a coordinate beyond ±${objLimits.maxCoordinate} (the GPU's float32 range): "${tokens.join(' ').slice(0, 60)}"`);
        continue;
      }
      (keyword === 'v' ? positions : normals).push(xyz[0], xyz[1], xyz[2]);
    } else if (keyword === 'f') {
      statements++;
      const count = parts.length - 1;
      if (count < 3) {
        report(lineNo, `a face needs at least 3 vertices, got ${count}`);
        continue;
      }
      triangles += count - 2;
      if (triangles > maxTriangles) {
        return fail([{ line: lineNo, message: `the mesh has more than ${maxTriangles.toLocaleString('en')} triangles (the limit)` }]);
      }
      const vCount = positions.length / 3, nCount = normals.length / 3;
      const faceCorners: number[] = [];
      let ok = true;
      for (let k = 1; k <= count && ok; k++) {
        const fields = parts[k].split('/');
        const resolve = (field: string, available: number, what: string): number | null => {
          if (!/^-?\d+$/.test(field)) {
            report(lineNo, `face vertex "${parts[k]}": ${what} index "${field}" is not a whole number`);
            return null;
          }
          const i = Number(field);
          if (i === 0) {
            report(lineNo, `face vertex "${parts[k]}": ${what} indices start at 1, got 0`);
            return null;
          }
          const index = i > 0 ? i - 1 : available + i;
          if (index < 0 || index >= available) {
            report(lineNo, `face vertex "${parts[k]}": ${what} index ${i} is out of range (${available === 0 ? `no ${what}s defined yet` : `1 to ${available}, or -1 to -${available}`})`);
            return null;
          }
          return index;
        };
        if (fields.length > 3 || fields[0] === '') {
          report(lineNo, `face vertex "${parts[k]}" is malformed (expected v, v/vt, v//vn or v/vt/vn)`);
          ok = false;
          break;
        }
        const vi = resolve(fields[0], vCount, 'vertex');
        let ni = -1;
        if (fields.length === 3 && fields[2] !== '') {
          const r = resolve(fields[2], nCount, 'normal');
          if (r === null) ok = false;
          else ni = r;
        }
        if (vi === null) ok = false;
        else faceCorners.push(vi, ni);
      }
      if (!ok) continue;
      faceStarts.push(corners.length);
      faceLines.push(lineNo);
      // a loop, not push(...faceCorners): one polygon may have 10⁶ corners, beyond the engine's argument limit
      for (let k = 0; k < faceCorners.length; k++) corners.push(faceCorners[k]);
    } else if (/^(vt|vp|o|g|s|usemtl|mtllib|l|p|cstype|deg|curv|surf|parm|end|bevel|c_interp|d_interp|lod|shadow_obj|trace_obj)$/.test(keyword)) {
      statements++;
    } else {
      report(lineNo, `unknown statement "${keyword.slice(0, 20)}"`);
      if (statements === 0 && lineNo >= 5) {
        return fail([{ line: 1, message: 'this does not look like an OBJ file (no v, vn or f statements in its first lines)' }]);
      }
    }
    if (end === text.length) break;
  }

  if (problems.length) return fail(problems);
  if (positions.length === 0 || faceStarts.length === 0) {
    return fail([{ line: lineNo, message: positions.length === 0 ? 'no vertices ("v" lines) found: is this an OBJ file?' : 'no faces ("f" lines) found' }]);
  }

  // conditioned in float64 before anything is computed or stored as float32: centred on the bounding box and
  // scaled to radius 1, so that coordinates of 1e-50, or a shape 1e8 away from the origin, keep their shape
  // (in float32 they would underflow to 0 or round to steps of 8)
  const fit = fitPositions(positions);

  // triangulate as fans and check areas (float64)
  const tri: number[] = []; // corner offsets into `corners`
  faceStarts.forEach((s, f) => {
    const endCorner = f + 1 < faceStarts.length ? faceStarts[f + 1] : corners.length;
    const n = (endCorner - s) / 2;
    for (let k = 1; k + 1 < n; k++) {
      const a = corners[s] * 3, b = corners[s + 2 * k] * 3, c = corners[s + 2 * k + 2] * 3;
      const e1 = [positions[b] - positions[a], positions[b + 1] - positions[a + 1], positions[b + 2] - positions[a + 2]];
      const e2 = [positions[c] - positions[a], positions[c + 1] - positions[a + 1], positions[c + 2] - positions[a + 2]];
      const cr = Math.hypot(e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]);
      if (!(cr > 1e-14 * Math.hypot(...e1) * Math.hypot(...e2))) {
        report(faceLines[f], n === 3 ? 'the face has zero area (its vertices lie on one line or coincide)' : `triangle ${k} of this ${n}-sided face has zero area`);
        continue;
      }
      tri.push(s, s + 2 * k, s + 2 * k + 2);
    }
  });
  if (problems.length) return fail(problems);

  // computed normals for corners without one: area-weighted per position
  let computedNormals = false;
  let smooth: Float64Array | null = null;
  for (let i = 1; i < corners.length; i += 2) if (corners[i] < 0) computedNormals = true;
  if (computedNormals) {
    smooth = new Float64Array(positions.length);
    for (let t = 0; t < tri.length; t += 3) {
      const a = corners[tri[t]] * 3, b = corners[tri[t + 1]] * 3, c = corners[tri[t + 2]] * 3;
      const e1 = [positions[b] - positions[a], positions[b + 1] - positions[a + 1], positions[b + 2] - positions[a + 2]];
      const e2 = [positions[c] - positions[a], positions[c + 1] - positions[a + 1], positions[c + 2] - positions[a + 2]];
      const n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
      for (const v of [a, b, c]) for (let k = 0; k < 3; k++) smooth[v + k] += n[k];
    }
  }

  // one mesh vertex per distinct (position, normal) pair
  const map = new Map<number, number>();
  const outP: number[] = [];
  const outN: number[] = [];
  const indices = new Uint32Array(tri.length);
  const nCount = normals.length / 3;
  for (let t = 0; t < tri.length; t++) {
    const corner = tri[t];
    const vi = corners[corner], ni = corners[corner + 1];
    const key = vi * (nCount + 1) + (ni + 1);
    let index = map.get(key);
    if (index === undefined) {
      index = outP.length / 3;
      map.set(key, index);
      outP.push(positions[vi * 3], positions[vi * 3 + 1], positions[vi * 3 + 2]);
      if (ni >= 0) outN.push(normals[ni * 3], normals[ni * 3 + 1], normals[ni * 3 + 2]);
      else outN.push(smooth![vi * 3], smooth![vi * 3 + 1], smooth![vi * 3 + 2]);
    }
    indices[t] = index;
  }
  // normals: scale each to unit length in float64 (zero stays zero: degenerate-normal)
  for (let i = 0; i < outN.length; i += 3) {
    const m = Math.max(Math.abs(outN[i]), Math.abs(outN[i + 1]), Math.abs(outN[i + 2]));
    if (m === 0) continue;
    const x = outN[i] / m, y = outN[i + 1] / m, z = outN[i + 2] / m;
    const l = Math.hypot(x, y, z);
    outN[i] = x / l; outN[i + 1] = y / l; outN[i + 2] = z / l;
  }
  return { ok: true, mesh: { positions: Float32Array.from(outP), normals: Float32Array.from(outN), indices }, triangles: tri.length / 3, computedNormals, fit };
}

/**
 * Moves and scales positions (x, y, z, …; in place, float64) so that their
 * bounding box is centred on the origin and the farthest lies at distance 1.
 * Returns what was done: p_file = center + p / scale.
 */
function fitPositions(p: number[]): { center: [number, number, number]; scale: number } {
  const { center, radius: r } = boundingSphere(p);
  const scale = r > 0 && Number.isFinite(1 / r) ? 1 / r : 1;
  for (let i = 0; i < p.length; i += 3) for (let k = 0; k < 3; k++) p[i + k] = (p[i + k] - center[k]) * scale;
  return { center, scale };
}

