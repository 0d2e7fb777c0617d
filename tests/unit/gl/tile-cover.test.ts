import { beforeAll, describe, expect, it } from 'vitest';
import { convexHullArea, LightingProxy, loadTileCover, tileCoverLoaded } from '../../../src/gl/deferred';
import { cameraFrame, gpuLights, observerFrame } from '../../../src/gl/frame';
import { defaultRenderOptions } from '../../../src/gl/render-options';
import { backFacing, clusterBoxes, projectionCentre, skippedLights, TileCover, tileSize, tileVertexSize, type PixelRect } from '../../../src/gl/tile-cover';
import type { RenderScene } from '../../../src/gl/variants';
import { torus } from '../../../src/mesh/shapes';
import { uvSphere } from '../../../src/mesh/sphere';
import { teapot } from '../../../src/mesh/teapot';
import { boundingSphere, bounds, fitToUnitSphere, type Mesh } from '../../../src/mesh/types';
import { mulberry32 } from '../../../src/lesson/random';

const scene = (eye: [number, number, number], model = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]): RenderScene => ({
  ambient: [0.1, 0.1, 0.1], material: { ka: [1, 1, 1], kd: [1, 1, 1], ks: [1, 1, 1], n: 32 },
  lights: [], camera: { eye, target: [0, 0, 0], up: [0, 1, 0] }, model,
  options: { specular: 'lecture', reflect: 'lecture' },
});

/** The pixel rectangles of `cover`'s output, back from NDC. */
function rects(out: Float32Array, vertices: number, view: PixelRect): PixelRect[] {
  const r: PixelRect[] = [];
  for (let v = 0; v < vertices; v += 6) {
    const xs = [0, 1, 2, 3, 4, 5].map((k) => view.x + ((out[tileVertexSize * (v + k)] + 1) / 2) * view.width);
    const ys = [0, 1, 2, 3, 4, 5].map((k) => view.y + ((out[tileVertexSize * (v + k) + 1] + 1) / 2) * view.height);
    const x = Math.round(Math.min(...xs)), y = Math.round(Math.min(...ys));
    r.push({ x, y, width: Math.round(Math.max(...xs)) - x, height: Math.round(Math.max(...ys)) - y });
  }
  return r;
}

/**
 * The pixels whose centres the mesh's triangles cover (a rasteriser's rule, with the float64
 * projection), as a mask over the viewport; a triangle with a vertex behind the eye is skipped (the
 * cover refuses those views anyway).
 */
function rasterise(mesh: Mesh, mv: ArrayLike<number>, pr: ArrayLike<number>, view: PixelRect, frontOnly = false): Uint8Array {
  const mask = new Uint8Array(view.width * view.height);
  const p = mesh.positions, idx = mesh.indices;
  const screen = (i: number) => {
    const e = [0, 1, 2, 3].map((k) => mv[k] * p[3 * i] + mv[4 + k] * p[3 * i + 1] + mv[8 + k] * p[3 * i + 2] + mv[12 + k]);
    const c = [0, 1, 3].map((r) => pr[r] * e[0] + pr[4 + r] * e[1] + pr[8 + r] * e[2] + pr[12 + r] * e[3]);
    return [((c[0] / c[2] + 1) / 2) * view.width, ((c[1] / c[2] + 1) / 2) * view.height, c[2]];
  };
  const edge = (a: number[], b: number[], x: number, y: number) => (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]);
  for (let f = 0; f < idx.length; f += 3) {
    const [a, b, c] = [idx[f], idx[f + 1], idx[f + 2]].map(screen);
    if (!(a[2] > 0 && b[2] > 0 && c[2] > 0)) continue;
    // counter-clockwise on screen is a front face (no mirroring model here)
    if (frontOnly && !(edge(a, b, c[0], c[1]) > 0)) continue;
    const x0 = Math.max(0, Math.floor(Math.min(a[0], b[0], c[0]))), x1 = Math.min(view.width - 1, Math.ceil(Math.max(a[0], b[0], c[0])));
    const y0 = Math.max(0, Math.floor(Math.min(a[1], b[1], c[1]))), y1 = Math.min(view.height - 1, Math.ceil(Math.max(a[1], b[1], c[1])));
    for (let y = y0; y <= y1; y++) {
      for (let x = x0; x <= x1; x++) {
        const w0 = edge(b, c, x + 0.5, y + 0.5), w1 = edge(c, a, x + 0.5, y + 0.5), w2 = edge(a, b, x + 0.5, y + 0.5);
        if ((w0 >= 0 && w1 >= 0 && w2 >= 0) || (w0 <= 0 && w1 <= 0 && w2 <= 0)) mask[y * view.width + x] = 1;
      }
    }
  }
  return mask;
}

