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

describe('LightingProxy', () => {
  const scene = (eye: [number, number, number]): RenderScene => ({
    ambient: [0.1, 0.1, 0.1], material: { ka: [1, 1, 1], kd: [1, 1, 1], ks: [1, 1, 1], n: 32 },
    lights: [], camera: { eye, target: [0, 0, 0], up: [0, 1, 0] }, model: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
    options: { specular: 'lecture', reflect: 'lecture' },
  });
  const sphere = { center: [0.2, 0, 0], radius: 1 };
  // a sphere mesh: its box is the cube around its sphere
  const round = new LightingProxy(sphere, { min: [-0.8, -1, -1], max: [1.2, 1, 1] });
  // a flat, wide mesh (like the teapot): its box covers far less of the screen than its sphere
  const flat = new LightingProxy(sphere, { min: [-0.8, -0.2, -0.3], max: [1.2, 0.2, 0.3] });

  it("holds the mesh: the polyhedron's vertices outside the sphere, the box 1 % of the radius outside the bounds", () => {
    const p = round.hull.positions;
    for (let i = 0; i < p.length; i += 3) expect(Math.hypot(p[i] - 0.2, p[i + 1], p[i + 2])).toBeGreaterThanOrEqual(1.01);
    const b = flat.box.positions;
    const xs = [0, 3, 6, 9, 12, 15, 18, 21].map((i) => b[i]), ys = xs.map((_, j) => b[3 * j + 1]);
    const got = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
    [-0.81, 1.21, -0.21, 0.21].forEach((x, i) => expect(got[i]).toBeCloseTo(x, 12));
  });

  it("the box is closed and wound outward: every face's normal points away from its centre, every edge in both directions once", () => {
    const { positions: p, indices } = flat.box;
    const c = [0.2, 0, 0];
    const edges = new Set<string>();
    for (let f = 0; f < indices.length; f += 3) {
      const [a, b, d] = [indices[f], indices[f + 1], indices[f + 2]].map((i) => [p[3 * i], p[3 * i + 1], p[3 * i + 2]]);
      const u = b.map((x, k) => x - a[k]), v = d.map((x, k) => x - a[k]);
      const n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
      expect(n[0] * (a[0] - c[0]) + n[1] * (a[1] - c[1]) + n[2] * (a[2] - c[2])).toBeGreaterThan(0);
      for (let e = 0; e < 3; e++) edges.add(`${indices[f + e]}>${indices[f + ((e + 1) % 3)]}`);
    }
    for (const e of edges) expect(edges.has(e.split('>').reverse().join('>'))).toBe(true);
    expect(indices.length).toBe(36);
  });

  it('bounds every vertex on screen, or none where one is not in front of the eye', () => {
    const far = cameraFrame(scene([0, 0, 5]), defaultRenderOptions, sphere, 1.5);
    const b = round.hull.ndcBounds(far.modelView, far.projection);
    expect(b).not.toBeNull();
    expect(b![0]).toBeLessThan(b![1]);
    expect(b![2]).toBeLessThan(b![3]);
    const inside = cameraFrame(scene([0.2, 0, 0.5]), defaultRenderOptions, sphere, 1.5);
    expect(round.hull.ndcBounds(inside.modelView, inside.projection)).toBeNull();
    // just outside the sphere but inside the polyhedron's corners
    const corner = cameraFrame(scene([0.2, 0, 1.02]), defaultRenderOptions, sphere, 1.5);
    expect(round.hull.ndcBounds(corner.modelView, corner.projection)).toBeNull();
  });

  it('chooses the box for a flat mesh, the polyhedron for a round one, neither with the eye inside; from an observer too', () => {
    const f = cameraFrame(scene([0, 0.4, 3.2]), defaultRenderOptions, sphere, 16 / 9);
    expect(flat.choose(f.modelView, f.projection)).toBe(flat.box);
    expect(round.choose(f.modelView, f.projection)).toBe(round.hull);
    const inside = cameraFrame(scene([0.2, 0, 0.1]), defaultRenderOptions, sphere, 1.5);
    expect(round.choose(inside.modelView, inside.projection)).toBeNull();
    const outside = observerFrame(f, { eye: [4, 3, 2], target: [0, 0, 0], up: [0, 1, 0] }, defaultRenderOptions.fovY, 1.5);
    const within = observerFrame(f, { eye: [0.3, 0.1, 0], target: [0, 0, -5], up: [0, 1, 0] }, defaultRenderOptions.fovY, 1.5);
    expect(round.choose(outside.modelView, outside.projection)).not.toBeNull();
    expect(round.choose(within.modelView, within.projection)).toBeNull();
  });
});
