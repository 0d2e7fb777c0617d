/**
 * Deferred per-fragment Phong: the mesh is rasterised once into a G-buffer
 * (P, N, facing and depth in float32 targets, gbuffer.frag), then the
 * lighting runs once per covered pixel over a full-viewport triangle
 * (mesh.frag with DEFERRED). The forward fragment shader gets the same
 * interpolated P and N, so both draw the same pixels; what differs is how
 * often the lighting runs. A rasteriser shades 2×2 quads, and a small
 * triangle covers only part of the quads it touches: on the benchmark's
 * 200k-triangle meshes (a few pixels per triangle) forward shading runs the
 * light loop about three times per visible pixel, and on an open mesh drawn
 * from both sides also for the back faces hidden behind the front. On a
 * software rasteriser (SwiftShader) the lighting pass costs as much on a
 * pixel without mesh as on one with it (neither `discard` nor a branch skips
 * the work), so both passes are confined to the rectangle the mesh's bounding
 * sphere and its bounding box cover on screen (the renderer's meshRect), and
 * the lighting runs over the screen tiles the mesh's clusters can cover
 * (tile-cover.ts), cut to the outline of a polyhedron around that sphere or
 * of the box, whichever is smaller (proxy.vert), not the whole rectangle.
 */
import { icoSphere } from '../mesh/sphere';
import type { MeshSphere } from './frame';
import { createFloatTargets, deleteFloatTargets, floatTargetsAvailable, type FloatTargets } from './float-targets';
import type { PixelRect, TileCover, TileCoverResult } from './tile-cover';

/**
 * The tile cover is loaded after the first screen (it is not needed for the first frame: the convex
 * shapes light the same pixels), by the first deferred draw that would use it; `whenTilesLoad` is
 * told once it is there, so that the renderer draws again.
 */
type TileModule = typeof import('./tile-cover');
let tileModule: TileModule | null = null;
let tileLoading: Promise<TileModule> | null = null;
const tileListeners = new Set<() => void>();

/** Loads the tile cover (tests and the benchmark wait for it, so that every frame they time uses it). */
export function loadTileCover(): Promise<TileModule> {
  tileLoading ??= import('./tile-cover').then(
    (m) => {
      tileModule = m;
      for (const f of tileListeners) f();
      tileListeners.clear();
      return m;
    },
    (e: unknown) => {
      // not loaded (offline before the chunk was cached): the convex shapes light the same pixels; tried again by the next frame
      tileLoading = null;
      throw e;
    },
  );
  return tileLoading;
}

/** Whether the tile cover has loaded. */
export function tileCoverLoaded(): boolean {
  return tileModule !== null;
}

/** Calls `f` once the tile cover has loaded (at once where it has; once however often it is asked). */
export function whenTilesLoad(f: () => void): void {
  if (tileModule) f();
  else tileListeners.add(f);
}

/** From this many lights on, auto lighting draws deferred (docs/performance.md: it pays from one light on). */
export const deferredMinLights = 1;

/** The largest G-buffer auto lighting allocates: 2^20 pixels, 32 MB in two RGBA32F targets. */
export const deferredMaxPixels = 1 << 20;

/**
 * A G-buffer pass the targets still hold: its inputs, compared by value, the scissor box it cleared and
 * drew in, and the part of that box its frame draws over afterwards (the camera inset over the 3D view),
 * where a later pass may draw without taking the kept pixels the frame shows.
 */
interface KeptPass {
  key: Float64Array;
  rect: PixelRect;
  covered: PixelRect | null;
}

/** Whether two keys hold the same numbers (the caches' inputs, compared by value: NaN never matches). */
function sameNumbers(a: ArrayLike<number>, b: ArrayLike<number>): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}

const inside = (a: PixelRect, b: PixelRect) => a.x >= b.x && a.y >= b.y && a.x + a.width <= b.x + b.width && a.y + a.height <= b.y + b.height;

export class GBufferTargets {
  private targets: FloatTargets | null = null;
  /** how many G-buffers were made (tests: reduced and full frames share one) */
  creations = 0;
  /**
   * The passes whose pixels are still in the targets. P, N, the facing and the depth depend on the mesh,
   * the matrices, the viewport, the raster state and the scissor box, not on the lights or the material:
   * a frame of a light drag or of a material slider, whose camera rests, lights the kept pixels again
   * without the mesh pass (the 3D view's pass and the camera inset's lie side by side, each kept until a
   * pass draws over its box).
   */
  private kept: KeptPass[] = [];
  /** G-buffer passes left out because the targets held them (tests) */
  reuses = 0;