describe('clusterBoxes', () => {
  it('puts every triangle into a box that holds its vertices, at most the given number per box', () => {
    const mesh = fitToUnitSphere(teapot(4));
    const per = 50;
    const boxes = clusterBoxes(mesh.positions, mesh.indices, per, 0);
    const triangles = mesh.indices.length / 3;
    expect(boxes.length / 6).toBeGreaterThanOrEqual(Math.ceil(triangles / per));
    expect(boxes.length / 6).toBeLessThanOrEqual(2 * Math.ceil(triangles / per));
    // every triangle lies in at least one box (its own cluster's)
    const p = mesh.positions;
    for (let t = 0; t < triangles; t++) {
      const inBox = (i: number) =>
        [0, 1, 2].every((v) => [0, 1, 2].every((k) => {
          const x = Math.fround(p[3 * mesh.indices[3 * t + v] + k]);
          return x >= boxes[i + k] && x <= boxes[i + 3 + k];
        }));
      let found = false;
      for (let i = 0; i < boxes.length && !found; i += 6) found = inBox(i);
      expect(found).toBe(true);
    }
  });

  it('leaves non-finite vertices out of the boxes (the GPU draws no such triangle), and gives nothing for no triangles', () => {
    expect(clusterBoxes([], [], 16, 0).length).toBe(0);
    // three triangles, one per cluster: finite, one vertex NaN, all vertices NaN or infinite
    const p = [0, 0, 0, 1, 0, 0, 0, 1, 0, NaN, 0, 0, NaN, NaN, NaN, Infinity, 0, 0];
    const boxes = Array.from(clusterBoxes(p, [0, 1, 2, 0, 1, 3, 4, 5, 4], 1, 0));
    expect(boxes.every(Number.isFinite)).toBe(true);
    const sorted = [boxes.slice(0, 6), boxes.slice(6)].sort((a, b) => a[4] - b[4]);
    expect(sorted).toEqual([[0, 0, 0, 1, 0, 0], [0, 0, 0, 1, 1, 0]]);
  });
});

