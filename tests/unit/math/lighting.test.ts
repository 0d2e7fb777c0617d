import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { createPointShading, flagNames, Flags, shade, unscaledMax, unscaledMin, type CameraLight, type Material } from '../../../src/math/lighting';
import { reflectGLSLFromL, reflectLecture } from '../../../src/math/reflect';
import { direction, dot, normalize, vec3 } from '../../../src/math/vec3';

const s = Math.SQRT1_2;

function light(position: [number, number, number], over: Partial<CameraLight> = {}): CameraLight {
  return { position, Id: [1, 1, 1], Is: [1, 1, 1], attenuation: [1, 0, 0], ...over };
}

describe('shade: the equation term by term', () => {
  // camera coordinates: P = (0,0,−2), N = (0,0,1), so V = (0,0,1);
  // the light at (1,0,−1) gives L = (1/√2, 0, 1/√2), R = (−1/√2, 0, 1/√2), d = √2
  const material: Material = { ka: [1, 0.5, 0], kd: [0.8, 0.8, 0.8], ks: [0.5, 0.5, 0.5], n: 2 };
  const lights = [light([1, 0, -1], { Id: [1, 0.5, 0], attenuation: [0, 0, 1] })];
  const out = shade(createPointShading(1), [0, 0, -2], [0, 0, 3], [0.2, 0.2, 0.2], material, lights);
  const t = out.lights[0];

  it('finds N, V, L, R and d in camera coordinates', () => {
    expect(out.N).toEqual([0, 0, 1]);
    expect(out.V).toEqual([0, 0, 1]);
    expect(t.L[0]).toBeCloseTo(s, 15);
    expect(t.L[2]).toBeCloseTo(s, 15);
    expect(t.R[0]).toBeCloseTo(-s, 15);
    expect(t.R[2]).toBeCloseTo(s, 15);
    expect(t.d).toBeCloseTo(Math.SQRT2, 15);
  });

  it('computes each factor and each RGB term', () => {
    expect(out.ambient).toEqual([0.2, 0.1, 0]);
    expect(t.fatt).toBeCloseTo(0.5, 15); // 1/(0 + 0·d + 1·d²) with d² = 2
    expect(t.NdotL).toBeCloseTo(s, 15);
    expect(t.diffuseFactor).toBeCloseTo(s, 15);
    expect(t.RdotV).toBeCloseTo(s, 15);
    expect(t.specularFactor).toBeCloseTo(0.5, 15);
    expect(t.diffuse[0]).toBeCloseTo(0.5 * s * 0.8, 15);
    expect(t.diffuse[1]).toBeCloseTo(0.5 * s * 0.4, 15);
    expect(t.diffuse[2]).toBe(0);
    for (const c of t.specular) expect(c).toBeCloseTo(0.125, 15);
    expect(out.I[0]).toBeCloseTo(0.2 + 0.4 * s + 0.125, 15);
    expect(out.I[1]).toBeCloseTo(0.1 + 0.2 * s + 0.125, 15);
    expect(out.I[2]).toBeCloseTo(0.125, 15);
    expect(out.display).toEqual(out.I);
    expect(out.flags).toBe(0);
    expect(t.flags).toBe(0);
  });

  it('sums several lights', () => {
    const two = shade(createPointShading(2), [0, 0, -2], [0, 0, 1], [0, 0, 0], material, [lights[0], lights[0]]);
    for (let i = 0; i < 3; i++) expect(two.I[i]).toBeCloseTo(2 * (out.I[i] - out.ambient[i]), 15);
  });

  it('flags overexposure and clamps only the display value', () => {
    const hot = shade(createPointShading(1), [0, 0, -1], [0, 0, 1], [0, 0, 0], { ...material, kd: [3, 3, 3] }, [light([0, 0, 0])]);
    expect(hot.I[0]).toBeGreaterThan(1);
    expect(hot.display).toEqual([1, 1, 1]);
    expect(flagNames(hot.flags)).toEqual(['overexposed']);
  });
});