  /** Whether the targets hold a pass with these inputs (`key`, with `rect` in it) that nothing has drawn over since. */
  has(key: ArrayLike<number>): boolean {
    return this.kept.some((k) => sameNumbers(k.key, key));
  }

  /** has(key), counted as a pass left out. */
  holds(key: ArrayLike<number>): boolean {
    const kept = this.has(key);
    if (kept) this.reuses++;
    return kept;
  }

  /**
   * A pass with these inputs cleared and drew inside `rect`, and its frame draws over `covered` afterwards
   * (`key` must hold `covered`: a frame without the same cover does not find the pass). The kept passes
   * it overlaps are gone, but where all it overlaps of one is that one's covered part.
   */
  drew(key: ArrayLike<number>, rect: PixelRect, covered: PixelRect | null = null): void {
    this.kept = this.kept.filter((k) => {
      const x0 = Math.max(k.rect.x, rect.x), y0 = Math.max(k.rect.y, rect.y);
      const x1 = Math.min(k.rect.x + k.rect.width, rect.x + rect.width), y1 = Math.min(k.rect.y + k.rect.height, rect.y + rect.height);
      if (x1 <= x0 || y1 <= y0) return true;
      return !!k.covered && inside({ x: x0, y: y0, width: x1 - x0, height: y1 - y0 }, k.covered);
    });
    // at most four (the view, the inset, the two halves of a comparison): a new one takes the oldest's place
    if (this.kept.length >= 4) this.kept.shift();
    this.kept.push({ key: Float64Array.from(key), rect: { ...rect }, covered: covered && { ...covered } });
  }
  /** false once EXT_color_buffer_float turned out to be missing, or the targets incomplete */
  private available: boolean | null = null;

  /** Whether this context can draw deferred at all. */
  usable(gl: WebGL2RenderingContext): boolean {
    if (this.available === null) this.available = floatTargetsAvailable(gl);
    return this.available;
  }

  /**
   * Targets at least this large (pixel (x, y) of the frame is pixel (x, y) of the G-buffer, so a larger one
   * serves as well): made on first use, remade when too small or more than four times too large. The
   * renderer asks for at least the canvas's size, so that an interaction's reduced frames (drawn into a
   * corner) and its full frame share one. Null where they cannot be made.
   */
  ensure(gl: WebGL2RenderingContext, width: number, height: number): FloatTargets | null {
    if (!this.usable(gl)) return null;
    const t = this.targets;
    if (t && (t.width < width || t.height < height || t.width * t.height > 4 * width * height)) this.release(gl);
    if (!this.targets) {
      try {
        this.creations++;
        this.targets = createFloatTargets(gl, width, height, 2);
      } catch {
        this.available = false;
        return null;
      }
      // RGBA32F is not filterable: texelFetch needs a complete texture, so no mipmaps and no filtering
      for (const t of this.targets.textures) {
        gl.bindTexture(gl.TEXTURE_2D, t);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
      }
      gl.bindTexture(gl.TEXTURE_2D, null);
    }
    return this.targets;
  }

  /**
   * Binds the targets and clears them inside the current scissor: no mesh (w = −1) and far depth.
   * N is not cleared: the lighting pass reads it only where this frame's G-buffer pass wrote P.
   */
  bindAndClear(gl: WebGL2RenderingContext, t: FloatTargets): void {
    gl.bindFramebuffer(gl.FRAMEBUFFER, t.fbo);
    gl.drawBuffers([gl.COLOR_ATTACHMENT0, gl.COLOR_ATTACHMENT1]);
    gl.clearBufferfv(gl.COLOR, 0, [0, 0, 0, -1]);
    gl.clearBufferfi(gl.DEPTH_STENCIL, 0, 1, 0);
  }