describe('TileCover', () => {
  const meshes: [string, Mesh][] = [
    ['the teapot', fitToUnitSphere(teapot(4))],
    ['a torus', torus(0.7, 0.3, 48, 24)],
    ['a sphere', uvSphere(32, 16)],
  ];
  const view: PixelRect = { x: 0, y: 0, width: 320, height: 180 };
  const random = mulberry32(7);
  // eyes around the mesh, a non-uniform scaling with a mirror, and an observer's view
  const eyes: [number, number, number][] = [[0, 0.4, 3.2], [2.5, 1.5, -1], [0.1, -3, 0.4], [0, 0, 1.8]];
  for (let i = 0; i < 4; i++) eyes.push([4 * random() - 2, 4 * random() - 2, 2 + 2 * random()]);
  const models = [
    [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
    [-1.6, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 1, 0, 0.2, 0, 0, 1],
  ];

  for (const [name, mesh] of meshes) {
    it(`covers every pixel ${name} covers, with rectangles that do not overlap, inside the scissor box`, () => {
      const s = boundingSphere(mesh.positions);
      const cover = new TileCover(mesh.positions, mesh.indices, s.radius, s.center);
      const out = new Float32Array(6 * tileVertexSize * 23 * 41);
      let checked = 0;
      for (const eye of eyes) {
        for (const model of models) {
          const f = cameraFrame(scene(eye, model), defaultRenderOptions, s, view.width / view.height);
          for (const [mv, pr] of [
            [f.modelView, f.projection],
            [observerFrame(f, { eye: [3, 2, 4], target: [0, 0, 0], up: [0, 1, 0] }, defaultRenderOptions.fovY, 16 / 9).modelView, observerFrame(f, { eye: [3, 2, 4], target: [0, 0, 0], up: [0, 1, 0] }, defaultRenderOptions.fovY, 16 / 9).projection],
          ]) {
            const clip = { x: 3, y: 5, width: 300, height: 170 };
            const got = cover.cover(mv, pr, view, clip, out);
            if (!got) continue;
            const mask = rasterise(mesh, mv, pr, view);
            const lit = new Uint8Array(view.width * view.height);
            let pixels = 0;
            for (const r of rects(out, got.vertices, view)) {
              pixels += r.width * r.height;
              expect(r.x).toBeGreaterThanOrEqual(clip.x);
              expect(r.y).toBeGreaterThanOrEqual(clip.y);
              expect(r.x + r.width).toBeLessThanOrEqual(clip.x + clip.width);
              expect(r.y + r.height).toBeLessThanOrEqual(clip.y + clip.height);
              for (let y = r.y; y < r.y + r.height; y++) for (let x = r.x; x < r.x + r.width; x++) lit[y * view.width + x]++;
            }
            expect(pixels).toBe(got.pixels);
            let missed = 0, twice = 0, mesh_ = 0;
            for (let y = 0; y < view.height; y++) {
              for (let x = 0; x < view.width; x++) {
                const inClip = x >= clip.x && x < clip.x + clip.width && y >= clip.y && y < clip.y + clip.height;
                if (mask[y * view.width + x] && inClip) {
                  mesh_++;
                  if (!lit[y * view.width + x]) missed++;
                }
                if (lit[y * view.width + x] > 1) twice++;
              }
            }
            expect(missed).toBe(0);
            expect(twice).toBe(0);
            if (mesh_ > 0) checked++;
          }
        }
      }
      expect(checked).toBeGreaterThan(8);
    });
  }

  it('refuses a view where a box corner is not in front of the eye', () => {
    const mesh = uvSphere(16, 8);
    const s = boundingSphere(mesh.positions);
    const cover = new TileCover(mesh.positions, mesh.indices, s.radius, s.center);
    const inside = cameraFrame(scene([0, 0, 0.3]), defaultRenderOptions, s, 16 / 9);
    expect(cover.cover(inside.modelView, inside.projection, view, view, new Float32Array(100000))).toBeNull();
  });

  it('refuses an output array too small, and covers nothing in an empty scissor box', () => {
    const mesh = uvSphere(16, 8);
    const s = boundingSphere(mesh.positions);
    const cover = new TileCover(mesh.positions, mesh.indices, s.radius, s.center);
    const f = cameraFrame(scene([0, 0, 3]), defaultRenderOptions, s, 16 / 9);
    expect(cover.cover(f.modelView, f.projection, view, view, new Float32Array(17))).toBeNull();
    expect(cover.cover(f.modelView, f.projection, view, { x: 10, y: 10, width: 0, height: 5 }, new Float32Array(100))).toEqual({ vertices: 0, pixels: 0 });
  });

  it('tiles are whole tiles of the scissor box, clipped only at its far edges', () => {
    const mesh = uvSphere(16, 8);
    const s = boundingSphere(mesh.positions);
    const cover = new TileCover(mesh.positions, mesh.indices, s.radius, s.center);
    const f = cameraFrame(scene([0, 0, 3]), defaultRenderOptions, s, 16 / 9);
    const out = new Float32Array(100000);
    const clip = { x: 13, y: 7, width: 250, height: 161 };
    const got = cover.cover(f.modelView, f.projection, view, clip, out)!;
    for (const r of rects(out, got.vertices, view)) {
      expect((r.x - clip.x) % tileSize).toBe(0);
      expect((r.y - clip.y) % tileSize).toBe(0);
      if (r.x + r.width !== clip.x + clip.width) expect(r.width % tileSize).toBe(0);
      if (r.y + r.height !== clip.y + clip.height) expect(r.height % tileSize).toBe(0);
    }
  });
});

describe('LightingProxy.plan', () => {
  const view: PixelRect = { x: 0, y: 0, width: 1280, height: 720 };

  it('uses the convex shapes until the tile cover has loaded, which the first plan starts', async () => {
    const mesh = fitToUnitSphere(teapot(4));
    const s = boundingSphere(mesh.positions);
    const proxy = new LightingProxy({ center: s.center, radius: s.radius }, bounds(mesh.positions), mesh);
    const f = cameraFrame(scene([0, 0.4, 3.2]), defaultRenderOptions, s, 16 / 9);
    const first = tileCoverLoaded() ? null : proxy.plan(f.modelView, f.projection, view, view);
    if (first !== null) expect(first).toBe(proxy.box);
    await loadTileCover();
    expect(tileCoverLoaded()).toBe(true);
    expect(proxy.plan(f.modelView, f.projection, view, view)).not.toBe(proxy.box);
  });

  const plan = (mesh: Mesh, eye: [number, number, number]) => {
    const s = boundingSphere(mesh.positions);
    const proxy = new LightingProxy({ center: s.center, radius: s.radius }, bounds(mesh.positions), mesh);
    const f = cameraFrame(scene(eye), defaultRenderOptions, s, 16 / 9);
    return { proxy, got: proxy.plan(f.modelView, f.projection, view, view) };
  };

  beforeAll(async () => {
    await loadTileCover();
  });

  it("takes the tiles for the teapot and the polyhedron for a sphere, the benchmark's view", () => {
    const teapotPlan = plan(fitToUnitSphere(teapot(6)), [0, 0.4, 3.2]);
    expect(teapotPlan.got).not.toBe(teapotPlan.proxy.box);
    expect(teapotPlan.got).not.toBe(teapotPlan.proxy.hull);
    expect((teapotPlan.got as { pixels: number }).pixels).toBeGreaterThan(0);
    const spherePlan = plan(uvSphere(64, 32), [0, 0.4, 3.2]);
    expect(spherePlan.got).toBe(spherePlan.proxy.hull);
  });

  it('takes the tiles with the eye close to the mesh, where the convex shapes cover far more, and the viewport inside it', () => {
    const near = plan(uvSphere(64, 32), [0, 0, 1.05]);
    expect(near.got).not.toBe(near.proxy.hull);
    expect(near.got).not.toBe(near.proxy.box);
    expect((near.got as { pixels: number }).pixels).toBeGreaterThan(0);
    const inside = plan(uvSphere(64, 32), [0, 0, 0.2]);
    expect(inside.got).toBeNull();
  });

  it('measures a convex outline: the hull of a square and its centre is the square', () => {
    expect(convexHullArea([[0, 0], [2, 0], [2, 2], [0, 2], [1, 1]])).toBe(4);
    expect(convexHullArea([[0, 0], [1, 1]])).toBe(0);
    expect(convexHullArea([[0, 0], [1, NaN], [1, 1]])).toBe(Infinity);
  });
});

describe('skippedLights and backFacing', () => {
  const random = mulberry32(11);
  const unitRandom = () => {
    for (;;) {
      const v = [2 * random() - 1, 2 * random() - 1, 2 * random() - 1];
      const l = Math.hypot(v[0], v[1], v[2]);
      if (l > 0.1 && l <= 1) return v.map((x) => x / l);
    }
  };
  const dot = (u: number[], v: number[]) => u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
  /** a unit vector within θ of the unit axis a */
  const inCone = (a: number[], theta: number) => {
    // a basis around a, then an angle up to θ from it, at a random azimuth
    const helper = Math.abs(a[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
    const cross = (u: number[], v: number[]) => [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
    const e1 = cross(a, helper), l1 = Math.hypot(e1[0], e1[1], e1[2]);
    const u1 = e1.map((x) => x / l1), u2 = cross(a, u1);
    const phi = theta * Math.sqrt(random()), az = 2 * Math.PI * random();
    return [0, 1, 2].map((k) => Math.cos(phi) * a[k] + Math.sin(phi) * (Math.cos(az) * u1[k] + Math.sin(az) * u2[k]));
  };
  const inBall = (c: number[], r: number) => {
    const u = unitRandom(), t = r * Math.cbrt(random());
    return [c[0] + t * u[0], c[1] + t * u[1], c[2] + t * u[2]];
  };

  it('skips a light only where N·L ≤ 0 and R·V ≤ 0 for every point of the sphere and normal of the cone (Phong), N·L ≤ 0 when gated', () => {
    let skipped = 0, kept = 0;
    for (let trial = 0; trial < 400; trial++) {
      const c = [4 * random() - 2, 4 * random() - 2, 4 * random() - 2], r = 0.3 * random();
      const a = unitRandom(), theta = 0.5 * random();
      const eye = [6 * random() - 3, 6 * random() - 3, 6 * random() - 3];
      const lights = Array.from({ length: 16 }, () => [8 * random() - 4, 8 * random() - 4, 8 * random() - 4]);
      for (const specularZero of ['reflection', 'gate'] as const) {
        const bits = skippedLights(c, r, a, theta, { eye, lights, modelView: [], normalMatrix: [], specularZero });
        for (let i = 0; i < 16; i++) {
          if (!(bits & (1 << i))) {
            kept++;
            continue;
          }
          skipped++;
          for (let k = 0; k < 40; k++) {
            const P = inBall(c, r), N = inCone(a, theta);
            const L = lights[i].map((x, j) => x - P[j]), lenL = Math.hypot(L[0], L[1], L[2]);
            const Lu = L.map((x) => x / lenL);
            const V = eye.map((x, j) => x - P[j]), lenV = Math.hypot(V[0], V[1], V[2]);
            const NL = dot(N, Lu);
            expect(NL).toBeLessThanOrEqual(-1e-4);
            if (specularZero === 'reflection') {
              const R = N.map((x, j) => 2 * NL * x - Lu[j]);
              expect(dot(R, V) / lenV).toBeLessThanOrEqual(-1e-4);
            }
          }
        }
      }
    }
    // both happen: the test samples what it claims
    expect(skipped).toBeGreaterThan(200);
    expect(kept).toBeGreaterThan(200);
  });

  it("skips nothing where the specular factor is never 0 ('never': n = 0 or Blinn), for a cone of a half-space, or with the eye inside the sphere", () => {
    const inputs = { eye: [0, 0, 5], lights: [[0, 0, -5]], modelView: [], normalMatrix: [], specularZero: 'never' as const };
    expect(skippedLights([0, 0, 0], 0.1, [0, 0, 1], 0.1, inputs)).toBe(0);
    const phong = { ...inputs, specularZero: 'reflection' as const };
    // the light straight behind a surface facing the eye: skipped
    expect(skippedLights([0, 0, 0], 0.1, [0, 0, 1], 0.1, phong)).toBe(1);
    expect(skippedLights([0, 0, 0], 0.1, [0, 0, 1], Math.PI, phong)).toBe(0);
    expect(skippedLights([0, 0, 4.95], 0.1, [0, 0, 1], 0.1, phong)).toBe(0);
  });

  it('calls a cluster back-facing only where every triangle of it faces away from every point of the sphere to the eye', () => {
    let back = 0;
    for (let trial = 0; trial < 2000; trial++) {
      const c = [4 * random() - 2, 4 * random() - 2, 4 * random() - 2], r = 0.3 * random();
      const a = unitRandom(), theta = 0.6 * random();
      const eye = [6 * random() - 3, 6 * random() - 3, 6 * random() - 3];
      if (!backFacing(c, r, a, theta, eye)) continue;
      back++;
      for (let k = 0; k < 20; k++) {
        const P = inBall(c, r), n = inCone(a, theta);
        expect(dot(n, eye.map((x, j) => x - P[j]))).toBeLessThan(0);
      }
    }
    expect(back).toBeGreaterThan(100);
  });

  it('finds the eye of a projection: the scene camera, or an observer looking on', () => {
    const s = { center: [0.3, 0, 0], radius: 1 };
    const f = cameraFrame(scene([0.5, 1, 4]), defaultRenderOptions, s, 16 / 9);
    const eye = projectionCentre(f.projection)!;
    // the lighting's coordinates have the eye at −origin
    f.origin.forEach((o, k) => expect(eye[k]).toBeCloseTo(-o, 4));
    const observer = { eye: [3, 2, 4] as [number, number, number], target: [0, 0, 0] as [number, number, number], up: [0, 1, 0] as [number, number, number] };
    const o = observerFrame(f, observer, defaultRenderOptions.fovY, 16 / 9);
    const seen = projectionCentre(o.projection)!;
    // the observer's eye in the scene camera's coordinates, divided by the scale, relative to the origin
    const v = f.view;
    const cam = [0, 1, 2].map((k) => (v[k] * 3 + v[4 + k] * 2 + v[8 + k] * 4 + v[12 + k]) / f.scale - f.origin[k]);
    cam.forEach((x, k) => expect(seen[k]).toBeCloseTo(x, 4));
    expect(projectionCentre(new Array(16).fill(0))).toBeNull();
  });
});

describe('TileCover with light skipping', () => {
  it('still covers every pixel of the front faces where it leaves out the clusters that face away (coarse meshes, large on screen)', () => {
    const view: PixelRect = { x: 0, y: 0, width: 320, height: 180 };
    let left = 0;
    for (const mesh of [uvSphere(8, 4), torus(0.7, 0.3, 12, 6), uvSphere(16, 8)]) {
      const s = boundingSphere(mesh.positions);
      const cover = new TileCover(mesh.positions, mesh.indices, s.radius, s.center, mesh.normals);
      const all = new TileCover(mesh.positions, mesh.indices, s.radius, s.center);
      for (const eye of [[0, 0.4, 2.2], [1.8, 1.2, 0.6], [-0.3, -2, 1], [0.1, 0.2, -2.5]] as [number, number, number][]) {
        const sc = scene(eye);
        sc.lights = [{ position: [0, 3, -3], Id: [1, 1, 1], Is: [1, 1, 1], attenuation: [1, 0, 0] }];
        const f = cameraFrame(sc, defaultRenderOptions, s, view.width / view.height);
        const inputs = { eye: f.origin.map((x) => -x), lights: gpuLights(f, sc.lights).map((g) => g.position), modelView: f.modelView, normalMatrix: f.normalMatrix, specularZero: 'reflection' as const };
        const out = new Float32Array(6 * tileVertexSize * 23 * 40);
        const got = cover.cover(f.modelView, f.projection, view, view, out, inputs)!;
        const lit = new Uint8Array(view.width * view.height);
        for (const r of rects(out, got.vertices, view)) for (let y = r.y; y < r.y + r.height; y++) for (let x = r.x; x < r.x + r.width; x++) lit[y * view.width + x] = 1;
        const mask = rasterise(mesh, f.modelView, f.projection, view, true);
        let missed = 0;
        for (let i = 0; i < mask.length; i++) if (mask[i] && !lit[i]) missed++;
        expect(missed).toBe(0);
        // and the clusters facing away were left out: fewer pixels than the cover of every cluster
        left += all.cover(f.modelView, f.projection, view, view, new Float32Array(out.length))!.pixels - got.pixels;
      }
    }
    expect(left).toBeGreaterThan(0);
  });

  it('skips on a tile only lights whose N·L and R·V are at most 0 at every pixel the mesh draws there (front faces)', () => {
    const mesh = uvSphere(48, 24);
    const s = boundingSphere(mesh.positions);
    const cover = new TileCover(mesh.positions, mesh.indices, s.radius, s.center, mesh.normals);
    const view: PixelRect = { x: 0, y: 0, width: 320, height: 180 };
    const sc = scene([0.4, 0.6, 3]);
    sc.lights = Array.from({ length: 8 }, (_, i) => ({ position: [3 * Math.cos(i), Math.sin(3 * i), 3 * Math.sin(i) - 1] as [number, number, number], Id: [1, 1, 1], Is: [1, 1, 1], attenuation: [1, 0, 0] }));
    const f = cameraFrame(sc, defaultRenderOptions, s, view.width / view.height);
    const lights = gpuLights(f, sc.lights).map((g) => g.position);
    const eye = f.origin.map((x) => -x);
    const inputs = { eye, lights, modelView: f.modelView, normalMatrix: f.normalMatrix, specularZero: 'reflection' as const };
    const out = new Float32Array(6 * 4 * 23 * 40);
    const got = cover.cover(f.modelView, f.projection, view, view, out, inputs)!;
    expect(got.skips).toBe(true);
    // per pixel the skipped bits of its rectangle
    const bitsAt = new Int32Array(view.width * view.height).fill(-1);
    for (let v = 0; v < got.vertices; v += 6) {
      const xs = [0, 1, 2].map((k) => ((out[4 * (v + k)] + 1) / 2) * view.width), ys = [0, 1, 2].map((k) => ((out[4 * (v + k) + 1] + 1) / 2) * view.height);
      const bits = out[4 * v + 3];
      for (let y = Math.round(Math.min(...ys)); y < Math.round(Math.max(...ys)); y++) for (let x = Math.round(Math.min(...xs)); x < Math.round(Math.max(...xs)); x++) bitsAt[y * view.width + x] = bits;
    }
    // the front faces' pixels: P and N interpolated in camera coordinates (relative, as the shader's)
    const mv = f.modelView, nm = f.normalMatrix, pr = f.projection, p = mesh.positions, n = mesh.normals;
    const camP = (i: number) => [0, 1, 2].map((k) => mv[k] * p[3 * i] + mv[4 + k] * p[3 * i + 1] + mv[8 + k] * p[3 * i + 2] + mv[12 + k]);
    const camN = (i: number) => [0, 1, 2].map((k) => nm[k] * n[3 * i] + nm[3 + k] * n[3 * i + 1] + nm[6 + k] * n[3 * i + 2]);
    const screen = (q: number[]) => {
      const c = [0, 1, 3].map((r) => pr[r] * q[0] + pr[4 + r] * q[1] + pr[8 + r] * q[2] + pr[12 + r]);
      return [((c[0] / c[2] + 1) / 2) * view.width, ((c[1] / c[2] + 1) / 2) * view.height];
    };
    let checked = 0, skippedPairs = 0;
    for (let t = 0; t < mesh.indices.length; t += 3) {
      const ids = [mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]];
      const P3 = ids.map(camP), N3 = ids.map(camN), S = P3.map(screen);
      const area = (S[1][0] - S[0][0]) * (S[2][1] - S[0][1]) - (S[1][1] - S[0][1]) * (S[2][0] - S[0][0]);
      if (!(area > 0)) continue; // back face (culled) or without area
      const x0 = Math.max(0, Math.floor(Math.min(S[0][0], S[1][0], S[2][0]))), x1 = Math.min(view.width - 1, Math.ceil(Math.max(S[0][0], S[1][0], S[2][0])));
      const y0 = Math.max(0, Math.floor(Math.min(S[0][1], S[1][1], S[2][1]))), y1 = Math.min(view.height - 1, Math.ceil(Math.max(S[0][1], S[1][1], S[2][1])));
      for (let y = y0; y <= y1; y++) {
        for (let x = x0; x <= x1; x++) {
          const px = x + 0.5, py = y + 0.5;
          const w = [1, 2, 0].map((j) => {
            const a = S[j], b = S[(j + 1) % 3];
            return ((b[0] - a[0]) * (py - a[1]) - (b[1] - a[1]) * (px - a[0])) / area;
          });
          if (w.some((x_) => x_ < 0)) continue;
          const bits = bitsAt[y * view.width + x];
          expect(bits).toBeGreaterThanOrEqual(0); // covered
          if (!bits) continue;
          const P = [0, 1, 2].map((k) => w[0] * P3[0][k] + w[1] * P3[1][k] + w[2] * P3[2][k]);
          const Nr = [0, 1, 2].map((k) => w[0] * N3[0][k] + w[1] * N3[1][k] + w[2] * N3[2][k]);
          const lenN = Math.hypot(Nr[0], Nr[1], Nr[2]), N = Nr.map((v) => v / lenN);
          const V = eye.map((e, k) => e - P[k]), lenV = Math.hypot(V[0], V[1], V[2]);
          checked++;
          for (let i = 0; i < lights.length; i++) {
            if (!(bits & (1 << i))) continue;
            skippedPairs++;
            const L = lights[i].map((l, k) => l - P[k]), lenL = Math.hypot(L[0], L[1], L[2]);
            const NL = (N[0] * L[0] + N[1] * L[1] + N[2] * L[2]) / lenL;
            expect(NL).toBeLessThanOrEqual(0);
            const R = N.map((v, k) => 2 * NL * v - L[k] / lenL);
            expect((R[0] * V[0] + R[1] * V[1] + R[2] * V[2]) / lenV).toBeLessThanOrEqual(0);
          }
        }
      }
    }
    expect(checked).toBeGreaterThan(1000);
    expect(skippedPairs).toBeGreaterThan(1000);
  });
});