describe('specular modes', () => {
  // N·L < 0 but R·V > 0: P = (−1,0,0) so V = (1,0,0); L = (−0.6, 0, −0.8), R = (0.6, 0, −0.8)
  const material: Material = { ka: [0, 0, 0], kd: [1, 1, 1], ks: [1, 1, 1], n: 3 };
  const lights = [light([-1.6, 0, -0.8])];

  it('lecture mode counts specular behind the surface, and flags it', () => {
    const out = shade(createPointShading(1), [-1, 0, 0], [0, 0, 1], [0, 0, 0], material, lights, { specular: 'lecture', reflect: 'lecture' });
    const t = out.lights[0];
    expect(t.NdotL).toBeCloseTo(-0.8, 15);
    expect(t.diffuseFactor).toBe(0);
    expect(t.RdotV).toBeCloseTo(0.6, 15);
    expect(t.specularFactor).toBeCloseTo(0.216, 15);
    expect(flagNames(t.flags)).toEqual(['specular-behind-surface']);
  });

  it('gated mode gives 0 there', () => {
    const out = shade(createPointShading(1), [-1, 0, 0], [0, 0, 1], [0, 0, 0], material, lights, { specular: 'gated', reflect: 'lecture' });
    expect(out.lights[0].specularFactor).toBe(0);
    expect(out.lights[0].specular).toEqual([0, 0, 0]);
    expect(out.lights[0].flags).toBe(0);
  });

  it('the GLSL reflect formula gives the same R', () => {
    const a = shade(createPointShading(1), [-1, 0, 0], [0, 0, 1], [0, 0, 0], material, lights, { specular: 'lecture', reflect: 'lecture' });
    const b = shade(createPointShading(1), [-1, 0, 0], [0, 0, 1], [0, 0, 0], material, lights, { specular: 'lecture', reflect: 'glsl' });
    for (let i = 0; i < 3; i++) expect(b.lights[0].R[i]).toBeCloseTo(a.lights[0].R[i], 15);
  });

  it('n = 0 gives a specular factor of 1 even where R·V ≤ 0 (0^0 = 1)', () => {
    const out = shade(createPointShading(1), [0, 0, -1], [0, 0, 1], [0, 0, 0], { ...material, n: 0 }, [light([5, 0, -1])]);
    expect(out.lights[0].RdotV).toBeLessThanOrEqual(0);
    expect(out.lights[0].specularFactor).toBe(1);
  });
});

describe('degenerate input is finite and flagged', () => {
  const material: Material = { ka: [0.1, 0.1, 0.1], kd: [1, 1, 1], ks: [1, 1, 1], n: 0 };

  it('a zero normal makes every diffuse and specular 0 (degenerate-normal)', () => {
    const out = shade(createPointShading(2), [0, 0, -1], [0, 0, 0], [1, 1, 1], material, [light([0, 1, 0]), light([1, 0, 0])]);
    expect(flagNames(out.flags)).toEqual(['degenerate-normal']);
    for (const t of out.lights) {
      expect(t.diffuseFactor).toBe(0);
      expect(t.specularFactor).toBe(0);
      expect(t.L).toEqual([0, 0, 0]);
    }
    expect(out.I).toEqual([0.1, 0.1, 0.1]);
  });

  it('a singular model-view, passed as a flag, does the same', () => {
    const out = shade(createPointShading(1), [0, 0, -1], [0, 0, 1], [1, 1, 1], material, [light([0, 1, 0])], undefined, Flags.degenerateNormal);
    expect(flagNames(out.flags)).toEqual(['degenerate-normal']);
    expect(out.N).toEqual([0, 0, 0]);
  });

  it('a light at the point makes only that light 0 (light-at-point)', () => {
    const out = shade(createPointShading(2), [0, 0, -1], [0, 0, 1], [0, 0, 0], material, [light([0, 0, -1]), light([0, 0, 0])]);
    expect(flagNames(out.lights[0].flags)).toEqual(['light-at-point']);
    expect(out.lights[0].d).toBe(0);
    expect(out.lights[0].diffuse).toEqual([0, 0, 0]);
    expect(out.lights[0].specular).toEqual([0, 0, 0]);
    expect(out.lights[1].diffuseFactor).toBe(1);
  });

  it('the eye at the point makes every specular 0 (eye-at-point)', () => {
    const out = shade(createPointShading(1), [0, 0, 0], [0, 0, 1], [0, 0, 0], material, [light([0, 0, 1])]);
    expect(flagNames(out.flags)).toEqual(['eye-at-point']);
    expect(out.V).toEqual([0, 0, 0]);
    expect(out.lights[0].specularFactor).toBe(0);
    expect(out.lights[0].diffuseFactor).toBe(1);
  });

  it('non-finite vectors from unvalidated input never produce NaN', () => {
    const out = shade(createPointShading(1), [NaN, 0, 0], [Infinity, 0, 0], [1, 1, 1], material, [light([NaN, 1, 1])]);
    for (const v of [out.N, out.V, out.I, out.display, out.lights[0].L, out.lights[0].R, out.lights[0].diffuse]) {
      for (const x of v) expect(Number.isFinite(x)).toBe(true);
    }
  });
});

