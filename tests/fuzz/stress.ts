/**
 * Adversarial cases through the float64 core: random and crafted N, L, V,
 * positions from 1e-30 to 1e30, lights and eyes at the point, n = 0 and
 * 10000, N·L at ±0 and ±1e-17, zero and non-finite vectors, singular,
 * nearly singular and mirroring model matrices, zero attenuation
 * denominators. Every output must be finite and within its range, every
 * flag right; the two R formulas must agree to 1e-12 where R is defined.
 */
import { createPointShading, Flags, shade, type CameraLight, type LightingOptions } from '../../src/math/lighting';
import { mat3TransformVec3, normalMatrixDirection } from '../../src/math/mat4';
import { reflectGLSLFromL, reflectLecture } from '../../src/math/reflect';
import { mulberry32 } from '../../src/lesson/random';

export interface StressReport {
  cases: number;
  failures: string[];
  worstReflectDisagreement: { value: number; case: string };
  worstUnitError: { value: number; case: string };
  flagCounts: Record<string, number>;
}

export function runStress(count: number, seed = 1): StressReport {
  const rnd = mulberry32(seed);
  const failures: string[] = [];
  const fail = (i: number, what: string) => {
    if (failures.length < 20) failures.push(`case ${i}: ${what}`);
  };
  const scales = [1e-30, 1e-17, 1e-8, 1, 1e8, 1e17, 1e30];
  const pick = <T>(xs: readonly T[]) => xs[Math.floor(rnd() * xs.length)];
  const dir = (): [number, number, number] => {
    const z = 2 * rnd() - 1, a = 2 * Math.PI * rnd(), r = Math.sqrt(1 - z * z);
    return [r * Math.cos(a), r * Math.sin(a), z];
  };
  const worstR = { value: 0, case: '' };
  const worstUnit = { value: 0, case: '' };
  const flagCounts: Record<string, number> = { degenerateNormal: 0, lightAtPoint: 0, eyeAtPoint: 0, specularBehindSurface: 0, overexposed: 0 };
  const shading = createPointShading(2);
  const nm = new Array<number>(9).fill(0);
  const Rl: [number, number, number] = [0, 0, 0], Rg: [number, number, number] = [0, 0, 0];

  for (let i = 0; i < count; i++) {
    const kind = i % 10;
    const k = pick(scales);
    const P = dir().map((x) => x * k * (0.5 + rnd())) as [number, number, number];
    let N = dir();
    let expectDegenerate = false, expectEye = false;
    const expectLightAt = [false, false];
    const lights: CameraLight[] = [0, 1].map(() => ({
      position: P.map((p, j) => p + dir()[j] * k * (0.1 + 3 * rnd())) as [number, number, number],
      Id: [rnd(), rnd(), rnd()], Is: [rnd(), rnd(), rnd()],
      attenuation: (rnd() < 0.2 ? [0, 0, 0] : [rnd(), rnd() / k, rnd() / (k * k)]) as [number, number, number],
    }));
    const n = pick([0, 1, 7.5, 32, 10000, rnd() * 200]);
    const options: LightingOptions = { specular: rnd() < 0.5 ? 'lecture' : 'gated', reflect: rnd() < 0.5 ? 'lecture' : 'glsl', highlight: rnd() < 0.2 ? 'blinn' : 'phong' };
    let extra = 0;
    switch (kind) {
      case 1: // light at the point
        lights[0].position = [...P];
        expectLightAt[0] = true;
        break;
      case 2: // eye at the point
        P[0] = P[1] = P[2] = 0;
        expectEye = true;
        for (const l of lights) l.position = dir().map((x) => x * k) as [number, number, number];
        break;
      case 3: { // N·L at ±0 and ±1e-17: the light in (or just off) the tangent plane
        const t = dir();
        const tn = t[0] * N[0] + t[1] * N[1] + t[2] * N[2];
        const tangent = t.map((x, j) => x - tn * N[j]);
        const len = Math.hypot(...tangent);
        const eps = pick([0, -0, 1e-17, -1e-17]);
        lights[0].position = P.map((p, j) => p + k * (tangent[j] / len + eps * N[j])) as [number, number, number];
        break;
      }
      case 4: // zero normal
        N = [0, 0, 0];
        expectDegenerate = true;
        break;
      case 5: // non-finite vectors (unvalidated input)
        if (rnd() < 0.5) {
          N = [NaN, 1, 0];
          expectDegenerate = true;
        } else lights[1].position = [Infinity, 0, 0];
        break;
      case 6: { // model matrices: singular, nearly singular, mirroring
        const s = pick([0, 1e-300, 1e-12, -1, -2.5, 1e12]);
        const m = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
        m[Math.floor(rnd() * 3) * 5] = s;
        const det = normalMatrixDirection(nm, m);
        if (!(det !== 0 && Number.isFinite(det))) {
          extra = Flags.degenerateNormal;
          expectDegenerate = true;
        }
        N = mat3TransformVec3([0, 0, 0], nm, N) as [number, number, number];
        if (Math.hypot(...N) === 0) expectDegenerate = true;
        break;
      }
      default:
        break;
    }
    const out = shade(shading, P, N, [rnd(), rnd(), rnd()], { ka: [rnd(), rnd(), rnd()], kd: [rnd(), rnd(), rnd()], ks: [rnd(), rnd(), rnd()], n }, lights, options, extra);
    const label = `kind ${kind}, scale ${k}, n ${n}`;
    const finite = (v: ArrayLike<number>) => Array.from(v).every(Number.isFinite);
    if (!finite(out.N) || !finite(out.V) || !finite(out.I) || !finite(out.display)) fail(i, `non-finite output (${label})`);
    for (const x of out.display) if (x < 0 || x > 1) fail(i, `display out of [0, 1] (${label})`);
    if (!!(out.flags & Flags.degenerateNormal) !== expectDegenerate) fail(i, `degenerate-normal flag ${!!(out.flags & Flags.degenerateNormal)}, expected ${expectDegenerate} (${label})`);
    if (expectEye && !(out.flags & Flags.eyeAtPoint)) fail(i, `eye-at-point not flagged (${label})`);
    if (!!(out.flags & Flags.overexposed) !== (out.I[0] > 1 || out.I[1] > 1 || out.I[2] > 1)) fail(i, 'overexposed flag wrong');
    for (const [name, bit] of Object.entries({ degenerateNormal: Flags.degenerateNormal, eyeAtPoint: Flags.eyeAtPoint, overexposed: Flags.overexposed })) if (out.flags & bit) flagCounts[name]++;
    for (const unit of [out.N, out.V]) {
      const len = Math.hypot(unit[0], unit[1], unit[2]);
      if (len !== 0 && Math.abs(len - 1) > worstUnit.value) Object.assign(worstUnit, { value: Math.abs(len - 1), case: label });
    }
    out.lights.forEach((t, j) => {
      const vals = [t.d, t.fatt, t.NdotL, t.RdotV, t.diffuseFactor, t.specularFactor, ...t.L, ...t.R, ...t.diffuse, ...t.specular];
      if (!vals.every(Number.isFinite)) fail(i, `light ${j}: non-finite term (${label})`);
      if (t.fatt < 0 || t.fatt > 1 || t.diffuseFactor < 0 || t.diffuseFactor > 1 || t.specularFactor < 0 || t.specularFactor > 1) fail(i, `light ${j}: factor out of range (${label})`);
      if (Math.abs(t.NdotL) > 1 || Math.abs(t.RdotV) > 1) fail(i, `light ${j}: cosine out of [-1, 1] (${label})`);
      if (expectLightAt[j] && !(t.flags & Flags.lightAtPoint)) fail(i, `light ${j}: light-at-point not flagged (${label})`);
      if (t.flags & Flags.lightAtPoint) flagCounts.lightAtPoint++;
      if (t.flags & Flags.specularBehindSurface) flagCounts.specularBehindSurface++;
      if (options.specular === 'gated' && t.NdotL <= 0 && t.specularFactor !== 0) fail(i, `light ${j}: gated specular behind the surface (${label})`);
      if (!!(t.flags & Flags.specularBehindSurface) !== (options.specular === 'lecture' && !(out.flags & Flags.degenerateNormal) && !(t.flags & Flags.lightAtPoint) && t.NdotL <= 0 && (t.specular[0] > 0 || t.specular[1] > 0 || t.specular[2] > 0))) fail(i, `light ${j}: specular-behind-surface flag wrong`);
      if (n === 0 && !(out.flags & (Flags.degenerateNormal | Flags.eyeAtPoint)) && !(t.flags & Flags.lightAtPoint) && !(options.specular === 'gated' && t.NdotL <= 0) && t.specularFactor !== 1) fail(i, `light ${j}: 0^0 is not 1`);
      // the two R formulas, where R is defined (unit N and L)
      const lenL = Math.hypot(t.L[0], t.L[1], t.L[2]), lenN = Math.hypot(out.N[0], out.N[1], out.N[2]);
      if (lenL > 0 && lenN > 0) {
        reflectLecture(Rl, out.N, t.L);
        reflectGLSLFromL(Rg, out.N, t.L);
        const dis = Math.max(Math.abs(Rl[0] - Rg[0]), Math.abs(Rl[1] - Rg[1]), Math.abs(Rl[2] - Rg[2]));
        if (dis > worstR.value) Object.assign(worstR, { value: dis, case: label });
        if (dis > 1e-12) fail(i, `R formulas disagree by ${dis} (${label})`);
        const lenR = Math.hypot(...Rl);
        if (Math.abs(lenR - 1) > worstUnit.value) Object.assign(worstUnit, { value: Math.abs(lenR - 1), case: `R, ${label}` });
      }
    });
  }
  return { cases: count, failures, worstReflectDisagreement: worstR, worstUnitError: worstUnit, flagCounts };
}
