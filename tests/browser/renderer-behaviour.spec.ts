import { expect, test, type Page } from '@playwright/test';
import { choosePreset, settle } from './helpers';

// Counts every draw call the page makes, on any WebGL2 context.
async function countDraws(page: Page) {
  await page.addInitScript(() => {
    const w = window as unknown as { drawCalls: number };
    w.drawCalls = 0;
    const proto = WebGL2RenderingContext.prototype;
    for (const name of ['drawElements', 'drawArrays', 'drawElementsInstanced', 'drawArraysInstanced', 'drawRangeElements'] as const) {
      const original = proto[name] as (...a: unknown[]) => void;
      (proto as unknown as Record<string, unknown>)[name] = function (this: WebGL2RenderingContext, ...args: unknown[]) {
        w.drawCalls++;
        return original.apply(this, args);
      };
    }
  });
}

test.describe('renderer behaviour', () => {
  test.beforeEach(async ({ page }) => {
    await countDraws(page);
    await page.goto('/tests/browser/harness.html');
    await expect(page).toHaveTitle('harness ready');
  });

  test('k_s = 0 runs a program without specular code; removing a light drops a loop', async ({ page }) => {
    const r = await page.evaluate(() => {
      const { measure, makeScene } = window as unknown as { measure: (c: object) => { variant: { defines: Record<string, unknown>; activeUniforms: string[] } }; makeScene: (c: object) => unknown };
      void makeScene;
      const noSpec = measure({ lights: 2, ks: 0 }).variant;
      const withSpec = measure({ lights: 2, ks: 0.5 }).variant;
      const three = measure({ lights: 3 }).variant;
      const two = measure({ lights: 2 }).variant;
      return { noSpec, withSpec, three, two };
    });
    expect(r.noSpec.defines.HAS_SPECULAR).toBe(0);
    expect(r.noSpec.defines.NUM_LIGHTS).toBe(2);
    // the compiled program has no specular uniforms at all
    expect(r.noSpec.activeUniforms).not.toContain('u_ks');
    expect(r.noSpec.activeUniforms).not.toContain('u_Is');
    expect(r.noSpec.activeUniforms).not.toContain('u_n');
    expect(r.noSpec.activeUniforms).toContain('u_Id');
    expect(r.withSpec.activeUniforms).toContain('u_ks');
    expect(r.withSpec.activeUniforms).toContain('u_n');
    expect(r.three.defines.NUM_LIGHTS).toBe(3);
    expect(r.two.defines.NUM_LIGHTS).toBe(2);
  });

  test('a black light and a zero ambient are left out of the specialised program', async ({ page }) => {
    const v = await page.evaluate(() => {
      const h = (window as unknown as { harness: { specialisedVariant: (s: unknown, o: unknown) => { defines: Record<string, unknown> }; defaultRenderOptions: object } }).harness;
      const { makeScene } = window as unknown as { makeScene: (c: object) => { lights: { Id: number[]; Is: number[] }[]; ambient: number[] } };
      const s = makeScene({ lights: 3 });
      s.lights[1].Id = [0, 0, 0];
      s.lights[1].Is = [0, 0, 0];
      s.ambient = [0, 0, 0];
      return h.specialisedVariant(s, h.defaultRenderOptions).defines;
    });
    expect(v.NUM_LIGHTS).toBe(2);
    expect(v.HAS_AMBIENT).toBe(0);
  });

  test('the generic and the specialised programs give the same pixels', async ({ page }) => {
    const r = await page.evaluate(() => {
      const h = (window as unknown as { harness: { Renderer: new (c: HTMLCanvasElement, s: unknown, o: object) => { setMesh(m: unknown): void; setOptions(o: object): void; draw(): void; readCanvas(): Uint8Array; renderGBuffer(w: number, h: number, p: string): { color: Float32Array }; lastVariant: { generic: boolean; activeUniforms: string[] } }; meshes: { torus: (...a: number[]) => unknown } } }).harness;
      const { makeScene } = window as unknown as { makeScene: (c: object) => unknown };
      const canvas = document.getElementById('view') as HTMLCanvasElement;
      const results = [];
      // the switches outside the light loop too: constants in the specialised program, uniforms in the generic one
      const cases: Array<[object, object]> = [
        [{ lights: 3, n: 40 }, {}], [{ lights: 1, ks: 0 }, {}], [{ lights: 5, n: 500, specular: 'gated', reflect: 'glsl' }, {}],
        [{ lights: 2, n: 40 }, { renormalize: false }], [{ lights: 2, n: 20, Is: 3 }, { overexposure: true }],
        [{ lights: 2, n: 40 }, { backFaces: 'cull' }], [{ lights: 2, n: 40 }, { shading: 'gouraud', renormalize: false }],
      ];
      const switches = ['u_renormalize', 'u_overexposure', 'u_flipBackFaces'];
      for (const [cfg, options] of cases) {
        const renderer = new h.Renderer(canvas, makeScene(cfg), { gizmos: false, ...options });
        renderer.setMesh(h.meshes.torus(0.7, 0.3, 48, 24));
        renderer.setOptions({ program: 'specialised' });
        renderer.draw();
        const a = renderer.readCanvas();
        const specialisedUsed = !renderer.lastVariant.generic;
        const specialisedSwitches = renderer.lastVariant.activeUniforms.filter((u) => switches.includes(u));
        renderer.setOptions({ program: 'generic' });
        renderer.draw();
        const b = renderer.readCanvas();
        const genericUsed = renderer.lastVariant.generic;
        const genericSwitches = renderer.lastVariant.activeUniforms.filter((u) => switches.includes(u));
        let diff8 = 0;
        for (let i = 0; i < a.length; i++) diff8 = Math.max(diff8, Math.abs(a[i] - b[i]));
        const fa = renderer.renderGBuffer(96, 96, 'specialised').color;
        const fb = renderer.renderGBuffer(96, 96, 'generic').color;
        let diffF = 0;
        for (let i = 0; i < fa.length; i++) diffF = Math.max(diffF, Math.abs(fa[i] - fb[i]));
        let lit = 0;
        for (let i = 0; i < a.length; i += 4) if (a[i] > 60) lit++;
        results.push({ diff8, diffF, specialisedUsed, genericUsed, lit, specialisedSwitches, genericSwitches });
      }
      return results;
    });
    for (const x of r) {
      expect(x.specialisedUsed).toBe(true);
      expect(x.genericUsed).toBe(true);
      expect(x.lit).toBeGreaterThan(500);
      expect(x.diff8).toBe(0);
      expect(x.diffF).toBeLessThan(1e-6);
      expect(x.specialisedSwitches).toEqual([]);
      expect(x.genericSwitches).toContain('u_renormalize');
    }
  });

  test('the deferred lighting pass draws the same pixels as the forward one', async ({ page }) => {
    const r = await page.evaluate(() => {
      type R = {
        setMesh(m: unknown): void; setOptions(o: object): void; setScene(s: unknown): void; draw(): void; readCanvas(): Uint8Array;
        setViewpoint(o: unknown, inset?: boolean): void; stats: { deferredDraws: number; lightingOutline?: string }; lastVariant: { deferred: boolean; defines: Record<string, unknown> };
      };
      const h = (window as unknown as { harness: { Renderer: new (c: HTMLCanvasElement, s: unknown, o: object) => R; meshes: { torus: (...a: number[]) => unknown; teapot: (d: number) => unknown } } }).harness;
      const { makeScene } = window as unknown as { makeScene: (c: object) => { model: number[]; camera: { eye: number[] } } };
      const canvas = document.getElementById('view') as HTMLCanvasElement;
      const torus = h.meshes.torus(0.7, 0.3, 48, 24), teapot = h.meshes.teapot(3);
      const mirrored = <S extends { model: number[] }>(s: S) => { s.model = [-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]; return s; };
      const squashed = (s: { model: number[] }) => { s.model = [2, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]; return s; };
      const observer = { eye: [3, 2.5, 4], target: [0, 0, 0], up: [0, 1, 0] };
      const eyeAt = (s: { camera: { eye: number[] } }, eye: number[]) => { s.camera.eye = eye; return s; };
      const cases: Array<{ name: string; scene: object; options?: object; mesh?: unknown; observer?: boolean }> = [
        { name: '3 lights', scene: makeScene({ lights: 3, n: 40 }) },
        { name: '16 lights, attenuated', scene: makeScene({ lights: 16, n: 80, attenuated: true }) },
        { name: 'teapot, both sides lit', scene: makeScene({ lights: 4, n: 30 }), mesh: teapot },
        { name: 'teapot, back faces culled', scene: makeScene({ lights: 4, n: 30 }), mesh: teapot, options: { backFaces: 'cull' } },
        { name: 'teapot far away, a few tiles', scene: eyeAt(makeScene({ lights: 3, n: 40 }), [0, 0.5, 12]), mesh: teapot },
        // lights on the far side, seen from the side, mirrored, the generic program
        { name: 'seen from behind the lights', scene: eyeAt(makeScene({ lights: 6, n: 40 }), [0.3, 0.8, -3]) },
        { name: 'from the side, 8 lights', scene: eyeAt(makeScene({ lights: 8, n: 60, attenuated: true }), [3.2, 0.4, 0]) },
        { name: 'mirroring model, from behind', scene: eyeAt(mirrored(makeScene({ lights: 4, n: 20 })), [-0.5, 0.5, -3]) },
        { name: 'the generic program, from behind', scene: eyeAt(makeScene({ lights: 5, n: 30 }), [0.2, -0.6, -3]), options: { program: 'generic' } },
        { name: 'torus from above, the hole unlit', scene: eyeAt(makeScene({ lights: 3, n: 40 }), [0.2, 3, 0.6]) },
        { name: 'close up, cut by the edges of the view', scene: eyeAt(makeScene({ lights: 3, n: 40 }), [0.3, 0.2, 1.2]) },
        { name: 'the eye inside the bounding sphere', scene: eyeAt(makeScene({ lights: 3, n: 40 }), [0.1, 0.45, 0.2]), mesh: teapot },
        { name: 'mirroring model', scene: mirrored(makeScene({ lights: 2, n: 40 })) },
        { name: 'non-uniform scaling, normals × M', scene: squashed(makeScene({ lights: 2, n: 40 })), options: { normalMatrix: 'model' } },
        { name: 'not renormalised', scene: makeScene({ lights: 2, n: 40 }), options: { renormalize: false } },
        { name: 'overexposure stripes', scene: makeScene({ lights: 2, n: 20, Is: 3 }), options: { overexposure: true } },
        { name: 'gated, reflect(), Blinn', scene: makeScene({ lights: 5, n: 500, specular: 'gated', reflect: 'glsl' }), options: { reflectionModel: 'blinn' } },
        { name: 'naive power, specular term only', scene: makeScene({ lights: 3, n: 0.5 }), options: { specularPower: 'naive', terms: 'specular' } },
        { name: 'compared with Gouraud', scene: makeScene({ lights: 3, n: 40 }), options: { compare: 'gouraud' } },
        { name: 'split normals', scene: squashed(makeScene({ lights: 3, n: 40 })), options: { splitNormals: true } },
        { name: 'the generic program', scene: makeScene({ lights: 4, n: 60, specular: 'gated' }), options: { program: 'generic', renormalize: false, overexposure: true } },
        { name: 'observer with inset, gizmos and hedgehog', scene: makeScene({ lights: 3, n: 40 }), options: { gizmos: true, hedgehog: true }, observer: true },
      ];
      return cases.map((c) => {
        const renderer = new h.Renderer(canvas, c.scene, { gizmos: false, program: 'specialised', ...c.options });
        renderer.setMesh(c.mesh ?? torus);
        if (c.observer) renderer.setViewpoint(observer, true);
        renderer.setOptions({ lightingPass: 'forward' });
        renderer.draw();
        const forward = renderer.readCanvas();
        const forwardDraws = renderer.stats.deferredDraws;
        renderer.setOptions({ lightingPass: 'deferred' });
        renderer.draw();
        const deferred = renderer.readCanvas();
        const deferredDraws = renderer.stats.deferredDraws - forwardDraws;
        let differing = 0, max = 0, lit = 0;
        for (let i = 0; i < forward.length; i++) {
          const d = Math.abs(forward[i] - deferred[i]);
          if (d) differing++;
          max = Math.max(max, d);
        }
        // pixels of the mesh: not the background (0.12, 0.13, 0.16)
        for (let i = 0; i < forward.length; i += 4) if (Math.abs(forward[i] - 31) + Math.abs(forward[i + 1] - 33) + Math.abs(forward[i + 2] - 41) > 6) lit++;
        return { name: c.name, differing, max, lit, forwardDraws, deferredDraws, deferredNoted: renderer.lastVariant.deferred, outline: renderer.stats.lightingOutline };
      });
    });
    // every outline of the lighting pass is among the cases: the clusters' tiles cut to the box and to the polyhedron, the viewport
    // (the convex shapes alone light the frames before the tile cover has loaded, and where a cluster reaches behind the eye)
    expect(new Set(r.map((x) => x.outline))).toEqual(new Set(['tiles∩box', 'tiles∩hull', 'viewport']));
    for (const x of r) {
      // the case draws something, both ways, and the deferred frame really was deferred
      expect(x.lit, x.name).toBeGreaterThan(500);
      expect(x.forwardDraws, x.name).toBe(0);
      expect(x.deferredDraws, x.name).toBeGreaterThan(0);
      // the comparison's right half is Gouraud, drawn forward, and it is drawn last
      expect(x.deferredNoted, x.name).toBe(x.name !== 'compared with Gouraud');
      expect({ name: x.name, differing: x.differing, max: x.max }).toEqual({ name: x.name, differing: 0, max: 0 });
    }
  });

  test('a frame whose camera rests lights the G-buffer it kept: the same pixels as a frame that draws the mesh again, and no kept pass once the view, the model or the mesh changes', async ({ page }) => {
    const r = await page.evaluate(() => {
      type R = {
        setMesh(m: unknown): void; setOptions(o: object): void; setScene(s: unknown): void; draw(): void; readCanvas(): Uint8Array;
        setViewpoint(o: unknown, inset?: boolean): void; keepGBuffer: boolean; gbufferReuses: number; stats: { deferredDraws: number };
        gl: WebGL2RenderingContext; insetImage: { release(gl: WebGL2RenderingContext): void };
      };
      const h = (window as unknown as { harness: { Renderer: new (c: HTMLCanvasElement, s: unknown, o: object) => R; meshes: { torus: (...a: number[]) => unknown; teapot: (d: number) => unknown } } }).harness;
      type S = { model: number[]; camera: { eye: number[] }; lights: Array<{ position: number[] }>; material: { n: number; kd: number[] } };
      const { makeScene } = window as unknown as { makeScene: (c: object) => S };
      const canvas = document.getElementById('view') as HTMLCanvasElement;
      const torus = h.meshes.torus(0.7, 0.3, 48, 24), teapot = h.meshes.teapot(3);
      const observer = { eye: [3, 2.5, 4], target: [0, 0, 0], up: [0, 1, 0] };
      const differing = (a: Uint8Array, b: Uint8Array) => { let n = 0; for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) n++; return n; };
      const cases: Array<{ name: string; options?: object; mesh?: unknown; observer?: boolean; close?: boolean }> = [
        { name: 'torus' },
        { name: 'teapot, both sides', mesh: teapot },
        { name: 'observer with inset and hedgehog', options: { gizmos: true, hedgehog: true }, observer: true },
        // the mesh over the whole view, the inset's box in it: a pass of the view draws over the inset's kept pass
        { name: 'observer close up, the inset over the mesh', observer: true, close: true },
        { name: 'split normals', options: { splitNormals: true } },
      ];
      return cases.map((c) => {
        const scene = makeScene({ lights: 3, n: 40 });
        const renderer = new h.Renderer(canvas, scene, { gizmos: false, program: 'specialised', lightingPass: 'deferred', ...c.options });
        renderer.setMesh(c.mesh ?? torus);
        // close to the torus's tube, which fills the view
        const near = (k: number) => ({ eye: [1.15 + 0.03 * k, 0.1, 0.25], target: [0.7, 0, 0], up: [0, 1, 0] });
        if (c.observer) renderer.setViewpoint(c.close ? near(0) : observer, true);
        renderer.draw();
        /** draws `s` with the G-buffer kept, then again with its mesh pass: the pixels, the kept passes used, whether they differ */
        const step = (s: S, first?: () => void) => {
          first?.();
          renderer.setScene(s);
          // what the frame's cost is filed under: whether the view's pass will be kept, foreseen before drawing
          const foreseen = (renderer as unknown as { viewPassKept(): boolean }).viewPassKept();
          const before = renderer.gbufferReuses;
          renderer.draw();
          const kept = renderer.readCanvas(), reused = renderer.gbufferReuses - before;
          // drawn again from scratch: the mesh passes, and the inset not copied from the image the first draw kept
          renderer.keepGBuffer = false;
          renderer.insetImage.release(renderer.gl);
          renderer.setScene(structuredClone(s));
          renderer.draw();
          const drawn = renderer.readCanvas();
          renderer.keepGBuffer = true;
          return { reused, differing: differing(kept, drawn), kept, foreseen };
        };
        // a light dragged, the material changed: the mesh pass is left out
        const lit = structuredClone(scene);
        lit.lights[0].position = [lit.lights[0].position[0] + 0.7, lit.lights[0].position[1] - 0.4, lit.lights[0].position[2]];
        lit.material.n = 90;
        lit.material.kd = [0.2, 0.9, 0.4];
        const first = renderer.readCanvas();
        const light = step(lit);
        // the view moved, the model scaled, the mesh replaced: the mesh pass is drawn again
        const moved = structuredClone(lit);
        moved.camera.eye = [moved.camera.eye[0] + 0.3, moved.camera.eye[1] + 0.2, moved.camera.eye[2]];
        const view = step(moved);
        const scaled = structuredClone(moved);
        scaled.model = [1.3, 0, 0, 0, 0, 0.8, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
        const model = step(scaled);
        renderer.setMesh(c.mesh ? torus : teapot);
        const mesh = step(structuredClone(scaled));
        // the observer orbits, the scene's camera rests (the inset is copied from its kept image): the view's pass draws
        // over the inset's, which must then not be kept; no reference frame in between, which would draw the inset's pass anew
        let orbit: number | null = null;
        if (c.close) {
          renderer.setViewpoint(near(1), true);
          const before = renderer.gbufferReuses;
          renderer.draw();
          orbit = renderer.gbufferReuses - before;
        }
        // then a light moves: the view's pass is kept (the inset's box is all the inset's pass drew over), the inset's drawn again
        const relit = structuredClone(scaled);
        relit.lights[1].position = [relit.lights[1].position[0] - 0.5, relit.lights[1].position[1] + 0.6, relit.lights[1].position[2]];
        const afterOrbit = c.close ? step(relit) : null;
        // the inset switched off: what its pass left in the view's G-buffer would show, so the view's pass is drawn again
        const noInset = c.close ? step(structuredClone(relit), () => renderer.setViewpoint(near(1), false)) : null;
        const strip = (x: ReturnType<typeof step>) => ({ reused: x.reused, differing: x.differing, foreseen: x.foreseen });
        return { name: c.name, light: strip(light), view: strip(view), model: strip(model), mesh: strip(mesh), orbit, afterOrbit: afterOrbit && strip(afterOrbit), noInset: noInset && strip(noInset), lightChanged: differing(first, light.kept) };
      });
    });
    for (const x of r) {
      expect(x.light.reused, `${x.name}: a light drag reuses the kept G-buffer`).toBeGreaterThan(0);
      for (const k of ['light', 'view', 'model', 'mesh'] as const) {
        expect(x[k].differing, `${x.name}, ${k}: the same pixels as with the mesh pass`).toBe(0);
      }
      expect([x.view.reused, x.model.reused, x.mesh.reused], x.name).toEqual([0, 0, 0]);
      // foreseen where the view's own pass is kept (a comparison's halves are not foreseen: filed as frames that draw the mesh)
      const halves = x.name === 'split normals';
      expect([x.light.foreseen, x.view.foreseen, x.model.foreseen, x.mesh.foreseen], x.name).toEqual([!halves, false, false, false]);
      if (x.orbit !== null) expect(x.orbit, x.name).toBe(0);
      // the view's pass kept, the inset's drawn again
      if (x.afterOrbit) expect(x.afterOrbit, x.name).toEqual({ reused: 1, differing: 0, foreseen: true });
      if (x.noInset) expect(x.noInset, x.name).toEqual({ reused: 0, differing: 0, foreseen: false });
      // the light's step changed the picture, so lighting with the old lights would have shown
      expect(x.lightChanged, x.name).toBeGreaterThan(1000);
    }
  });

  test("the camera inset culls by its own eye: the scene's camera inside the torus's tube sees its inner wall everywhere, while the observer outside would cull it", async ({ page }) => {
    const r = await page.evaluate(() => {
      type R = { setMesh(m: unknown): void; setViewpoint(o: unknown, inset?: boolean): void; draw(): void; readCanvas(): Uint8Array; insetRect(): { x: number; y: number; width: number; height: number } };
      const h = (window as unknown as { harness: { Renderer: new (c: HTMLCanvasElement, s: unknown, o: object) => R; meshes: { torus: (...a: number[]) => unknown } } }).harness;
      const { makeScene } = window as unknown as { makeScene: (c: object) => { camera: object } };
      const canvas = document.getElementById('view') as HTMLCanvasElement;
      const out: Array<{ pass: string; inside: boolean; lit: number; area: number }> = [];
      // in the tube (the ring of radius 0.7 about y, the tube 0.3 thick), and outside the torus
      for (const [inside, eye] of [[true, [0.7, 0.02, 0.05]], [false, [0.3, 2.2, 2.6]]] as const) {
        const scene = makeScene({ lights: 2, n: 20 });
        scene.camera = { eye, target: [0, 0, 0], up: [0, 1, 0] };
        for (const pass of ['forward', 'deferred']) {
          const renderer = new h.Renderer(canvas, scene, { gizmos: false, program: 'specialised', lightingPass: pass });
          renderer.setMesh(h.meshes.torus(0.7, 0.3, 48, 24));
          renderer.setViewpoint({ eye: [3, 2.5, 4], target: [0, 0, 0], up: [0, 1, 0] }, true);
          renderer.draw();
          const px = renderer.readCanvas(), box = renderer.insetRect();
          let lit = 0;
          for (let y = box.y; y < box.y + box.height; y++) {
            for (let x = box.x; x < box.x + box.width; x++) {
              const i = 4 * (y * canvas.width + x);
              // not the background (0.12, 0.13, 0.16)
              if (Math.abs(px[i] - 31) + Math.abs(px[i + 1] - 33) + Math.abs(px[i + 2] - 41) > 6) lit++;
            }
          }
          out.push({ pass, inside, lit, area: box.width * box.height });
        }
      }
      return out;
    });
    for (const x of r) {
      // from inside the tube every direction meets its wall (culled by the observer's eye, 44 % of the inset was background)
      if (x.inside) expect(x.lit, x.pass).toBe(x.area);
      else expect(x.lit, x.pass).toBeLessThan(0.6 * x.area);
      expect(x.lit, x.pass).toBeGreaterThan(0.1 * x.area);
    }
  });

  test('auto lighting draws deferred from one light on, ambient alone in one pass; a cold scene is drawn in one pass or by the generic program until its deferred pass is warm', async ({ page }) => {
    const r = await page.evaluate(async () => {
      type R = { setMesh(m: unknown): void; setScene(s: unknown): void; draw(): void; pending: boolean; lastVariant: { deferred: boolean; generic: boolean; defines: Record<string, unknown> } };
      const h = (window as unknown as { harness: { Renderer: new (c: HTMLCanvasElement, s: unknown, o: object) => R; meshes: { torus: (...a: number[]) => unknown } } }).harness;
      const { makeScene } = window as unknown as { makeScene: (c: object) => unknown };
      const renderer = new h.Renderer(document.getElementById('view') as HTMLCanvasElement, makeScene({ lights: 0 }), { gizmos: false });
      renderer.setMesh(h.meshes.torus(0.7, 0.3, 48, 24));
      const idle = async () => { for (let i = 0; i < 600 && renderer.pending; i++) await new Promise((res) => setTimeout(res, 20)); };
      const frame = async (lights: number) => {
        await idle();
        renderer.setScene(makeScene({ lights }));
        renderer.draw();
        const v = renderer.lastVariant;
        return { lights: v.defines.NUM_LIGHTS, deferred: v.deferred, generic: v.generic };
      };
      const frames = [await frame(0), await frame(2), await frame(2), await frame(3)];
      // no input after that: once the deferred pass of three lights is warm, the renderer draws the frame again
      // with it by itself (the same pixels), while the page is idle, rather than in the first frame of a drag
      const drawn: boolean[] = [];
      (renderer as unknown as { onFrame: () => void }).onFrame = () => drawn.push(renderer.lastVariant.deferred);
      await idle();
      const v = renderer.lastVariant;
      frames.push({ lights: v.defines.NUM_LIGHTS, deferred: v.deferred, generic: v.generic });
      // and then nothing more
      const settled = drawn.length;
      await new Promise((res) => setTimeout(res, 500));
      return { frames, drawn, later: drawn.length - settled };
    });
    // (the frame setScene asked for may come before the deferred pass is warm: one frame in one pass first)
    expect(r.drawn.filter((d) => d), 'frames drawn deferred by the renderer itself, without a draw asked for').toEqual([true]);
    expect(r.drawn.at(-1)).toBe(true);
    expect(r.later, 'frames once idle').toBe(0);
    expect(r.frames).toEqual([
      { lights: 0, deferred: false, generic: false },
      // two lights are no neighbour of none: the generic program, deferred (its pass covers every light count)
      { lights: undefined, deferred: true, generic: true },
      { lights: 2, deferred: true, generic: false },
      // three are: their one-pass variant was warmed, their deferred pass warms after this frame (the same pixels)
      { lights: 3, deferred: false, generic: false },
      // and is then drawn without being asked
      { lights: 3, deferred: true, generic: false },
    ]);
  });

  test("the variants' warm-up draws a triangle of the frames' own vertex array, in a target of the canvas's formats, and leaves the image alone", async ({ page }) => {
    const r = await page.evaluate(async () => {
      type R = { setMesh(m: unknown): void; setScene(s: unknown): void; draw(): void; readCanvas(): Uint8Array; gl: WebGL2RenderingContext; pending: boolean; stats: { warmups: number } };
      const h = (window as unknown as { harness: { Renderer: new (c: HTMLCanvasElement, s: unknown, o: object) => R; meshes: { uvSphere: () => unknown } } }).harness;
      const { makeScene } = window as unknown as { makeScene: (c: object) => unknown };
      const renderer = new h.Renderer(document.getElementById('view') as HTMLCanvasElement, makeScene({ lights: 2 }), {});
      renderer.setMesh(h.meshes.uvSphere());
      const gl = renderer.gl;
      const idle = async () => { while (renderer.pending) await new Promise((res) => setTimeout(res, 50)); };
      await idle();
      // every draw from here on: its vertex array, its count and its target's formats
      let vao: WebGLVertexArrayObject | null = null;
      const bindVertexArray = gl.bindVertexArray.bind(gl);
      gl.bindVertexArray = (v) => { vao = v; bindVertexArray(v); };
      const size = (attachment: number, what: number) => gl.getFramebufferAttachmentParameter(gl.FRAMEBUFFER, attachment, what) as number;
      const formats = () => {
        const own = gl.getParameter(gl.FRAMEBUFFER_BINDING) === null;
        const color = own ? gl.BACK : gl.COLOR_ATTACHMENT0, depth = own ? gl.DEPTH : gl.DEPTH_ATTACHMENT;
        const stencil = gl.getFramebufferAttachmentParameter(gl.FRAMEBUFFER, own ? gl.STENCIL : gl.STENCIL_ATTACHMENT, gl.FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE) === gl.NONE ? 0 : size(own ? gl.STENCIL : gl.STENCIL_ATTACHMENT, gl.FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE);
        return [size(color, gl.FRAMEBUFFER_ATTACHMENT_RED_SIZE), size(color, gl.FRAMEBUFFER_ATTACHMENT_GREEN_SIZE), size(color, gl.FRAMEBUFFER_ATTACHMENT_BLUE_SIZE), size(color, gl.FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE), size(depth, gl.FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE), stencil];
      };
      const draws: Array<{ vao: WebGLVertexArrayObject | null; count: number; own: boolean; width: number; formats: number[] }> = [];
      const drawElements = gl.drawElements.bind(gl);
      gl.drawElements = (mode, count, type, offset) => {
        draws.push({ vao, count, own: gl.getParameter(gl.FRAMEBUFFER_BINDING) === null, width: (gl.getParameter(gl.VIEWPORT) as Int32Array)[2], formats: formats() });
        drawElements(mode, count, type, offset);
      };
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      const canvasFormats = formats();
      // a third light: the frame draws it, the idle warm-up then compiles its neighbours (two and four lights)
      const warmupsBefore = renderer.stats.warmups;
      renderer.setScene(makeScene({ lights: 3 }));
      renderer.draw();
      const drawn = renderer.readCanvas();
      await idle();
      const after = renderer.readCanvas();
      let changed = 0;
      for (let i = 0; i < drawn.length; i++) if (drawn[i] !== after[i]) changed++;
      const meshDraws = draws.filter((d) => d.count > 3);
      const warmDraws = draws.filter((d) => d.count === 3 && d.width === 1);
      return {
        canvasFormats, changed, warmups: renderer.stats.warmups - warmupsBefore,
        meshVaos: new Set(meshDraws.map((d) => d.vao)).size, warmDraws: warmDraws.length,
        warmWithMeshVao: warmDraws.filter((d) => meshDraws.some((m) => m.vao === d.vao)).length,
        warmFormats: warmDraws.map((d) => d.formats.join(' ')), warmIntoCanvas: warmDraws.filter((d) => d.own).length,
      };
    });
    expect(r.warmups).toBeGreaterThan(0);
    expect(r.meshVaos).toBe(1);
    // each forward variant warmed drew one triangle of the mesh's vertex array, into its own 1×1 target
    expect(r.warmDraws).toBeGreaterThan(0);
    expect(r.warmWithMeshVao).toBe(r.warmDraws);
    expect(r.warmIntoCanvas).toBe(0);
    // the canvas's colour and depth formats (RGB8, 24-bit depth); the stencil that ANGLE adds to the canvas's
    // depth buffer without reporting it, which a target with depth alone does not match (bench/bench.ts lightChange)
    expect(r.canvasFormats.slice(0, 5)).toEqual([8, 8, 8, 0, 24]);
    for (const f of r.warmFormats) expect(f).toBe([...r.canvasFormats.slice(0, 5), 8].join(' '));
    expect(r.changed).toBe(0);
  });

  test('no draw call at all while nothing changes for 2 s; one change draws one frame', async ({ page }) => {
    await page.evaluate(() => {
      const h = (window as unknown as { harness: { Renderer: new (c: HTMLCanvasElement, s: unknown, o: object) => unknown; meshes: { uvSphere: () => unknown } } }).harness;
      const { makeScene } = window as unknown as { makeScene: (c: object) => unknown };
      const r = new h.Renderer(document.getElementById('view') as HTMLCanvasElement, makeScene({ lights: 2 }), {}) as { setMesh(m: unknown): void; pending: boolean };
      r.setMesh(h.meshes.uvSphere());
      (window as unknown as { r: unknown }).r = r;
    });
    // let the first frame and the warm-up of likely variants finish
    await page.waitForFunction(() => !(window as unknown as { r: { pending: boolean } }).r.pending, null, { timeout: 20_000 });
    await page.waitForTimeout(300);
    const before = await page.evaluate(() => (window as unknown as { drawCalls: number }).drawCalls);
    expect(before).toBeGreaterThan(0);
    await page.waitForTimeout(2000);
    const after = await page.evaluate(() => (window as unknown as { drawCalls: number }).drawCalls);
    expect(after - before).toBe(0);
    // many changes within one animation frame collapse into a single frame
    const frames = await page.evaluate(async () => {
      const r = (window as unknown as { r: { setOptions(o: object): void; stats: { frames: number } } }).r;
      const start = r.stats.frames;
      for (let i = 0; i < 50; i++) r.setOptions({ overexposure: i % 2 === 0 });
      await new Promise((res) => requestAnimationFrame(() => requestAnimationFrame(res)));
      return r.stats.frames - start;
    });
    expect(frames).toBe(1);
  });

  test('after a lost and restored context the image is identical', async ({ page }) => {
    const r = await page.evaluate(async () => {
      const h = (window as unknown as { harness: { Renderer: new (c: HTMLCanvasElement, s: unknown, o: object) => { setMesh(m: unknown): void; draw(): void; readCanvas(): Uint8Array; gl: WebGL2RenderingContext; stats: { frames: number }; lost: boolean } ; meshes: { uvSphere: () => unknown } } }).harness;
      const { makeScene } = window as unknown as { makeScene: (c: object) => unknown };
      const renderer = new h.Renderer(document.getElementById('view') as HTMLCanvasElement, makeScene({ lights: 3, n: 60 }), { program: 'specialised' });
      renderer.setMesh(h.meshes.uvSphere());
      renderer.draw();
      const before = renderer.readCanvas();
      const ext = renderer.gl.getExtension('WEBGL_lose_context')!;
      const lostEvent = new Promise((res) => renderer.gl.canvas.addEventListener('webglcontextlost', res, { once: true }));
      ext.loseContext();
      await lostEvent;
      const wasLost = renderer.lost;
      await new Promise((res) => setTimeout(res, 50));
      const restored = new Promise((res) => renderer.gl.canvas.addEventListener('webglcontextrestored', res, { once: true }));
      ext.restoreContext();
      await restored;
      const frames = renderer.stats.frames;
      await new Promise((res) => setTimeout(res, 300));
      const redrawn = renderer.stats.frames > frames;
      const after = renderer.readCanvas();
      let diff = 0, lit = 0;
      for (let i = 0; i < before.length; i++) diff = Math.max(diff, Math.abs(before[i] - after[i]));
      for (let i = 0; i < after.length; i += 4) if (after[i] > 60) lit++;
      return { wasLost, redrawn, diff, lit };
    });
    expect(r.wasLost).toBe(true);
    expect(r.redrawn).toBe(true);
    expect(r.lit).toBeGreaterThan(1000);
    expect(r.diff).toBe(0);
  });

  test('no NaN or Inf pixel for a light on the surface, the eye on the surface, or a zero normal', async ({ page }) => {
    const r = await page.evaluate(() => {
      const h = (window as unknown as { harness: { Renderer: new (c: HTMLCanvasElement, s: unknown, o: object) => { setMesh(m: unknown): void; setScene(s: unknown): void; renderGBuffer(w: number, h: number, p: string): { color: Float32Array; position: Float32Array; normal: Float32Array; width: number; height: number }; options: object }; meshes: { plane: (s: number, d: number) => { normals: Float32Array }; uvSphere: () => { normals: Float32Array } }; compareWithReference: (g: unknown, s: unknown, o: unknown) => { nonFinite: number; max255: number; pixels: number } } }).harness;
      const { makeScene } = window as unknown as { makeScene: (c: object) => { lights: { position: number[] }[]; camera: { eye: number[]; target: number[] }; model: number[] } };
      const canvas = document.getElementById('view') as HTMLCanvasElement;
      const out: Record<string, { nonFinite: number; max255: number; pixels: number }> = {};
      // a plane y = 0 with a light exactly on it (at a vertex) and the eye above
      const lightOn = makeScene({ lights: 1, n: 20 });
      lightOn.lights[0].position = [0, 0, 0];
      lightOn.camera = { eye: [0, 2, 2], target: [0, 0, 0], up: [0, 1, 0] } as never;
      const r1 = new h.Renderer(canvas, lightOn, { gizmos: false });
      r1.setMesh(h.meshes.plane(1, 8));
      const g1 = r1.renderGBuffer(96, 96, 'specialised');
      out.lightOnSurface = h.compareWithReference(g1, lightOn, r1.options);
      // a sphere whose normals are all zero
      const zero = makeScene({ lights: 2, n: 0 });
      const sphere = h.meshes.uvSphere();
      sphere.normals.fill(0);
      r1.setScene(zero);
      r1.setMesh(sphere);
      const g2 = r1.renderGBuffer(96, 96, 'specialised');
      out.zeroNormal = h.compareWithReference(g2, zero, r1.options);
      // the eye on the surface: camera on the sphere of radius 1
      const eyeOn = makeScene({ lights: 1, n: 8 });
      eyeOn.camera = { eye: [0, 0, 1], target: [0, 0, 0], up: [0, 1, 0] } as never;
      r1.setScene(eyeOn);
      r1.setMesh(h.meshes.uvSphere());
      const g3 = r1.renderGBuffer(96, 96, 'specialised');
      let nonFinite = 0;
      for (const arr of [g3.color, g3.position, g3.normal]) for (const x of arr) if (!Number.isFinite(x)) nonFinite++;
      out.eyeOnSurface = { nonFinite, max255: 0, pixels: 0 };
      return out;
    });
    expect(r.lightOnSurface.nonFinite).toBe(0);
    expect(r.lightOnSurface.pixels).toBeGreaterThan(1000);
    expect(r.lightOnSurface.max255).toBeLessThanOrEqual(0.01);
    expect(r.zeroNormal.nonFinite).toBe(0);
    expect(r.zeroNormal.max255).toBeLessThanOrEqual(0.01);
    expect(r.eyeOnSurface.nonFinite).toBe(0);
  });
});