describe('bounds (property)', () => {
  const coord = fc.oneof(
    fc.double({ min: -1e30, max: 1e30, noNaN: true }),
    fc.constantFrom(0, -0, 1e-30, -1e-17, 1e-17),
  );
  const v3 = fc.tuple(coord, coord, coord);
  const rgb = fc.tuple(fc.double({ min: 0, max: 2, noNaN: true }), fc.double({ min: 0, max: 2, noNaN: true }), fc.double({ min: 0, max: 2, noNaN: true }));
  const atten = fc.tuple(fc.double({ min: 0, max: 10, noNaN: true }), fc.double({ min: 0, max: 10, noNaN: true }), fc.double({ min: 0, max: 10, noNaN: true }));
  const lightArb = fc.record({ position: v3, Id: rgb, Is: rgb, attenuation: atten });

  it('every output is finite and within its range; vectors are unit or zero', () => {
    fc.assert(
      fc.property(
        v3, v3, rgb, rgb, rgb, rgb, fc.oneof(fc.constantFrom(0, 1, 10000), fc.double({ min: 0, max: 10000, noNaN: true })),
        fc.array(lightArb, { maxLength: 4 }), fc.constantFrom('lecture', 'gated'), fc.constantFrom('lecture', 'glsl'),
        (P, N, Ia, ka, kd, ks, n, lights, specular, reflect) => {
          const out = shade(createPointShading(lights.length), P, N, Ia, { ka, kd, ks, n }, lights, { specular, reflect } as const);
          const unitOrZero = (v: ArrayLike<number>) => {
            const len = Math.hypot(v[0], v[1], v[2]);
            expect(len === 0 || Math.abs(len - 1) < 1e-14).toBe(true);
          };
          unitOrZero(out.N);
          unitOrZero(out.V);
          for (const x of out.I) expect(Number.isFinite(x) && x >= 0).toBe(true);
          for (const x of out.display) expect(x >= 0 && x <= 1).toBe(true);
          for (const t of out.lights) {
            unitOrZero(t.L);
            unitOrZero(t.R);
            expect(t.fatt >= 0 && t.fatt <= 1).toBe(true);
            expect(t.NdotL >= -1 && t.NdotL <= 1).toBe(true);
            expect(t.RdotV >= -1 && t.RdotV <= 1).toBe(true);
            expect(t.diffuseFactor >= 0 && t.diffuseFactor <= 1).toBe(true);
            expect(t.specularFactor >= 0 && t.specularFactor <= 1).toBe(true);
            expect(t.d >= 0 && Number.isFinite(t.d)).toBe(true);
            if (specular === 'gated' && t.NdotL <= 0) expect(t.specularFactor).toBe(0);
            if (t.flags & Flags.specularBehindSurface) expect(t.NdotL).toBeLessThanOrEqual(0);
          }
          if ((out.I[0] > 1 || out.I[1] > 1 || out.I[2] > 1) !== !!(out.flags & Flags.overexposed)) throw new Error('overexposed flag wrong');
        },
      ),
      { seed: 11, numRuns: 3000 },
    );
  });
});