  /** Binds the G-buffer's textures to units 0 (P) and 1 (N) for the lighting pass. */
  bindTextures(gl: WebGL2RenderingContext, t: FloatTargets): void {
    gl.activeTexture(gl.TEXTURE1);
    gl.bindTexture(gl.TEXTURE_2D, t.textures[1]);
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D, t.textures[0]);
  }

  /** Unbinds the textures, so that the next G-buffer pass does not draw into textures being sampled. */
  unbindTextures(gl: WebGL2RenderingContext): void {
    gl.activeTexture(gl.TEXTURE1);
    gl.bindTexture(gl.TEXTURE_2D, null);
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D, null);
  }

  release(gl: WebGL2RenderingContext): void {
    if (this.targets) deleteFloatTargets(gl, this.targets);
    this.targets = null;
    this.kept = [];
  }

  /** After a context loss: the objects are gone with the context, and the extension must be enabled again. */
  forget(): void {
    this.targets = null;
    this.available = null;
    this.kept = [];
  }
}

/**
 * The unit sphere's 80-face geodesic polyhedron (an icosahedron divided once), scaled so that every
 * face plane lies at least `margin` from the centre: a convex polyhedron that holds the unit sphere,
 * with room for float32's rounding. Faces are wound counter-clockwise seen from outside.
 */
export function circumscribedPolyhedron(margin = 1.01): { positions: Float64Array; indices: Uint16Array } {
  const ico = icoSphere(1);
  const p = Float64Array.from(ico.positions), idx = Uint16Array.from(ico.indices);
  let inradius = Infinity;
  for (let f = 0; f < idx.length; f += 3) {
    const [a, b, c] = [idx[f], idx[f + 1], idx[f + 2]].map((i) => [p[3 * i], p[3 * i + 1], p[3 * i + 2]]);
    const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]], v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    const n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
    const len = Math.hypot(n[0], n[1], n[2]);
    let d = (n[0] * a[0] + n[1] * a[1] + n[2] * a[2]) / len;
    if (d < 0) {
      // wound the other way: turn it round, so that front faces face outward
      [idx[f + 1], idx[f + 2]] = [idx[f + 2], idx[f + 1]];
      d = -d;
    }
    inradius = Math.min(inradius, d);
  }
  const k = margin / inradius;
  for (let i = 0; i < p.length; i++) p[i] *= k;
  return { positions: p, indices: idx };
}

const unitPolyhedron = circumscribedPolyhedron();

/** The 12 triangles of a box's 8 corners (corner i has max x where bit 0 is set, max y bit 1, max z bit 2), wound outward. */
const boxIndices = (() => {
  const quads = [[0, 4, 6, 2], [1, 3, 7, 5], [0, 1, 5, 4], [2, 6, 7, 3], [0, 2, 3, 1], [4, 5, 7, 6]];
  const corner = (i: number) => [i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1];
  const out: number[] = [];
  for (const [a, b, c, d] of quads) {
    const [pa, pb, pc] = [a, b, c].map(corner);
    const u = pb.map((x, k) => x - pa[k]), v = pc.map((x, k) => x - pa[k]);
    const n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
    const mid = [a, b, c, d].map(corner).reduce((m, q) => m.map((x, k) => x + q[k] / 4), [0, 0, 0]);
    const outward = n[0] * mid[0] + n[1] * mid[1] + n[2] * mid[2] > 0;
    out.push(...(outward ? [a, b, c, a, c, d] : [a, c, b, a, d, c]));
  }
  return Uint16Array.from(out);
})();

/** A convex shape around the mesh in its object coordinates, drawn by the lighting pass (its front faces cover its outline once). */
export class ConvexProxy {
  private vao: WebGLVertexArrayObject | null = null;
  private buffers: WebGLBuffer[] = [];

  constructor(readonly positions: Float64Array, readonly indices: Uint16Array) {}

  /**
   * The rectangle of normalised device coordinates its vertices cover under this model-view and
   * projection (column-major, as uploaded), [xMin, xMax, yMin, yMax] (a convex shape lies inside
   * its vertices' hull), or null where a vertex is not in front of the eye (w ≤ 0): then clipping
   * could cut it open, and it is not drawn.
   */
  ndcBounds(modelView: ArrayLike<number>, projection: ArrayLike<number>): [number, number, number, number] | null {
    const points = this.ndcPoints(modelView, projection);
    if (!points) return null;
    const b: [number, number, number, number] = [Infinity, -Infinity, Infinity, -Infinity];
    for (const [x, y] of points) {
      b[0] = Math.min(b[0], x);
      b[1] = Math.max(b[1], x);
      b[2] = Math.min(b[2], y);
      b[3] = Math.max(b[3], y);
    }
    return b;
  }