test('replaced meshes and variants release their GPU buffers, vertex arrays and programs', async ({ page }) => {
  await page.addInitScript(() => {
    const live = { buffers: 0, vaos: 0, programs: 0 };
    (window as unknown as { live: typeof live }).live = live;
    const p = WebGL2RenderingContext.prototype as unknown as Record<string, (...a: unknown[]) => unknown>;
    const wrap = (create: string, del: string, key: keyof typeof live) => {
      const c = p[create], d = p[del];
      p[create] = function (this: unknown, ...a: unknown[]) { live[key]++; return c.apply(this, a); };
      p[del] = function (this: unknown, ...a: unknown[]) { if (a[0]) live[key]--; return d.apply(this, a); };
    };
    wrap('createBuffer', 'deleteBuffer', 'buffers');
    wrap('createVertexArray', 'deleteVertexArray', 'vaos');
    wrap('createProgram', 'deleteProgram', 'programs');
  });
  await page.goto('/');
  await page.waitForFunction(() => (window as unknown as { phongLab?: unknown }).phongLab !== undefined);
  const counts = await page.evaluate(async () => {
    const app = (window as unknown as { phongLab: { store: { update(f: (d: { mesh: string; detail: number; material: { ks: number[] }; lights: unknown[] }) => void): void } } }).phongLab;
    const live = (window as unknown as { live: { buffers: number; vaos: number; programs: number } }).live;
    const frame = () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    await frame();
    const start = { ...live };
    const meshes = ['uvSphere', 'torus', 'cube', 'icoSphere', 'plane'];
    for (let i = 0; i < 50; i++) {
      app.store.update((d) => { d.mesh = meshes[i % meshes.length]; d.detail = 1 + (i % 3); });
      await frame();
    }
    return { start, end: { ...live } };
  });
  // the same mesh kinds as at the start: no growth beyond one mesh's buffers
  expect(counts.end.buffers - counts.start.buffers).toBeLessThanOrEqual(3);
  expect(counts.end.vaos - counts.start.vaos).toBeLessThanOrEqual(1);
  expect(counts.end.programs).toBeLessThan(40);
});

