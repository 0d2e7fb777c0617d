/**
 * The lecture's lighting equation ("Beleuchtungsgleichung"), in float64:
 *
 *   I = I_a·k_a + Σ_i f_att_i · ( I_d_i·k_d·max(0, N·L_i) + I_s_i·k_s·max(0, R_i·V)^n )
 *
 * Intensities and coefficients are RGB and multiplied componentwise; N·L and
 * R·V are scalar products. Every vector is in camera coordinates: the eye is
 * at the origin, so V = normalize(−P). One file for the whole equation (the
 * terms, the sum, the degenerate cases and their flags), so that it can be
 * read beside the lecture from top to bottom.
 *
 * Nothing here allocates per evaluation: callers create the result objects
 * once (createPointShading) and `shade` overwrites them.
 */
import { attenuation } from './attenuation';
import { diffuseFactor, specularFactor } from './specular';
import { normalize, set, type ReadonlyVec3, type Vec3 } from './vec3';

export type SpecularMode = 'lecture' | 'gated';
export type ReflectFormula = 'lecture' | 'glsl';

export interface LightingOptions {
  /** `lecture`: the literal equation, specular counts even where N·L ≤ 0. `gated`: specular is 0 where N·L ≤ 0. */
  specular: SpecularMode;
  /** `lecture`: R = 2·N·(N·L) − L. `glsl`: R = reflect(−L, N). */
  reflect: ReflectFormula;
  /**
   * `phong` (default): the lecture's max(0, R·V)^n. `blinn`: Blinn-Phong's
   * max(0, N·H)^n with H = normalize(L + V), for comparison in the renderer.
   */
  highlight?: 'phong' | 'blinn';
  /**
   * `true` (default): N is normalised before use. `false`: the pitfall of
   * forgetting to normalise after the transformation, N is used as given, so
   * N·L, R·V (R from that N) and N·H may leave [−1, 1] and the factors may
   * exceed 1, as in a shader that skips normalize(). Zero or non-finite N is
   * still degenerate; factors and terms saturate at Number.MAX_VALUE.
   */
  renormalize?: boolean;
}

/**
 * The range of |light − P|² in which L and d need no scaling before squaring: below 2^900 no
 * square has overflowed, and above 2^-900 a square that underflowed (below 2^-1022) is less than
 * 2^-122 of the sum, so d is as exact as the scaled one (within about 1.5 units in the last place,
 * both). Distances from 2^-450 (3.5·10⁻¹³⁶) to 2^450 (2.9·10¹³⁵) are in range; NaN and ±∞ fail
 * both comparisons. The rest, such as the 10¹⁵⁰ coordinates a scene may have (scene/types.ts),
 * takes vec3.normalize's scaling by the largest component. vec3.normalize itself always scales:
 * its quotients of proportional inputs come out the same at every scale, so that a scene drawn at
 * 10¹⁰⁰ gets the very view basis it gets at 1 (tests/browser/reliability.spec.ts), where the
 * unscaled form differed in the last digit and moved an edge pixel.
 */
export const unscaledMin = 2 ** -900;
export const unscaledMax = 2 ** 900;

export const defaultOptions: Readonly<LightingOptions> = { specular: 'lecture', reflect: 'lecture' };

export interface Material {
  ka: ReadonlyVec3;
  kd: ReadonlyVec3;
  ks: ReadonlyVec3;
  /** specular exponent n ≥ 0 */
  n: number;
}

/** A point light whose position is already in camera coordinates. */
export interface CameraLight {
  position: ReadonlyVec3;
  Id: ReadonlyVec3;
  Is: ReadonlyVec3;
  /** (c1, c2, c3) of f_att */
  attenuation: ReadonlyVec3;
}

/** Bit flags; `flagNames` turns them into the strings of the solve output. */
export const Flags = {
  /** zero-length normal, or a singular model-view: no direction, diffuse and specular 0 */
  degenerateNormal: 1,
  /** the light sits at the point (d = 0): this light's diffuse and specular 0 */
  lightAtPoint: 2,
  /** the eye sits at the point: every specular 0 */
  eyeAtPoint: 4,
  /** lecture mode, N·L ≤ 0, and still a specular contribution */
  specularBehindSurface: 8,
  /** a channel of I above 1 */
  overexposed: 16,
} as const;

