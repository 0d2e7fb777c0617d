import { describe, expect, it } from 'vitest';
import { circumscribedPolyhedron, LightingProxy } from '../../../src/gl/deferred';
import { cameraFrame, observerFrame } from '../../../src/gl/frame';
import { defaultRenderOptions } from '../../../src/gl/render-options';
import type { RenderScene } from '../../../src/gl/variants';

describe('circumscribedPolyhedron', () => {
  const { positions: p, indices } = circumscribedPolyhedron(1.01);
  const vertex = (i: number) => [p[3 * i], p[3 * i + 1], p[3 * i + 2]];
  const faces = Array.from({ length: indices.length / 3 }, (_, f) => [indices[3 * f], indices[3 * f + 1], indices[3 * f + 2]].map(vertex));
  const plane = ([a, b, c]: number[][]) => {
    const u = b.map((x, k) => x - a[k]), v = c.map((x, k) => x - a[k]);
    const n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
    const len = Math.hypot(n[0], n[1], n[2]);
    const unit = n.map((x) => x / len);
    return { n: unit, d: unit[0] * a[0] + unit[1] * a[1] + unit[2] * a[2] };
  };

  it('has 80 faces, every face plane outside the sphere by the margin and wound outward', () => {
    expect(faces.length).toBe(80);
    for (const f of faces) expect(plane(f).d).toBeGreaterThanOrEqual(1.01 - 1e-12);
  });

  it('is convex: every vertex lies on the inner side of every face plane, so its front faces cover its outline once', () => {
    for (const f of faces) {
      const { n, d } = plane(f);
      for (let i = 0; i < p.length / 3; i++) {
        const v = vertex(i);
        expect(n[0] * v[0] + n[1] * v[1] + n[2] * v[2]).toBeLessThanOrEqual(d + 1e-12);
      }
    }
  });

  it('is closed: every edge belongs to two faces, once in each direction', () => {
    const edges = new Map<string, number>();
    for (let f = 0; f < indices.length; f += 3) {
      for (let e = 0; e < 3; e++) {
        const key = `${indices[f + e]}>${indices[f + ((e + 1) % 3)]}`;
        edges.set(key, (edges.get(key) ?? 0) + 1);
      }
    }
    for (const [key, count] of edges) {
      const [a, b] = key.split('>');
      expect(count).toBe(1);
      expect(edges.get(`${b}>${a}`)).toBe(1);
    }
  });
});

describe('LightingProxy.inFront', () => {
  const scene = (eye: [number, number, number]): RenderScene => ({
    ambient: [0.1, 0.1, 0.1], material: { ka: [1, 1, 1], kd: [1, 1, 1], ks: [1, 1, 1], n: 32 },
    lights: [], camera: { eye, target: [0, 0, 0], up: [0, 1, 0] }, model: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
    options: { specular: 'lecture', reflect: 'lecture' },
  });
  const sphere = { center: [0.2, 0, 0], radius: 1 };
  const proxy = new LightingProxy(sphere);

  it('holds the mesh sphere: every vertex at least the radius from its centre', () => {
    for (let i = 0; i < proxy.positions.length; i += 3) {
      const d = Math.hypot(proxy.positions[i] - 0.2, proxy.positions[i + 1], proxy.positions[i + 2]);
      expect(d).toBeGreaterThanOrEqual(1.01);
    }
  });

  it('is true for a mesh well in front of the camera, false when the eye is at or inside the polyhedron', () => {
    const far = cameraFrame(scene([0, 0, 5]), defaultRenderOptions, sphere, 1.5);
    expect(proxy.inFront(far.modelView, far.projection)).toBe(true);
    const inside = cameraFrame(scene([0.2, 0, 0.5]), defaultRenderOptions, sphere, 1.5);
    expect(proxy.inFront(inside.modelView, inside.projection)).toBe(false);
    // just outside the sphere but inside the polyhedron's corners
    const corner = cameraFrame(scene([0.2, 0, 1.02]), defaultRenderOptions, sphere, 1.5);
    expect(proxy.inFront(corner.modelView, corner.projection)).toBe(false);
  });

  it('follows the observer: the polyhedron seen from outside, from an observer inside it', () => {
    const f = cameraFrame(scene([0, 0, 5]), defaultRenderOptions, sphere, 1.5);
    const outside = observerFrame(f, { eye: [4, 3, 2], target: [0, 0, 0], up: [0, 1, 0] }, defaultRenderOptions.fovY, 1.5);
    const inside = observerFrame(f, { eye: [0.3, 0.1, 0], target: [0, 0, -5], up: [0, 1, 0] }, defaultRenderOptions.fovY, 1.5);
    expect(proxy.inFront(outside.modelView, outside.projection)).toBe(true);
    expect(proxy.inFront(inside.modelView, inside.projection)).toBe(false);
  });
});