  /** Its vertices' images in normalised device coordinates, or null where one is not in front of the eye. */
  ndcPoints(modelView: ArrayLike<number>, projection: ArrayLike<number>): [number, number][] | null {
    const mv = modelView, pr = projection, p = this.positions;
    const points: [number, number][] = [];
    const e = [0, 0, 0, 0];
    for (let i = 0; i < p.length; i += 3) {
      for (let k = 0; k < 4; k++) e[k] = mv[k] * p[i] + mv[4 + k] * p[i + 1] + mv[8 + k] * p[i + 2] + mv[12 + k];
      const clip = (r: number) => pr[r] * e[0] + pr[4 + r] * e[1] + pr[8 + r] * e[2] + pr[12 + r] * e[3];
      const w = clip(3);
      if (!(w > 0)) return null;
      const x = clip(0) / w, y = clip(1) / w;
      if (!Number.isFinite(x) || !Number.isFinite(y)) return null;
      points.push([x, y]);
    }
    return points;
  }

  /** Draws it (the caller culls the back faces). */
  draw(gl: WebGL2RenderingContext): void {
    if (!this.vao) {
      this.vao = gl.createVertexArray()!;
      gl.bindVertexArray(this.vao);
      const vb = gl.createBuffer()!, ib = gl.createBuffer()!;
      gl.bindBuffer(gl.ARRAY_BUFFER, vb);
      gl.bufferData(gl.ARRAY_BUFFER, Float32Array.from(this.positions), gl.STATIC_DRAW);
      gl.enableVertexAttribArray(0);
      gl.vertexAttribPointer(0, 3, gl.FLOAT, false, 0, 0);
      gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, ib);
      gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, this.indices, gl.STATIC_DRAW);
      this.buffers = [vb, ib];
    } else gl.bindVertexArray(this.vao);
    gl.drawElements(gl.TRIANGLES, this.indices.length, gl.UNSIGNED_SHORT, 0);
    gl.bindVertexArray(null);
  }

  release(gl: WebGL2RenderingContext): void {
    if (this.vao) gl.deleteVertexArray(this.vao);
    for (const b of this.buffers) gl.deleteBuffer(b);
    this.forget();
  }

  forget(): void {
    this.vao = null;
    this.buffers = [];
  }
}

/** NDC rectangle area; 0 for null. */
const area = (b: readonly number[] | null) => (b ? Math.max(0, b[1] - b[0]) * Math.max(0, b[3] - b[2]) : 0);

/**
 * The lighting pass's geometry for one mesh, in the mesh's object coordinates (the mesh's Model·View
 * moves it as it moves the mesh, so a non-uniform scaling turns both into the same shape): the
 * polyhedron around the bounding sphere and the bounding box, each widened by 1 % of the radius for
 * float32's rounding, the screen tiles of the mesh's clusters (tile-cover.ts, made at first use), and
 * one triangle over the whole viewport for where none of them can be used.
 */
export class LightingProxy {
  readonly hull: ConvexProxy;
  readonly box: ConvexProxy;
  private screen: { vao: WebGLVertexArrayObject; buffer: WebGLBuffer } | null = null;
  private cover: TileCover | null = null;
  /**
   * The last two plans (the 3D view and its camera inset are drawn with different matrices in one
   * frame), each with its tiles' vertices and their buffer: while the camera rests (a light drag, a
   * slider) a plan is reused and its vertices are not sent again.
   */
  private readonly slots: [PlanSlot, PlanSlot] = [new PlanSlot(), new PlanSlot()];
  /** the slot whose tiles drawTiles draws */
  private current: PlanSlot = this.slots[0];
  /** a plan's inputs as the slots compare them: model-view, projection, viewport and scissor box */
  private readonly planKey = new Float64Array(40);
  private tileVao: WebGLVertexArrayObject | null = null;
  /** how many plans were worked out rather than reused (the tests count them) */
  plansMade = 0;