const flagOrder: ReadonlyArray<[number, string]> = [
  [Flags.degenerateNormal, 'degenerate-normal'],
  [Flags.lightAtPoint, 'light-at-point'],
  [Flags.eyeAtPoint, 'eye-at-point'],
  [Flags.specularBehindSurface, 'specular-behind-surface'],
  [Flags.overexposed, 'overexposed'],
];

export function flagNames(flags: number): string[] {
  const names: string[] = [];
  for (const [bit, name] of flagOrder) if (flags & bit) names.push(name);
  return names;
}

/** One light's terms at one point. */
export interface LightTerm {
  /** unit vector from the point to the light; (0,0,0) when undefined */
  L: Vec3;
  /** unit reflection of L about N; (0,0,0) when undefined */
  R: Vec3;
  /** distance from the point to the light */
  d: number;
  fatt: number;
  /** raw cosine N·L in [−1, 1] */
  NdotL: number;
  /** raw cosine R·V in [−1, 1] */
  RdotV: number;
  /** Blinn-Phong only: the half vector H = normalize(L + V) and N·H; zero otherwise */
  H: Vec3;
  NdotH: number;
  /** max(0, N·L) */
  diffuseFactor: number;
  /** max(0, R·V)^n after the specular mode */
  specularFactor: number;
  /** f_att·I_d·k_d·max(0, N·L) */
  diffuse: Vec3;
  /** f_att·I_s·k_s·max(0, R·V)^n */
  specular: Vec3;
  flags: number;
}

export interface PointShading {
  /** unit normal in camera coordinates (as given with renormalize: false), (0,0,0) if degenerate */
  N: Vec3;
  /** unit vector to the eye, (0,0,0) if the eye is at the point */
  V: Vec3;
  /** I_a·k_a */
  ambient: Vec3;
  lights: LightTerm[];
  /** the sum, unclamped */
  I: Vec3;
  /** I clamped to [0, 1], what a display shows */
  display: Vec3;
  /** point-level flags: degenerate-normal, eye-at-point, overexposed */
  flags: number;
}

export function createLightTerm(): LightTerm {
  return {
    L: [0, 0, 0], R: [0, 0, 0], d: 0, fatt: 1, NdotL: 0, RdotV: 0, H: [0, 0, 0], NdotH: 0,
    diffuseFactor: 0, specularFactor: 0, diffuse: [0, 0, 0], specular: [0, 0, 0], flags: 0,
  };
}

export function createPointShading(lightCount: number): PointShading {
  const lights: LightTerm[] = [];
  for (let i = 0; i < lightCount; i++) lights.push(createLightTerm());
  return { N: [0, 0, 0], V: [0, 0, 0], ambient: [0, 0, 0], lights, I: [0, 0, 0], display: [0, 0, 0], flags: 0 };
}

// Math.min/max rather than ?: with literal 1 and −1, so the optimiser keeps a
// plain float and does not box a mix of small integers and doubles per call
function clampCosine(c: number): number {
  return Number.isNaN(c) ? 0 : Math.min(1, Math.max(-1, c));
}

/** A product of a non-unit N with a unit vector: NaN is 0, the rest saturates at ±Number.MAX_VALUE. */
function boundedProduct(c: number): number {
  return Number.isNaN(c) ? 0 : Math.min(Number.MAX_VALUE, Math.max(-Number.MAX_VALUE, c));
}

/**
 * One light's contribution at point P with unit normal N and unit eye vector V
 * (either may be (0,0,0) when undefined; pass the matching flags).
 *
 * Longer than the rest on purpose: it is the lecture's equation for one light
 * read from top to bottom (L and d, f_att, N·L, R or H, the power, the
 * products), with each degenerate case decided where it arises, so that the
 * order of the lecture and of the code is the same.
 */
