import { describe, expect, it } from 'vitest';
import { cameraFrame, eyeOutside, gizmoPosition, gpuLights, insetRectangle, mirrors, observerFrame, sphereScreenBounds, type Frame } from '../../../src/gl/frame';
import { defaultRenderOptions } from '../../../src/gl/render-options';
import { mat4Identity, transformPoint } from '../../../src/math/mat4';
import { viewMatrix } from '../../../src/scene/camera-space';
import type { SceneLight } from '../../../src/scene/types';
import type { RenderScene } from '../../../src/gl/variants';

const light = (position: [number, number, number]): SceneLight => ({ name: 'L', position, Id: [1, 1, 1], Is: [1, 1, 1], attenuation: [1, 0, 0] });

function scene(eye: [number, number, number], model = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]): RenderScene {
  return {
    ambient: [0.1, 0.1, 0.1], material: { ka: [1, 1, 1], kd: [1, 1, 1], ks: [1, 1, 1], n: 32 },
    lights: [light([0, 0, 10])], camera: { eye, target: [0, 0, 0], up: [0, 1, 0] }, model,
    options: { specular: 'lecture', reflect: 'lecture' },
  };
}
const unitSphere = { center: [0, 0, 0], radius: 1 };

describe('cameraFrame', () => {
  it('puts the mesh between near and far, and the GPU positions relative to the mesh centre (origin)', () => {
    const f = cameraFrame(scene([0, 0, 4]), defaultRenderOptions, unitSphere, 1.5);
    expect(f.scale).toBe(1);
    expect(f.origin).toEqual([0, 0, -4]);
    // the mesh centre goes to the origin of the GPU's positions
    expect(f.modelView[14]).toBeCloseTo(0, 6);
    expect(f.near).toBeLessThan(3);
    expect(f.far).toBeGreaterThan(5);
    expect(f.radius).toBeCloseTo(1, 12);
  });

  it('divides camera space by a power of two for a scene beyond float32, and keeps the normal matrix unscaled', () => {
    const k = 1e100;
    const model = [k, 0, 0, 0, 0, k, 0, 0, 0, 0, k, 0, 0, 0, 0, 1];
    const f = cameraFrame(scene([0, 0, 4 * k], model), defaultRenderOptions, unitSphere, 1);
    expect(Math.log2(f.scale) % 1).toBe(0);
    expect(Math.abs(f.origin[2])).toBeLessThan(16);
    for (const x of f.modelView) expect(Number.isFinite(x)).toBe(true);
    expect(Math.abs(f.normalMatrix[0] - 1)).toBeLessThan(1e-6);
  });
});

describe('gizmos and lights', () => {
  it('a light far ahead on the view axis is at the centre of the screen; one behind the viewer has no gizmo', () => {
    // the eye at z = 4 looks down −z at the origin
    const f = cameraFrame(scene([0, 0, 4]), defaultRenderOptions, unitSphere, 1);
    const ahead = gizmoPosition(f, light([0, 0, -1e30]))!;
    expect(ahead[0]).toBeCloseTo(0, 9);
    expect(ahead[1]).toBeCloseTo(0, 9);
    expect(gizmoPosition(f, light([0, 0, 100]))).toBeNull();
  });

  it('the GPU lights are camera coordinates relative to the frame origin', () => {
    const s = scene([0, 0, 4]);
    const f = cameraFrame(s, defaultRenderOptions, unitSphere, 1);
    const [g] = gpuLights(f, s.lights);
    const camera = transformPoint([0, 0, 0], viewMatrix(mat4Identity(), s.camera), s.lights[0].position);
    for (let c = 0; c < 3; c++) expect(g.position[c]).toBeCloseTo(camera[c] - f.origin[c], 9);
  });
});

describe('observerFrame', () => {
  it('changes only the map to clip space: lighting matrices and origin stay those of the scene camera', () => {
    const s = scene([0, 0, 4]);
    const f = cameraFrame(s, defaultRenderOptions, unitSphere, 1);
    const o = observerFrame(f, { eye: [6, 2, 0], target: [0, 0, 0], up: [0, 1, 0] }, defaultRenderOptions.fovY, 1);
    expect(o.modelView).toEqual(f.modelView);
    expect(o.normalMatrix).toEqual(f.normalMatrix);
    expect(o.origin).toEqual(f.origin);
    expect(o.projection).not.toEqual(f.projection);
  });
});