  constructor(
    private readonly sphere: MeshSphere,
    box: { min: readonly number[]; max: readonly number[] },
    private readonly mesh: { positions: ArrayLike<number>; indices: ArrayLike<number> } | null = null,
  ) {
    const unit = unitPolyhedron.positions, hull = new Float64Array(unit.length);
    for (let i = 0; i < unit.length; i++) hull[i] = sphere.center[i % 3] + sphere.radius * unit[i];
    this.hull = new ConvexProxy(hull, unitPolyhedron.indices);
    const pad = 0.01 * sphere.radius, corners = new Float64Array(24);
    for (let i = 0; i < 8; i++) {
      for (let k = 0; k < 3; k++) corners[3 * i + k] = i & (1 << k) ? box.max[k] + pad : box.min[k] - pad;
    }
    this.box = new ConvexProxy(corners, boxIndices);
  }

  /**
   * The shape with less of the screen to light: the box where its rectangle is smaller than 0.8 of the
   * polyhedron's (the polyhedron's outline is an ellipse, about π/4 of its rectangle; a box's, a hexagon
   * that fills more of its own); null where neither lies in front of the eye.
   */
  choose(modelView: ArrayLike<number>, projection: ArrayLike<number>): ConvexProxy | null {
    const h = this.hull.ndcBounds(modelView, projection), b = this.box.ndcBounds(modelView, projection);
    if (b && (!h || area(b) < 0.8 * area(h))) return this.box;
    return h ? this.hull : null;
  }

  /**
   * What the lighting pass draws in the viewport `view` inside the scissor box `clip`: the tiles of
   * the mesh's clusters cut to the outline of the convex shape `choose` picks (both hold every pixel
   * of the mesh, so their intersection does; their vertices are then in `tileVertices`, ready for
   * drawTiles), or where there are no tiles the convex shape, or null for the triangle over the
   * viewport.
   */
  plan(modelView: ArrayLike<number>, projection: ArrayLike<number>, view: PixelRect, clip: PixelRect, reuse = true): ConvexProxy | TileCoverResult | null {
    // before the tile cover has loaded the plan is the convex shape, not kept (the next plan will have tiles)
    if (!this.mesh || !tileModule) return this.planned(modelView, projection, view, clip, this.current);
    const [a, b] = this.slots, key = this.planKey;
    key.set(modelView, 0);
    key.set(projection, 16);
    key[32] = view.x; key[33] = view.y; key[34] = view.width; key[35] = view.height;
    key[36] = clip.x; key[37] = clip.y; key[38] = clip.width; key[39] = clip.height;
    // without `reuse` (the benchmark, which times frames as if the view moved) every plan is worked out
    const hit = !reuse ? null : a.holds(key) ? a : b.holds(key) ? b : null;
    if (hit) {
      hit.used = ++useCount;
      this.current = hit;
      return hit.result;
    }
    const slot = a.used <= b.used ? a : b;
    slot.keep(key, this.planned(modelView, projection, view, clip, slot));
    slot.used = ++useCount;
    this.current = slot;
    return slot.result;
  }

  /** Works out the plan into `slot`'s vertex arrays. */
  private planned(modelView: ArrayLike<number>, projection: ArrayLike<number>, view: PixelRect, clip: PixelRect, slot: PlanSlot): ConvexProxy | TileCoverResult | null {
    this.plansMade++;
    const shape = this.choose(modelView, projection);
    if (!this.mesh) return shape;
    const tm = tileModule;
    if (!tm) {
      loadTileCover().catch(() => {});
      return shape;
    }
    const { tileSize, tileVertexSize } = tm;
    if (!this.cover) this.cover = new tm.TileCover(this.mesh.positions, this.mesh.indices, this.sphere.radius, this.sphere.center);
    // one rectangle per tile at most
    const w = Math.min(view.width, clip.width), h = Math.min(view.height, clip.height);
    const need = 6 * tileVertexSize * Math.ceil(h / tileSize) * Math.ceil(w / tileSize);
    if (slot.rects.length < need) slot.rects = new Float32Array(need);
    const tiles = this.cover.cover(modelView, projection, view, clip, slot.rects);
    if (!tiles) return shape;
    const outline = shape?.ndcPoints(modelView, projection);
    if (!outline) {
      slot.vertices = slot.rects;
      return tiles;
    }
    // each rectangle cut to the outline: a convex polygon of at most 4 + outline.length corners, a fan of triangles
    const polygon = tm.convexHull(outline);
    const most = (tiles.vertices / 6) * (polygon.length + 2) * 3 * tileVertexSize;
    if (slot.clipped.length < most) slot.clipped = new Float32Array(most);
    const cut = tm.clipTiles(slot.rects, tiles.vertices, polygon, view, slot.clipped);
    slot.vertices = slot.clipped;
    return { ...cut, clippedBy: shape === this.box ? 'box' : 'hull' };
  }