export function evaluateLight(
  out: LightTerm,
  P: ReadonlyVec3,
  N: ReadonlyVec3,
  V: ReadonlyVec3,
  pointFlags: number,
  light: CameraLight,
  material: Material,
  options: LightingOptions,
): LightTerm {
  // Everything is worked out in local numbers and written into `out` once: the vectors are read
  // once each, and no helper shared with other callers reads arrays here (dot, reflect; `set`
  // only writes the results); their mixed arrays sent this function's optimised code back to the
  // interpreter once per process ("wrong map"). With the unscaled L: 1.14 times the rate
  // (docs/accuracy.md).
  let flags = 0;
  const H = out.H;
  H[0] = 0; H[1] = 0; H[2] = 0;
  out.NdotH = 0;
  // L = (light − P)/d, written out here rather than calling direction(): a
  // float returned from a call that is not inlined is boxed, and this loop
  // must not allocate. Outside [unscaledMin, unscaledMax] the scaling of vec3.normalize
  // (no overflow or underflow).
  let lx = 0, ly = 0, lz = 0, d: number;
  {
    const q = light.position;
    let dx = q[0] - P[0], dy = q[1] - P[1], dz = q[2] - P[2];
    const s = dx * dx + dy * dy + dz * dz;
    if (s > unscaledMin && s < unscaledMax) {
      // distances from 2^-450 to 2^450: no scaling needed (unscaledMin)
      d = Math.sqrt(s);
      lx = dx / d; ly = dy / d; lz = dz / d;
    } else {
      let scaleUp = 1;
      if (!(Number.isFinite(dx) && Number.isFinite(dy) && Number.isFinite(dz))) {
        dx = q[0] / 2 - P[0] / 2; dy = q[1] / 2 - P[1] / 2; dz = q[2] / 2 - P[2] / 2;
        scaleUp = 2;
      }
      const m = Math.max(Math.abs(dx), Math.abs(dy), Math.abs(dz));
      if (m === 0 || !Number.isFinite(m)) {
        d = m === 0 ? 0 : NaN;
      } else {
        const x = dx / m, y = dy / m, z = dz / m;
        const r = Math.sqrt(x * x + y * y + z * z);
        lx = x / r; ly = y / r; lz = z / r;
        d = scaleUp * m * r;
      }
    }
  }
  // a distance beyond float64 (only for unvalidated input) saturates; a
  // non-finite light position has no direction and counts as light-at-point
  out.d = d > 0 ? Math.min(Number.MAX_VALUE, d) : 0 * 0.5;
  const c = light.attenuation;
  out.fatt = attenuation(c[0], c[1], c[2], out.d);

  if (!(d > 0)) flags |= Flags.lightAtPoint;
  if (flags & Flags.lightAtPoint || pointFlags & Flags.degenerateNormal) {
    set(out.L, 0, 0, 0);
    set(out.R, 0, 0, 0);
    out.NdotL = 0;
    out.RdotV = 0;
    out.diffuseFactor = 0;
    out.specularFactor = 0;
    set(out.diffuse, 0, 0, 0);
    set(out.specular, 0, 0, 0);
    out.flags = flags;
    return out;
  }
  set(out.L, lx, ly, lz);

  const nx = N[0], ny = N[1], nz = N[2];
  // a unit N gives cosines in [−1, 1]; an un-normalised one (renormalize: false) does not
  const unit = options.renormalize !== false;
  const upTo = unit ? 1 : Number.MAX_VALUE;
  const nl = nx * lx + ny * ly + nz * lz; // N·L, summed in the order of vec3.dot
  const NdotL = unit ? clampCosine(nl) : boundedProduct(nl);
  out.NdotL = NdotL;
  out.diffuseFactor = diffuseFactor(NdotL, upTo);

  // R as reflect.ts computes it, term for term: the lecture's 2·N·(N·L) − L (reflectLecture), or
  // GLSL's reflect(−L, N) = −L + 2·(N·L)·N (reflectGLSLFromL); tests/unit/math/lighting.test.ts
  // holds both to those functions bit for bit
  const twoNdotL = 2 * nl;
  let rx: number, ry: number, rz: number;
  if (options.reflect === 'glsl') {
    rx = -lx + twoNdotL * nx; ry = -ly + twoNdotL * ny; rz = -lz + twoNdotL * nz;
  } else {
    rx = twoNdotL * nx - lx; ry = twoNdotL * ny - ly; rz = twoNdotL * nz - lz;
  }
  set(out.R, rx, ry, rz);

  if (pointFlags & Flags.eyeAtPoint) {
    out.RdotV = 0;
    out.specularFactor = 0;
  } else {
    const vx = V[0], vy = V[1], vz = V[2];
    const rv = rx * vx + ry * vy + rz * vz;
    out.RdotV = unit ? clampCosine(rv) : boundedProduct(rv);
    let cosine = out.RdotV;
    if (options.highlight === 'blinn') {
      set(H, lx + vx, ly + vy, lz + vz);
      normalize(H, H); // L = −V leaves no half vector: H = 0, N·H = 0
      const nh = nx * H[0] + ny * H[1] + nz * H[2];
      out.NdotH = cosine = unit ? clampCosine(nh) : boundedProduct(nh);
    }
    out.specularFactor = options.specular === 'gated' && NdotL <= 0 ? 0 : specularFactor(cosine, material.n, upTo);
  }

  const fd = out.fatt * out.diffuseFactor;
  const fs = out.fatt * out.specularFactor;
  const Id = light.Id, Is = light.Is, kd = material.kd, ks = material.ks;
  if (unit) {
    set(out.diffuse, fd * Id[0] * kd[0], fd * Id[1] * kd[1], fd * Id[2] * kd[2]);
    set(out.specular, fs * Is[0] * ks[0], fs * Is[1] * ks[1], fs * Is[2] * ks[2]);
  } else {
    // factors up to Number.MAX_VALUE: I·k first (finite), so 0 stays 0 and nothing is ∞·0
    set(out.diffuse, saturate(fd * (Id[0] * kd[0])), saturate(fd * (Id[1] * kd[1])), saturate(fd * (Id[2] * kd[2])));
    set(out.specular, saturate(fs * (Is[0] * ks[0])), saturate(fs * (Is[1] * ks[1])), saturate(fs * (Is[2] * ks[2])));
  }
  if (NdotL <= 0 && (out.specular[0] > 0 || out.specular[1] > 0 || out.specular[2] > 0)) {
    flags |= Flags.specularBehindSurface;
  }
  out.flags = flags;
  return out;
}