test('a variant whose program the cache dropped is warmed again, so its scene is not left to the generic program', async ({ page }) => {
  type R = { programs: { maxPrograms: number; clear(): void }; lastVariant: { generic: boolean; key: string } | null };
  /** the variant the last frame drew with, after an optional change to the program cache */
  const renderer = (p: Page, change: 'none' | 'shrink' | 'clear' = 'none') => p.evaluate((change) => {
    const r = (window as unknown as { phongLab: { view: { renderer: R } } }).phongLab.view.renderer;
    // a cache of six programs, three of them the generic ones
    if (change === 'shrink') r.programs.maxPrograms = 6;
    // every program deleted at once (what a restored context starts from)
    if (change === 'clear') r.programs.clear();
    return { generic: r.lastVariant?.generic ?? null, key: r.lastVariant?.key ?? '' };
  }, change);
  /** idle, and the frame after the warm-up drawn: the variant the page shows from now on */
  const specialisedOnceIdle = (p: Page) => expect.poll(async () => (await renderer(p)).generic, { timeout: 20_000 }).toBe(false);
  await page.goto('/');
  await settle(page);
  await specialisedOnceIdle(page);
  const first = (await renderer(page)).key;
  // the other presets and the warm-up of their neighbours push the sphere's variant out of the small cache
  await renderer(page, 'shrink');
  for (const preset of ['shinyThree', 'fiveLights', 'reflection', 'scaled', 'sphere']) {
    await choosePreset(page, preset);
    await specialisedOnceIdle(page);
  }
  expect((await renderer(page)).key).toBe(first);
  await renderer(page, 'clear');
  await page.evaluate(() => (window as unknown as { phongLab: { store: { update(f: (d: { material: { n: number } }) => void): void } } }).phongLab.store.update((d) => { d.material.n += 1; }));
  await settle(page);
  await specialisedOnceIdle(page);
});

test('the first frame is drawn with its own specialised program, not the generic one', async ({ page }) => {
  await page.goto('/');
  await settle(page);
  const r = await page.evaluate(() => {
    const r = (window as unknown as { phongLab: { view: { renderer: { gl: WebGL2RenderingContext; stats: { frames: number; genericFrames: number }; lastVariant: { generic: boolean } | null } } } }).phongLab.view.renderer;
    return { parallel: r.gl.getExtension('KHR_parallel_shader_compile') !== null, frames: r.stats.frames, genericFrames: r.stats.genericFrames, generic: r.lastVariant?.generic };
  });
  expect(r.frames).toBeGreaterThan(0);
  expect(r.generic).toBe(false);
  // with parallel compilation the first frame may not wait for its variant and uses the generic
  // program meanwhile; without it (SwiftShader) the wait is the same, and the smaller program is quicker
  if (!r.parallel) expect(r.genericFrames).toBe(0);
});