describe('L and d on both sides of the unscaled range (|light − P|² from 2^-900 to 2^900)', () => {
  it('give the same direction and 2^k times the distance for the light at P + v·2^k, k from −1020 to 1020', () => {
    // v·2^k is exact (no component subnormal), so every k must give v's direction and 2^k times its
    // length; the range of k crosses both ends of the range in which L is not scaled first
    const v: [number, number, number] = [0.3, -0.4, 1.2];
    const material: Material = { ka: [0, 0, 0], kd: [1, 1, 1], ks: [1, 1, 1], n: 8 };
    const unit = vec3();
    const base = normalize(unit, v);
    let scaled = 0;
    for (let k = -1020; k <= 1020; k++) {
      const s = 2 ** k;
      const q: [number, number, number] = [v[0] * s, v[1] * s, v[2] * s];
      const squared = q[0] * q[0] + q[1] * q[1] + q[2] * q[2];
      if (!(squared > unscaledMin && squared < unscaledMax)) scaled++;
      const t = shade(createPointShading(1), [0, 0, 0], [0, 0, 1], [0, 0, 0], material, [light(q)]).lights[0];
      for (let i = 0; i < 3; i++) expect(Math.abs(t.L[i] - unit[i])).toBeLessThanOrEqual(4 * Number.EPSILON);
      expect(Math.abs(t.d / s / base - 1)).toBeLessThanOrEqual(4 * Number.EPSILON);
    }
    expect(scaled).toBeGreaterThan(200); // both paths were taken
  });
});

describe('evaluateLight works its vectors out as vec3.ts and reflect.ts do (property)', () => {
  // evaluateLight keeps L, R and the dot products in local numbers for speed; they must be, bit for
  // bit, what the named helpers give, in both reflection formulas and with N as given or normalised
  const coord = fc.oneof(fc.double({ min: -1e6, max: 1e6, noNaN: true }), fc.constantFrom(0, 1e-9, -3));
  const v3 = fc.tuple(coord, coord, coord);
  it('L = direction(P, light) to rounding; N·L, R by either formula, R·V and N·H bit for bit', () => {
    fc.assert(
      fc.property(
        v3, v3, v3, fc.constantFrom('lecture', 'glsl'), fc.boolean(), fc.constantFrom('phong', 'blinn'),
        (P, N, q, reflect, renormalize, highlight) => {
          const options = { specular: 'lecture', reflect, renormalize, highlight } as const;
          const out = shade(createPointShading(1), P, N, [0, 0, 0], { ka: [0, 0, 0], kd: [1, 1, 1], ks: [1, 1, 1], n: 8 }, [light(q)], options);
          const t = out.lights[0];
          if (out.flags & (Flags.degenerateNormal | Flags.eyeAtPoint) || t.flags & Flags.lightAtPoint) return;
          // L and d to rounding (direction() scales by the largest component first, evaluateLight need
          // not: the test above), the rest bit for bit from evaluateLight's own L
          const expected = vec3();
          const d = direction(expected, P, q);
          for (let i = 0; i < 3; i++) expect(Math.abs(t.L[i] - expected[i])).toBeLessThanOrEqual(4 * Number.EPSILON);
          expect(Math.abs(t.d / d - 1)).toBeLessThanOrEqual(4 * Number.EPSILON);
          const L = t.L;
          const clamp = (c: number) => (renormalize ? Math.min(1, Math.max(-1, c)) : c);
          expect(t.NdotL).toBe(clamp(dot(out.N, L)));
          const R = vec3();
          if (reflect === 'glsl') reflectGLSLFromL(R, out.N, L);
          else reflectLecture(R, out.N, L);
          expect(t.R).toEqual(R);
          expect(t.RdotV).toBe(clamp(dot(R, out.V)));
          if (highlight === 'blinn') {
            const H = vec3();
            normalize(H, [L[0] + out.V[0], L[1] + out.V[1], L[2] + out.V[2]]);
            expect(t.H).toEqual(H);
            expect(t.NdotH).toBe(clamp(dot(out.N, H)));
          }
        },
      ),
      { seed: 5, numRuns: 3000 },
    );
  });
});

