import { describe, expect, it } from 'vitest';
import { mirrors } from '../../../src/gl/frame';
import { deferredVariant, genericVariant, neighbourVariants, specialisedVariant } from '../../../src/gl/variants';
import { definesKey } from '../../../src/gl/shader-source';
import { defaultRenderOptions } from '../../../src/gl/render-options';
import { validateScene } from '../../../src/scene/validate';

describe('mirrors: the winding the renderer takes as front', () => {
  const diag = (x: number, y: number, z: number) => [x, 0, 0, 0, 0, y, 0, 0, 0, 0, z, 0, 5, 6, 7, 1];

  it('is true for an odd number of negative scales, false for an even number and for rotations', () => {
    expect(mirrors(diag(1, 1, 1))).toBe(false);
    expect(mirrors(diag(-1, 1, 1))).toBe(true);
    expect(mirrors(diag(-2, -0.5, 1))).toBe(false);
    expect(mirrors(diag(-1, -1, -1))).toBe(true);
    const c = Math.cos(2), s = Math.sin(2);
    expect(mirrors([c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])).toBe(false);
  });

  it('reads only the 3×3: the translation does not count, a singular model is no mirror', () => {
    expect(mirrors([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -9, -9, -9, 1])).toBe(false);
    expect(mirrors(diag(0, 1, 1))).toBe(false);
  });
});

describe('specialisedVariant: the program holds only what the scene needs', () => {
  const sceneOf = (over: Record<string, unknown> = {}) => {
    const r = validateScene({
      ambient: [0.1, 0.1, 0.1],
      material: { ka: [1, 1, 1], kd: [0.5, 0.5, 0.5], ks: [0.5, 0.5, 0.5], n: 16 },
      lights: [
        { position: [1, 2, 3], Id: [1, 1, 1], Is: [1, 1, 1] },
        { position: [-1, 2, 3], Id: [0, 0, 0], Is: [0, 0, 0] }, // black: contributes nothing
        { position: [0, -2, 3], Id: [0.5, 0, 0], Is: [0, 0, 0] }, // diffuse only
      ],
      camera: { eye: [0, 0, 4], target: [0, 0, 0], up: [0, 1, 0] },
      points: [{ position: [0, 0, 1], normal: [0, 0, 1] }],
      ...over,
    });
    if (!r.ok) throw new Error(JSON.stringify(r.problems));
    return r.scene;
  };
  const options = { ...defaultRenderOptions };

  it('leaves out a black light and keeps the others in order', () => {
    const { defines, lights } = specialisedVariant(sceneOf(), options);
    expect(lights.map((l) => l.position)).toEqual([[1, 2, 3], [0, -2, 3]]);
    expect(defines).toMatchObject({ NUM_LIGHTS: 2, HAS_AMBIENT: 1, HAS_DIFFUSE: 1, HAS_SPECULAR: 1, USE_BLINN: false, USE_NAIVE_POW: false });
    expect(defines.GBUFFER).toBeUndefined();
    expect(specialisedVariant(sceneOf(), options, true).defines.GBUFFER).toBe(1);
  });

  it('drops the specular code for k_s = 0, the ambient for I_a = 0, and every light when k_d and k_s are 0', () => {
    const noSpecular = specialisedVariant(sceneOf({ material: { ka: [1, 1, 1], kd: [0.5, 0.5, 0.5], ks: [0, 0, 0], n: 16 } }), options);
    expect(noSpecular.defines).toMatchObject({ HAS_SPECULAR: 0, HAS_DIFFUSE: 1, NUM_LIGHTS: 2 });
    expect(specialisedVariant(sceneOf({ ambient: [0, 0, 0] }), options).defines.HAS_AMBIENT).toBe(0);
    const unlit = specialisedVariant(sceneOf({ material: { ka: [1, 1, 1], kd: [0, 0, 0], ks: [0, 0, 0], n: 16 } }), options);
    expect(unlit.defines).toMatchObject({ NUM_LIGHTS: 0, HAS_DIFFUSE: 0, HAS_SPECULAR: 0, HAS_AMBIENT: 1 });
  });

  it('follows the terms switch, the solo light and the pitfall switches', () => {
    const specularOnly = specialisedVariant(sceneOf(), { ...options, terms: 'specular' });
    // the diffuse-only light has nothing to add to a specular image
    expect(specularOnly.defines).toMatchObject({ HAS_AMBIENT: 0, HAS_DIFFUSE: 0, HAS_SPECULAR: 1, NUM_LIGHTS: 1 });
    const solo = specialisedVariant(sceneOf(), { ...options, terms: 'light', soloLight: 2 });
    expect(solo.lights.map((l) => l.position)).toEqual([[0, -2, 3]]);
    expect(solo.defines).toMatchObject({ HAS_SPECULAR: 0, HAS_DIFFUSE: 1 });
    const pitfalls = specialisedVariant(sceneOf({ options: { specular: 'gated', reflect: 'glsl' } }), { ...options, reflectionModel: 'blinn', specularPower: 'naive' });
    expect(pitfalls.defines).toMatchObject({ USE_BLINN: true, USE_GATED: true, USE_REFLECT_GLSL: true, USE_NAIVE_POW: true });
    expect(genericVariant(options)).toEqual({ GENERIC: 1, SHADING: specialisedVariant(sceneOf(), options).defines.SHADING });
  });

  it('the switches outside the light loop are constants of the variant', () => {
    const d = specialisedVariant(sceneOf(), { ...options, renormalize: false, overexposure: true, backFaces: 'cull' }).defines;
    expect(d).toMatchObject({ RENORMALIZE: false, OVEREXPOSURE: true, FLIP_BACK_FACES: false });
    // the defaults: re-normalised, no hatching, back faces lit from their side
    expect(specialisedVariant(sceneOf(), options).defines).toMatchObject({ RENORMALIZE: true, OVEREXPOSURE: false, FLIP_BACK_FACES: true });
  });

  it('warms the variants asked for next: one light fewer, one more, k_s and k_d switched', () => {
    const next = neighbourVariants(sceneOf(), options);
    const counts = next.map((d) => d.NUM_LIGHTS);
    // three lights of which two contribute: one fewer drops the diffuse-only light, one more repeats it
    expect(counts).toEqual([1, 3, 2, 1]);
    expect(next[2]).toMatchObject({ HAS_SPECULAR: 0 });
    expect(next[3]).toMatchObject({ HAS_DIFFUSE: 0, HAS_SPECULAR: 1 });
    // one key names a variant: the same define set in another key order is the same variant
    const d = specialisedVariant(sceneOf(), options).defines;
    const reversed = Object.fromEntries(Object.entries(d).reverse());
    expect(definesKey(reversed)).toBe(definesKey(d));
    expect(new Set(next.map(definesKey)).size).toBe(next.length);
  });
});

