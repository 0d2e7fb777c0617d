import { beforeAll, describe, expect, it } from 'vitest';
import { LightingProxy, loadTileCover, tileCoverLoaded } from '../../../src/gl/deferred';
import { cameraFrame, observerFrame } from '../../../src/gl/frame';
import { defaultRenderOptions } from '../../../src/gl/render-options';
import { clipTiles, clusterBoxes, convexHull, polygonArea, TileCover, tileSize, tileVertexSize, type PixelRect, type TileCoverResult } from '../../../src/gl/tile-cover';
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

  it('leaves non-finite vertices out of the boxes (the GPU draws no such triangle), not the finite triangles beside them, and gives nothing for no triangles', () => {
    expect(clusterBoxes([], [], 16, 0).length).toBe(0);
    // one cluster of three triangles: finite, one vertex NaN, one vertex infinite
    const p = [0, 0, 0, 1, 0, 0, 0, 1, 0, NaN, 0, 0, Infinity, 0, 0, 0, 0, 2];
    expect(Array.from(clusterBoxes(p, [0, 1, 2, 0, 1, 3, 4, 5, 0], 3, 0))).toEqual([0, 0, 0, 1, 1, 2]);
    // a cluster of nothing but non-finite vertices gives no box
    expect(Array.from(clusterBoxes([NaN, 0, 0, Infinity, 0, 0, 0, -Infinity, 0], [0, 1, 2], 1, 0))).toEqual([]);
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

  /** A small sphere's tile cover, for the tests of its edge cases. */
  const smallSphere = () => {
    const mesh = uvSphere(16, 8);
    const s = boundingSphere(mesh.positions);
    return { s, cover: new TileCover(mesh.positions, mesh.indices, s.radius, s.center) };
  };

  it('refuses a view where a box corner is not in front of the eye', () => {
    const { s, cover } = smallSphere();
    const inside = cameraFrame(scene([0, 0, 0.3]), defaultRenderOptions, s, 16 / 9);
    expect(cover.cover(inside.modelView, inside.projection, view, view, new Float32Array(100000))).toBeNull();
  });

  it('refuses an output array too small, and covers nothing in an empty scissor box', () => {
    const { s, cover } = smallSphere();
    const f = cameraFrame(scene([0, 0, 3]), defaultRenderOptions, s, 16 / 9);
    expect(cover.cover(f.modelView, f.projection, view, view, new Float32Array(17))).toBeNull();
    expect(cover.cover(f.modelView, f.projection, view, { x: 10, y: 10, width: 0, height: 5 }, new Float32Array(100))).toEqual({ vertices: 0, pixels: 0 });
  });

  it('tiles are whole tiles of the scissor box, clipped only at its far edges', () => {
    const { s, cover } = smallSphere();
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

  it("cuts the tiles to the box for the teapot and to the polyhedron for a sphere, the benchmark's view, no more pixels than either", () => {
    for (const [mesh, by] of [[fitToUnitSphere(teapot(6)), 'box'], [uvSphere(64, 32), 'hull']] as const) {
      const { got } = plan(mesh, [0, 0.4, 3.2]);
      const tiles = got as TileCoverResult;
      expect(tiles.clippedBy).toBe(by);
      expect(tiles.pixels).toBeGreaterThan(0);
      const s = boundingSphere(mesh.positions);
      const f = cameraFrame(scene([0, 0.4, 3.2]), defaultRenderOptions, s, 16 / 9);
      const uncut = new TileCover(mesh.positions, mesh.indices, s.radius, s.center).cover(f.modelView, f.projection, view, view, new Float32Array(1 << 20))!;
      expect(tiles.pixels).toBeLessThanOrEqual(uncut.pixels + 1);
      const proxy = new LightingProxy({ center: s.center, radius: s.radius }, bounds(mesh.positions), mesh);
      const outline = polygonArea(convexHull(proxy.choose(f.modelView, f.projection)!.ndcPoints(f.modelView, f.projection)!)) * view.width * view.height / 4;
      expect(tiles.pixels).toBeLessThanOrEqual(outline + 1);
    }
  });

  it('takes the tiles with the eye close to the mesh, where the convex shapes cover far more, and the viewport inside it', () => {
    const near = plan(uvSphere(64, 32), [0, 0, 1.05]);
    expect(near.got).not.toBe(near.proxy.hull);
    expect(near.got).not.toBe(near.proxy.box);
    expect((near.got as { pixels: number }).pixels).toBeGreaterThan(0);
    const inside = plan(uvSphere(64, 32), [0, 0, 0.2]);
    expect(inside.got).toBeNull();
  });

  it('reuses the last two plans while their matrices, viewport and scissor box are the same, and sends their vertices once', () => {
    const mesh = fitToUnitSphere(teapot(4));
    const s = boundingSphere(mesh.positions);
    const proxy = new LightingProxy({ center: s.center, radius: s.radius }, bounds(mesh.positions), mesh);
    const main = cameraFrame(scene([0, 0.4, 3.2]), defaultRenderOptions, s, 16 / 9);
    const inset = cameraFrame(scene([2.5, 1.5, 1.5]), defaultRenderOptions, s, 4 / 3);
    const small: PixelRect = { x: 900, y: 20, width: 320, height: 240 };
    // a context that keeps what each buffer was sent, to see which vertices each draw used
    const sent = new Map<object, Float32Array>();
    let bound: object | null = null, uploads = 0;
    const drawn: Float32Array[] = [];
    const gl = {
      ARRAY_BUFFER: 1, FLOAT: 2, DYNAMIC_DRAW: 3, TRIANGLES: 4,
      createVertexArray: () => ({}), bindVertexArray: () => {}, enableVertexAttribArray: () => {}, vertexAttribPointer: () => {},
      createBuffer: () => ({}), bindBuffer: (_: number, b: object) => { bound = b; },
      bufferData: (_: number, data: Float32Array) => { sent.set(bound!, data.slice()); uploads++; },
      drawArrays: (_: number, __: number, count: number) => { drawn.push(sent.get(bound!)!.subarray(0, count * tileVertexSize)); },
    } as unknown as WebGL2RenderingContext;
    const draw = (f: typeof main, v: PixelRect) => {
      const got = proxy.plan(f.modelView, f.projection, v, v) as TileCoverResult;
      expect(got.vertices).toBeGreaterThan(0);
      proxy.drawTiles(gl, got);
      return got;
    };
    const a = draw(main, view), b = draw(inset, small);
    const made = proxy.plansMade;
    expect(made).toBe(2);
    const [va, vb] = drawn.map((d) => d.slice());
    expect(va).not.toEqual(vb);
    // frames of a light drag: both plans reused, in the same order, nothing sent again, each draw its own vertices
    for (let i = 0; i < 3; i++) {
      expect(draw(main, view)).toBe(a);
      expect(draw(inset, small)).toBe(b);
    }
    expect(proxy.plansMade).toBe(made);
    expect(uploads).toBe(2);
    for (let i = 0; i < drawn.length; i++) expect(drawn[i]).toEqual(i % 2 ? vb : va);
    // the same matrices in a copy count as the same
    expect(proxy.plan(Float32Array.from(main.modelView), Array.from(main.projection), { ...view }, { ...view })).toBe(a);
    // another scissor box, one entry of the model-view changed by an ulp: new plans, the older slot given up
    const clip = { x: 0, y: 0, width: 640, height: 720 };
    const c = proxy.plan(main.modelView, main.projection, view, clip) as TileCoverResult;
    expect(c).not.toBe(a);
    expect(c.pixels).toBeLessThan(a.pixels);
    expect(proxy.plansMade).toBe(made + 1);
    // the main view was used last, so the inset's slot was the one given up
    expect(proxy.plan(main.modelView, main.projection, view, view)).toBe(a);
    expect(proxy.plan(inset.modelView, inset.projection, small, small)).not.toBe(b);
    expect(proxy.plansMade).toBe(made + 2);
    const moved = Float32Array.from(main.modelView);
    moved[12] = Math.fround(moved[12] + Math.max(1e-7, Math.abs(moved[12]) * 1.2e-7));
    expect(moved[12]).not.toBe(main.modelView[12]);
    expect(proxy.plan(moved, main.projection, view, view)).not.toBe(a);
    expect(proxy.plansMade).toBe(made + 3);
    // without reuse (the benchmark's frames) the same inputs are worked out again
    const again = proxy.plan(moved, main.projection, view, view, false) as TileCoverResult;
    expect(proxy.plansMade).toBe(made + 4);
    expect(again.pixels).toBeGreaterThan(0);
  });

  it('finds a convex outline: the hull of a square and its centre is the square, counter-clockwise', () => {
    const hull = convexHull([[0, 0], [2, 0], [2, 2], [0, 2], [1, 1], [1, NaN]]);
    expect(hull).toEqual([[0, 0], [2, 0], [2, 2], [0, 2]]);
    expect(polygonArea(hull)).toBe(4);
    expect(convexHull([[0, 0], [1, 1]])).toEqual([[0, 0], [1, 1]]);
  });

  it('cuts rectangles to a convex polygon: a pixel is in a piece exactly where its centre is in both', () => {
    const v: PixelRect = { x: 0, y: 0, width: 64, height: 48 };
    const ndc = (px: number, py: number) => [(px / v.width) * 2 - 1, (py / v.height) * 2 - 1];
    const rect = (x0: number, y0: number, x1: number, y1: number) => {
      const [l, b] = ndc(x0, y0), [r, t] = ndc(x1, y1);
      return [l, b, 0, r, b, 0, r, t, 0, l, b, 0, r, t, 0, l, t, 0];
    };
    const boxes = [[0, 0, 40, 8], [8, 8, 64, 48], [0, 40, 4, 48]];
    const rects = Float32Array.from(boxes.flatMap(([x0, y0, x1, y1]) => rect(x0, y0, x1, y1)));
    // a triangle through the middle, counter-clockwise, corners off the pixel centres
    const polygon = convexHull([ndc(2.3, 1.7), ndc(61.2, 20.1), ndc(20.6, 46.9)] as [number, number][]);
    const out = new Float32Array(3 * 5 * 3 * tileVertexSize);
    const got = clipTiles(rects, 18, polygon, v, out);
    const inTriangle = (p: number[], a: number[], b: number[], c: number[]) => {
      const e = (u: number[], w: number[]) => (w[0] - u[0]) * (p[1] - u[1]) - (w[1] - u[1]) * (p[0] - u[0]);
      return e(a, b) >= 0 && e(b, c) >= 0 && e(c, a) >= 0;
    };
    let inside = 0;
    for (let y = 0; y < v.height; y++) {
      for (let x = 0; x < v.width; x++) {
        const c = ndc(x + 0.5, y + 0.5);
        const inRect = boxes.some(([x0, y0, x1, y1]) => x + 0.5 > x0 && x + 0.5 < x1 && y + 0.5 > y0 && y + 0.5 < y1);
        const want = inRect && inTriangle(c, polygon[0], polygon[1], polygon[2]) ? 1 : 0;
        let have = 0;
        for (let k = 0; k < got.vertices; k += 3) {
          const tri = [0, 1, 2].map((j) => [out[(k + j) * tileVertexSize], out[(k + j) * tileVertexSize + 1]]);
          if (inTriangle(c, tri[0], tri[1], tri[2])) have++;
        }
        expect(have > 0 ? 1 : 0, `pixel ${x}, ${y}`).toBe(want);
        if (want) inside++;
      }
    }
    expect(inside).toBeGreaterThan(500);
    // the area within a pixel's rounding of the pixels counted
    expect(Math.abs(got.pixels - inside)).toBeLessThan(0.05 * inside);
  });
});