describe('renormalize: false, the pitfall of an un-normalised N', () => {
  // P = (0,0,−2), N = (0,0,3) as given, light at (1,0,−1): L = (s, 0, s), V = (0, 0, 1)
  const material: Material = { ka: [0, 0, 0], kd: [1, 1, 1], ks: [1, 1, 1], n: 2 };
  const raw = { specular: 'lecture', reflect: 'lecture', renormalize: false } as const;

  it('uses N as given: N·L = 3/√2, R = 2N(N·L) − L = (−s, 0, 17s), factors above 1', () => {
    const out = shade(createPointShading(1), [0, 0, -2], [0, 0, 3], [0, 0, 0], material, [light([1, 0, -1])], raw);
    const t = out.lights[0];
    expect(out.N).toEqual([0, 0, 3]);
    expect(t.NdotL).toBeCloseTo(3 * s, 14);
    expect(t.R[0]).toBeCloseTo(-s, 14);
    expect(t.R[2]).toBeCloseTo(17 * s, 14);
    expect(t.RdotV).toBeCloseTo(17 * s, 14);
    expect(t.diffuseFactor).toBeCloseTo(3 * s, 14);
    expect(t.specularFactor).toBeCloseTo(144.5, 11);
    expect(out.I[0]).toBeCloseTo(3 * s + 144.5, 11);
    expect(flagNames(out.flags)).toEqual(['overexposed']);
  });

  it('Blinn-Phong: N·H with that N', () => {
    const out = shade(createPointShading(1), [0, 0, -2], [0, 0, 3], [0, 0, 0], material, [light([1, 0, -1])], { ...raw, highlight: 'blinn' });
    const NdotH = (3 * (s + 1)) / Math.hypot(s, s + 1);
    expect(out.lights[0].NdotH).toBeCloseTo(NdotH, 14);
    expect(out.lights[0].specularFactor).toBeCloseTo(NdotH ** 2, 13);
  });

  it('a short N darkens: N = (0, 0, 0.5) halves N·L', () => {
    const out = shade(createPointShading(1), [0, 0, -2], [0, 0, 0.5], [0, 0, 0], material, [light([1, 0, -1])], raw);
    expect(out.lights[0].diffuseFactor).toBeCloseTo(0.5 * s, 14);
  });

  it('a unit N gives the same numbers as the default', () => {
    fc.assert(fc.property(fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true })), ([x, y, z]) => {
      const len = Math.hypot(x, y, z);
      if (!(len > 1e-3)) return;
      const N: [number, number, number] = [x / len, y / len, z / len];
      const lights = [light([1, 2, 0]), light([-1, 0.5, -3])];
      const a = shade(createPointShading(2), [0.1, 0, -2], N, [0.1, 0.1, 0.1], { ...material, n: 40 }, lights, raw);
      const b = shade(createPointShading(2), [0.1, 0, -2], N, [0.1, 0.1, 0.1], { ...material, n: 40 }, lights);
      for (let c = 0; c < 3; c++) expect(Math.abs(a.I[c] - b.I[c])).toBeLessThan(1e-12);
    }), { seed: 5, numRuns: 500 });
  });

  it('zero, non-finite and huge N: degenerate or saturated, never NaN', () => {
    const zero = shade(createPointShading(1), [0, 0, -2], [0, 0, 0], [0, 0, 0], material, [light([1, 0, -1])], raw);
    expect(flagNames(zero.flags)).toEqual(['degenerate-normal']);
    const inf = shade(createPointShading(1), [0, 0, -2], [0, Infinity, 1], [0, 0, 0], material, [light([1, 0, -1])], raw);
    expect(flagNames(inf.flags)).toEqual(['degenerate-normal']);
    for (const N of [[0, 0, 1e200], [1e300, -1e300, 1e300], [0, 0, -1e200]] as const) {
      for (const ks of [[0, 0, 0], [1, 1, 1]] as const) {
        const out = shade(createPointShading(1), [0, 0, -2], N, [0, 0, 0], { ...material, ks, n: 3 }, [light([1, 0, -1])], raw);
        const t = out.lights[0];
        for (const x of [t.NdotL, t.RdotV, t.diffuseFactor, t.specularFactor, ...t.diffuse, ...t.specular, ...out.I]) {
          expect(Number.isFinite(x), String(x)).toBe(true);
        }
        if (ks[0] === 0) expect(t.specular).toEqual([0, 0, 0]);
      }
    }
  });
});