describe('mirrors, eyeOutside and the inset', () => {
  it('a negative determinant mirrors; a rotation does not', () => {
    expect(mirrors([-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])).toBe(true);
    expect(mirrors([0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])).toBe(false);
  });

  it('the eye is outside the mesh sphere as the model places it', () => {
    const scaled = [3, 0, 0, 0, 0, 3, 0, 0, 0, 0, 3, 0, 0, 0, 0, 1];
    expect(eyeOutside([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], [0, 0, 2], unitSphere)).toBe(true);
    expect(eyeOutside(scaled, [0, 0, 2], unitSphere)).toBe(false);
    // a singular model has no inside to speak of: culling is not assumed
    expect(eyeOutside([0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1], [0, 0, 2], unitSphere)).toBe(false);
  });

  it('the inset lies inside the canvas, in the lower right, 30 % wide, with the canvas aspect', () => {
    for (const [w, h] of [[1280, 720], [390, 844], [2, 2]]) {
      const r = insetRectangle(w, h);
      expect(r.x + r.width).toBeLessThanOrEqual(w);
      expect(r.y).toBeGreaterThanOrEqual(0);
      expect(r.y + r.height).toBeLessThanOrEqual(Math.max(h, 2));
      if (w > 100) expect(r.width / w).toBeCloseTo(0.3, 2);
    }
  });
});

describe('sphereScreenBounds', () => {
  /** Points on the frame's bounding sphere (a Fibonacci lattice) in normalised device coordinates. */
  function projectedSphere(f: Frame, count = 20000): number[][] {
    const m = f.clipFromCamera, out: number[][] = [];
    for (let i = 0; i < count; i++) {
      const z = 1 - (2 * (i + 0.5)) / count, rho = Math.sqrt(1 - z * z), phi = i * 2.399963229728653;
      const d = [rho * Math.cos(phi), rho * Math.sin(phi), z];
      const p = [0, 1, 2].map((k) => (f.center[k] + f.radius * d[k]) / f.scale);
      const clip = [0, 1, 3].map((r) => m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r]);
      out.push([clip[0] / clip[2], clip[1] / clip[2]]);
    }
    return out;
  }
  const observer = { eye: [5, 3, -2] as [number, number, number], target: [0.5, 0, 0] as [number, number, number], up: [0, 1, 0] as [number, number, number] };
  const offCentre = { center: [0.3, -0.2, 0.1], radius: 0.7 };
  const cases: Array<[string, Frame]> = [
    ['on the axis', cameraFrame(scene([0, 0, 4]), defaultRenderOptions, unitSphere, 16 / 9)],
    ['off-centre, seen obliquely', cameraFrame(scene([2.5, 1.5, 2]), defaultRenderOptions, offCentre, 4 / 3)],
    ['close to the eye, wide', cameraFrame(scene([0, 0, 1.3]), { ...defaultRenderOptions, fovY: 1.6 }, unitSphere, 1)],
    ['scaled far away', cameraFrame(scene([0, 0, 4e6], [1e5, 0, 0, 0, 0, 1e5, 0, 0, 0, 0, 1e5, 0, 3e5, 0, 0, 1]), defaultRenderOptions, unitSphere, 2)],
    ['from an observer', observerFrame(cameraFrame(scene([0, 0, 4]), defaultRenderOptions, offCentre, 1.5), observer, defaultRenderOptions.fovY, 1.5)],
  ];
  for (const [name, f] of cases) {
    it(`holds every point of the projected sphere and touches it on all four sides: ${name}`, () => {
      const b = sphereScreenBounds(f);
      expect(b).not.toBeNull();
      const [x0, x1, y0, y1] = b!;
      const pts = projectedSphere(f);
      const tol = 1e-9 * Math.max(1, Math.abs(x0), Math.abs(x1), Math.abs(y0), Math.abs(y1));
      const xs = pts.map((p) => p[0]), ys = pts.map((p) => p[1]);
      const [px0, px1, py0, py1] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
      expect(px0).toBeGreaterThanOrEqual(x0 - tol);
      expect(px1).toBeLessThanOrEqual(x1 + tol);
      expect(py0).toBeGreaterThanOrEqual(y0 - tol);
      expect(py1).toBeLessThanOrEqual(y1 + tol);
      // tight: the lattice comes within 2 % of the width of every side
      const w = x1 - x0, h = y1 - y0;
      expect(px0 - x0).toBeLessThan(0.02 * w);
      expect(x1 - px1).toBeLessThan(0.02 * w);
      expect(py0 - y0).toBeLessThan(0.02 * h);
      expect(y1 - py1).toBeLessThan(0.02 * h);
    });
  }
  it('is null where the sphere reaches the eye (no finite bound), and never NaN', () => {
    const f = cameraFrame(scene([0, 0, 4]), defaultRenderOptions, unitSphere, 1.5);
    expect(sphereScreenBounds({ ...f, center: [0, 0, -0.5] })).toBeNull();
    expect(sphereScreenBounds({ ...f, center: [0, 0, -1] })).toBeNull();
    expect(sphereScreenBounds({ ...f, center: [0, 0, 3] })).toBeNull();
    expect(sphereScreenBounds({ ...f, radius: NaN })).toBeNull();
    expect(sphereScreenBounds({ ...f, radius: 0 })).toEqual(expect.arrayContaining([expect.any(Number)]));
  });
});
