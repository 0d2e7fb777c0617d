import { describe, expect, it } from 'vitest';
import { broadsideDirection, defaultObserver, orbitEye, worldVectors, zoomDistance, zoomFar, zoomMargin } from '../../../src/scene/observer';
import { presets, type PresetName } from '../../../src/scene/presets';
import { lookAt, mat4Identity, transformPoint } from '../../../src/math/mat4';
import type { Vec3 } from '../../../src/math/vec3';

const fov = (45 * Math.PI) / 180;

/** Where a world point lands on the observer's screen, in NDC (aspect 4:3), or null behind it. */
function ndc(o: { eye: number[]; target: number[]; up: number[] }, p: ArrayLike<number>): [number, number] | null {
  const v = lookAt(mat4Identity(), o.eye as [number, number, number], o.target as [number, number, number], o.up as [number, number, number]);
  const c = transformPoint([0, 0, 0], v, p as [number, number, number]);
  if (c[2] >= 0) return null;
  const t = Math.tan(fov / 2);
  return [c[0] / (-c[2] * t * (4 / 3)), c[1] / (-c[2] * t)];
}

describe('broadsideDirection', () => {
  it('is perpendicular to vectors that lie in one plane', () => {
    const s = Math.SQRT1_2;
    const w = broadsideDirection([[0, 1, 0], [-s, s, 0], [s, s, 0]] as Vec3[]);
    expect(Math.abs(w[2])).toBeCloseTo(1, 9);
  });
  it('is a unit vector for any input, also none or parallel ones', () => {
    for (const set of [[], [[1, 0, 0]], [[1, 0, 0], [1, 0, 0]], [[0, 0, 0]]] as Vec3[][]) {
      const w = broadsideDirection(set);
      expect(Math.hypot(w[0], w[1], w[2])).toBeCloseTo(1, 9);
      if (set.length && set[0][0] === 1) expect(Math.abs(w[0])).toBeLessThan(1e-9);
    }
  });
});

describe('defaultObserver', () => {
  for (const name of Object.keys(presets) as PresetName[]) {
    it(`frames the point and the eye of preset ${name}, seen from outside, with V not pointing at the observer`, () => {
      const scene = presets[name]();
      const o = defaultObserver(scene, scene.points[0]);
      const { P, V } = worldVectors(scene, scene.points[0]);
      const pP = ndc(o, P), pE = ndc(o, scene.camera.eye);
      expect(pP).not.toBeNull();
      expect(pE).not.toBeNull();
      for (const q of [pP!, pE!]) for (const x of q) expect(Math.abs(x)).toBeLessThan(1);
      // V seen from the side: its projection is long, not a dot
      const tip = ndc(o, [P[0] + V[0] * 0.5, P[1] + V[1] * 0.5, P[2] + V[2] * 0.5])!;
      expect(Math.hypot(tip[0] - pP![0], tip[1] - pP![1])).toBeGreaterThan(0.05);
      // the observer is not the scene's own camera
      expect(Math.hypot(o.eye[0] - scene.camera.eye[0], o.eye[1] - scene.camera.eye[1], o.eye[2] - scene.camera.eye[2])).toBeGreaterThan(0.5);
    });
  }
  it('shows the lecture example as on the slides: L to the left of N, R to the right', () => {
    const scene = presets.reflection();
    const o = defaultObserver(scene, scene.points[0]);
    const { P, L, R } = worldVectors(scene, scene.points[0]);
    const at = (d: ArrayLike<number>) => ndc(o, [P[0] + d[0] * 0.3, P[1] + d[1] * 0.3, P[2] + d[2] * 0.3])!;
    const p = ndc(o, P)!;
    expect(at(L[0])[0]).toBeLessThan(p[0]);
    expect(at(R[0])[0]).toBeGreaterThan(p[0]);
  });
  it('stays finite for degenerate and huge scenes', () => {
    const scene = presets.sphere();
    for (const eye of [[0, 0, 0], [1e150, 0, 0], [0, 1e-150, 0]] as Array<[number, number, number]>) {
      const o = defaultObserver({ ...scene, camera: { ...scene.camera, eye } }, { position: [0, 0, 0], normal: [0, 0, 0] });
      for (const v of [o.eye, o.target, o.up]) for (const x of v) expect(Number.isFinite(x)).toBe(true);
      expect(o.eye).not.toEqual(o.target);
    }
  });
});

