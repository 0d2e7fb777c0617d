import { describe, expect, it } from 'vitest';
import { cameraFrame, eyeOutside, gizmoPosition, gpuLights, insetRectangle, mirrors, observerFrame } from '../../../src/gl/frame';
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