describe('deferredVariant: which variants have a deferred lighting pass', () => {
  const o = defaultRenderOptions;
  const phong = (lights: number) => ({ SHADING: 2, NUM_LIGHTS: lights, HAS_AMBIENT: 1 });

  it('per-fragment Phong with lights, and the generic program whatever its light count', () => {
    expect(deferredVariant(phong(1), o)).toEqual({ ...phong(1), DEFERRED: 1 });
    expect(deferredVariant(phong(16), o)).toEqual({ ...phong(16), DEFERRED: 1 });
    expect(deferredVariant(genericVariant(o), o)).toEqual({ ...genericVariant(o), DEFERRED: 1 });
  });

  it('none for ambient alone (auto), flat and Gouraud, the read-back G-buffer, a deferred variant, or lightingPass forward', () => {
    expect(deferredVariant(phong(0), o)).toBeNull();
    expect(deferredVariant(phong(0), { lightingPass: 'deferred' })).toEqual({ ...phong(0), DEFERRED: 1 });
    expect(deferredVariant({ ...phong(2), SHADING: 1 }, o)).toBeNull();
    expect(deferredVariant({ ...phong(2), SHADING: 0 }, o)).toBeNull();
    expect(deferredVariant({ ...phong(2), GBUFFER: 1 }, o)).toBeNull();
    expect(deferredVariant({ ...phong(2), DEFERRED: 1 }, o)).toBeNull();
    expect(deferredVariant(phong(2), { lightingPass: 'forward' })).toBeNull();
    expect(deferredVariant(genericVariant(o), { lightingPass: 'forward' })).toBeNull();
  });
});