describe('zoomDistance: the eye never enters the mesh', () => {
  const z = [0, 0, 1];
  it('stops just outside the bounding sphere around the target', () => {
    expect(zoomDistance(3, 0.1, [0, 0, 0], z, [0, 0, 0], 1)).toBeCloseTo(1 + zoomMargin, 12);
    let d = 3;
    for (let i = 0; i < 200; i++) d = zoomDistance(d, 1 / 1.1, [0, 0, 0], z, [0, 0, 0], 1);
    expect(d).toBeCloseTo(1 + zoomMargin, 12);
    // a model that scales the sphere by 2 (the caller passes the world radius)
    expect(zoomDistance(10, 0.01, [0, 0, 0], z, [0, 0, 0], 2)).toBeCloseTo(2 + 2 * zoomMargin, 12);
  });
  it('a target off the centre: where the ray towards the eye leaves the sphere', () => {
    // from (0, 0.6, 0) along +z the unit sphere is left at z = 0.8
    expect(zoomDistance(5, 0.01, [0, 0.6, 0], z, [0, 0, 0], 1)).toBeCloseTo(0.8 + zoomMargin, 12);
    // a target outside, the sphere between it and the eye: the eye stays beyond the sphere
    expect(zoomDistance(10, 0.01, [0, 0, -3], z, [0, 0, 0], 1)).toBeCloseTo(4 + zoomMargin, 12);
  });
  it('beside the mesh it may come near the target, not onto it', () => {
    expect(zoomDistance(5, 0.001, [3, 0, 0], z, [0, 0, 0], 1)).toBeCloseTo(zoomMargin, 12);
    expect(zoomDistance(5, 0.5, [3, 0, 0], z, [0, 0, 0], 1)).toBe(2.5);
  });
  it('an eye already inside only stops moving in, and zooms out freely', () => {
    expect(zoomDistance(0.5, 0.9, [0, 0, 0], z, [0, 0, 0], 1)).toBe(0.5);
    expect(zoomDistance(0.5, 1.1, [0, 0, 0], z, [0, 0, 0], 1)).toBeCloseTo(0.55, 12);
  });
  it('zooming out ends at zoomFar; nothing becomes NaN', () => {
    expect(zoomDistance(150, 2, [0, 0, 0], z, [0, 0, 0], 1)).toBe(zoomFar);
    expect(zoomDistance(300, 1.1, [0, 0, 0], z, [0, 0, 0], 1)).toBe(300);
    expect(zoomDistance(3, NaN, [0, 0, 0], z, [0, 0, 0], 1)).toBe(3);
    expect(zoomDistance(3, 0.5, [0, 0, 0], z, [0, 0, 0], NaN)).toBe(1.5);
    expect(zoomDistance(3, 0.5, [NaN, 0, 0], z, [0, 0, 0], 1)).toBe(1.5);
    expect(zoomDistance(3, 0.5, [0, 0, 0], z, [0, 0, 0], Infinity)).toBe(1.5);
  });
});

describe('orbitEye', () => {
  const camera = { eye: [0, 0, 5] as [number, number, number], target: [1, 2, 3] as [number, number, number], up: [0, 1, 0] as [number, number, number] };
  const dist = (e: readonly number[]) => Math.hypot(e[0] - 1, e[1] - 2, e[2] - 3);

  it('keeps the distance to the target, and a yaw turns about the up vector (the height stays)', () => {
    const out: [number, number, number] = [0, 0, 0];
    orbitEye(out, camera, 0.7, 0);
    expect(dist(out)).toBeCloseTo(dist(camera.eye), 12);
    expect(out[1]).toBeCloseTo(camera.eye[1], 12);
    expect(out[0]).not.toBeCloseTo(camera.eye[0], 3);
  });

  it('a full turn of yaw comes back; pitch stops short of the up vector', () => {
    const out: [number, number, number] = [0, 0, 0];
    orbitEye(out, camera, 2 * Math.PI, 0);
    for (let k = 0; k < 3; k++) expect(out[k]).toBeCloseTo(camera.eye[k], 10);
    orbitEye(out, camera, 0, 10);
    const up = (out[1] - 2) / dist(out);
    expect(up).toBeLessThan(Math.sin((89 * Math.PI) / 180) + 1e-9);
    expect(up).toBeGreaterThan(0.99);
  });

  it('writes into its out argument, which may be the eye itself', () => {
    const eye: [number, number, number] = [...camera.eye];
    const expected = orbitEye([0, 0, 0], camera, 0.3, -0.2);
    const same = orbitEye(eye, { ...camera, eye }, 0.3, -0.2);
    expect(same).toBe(eye);
    for (let k = 0; k < 3; k++) expect(eye[k]).toBeCloseTo(expected[k], 12);
  });
});