/**
 * The whole equation at one point, in camera coordinates.
 * `Nraw` is the (not necessarily unit) normal in camera coordinates; it is
 * normalised here unless `options.renormalize` is false. `out.lights` must
 * have one entry per light.
 */
export function shade(
  out: PointShading,
  P: ReadonlyVec3,
  Nraw: ReadonlyVec3,
  Ia: ReadonlyVec3,
  material: Material,
  lights: readonly CameraLight[],
  options: LightingOptions = defaultOptions,
  extraFlags = 0,
): PointShading {
  let flags = extraFlags & Flags.degenerateNormal;
  const usable = options.renormalize === false ? asGiven(out.N, Nraw) : normalize(out.N, Nraw) > 0;
  if (flags & Flags.degenerateNormal || !usable) {
    flags |= Flags.degenerateNormal;
    set(out.N, 0, 0, 0);
  }
  // the eye is the origin of camera coordinates: V points from P to (0,0,0)
  if (!(normalize(out.V, set(out.V, 0 - P[0], 0 - P[1], 0 - P[2])) > 0)) flags |= Flags.eyeAtPoint;

  const ka = material.ka;
  set(out.ambient, Ia[0] * ka[0], Ia[1] * ka[1], Ia[2] * ka[2]);
  let r = out.ambient[0], g = out.ambient[1], b = out.ambient[2];
  for (let i = 0; i < lights.length; i++) {
    const t = evaluateLight(out.lights[i], P, out.N, out.V, flags, lights[i], material, options);
    r += t.diffuse[0] + t.specular[0];
    g += t.diffuse[1] + t.specular[1];
    b += t.diffuse[2] + t.specular[2];
  }
  if (options.renormalize === false) { r = saturate(r); g = saturate(g); b = saturate(b); }
  set(out.I, r, g, b);
  if (r > 1 || g > 1 || b > 1) flags |= Flags.overexposed;
  set(out.display, clamp01(r), clamp01(g), clamp01(b));
  out.flags = flags;
  return out;
}

function saturate(x: number): number {
  return Math.min(Number.MAX_VALUE, x);
}

/** out = N unchanged; false for a zero or non-finite N (no direction). */
function asGiven(out: Vec3, N: ReadonlyVec3): boolean {
  const x = N[0], y = N[1], z = N[2];
  if (!(Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z)) || (x === 0 && y === 0 && z === 0)) return false;
  set(out, x, y, z);
  return true;
}

function clamp01(x: number): number {
  return x > 1 ? 1 : x > 0 ? x : 0;
}