describe('shade with Blinn-Phong: max(0, N·H)^n with H = normalize(L + V)', () => {
  // P = (0,0,−2), N = (0,0,1), V = (0,0,1); the light at (1,0,−1): L = (1/√2, 0, 1/√2),
  // H = normalize(L + V) = (sin 22.5°, 0, cos 22.5°), N·H = cos 22.5°
  const material: Material = { ka: [0, 0, 0], kd: [0, 0, 0], ks: [1, 0.5, 0.25], n: 8 };
  const out = shade(createPointShading(1), [0, 0, -2], [0, 0, 1], [0, 0, 0], material, [light([1, 0, -1])], { specular: 'lecture', reflect: 'lecture', highlight: 'blinn' });
  const t = out.lights[0];
  const c = Math.cos(Math.PI / 8);

  it('finds H halfway between L and V, and N·H', () => {
    expect(t.H[0]).toBeCloseTo(Math.sin(Math.PI / 8), 15);
    expect(t.H[1]).toBe(0);
    expect(t.H[2]).toBeCloseTo(c, 15);
    expect(Math.hypot(...t.H)).toBeCloseTo(1, 15);
    expect(t.NdotH).toBeCloseTo(c, 15);
  });

  it('raises N·H, not R·V, to n; R is still reported', () => {
    expect(t.specularFactor).toBeCloseTo(c ** 8, 14);
    expect(t.RdotV).toBeCloseTo(s, 15); // R = (−1/√2, 0, 1/√2): R·V = cos 45°, whose 8th power would be 1/16
    expect(t.specularFactor).not.toBeCloseTo(s ** 8, 3);
    expect(t.specular[0]).toBeCloseTo(c ** 8, 14);
    expect(t.specular[1]).toBeCloseTo(0.5 * c ** 8, 14);
    expect(t.specular[2]).toBeCloseTo(0.25 * c ** 8, 14);
  });

  it('leaves H and N·H at zero under Phong, and gives no half vector when L = −V', () => {
    const phong = shade(createPointShading(1), [0, 0, -2], [0, 0, 1], [0, 0, 0], material, [light([1, 0, -1])]);
    expect(Array.from(phong.lights[0].H)).toEqual([0, 0, 0]);
    expect(phong.lights[0].NdotH).toBe(0);
    // the light straight behind the point as seen from the eye: L = (0,0,−1) = −V
    const opposite = shade(createPointShading(1), [0, 0, -2], [0, 0, 1], [0, 0, 0], material, [light([0, 0, -5])], { specular: 'lecture', reflect: 'lecture', highlight: 'blinn' });
    const o = opposite.lights[0];
    expect(Array.from(o.H)).toEqual([0, 0, 0]);
    expect(o.NdotH).toBe(0);
    expect(o.specularFactor).toBe(0);
    for (const x of o.specular) expect(Number.isFinite(x)).toBe(true);
  });
});