  /** Draws the tiles the last `plan` chose (the caller sets identity matrices and no culling). */
  drawTiles(gl: WebGL2RenderingContext, tiles: TileCoverResult): void {
    if (tiles.vertices === 0 || !tileModule) return;
    const { tileVertexSize } = tileModule;
    const slot = this.current;
    // one vertex array for both slots, pointed at the slot's buffer
    if (!this.tileVao) this.tileVao = gl.createVertexArray()!;
    gl.bindVertexArray(this.tileVao);
    if (!slot.buffer) {
      slot.buffer = gl.createBuffer()!;
      slot.sent = null;
    }
    gl.bindBuffer(gl.ARRAY_BUFFER, slot.buffer);
    gl.enableVertexAttribArray(0);
    gl.vertexAttribPointer(0, tileVertexSize, gl.FLOAT, false, 0, 0);
    if (slot.sent !== tiles) {
      gl.bufferData(gl.ARRAY_BUFFER, slot.vertices.subarray(0, tileVertexSize * tiles.vertices), gl.DYNAMIC_DRAW);
      slot.sent = tiles;
    }
    gl.drawArrays(gl.TRIANGLES, 0, tiles.vertices);
    gl.bindVertexArray(null);
  }

  /** Draws one triangle over the viewport (the caller sets identity matrices and no culling). */
  drawViewport(gl: WebGL2RenderingContext): void {
    if (!this.screen) {
      const vao = gl.createVertexArray()!;
      gl.bindVertexArray(vao);
      const buffer = gl.createBuffer()!;
      gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
      gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([-1, -1, 0, 3, -1, 0, -1, 3, 0]), gl.STATIC_DRAW);
      gl.enableVertexAttribArray(0);
      gl.vertexAttribPointer(0, 3, gl.FLOAT, false, 0, 0);
      this.screen = { vao, buffer };
    } else gl.bindVertexArray(this.screen.vao);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    gl.bindVertexArray(null);
  }

  release(gl: WebGL2RenderingContext): void {
    this.hull.release(gl);
    this.box.release(gl);
    if (this.screen) {
      gl.deleteVertexArray(this.screen.vao);
      gl.deleteBuffer(this.screen.buffer);
    }
    if (this.tileVao) gl.deleteVertexArray(this.tileVao);
    for (const s of this.slots) if (s.buffer) gl.deleteBuffer(s.buffer);
    this.screen = null;
    this.tileVao = null;
    for (const s of this.slots) s.buffer = null;
  }

  /** After a context loss: the objects are gone with the context. */
  forget(): void {
    this.hull.forget();
    this.box.forget();
    this.screen = null;
    this.tileVao = null;
    for (const s of this.slots) s.buffer = null;
  }
}

let useCount = 0;

/** One remembered plan of LightingProxy: its inputs, its result, its tiles' vertices and their buffer. */
class PlanSlot {
  /** the inputs of the plan it holds (LightingProxy.planKey) */
  private readonly key = new Float64Array(40);
  private filled = false;
  result: ConvexProxy | TileCoverResult | null = null;
  used = 0;
  rects = new Float32Array(0);
  clipped = new Float32Array(0);
  /** rects or clipped: the array the result's vertices are in */
  vertices = this.rects;
  buffer: WebGLBuffer | null = null;
  /** the result whose vertices the buffer holds */
  sent: TileCoverResult | null = null;

  holds(key: ArrayLike<number>): boolean {
    return this.filled && sameNumbers(this.key, key);
  }

  keep(key: ArrayLike<number>, result: ConvexProxy | TileCoverResult | null): void {
    this.key.set(key);
    this.result = result;
    this.sent = null;
    this.filled = true;
  }
}
