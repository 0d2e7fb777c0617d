/**
 * The 3D view's engine: draws a mesh lit by the lecture's equation.
 *
 * Everything the shader needs in camera coordinates (light positions × View,
 * Model·View, the normal matrix) is computed on the CPU in float64 and
 * uploaded when it changes (frame.ts, mesh-uniforms.ts). Programs are
 * specialised per scene (light count, which terms are non-zero, modes);
 * while a new variant compiles and warms, a generic program that reads the
 * same switches from uniforms draws identical pixels (variants.ts). Nothing
 * is drawn unless something changed (schedule.ts).
 *
 * It stays the largest file of src/gl because it is where those parts meet:
 * one frame (the view, the two halves of a comparison, the camera inset),
 * the choice of program for it, and the context's lifetime; each of them
 * calls into the module that holds its concern.
 */
import type { Mesh } from '../mesh/types';
import { boundingSphere, bounds, isClosed } from '../mesh/types';
import type { SceneLight } from '../scene/types';
import type { ViewCamera } from '../scene/observer';
import { drawGeometry, MeshBuffers, type Geometry } from './geometry';
import { ProgramCache, type Program } from './program';
import { fitsFloat32 } from './conditioning';
import { definesKey, type Defines } from './shader-source';
import { cameraFrame, eyeOutside, insetRectangle, mirrors, observerFrame, sphereScreenBounds, type Frame, type MeshSphere } from './frame';
import { uploadMeshUniforms, type GpuInputs } from './mesh-uniforms';
import { drawGizmos, drawHedgehog } from './overlays';
import { compareDifference, comparedOptions, renderGBuffer, type GBuffer } from './read-back';
import { DrawSchedule, Refinement, type RenderStats } from './schedule';
import { deferredVariant, genericVariant, meshProgram, neighbourVariants, shadingOf, specialisedVariant, VariantWarmer, viewedLights, type RenderScene, type VariantInfo } from './variants';
import { ConvexProxy, deferredMaxPixels, deferredMinLights, GBufferTargets, LightingProxy, tileCoverLoaded, whenTilesLoad } from './deferred';
import meshVert from '../../shaders/mesh.vert.glsl?raw';
import gbufferFrag from '../../shaders/gbuffer.frag.glsl?raw';
import type { RenderOptions } from './render-options';
import { defaultRenderOptions } from './render-options';
import { KeptImage } from './target';
import { GpuTimer } from './gpu-timer';
export { defaultRenderOptions, type RenderOptions, type ShadingMethod, type TermView, type ReflectionModel } from './render-options';
export { genericVariant, specialisedVariant, viewedLights, type RenderScene } from './variants';
export { mirrors } from './frame';
export type { GpuInputs } from './mesh-uniforms';
export type { GBuffer } from './read-back';
export type { RenderStats } from './schedule';
export type { VariantInfo } from './variants';

/** the lighting pass's tiles are in normalised device coordinates already */
const identity4 = new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);

/** A rectangle of target pixels, GL's way (from the lower left). */
interface Rect {
  x: number;
  y: number;
  width: number;
  height: number;
}

/** The program a draw uses, with the lights it is given. */
interface Chosen {
  program: Program;
  lights: SceneLight[];
  generic: boolean;
}

export class Renderer {
  readonly canvas: HTMLCanvasElement;
  gl: WebGL2RenderingContext;
  scene: RenderScene;
  options: RenderOptions;
  stats: RenderStats = { frames: 0, genericFrames: 0, deferredDraws: 0, warmups: 0, lastFrameMs: 0, reducedFrames: 0, fullFrameMs: 0, timedOnGpu: false };
  /** called with each measured frame time */
  onFrameTime: ((ms: number) => void) | null = null;
  /** called after each frame (views that overlay the canvas follow it) */
  onFrame: (() => void) | null = null;
  /** the variant used by the last frame */
  lastVariant: VariantInfo | null = null;
  lost = false;
  /** the scene's numbers do not fit the GPU's float32 (coordinates beyond about 3e38): nothing but the background is drawn */
  outOfRange = false;
  /** when frames are drawn (the app sets `whenQuiet`, the view `setVisible`) */
  readonly schedule = new DrawSchedule(() => this.draw(), () => this.lost);
  /** reduced frames during a slow interaction (the app sets `interacting`) */
  readonly refinement = new Refinement(() => this.draw());
  /** the camera inset, kept while only the observer moves */
  readonly insetImage = new KeptImage();
  /** the GPU time of each frame of the view, where the context can time it: tagged with whether it was reduced, and its kind */
  private gpuTimer: GpuTimer<{ reduced: boolean; kind: string }>;

  private programs: ProgramCache;
  private readonly warmer: VariantWarmer;
  private mesh: MeshBuffers | null = null;
  private meshGeneration = 0;
  private meshSphere: MeshSphere = { center: [0, 0, 0], radius: 1 };
  private meshClosed = false;
  private resizeObserver: ResizeObserver | null = null;
  /**
   * The canvas' size in CSS pixels at the last layout the observer reported, or null before the first:
   * read after a frame (the overlay), it costs no layout, where the canvas' own size would.
   */
  cssSize: { width: number; height: number } | null = null;
  private listeners: Array<() => void> = [];
  private observer: ViewCamera | null = null;
  private showInset = true;
  /** the lighting uniforms of the last mesh drawn (GBuffer.inputs) */
  private uploaded: GpuInputs | null = null;
  /** the framebuffer this frame draws into, while a frame of the view is drawn (undefined otherwise: read-backs draw forward) */
  private frameTarget: WebGLFramebuffer | null | undefined = undefined;
  /** the deferred lighting's G-buffer, and the geometry its lighting pass runs over (made with the mesh) */
  private readonly gbuffer = new GBufferTargets();
  private readonly passKey = new Float64Array(56);
  /**
   * What the frame draws over after the view's mesh: the camera inset's box in a full frame (drawn anew
   * or copied, it covers every pixel of it), null otherwise. The view's G-buffer pass may then be kept
   * while the inset's pass draws into that box.
   */
  private coveredLater: Rect | null = null;
  /**
   * Whether a deferred frame may light the G-buffer's kept pixels again when its mesh pass would draw
   * the same (a light drag, a material slider), and reuse the lighting pass's tile plan. The benchmark
   * turns it off: it times what a frame costs when the view moves.
   */
  keepGBuffer = true;
  private proxy: LightingProxy | null = null;
  /** the viewport and the scissor box (null: no scissor test) the current draw of the mesh is confined to */
  private viewportRect: Rect = { x: 0, y: 0, width: 1, height: 1 };
  private scissorRect: Rect | null = null;
  private targetWidth = 1;
  private targetHeight = 1;
  /** whether the frame being drawn drew the inset's mesh (rather than copying its kept image) */
  private insetDrawn = false;
  /** whether the mesh being drawn is the camera inset's (whose eye decides the culling) */
  private drawingInset = false;
  /** whether the last frame showed the inset one frame late (during an interaction, at most every second frame does) */
  private insetLagged = false;

  constructor(canvas: HTMLCanvasElement, scene: RenderScene, options: Partial<RenderOptions> = {}) {
    this.canvas = canvas;
    const gl = canvas.getContext('webgl2', { antialias: false, preserveDrawingBuffer: true, premultipliedAlpha: false, alpha: false });
    if (!gl) throw new Error('WebGL2 is not available');
    this.gl = gl;
    this.scene = scene;
    this.options = { ...defaultRenderOptions, ...options };
    this.programs = this.newProgramCache();
    this.gpuTimer = this.newGpuTimer();
    const renderer = this;
    this.warmer = new VariantWarmer({
      gl,
      get programs() { return renderer.programs; },
      get contextGone() { return renderer.contextGone; },
      frameGeometry: (defines) => renderer.frameGeometry(defines),
      warmed: (wasNeeded, defines) => {
        this.stats.warmups++;
        if (!wasNeeded) return;
        const last = this.lastVariant;
        // the frame drawn with the generic program can now use the specialised one
        if (last?.generic && this.options.program === 'auto') this.requestDraw();
        // the frame drawn in one pass can now be drawn deferred (the same pixels): drawn now, while the
        // page is idle, because a driver may build the pass's pipeline only at its first real draw (the
        // warm-up's 1×1 draw does not match the canvas's state; SwiftShader: about 250 ms), which
        // would otherwise fall into the first frame of the student's next drag
        else if (last && !last.deferred && last.lightCount >= deferredMinLights && definesKey(defines) === definesKey(deferredVariant(last.defines, this.options) ?? {})) this.requestDraw();
      },
    });
    const lostHandler = (e: Event) => {
      e.preventDefault();
      this.lost = true;
      this.schedule.cancel();
      this.warmer.stop();
    };
    const restoredHandler = () => this.restore();
    canvas.addEventListener('webglcontextlost', lostHandler);
    canvas.addEventListener('webglcontextrestored', restoredHandler);
    this.listeners.push(() => canvas.removeEventListener('webglcontextlost', lostHandler));
    this.listeners.push(() => canvas.removeEventListener('webglcontextrestored', restoredHandler));
    this.warmer.queueGeneric(this.options);
  }

  /** A program cache whose deletions the warm-up hears of (a variant whose program is gone is warmed again). */
  private newProgramCache(): ProgramCache {
    const programs = new ProgramCache(this.gl);
    programs.onDelete = (p) => this.warmer.forget(p);
    return programs;
  }

  /** A timer of this context's frames (made anew with a restored context, whose extensions are enabled anew). */
  private newGpuTimer(): GpuTimer<{ reduced: boolean; kind: string }> {
    const timer = new GpuTimer<{ reduced: boolean; kind: string }>(this.gl);
    this.stats.timedOnGpu = this.refinement.timedOnGpu = timer.available;
    this.stats.fullFrameMs = 0;
    this.refinement.forgetCosts();
    return timer;
  }

  /** The GPU times that came in: a full frame's is the cost of a full frame, a reduced one's is told to the refinement. */
  private takeGpuTimes(): void {
    this.gpuTimer.poll((ms, { reduced, kind }) => {
      if (!reduced) this.stats.fullFrameMs = this.refinement.fullFrame(ms, kind);
      else this.refinement.measured(ms, kind);
    });
  }

  /** Follows the element's size (device pixel ratio capped at 2). */
  observeSize(): void {
    if (typeof ResizeObserver === 'undefined') return;
    this.resizeObserver = new ResizeObserver((entries) => {
      const e = entries[entries.length - 1], box = e.borderBoxSize?.[0];
      this.cssSize = box ? { width: box.inlineSize, height: box.blockSize } : { width: e.contentRect.width, height: e.contentRect.height };
      this.fitCanvas();
    });
    this.resizeObserver.observe(this.canvas);
    this.fitCanvas();
  }

  fitCanvas(): void {
    const dpr = Math.min(2, window.devicePixelRatio || 1);
    const w = Math.max(1, Math.round(this.canvas.clientWidth * dpr));
    const h = Math.max(1, Math.round(this.canvas.clientHeight * dpr));
    if (w !== this.canvas.width || h !== this.canvas.height) {
      this.canvas.width = w;
      this.canvas.height = h;
      this.requestDraw();
    }
  }

  setMesh(mesh: Mesh): void {
    this.mesh?.release(this.gl);
    this.mesh = new MeshBuffers(mesh);
    this.meshGeneration++;
    const b = boundingSphere(mesh.positions);
    this.meshSphere = { center: b.center, radius: Math.max(1e-30, b.radius) };
    this.meshClosed = mesh.closed ?? isClosed(mesh);
    this.proxy?.release(this.gl);
    this.proxy = new LightingProxy(this.meshSphere, bounds(mesh.positions), mesh);
    this.requestDraw();
  }

  setScene(scene: RenderScene): void {
    this.scene = scene;
    this.requestDraw();
  }

  setOptions(options: Partial<RenderOptions>): void {
    this.options = { ...this.options, ...options };
    this.requestDraw();
  }

  /** Schedules one frame; several requests before it collapse into one. */
  requestDraw(): void {
    this.schedule.request();
  }

  /** The canvas came on screen or left it. */
  setVisible(visible: boolean): void {
    this.schedule.setVisible(visible);
  }

  /** Whether a frame is scheduled (for tests: the app is idle when false). */
  get pending(): boolean {
    return this.schedule.pending || this.refinement.pending || this.warmer.pending;
  }

  /** Draws one frame now: at full quality, or reduced during an interaction whose frames are too slow. */
  draw(): void {
    if (this.contextGone || !this.mesh) return;
    const started = performance.now();
    const gl = this.gl;
    this.takeGpuTimes();
    // a full frame whose view lights the kept G-buffer (a light drag, a slider) costs its lighting pass only:
    // its own kind of cost, and never reduced, since a reduced frame would draw the mesh at its resolution
    // and scale the image up (about 5 ms of SwiftShader's time alone), more than the lighting pass it saves
    const viewKept = this.viewPassKept();
    const meshKind = this.meshSize + (viewKept ? '|mesh pass kept' : '');
    const reduced = !viewKept && this.refinement.shouldReduce(this.canvas.width, this.canvas.height, meshKind, this.stats.fullFrameMs, () => !this.insetKept());
    const kind = this.refinement.measuredKind;
    this.refinement.cancelFull();
    const k = reduced ? this.refinement.reduction : 1;
    this.targetWidth = Math.max(1, Math.floor(this.canvas.width / k));
    this.targetHeight = Math.max(1, Math.floor(this.canvas.height / k));
    const lowRes = reduced ? this.refinement.target(gl, this.targetWidth, this.targetHeight) : null;
    gl.bindFramebuffer(gl.FRAMEBUFFER, lowRes ? lowRes.fbo : null);
    this.frameTarget = lowRes ? lowRes.fbo : null;
    let drawn: { chosen: Chosen; insetLater: boolean } | null = null;
    let frameKind = kind;
    const timed = this.gpuTimer.begin();
    this.insetDrawn = false;
    try {
      drawn = this.drawScene(this.frameTarget, !!lowRes);
      if (lowRes) this.upscale(lowRes, drawn);
    } finally {
      this.frameTarget = undefined;
      frameKind = this.frameKind(reduced, kind, meshKind);
      if (timed) this.gpuTimer.end({ reduced, kind: frameKind });
    }
    requestAnimationFrame(() => {
      this.stats.lastFrameMs = performance.now() - started;
      if (!this.gpuTimer.available) {
        if (!reduced) this.stats.fullFrameMs = this.refinement.fullFrame(this.stats.lastFrameMs, frameKind);
        else this.refinement.measured(this.stats.lastFrameMs, kind);
      } else this.takeGpuTimes();
      this.onFrameTime?.(this.stats.lastFrameMs);
    });
  }

  /** The kind a frame's cost is kept for; a full frame's: whether it drew the inset's mesh or copied the kept image. */
  private frameKind(reduced: boolean, reducedKind: string, meshKind: string): string {
    return reduced ? reducedKind : Refinement.kindOf(this.canvas.width, this.canvas.height, meshKind, this.insetDrawn);
  }

  /** Whether a full frame drawn now would light the view's kept G-buffer pass (the same key drawDeferred makes). */
  private viewPassKept(): boolean {
    if (!this.keepGBuffer || !this.mesh || this.options.compare !== 'none' || this.options.splitNormals) return false;
    const w = this.canvas.width, h = this.canvas.height, v: Rect = { x: 0, y: 0, width: w, height: h };
    const frame = this.viewFrame(w / h);
    const rect = this.meshRect(frame, v, null);
    return !!rect && this.gbuffer.has(this.gbufferPassKey(frame, rect, this.rasterCode(), this.insetRect(w, h), v));
  }

  /** A reduced frame scaled up into the canvas, the kept inset over it; the full-quality frame follows once the input pauses. */
  private upscale(lowRes: { fbo: WebGLFramebuffer }, drawn: { chosen: Chosen; insetLater: boolean } | null): void {
    const gl = this.gl;
    gl.bindFramebuffer(gl.READ_FRAMEBUFFER, lowRes.fbo);
    gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, null);
    gl.blitFramebuffer(0, 0, this.targetWidth, this.targetHeight, 0, 0, this.canvas.width, this.canvas.height, gl.COLOR_BUFFER_BIT, gl.LINEAR);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    this.stats.reducedFrames++;
    this.refinement.scheduleFull();
    this.targetWidth = this.canvas.width;
    this.targetHeight = this.canvas.height;
    if (drawn?.insetLater) {
      // the kept inset, copied at full resolution over the upscaled view
      this.frameTarget = null;
      this.setViewport({ x: 0, y: 0, width: this.targetWidth, height: this.targetHeight });
      this.drawInset(drawn.chosen, null, true);
    }
  }

  /**
   * Everything of one frame, into `target` (bound, targetWidth × targetHeight); the program it drew with,
   * null where it drew no mesh. A `reduced` frame draws the camera's inset at its resolution only where the
   * full frames' kept copy does not fit (a light or the scene's camera moved); where it fits (an orbit), the
   * copy is put over the upscaled frame afterwards (`insetLater`): a frame's cost here is per mesh draw more
   * than per pixel, and drawing the inset anew would be a second mesh draw in every reduced frame.
   */
  private drawScene(target: WebGLFramebuffer | null, reduced: boolean): { chosen: Chosen; insetLater: boolean } | null {
    const gl = this.gl;
    const chosen = this.chooseProgram(false);
    this.setViewport({ x: 0, y: 0, width: this.targetWidth, height: this.targetHeight });
    const bg = this.options.background;
    gl.clearColor(bg[0], bg[1], bg[2], 1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    const frame = this.viewFrame(this.targetWidth / this.targetHeight);
    // what conditioning cannot bring into float32 would make every pixel NaN: draw nothing rather than garbage
    this.outOfRange = !fitsFloat32([...frame.modelView, ...frame.projection, ...frame.normalMatrix]);
    let insetLater = false;
    if (!this.outOfRange) {
      // a reduced frame's inset may come later, over the frame scaled up: it covers nothing of this target for sure
      this.coveredLater = reduced ? null : this.insetRect(this.targetWidth, this.targetHeight);
      try {
        if (this.options.compare !== 'none' || this.options.splitNormals) this.drawHalves(chosen, frame);
        else this.drawMesh(chosen, frame);
      } finally {
        this.coveredLater = null;
      }
      if (this.options.hedgehog) drawHedgehog(gl, this.programs, frame, () => this.mesh!.lines(gl), this.meshSphere.radius);
      // in pixels of the target: a reduced frame draws them smaller, so they are scaled up to the same size
      const gizmoPx = 14 * Math.min(2, window.devicePixelRatio || 1) * (this.targetWidth / this.canvas.width);
      if (this.options.gizmos) drawGizmos(gl, this.programs, frame, this.scene.lights, gizmoPx);
      const full = reduced ? this.insetRect(this.canvas.width, this.canvas.height) : null;
      insetLater = !!full && this.insetImage.holds(this.insetKey(chosen.program.key, full));
      if (!insetLater) this.drawInset(chosen, target, !reduced);
      if (chosen.generic) this.stats.genericFrames++;
    }
    this.stats.frames++;
    this.onFrame?.();
    return this.outOfRange ? null : { chosen, insetLater };
  }

  /**
   * Side by side: with a comparison, the left half as chosen and the right
   * half with the other shading or highlight; with split normals, the left
   * half with normals × M (wrong) and the right half with (M^T)^-1.
   */
  private drawHalves(chosen: Chosen, frame: Frame): void {
    const w = this.targetWidth, h = this.targetHeight, half = Math.floor(w / 2);
    const saved = this.options;
    const split = saved.splitNormals;
    const left: RenderOptions = split ? { ...saved, normalMatrix: 'model' } : saved;
    const right: RenderOptions = split ? { ...saved, normalMatrix: 'inverseTranspose' } : comparedOptions(saved);
    try {
      this.setScissor({ x: 0, y: 0, width: half, height: h });
      this.options = left;
      this.drawMesh(chosen, split ? this.viewFrame(w / h) : frame);
      this.options = right;
      this.setScissor({ x: half + 2, y: 0, width: w - half - 2, height: h });
      this.drawMesh(split ? chosen : this.chooseProgram(false), this.viewFrame(w / h));
    } finally {
      this.options = saved;
      this.setScissor(null);
    }
  }

  /** The image as the scene's camera sees it, inset from the observer's view: the numbers' own viewpoint, always on screen. */
  private drawInset(chosen: Chosen, target: WebGLFramebuffer | null, keep: boolean): void {
    const gl = this.gl;
    const inset = this.insetRect(this.targetWidth, this.targetHeight);
    if (!inset) return;
    // a reduced frame's inset (keep false) neither uses nor keeps the copy, which is at full resolution
    const key = keep ? this.insetKey(chosen.program.key, inset) : '';
    if (this.insetImage.restore(gl, key, inset, target)) {
      this.insetLagged = false;
      return;
    }
    // during an interaction, every second frame shows the inset as the frame before drew it (the inset
    // follows a moving light at half the rate: a second mesh draw in every other frame is saved), and a
    // frame as if nobody interacted follows once the input pauses
    if (keep && !this.insetLagged && this.refinement.interacting?.() && this.insetImage.restoreStale(gl, inset, target)) {
      this.insetLagged = true;
      this.refinement.scheduleFull();
      return;
    }
    this.insetLagged = false;
    this.insetDrawn = true;
    this.setScissor(inset);
    this.setViewport(inset);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    this.drawingInset = true;
    try {
      this.drawMesh(chosen, this.frame(inset.width / inset.height));
    } finally {
      this.drawingInset = false;
    }
    this.setScissor(null);
    this.setViewport({ x: 0, y: 0, width: this.targetWidth, height: this.targetHeight });
    // kept for the next frame that only moves the observer
    if (key) this.insetImage.keep(gl, key, inset);
  }

  /** Whether the kept copy of the inset still shows this frame's inset (the program as the last frame's: a new program is drawn anew anyway). */
  private insetKept(): boolean {
    const inset = this.insetRect(this.canvas.width, this.canvas.height);
    if (!inset) return true;
    const program = this.programs.inUse;
    return !!program && this.insetImage.holds(this.insetKey(program, inset));
  }

  /** The mesh's size, which the cost of its frames depends on (a preset chosen again is the same mesh). */
  private get meshSize(): string {
    const m = this.mesh?.mesh;
    return m ? `${m.positions.length}|${m.indices.length}|${this.meshClosed}` : '';
  }

  /** What the inset's image depends on: its size, the mesh, the program, the scene and the options (not the observer). */
  private insetKey(program: string, inset: Rect): string {
    return `${inset.width}x${inset.height}|${this.meshGeneration}|${program}|${JSON.stringify(this.scene)}|${JSON.stringify(this.options)}`;
  }

  private setViewport(r: Rect): void {
    this.viewportRect = { ...r };
    this.gl.viewport(r.x, r.y, r.width, r.height);
  }

  private setScissor(r: Rect | null): void {
    const gl = this.gl;
    this.scissorRect = r ? { ...r } : null;
    if (r) {
      gl.enable(gl.SCISSOR_TEST);
      gl.scissor(r.x, r.y, r.width, r.height);
    } else gl.disable(gl.SCISSOR_TEST);
  }

  /**
   * The pixels the mesh can cover in this draw: the rectangles on screen of its bounding sphere
   * (frame.ts) and of its bounding box, widened by 2 pixels for float32's rounding of the vertices,
   * inside the viewport and the scissor box (where one reaches the eye, the others); null where
   * nothing is left.
   */
  private meshRect(frame: Frame, v: Rect = this.viewportRect, scissor: Rect | null = this.scissorRect): Rect | null {
    let r: Rect = scissor ?? v;
    for (const b of [sphereScreenBounds(frame), this.proxy?.box.ndcBounds(frame.modelView, frame.projection) ?? null]) {
      if (!b) continue;
      const x0 = Math.floor(v.x + ((b[0] + 1) / 2) * v.width) - 2, x1 = Math.ceil(v.x + ((b[1] + 1) / 2) * v.width) + 2;
      const y0 = Math.floor(v.y + ((b[2] + 1) / 2) * v.height) - 2, y1 = Math.ceil(v.y + ((b[3] + 1) / 2) * v.height) + 2;
      const left = Math.max(r.x, x0), bottom = Math.max(r.y, y0);
      r = { x: left, y: bottom, width: Math.min(r.x + r.width, x1) - left, height: Math.min(r.y + r.height, y1) - bottom };
    }
    return r.width > 0 && r.height > 0 ? r : null;
  }

  /** G-buffers made so far (tests) */
  get gbufferCreations(): number {
    return this.gbuffer.creations;
  }

  /** G-buffer passes left out because the G-buffer still held them (tests) */
  get gbufferReuses(): number {
    return this.gbuffer.reuses;
  }

  /** frames whose inset came from the kept copy (tests) */
  get insetReuses(): number {
    return this.insetImage.reuses;
  }

  /** I, P and N in float targets, for comparison with the float64 reference (read-back.ts). */
  renderGBuffer(width: number, height: number, which: RenderOptions['program'] = 'specialised'): GBuffer {
    return renderGBuffer(this, width, height, which);
  }

  /** The largest difference between a comparison's two methods over the camera image, in 1/255 (read-back.ts). */
  compareDifference(width = this.canvas.width, height = this.canvas.height): number | null {
    return compareDifference(this, width, height);
  }

  /**
   * Draws the mesh through the scene's camera into the bound target, with
   * these options and the program they choose (the read-backs use it).
   */
  drawThroughCamera(options: RenderOptions, gbuffer: boolean, aspect: number): { frame: Frame; inputs: GpuInputs } {
    const saved = this.options;
    this.options = options;
    try {
      const chosen = this.chooseProgram(gbuffer);
      const frame = this.frame(aspect);
      this.drawMesh(chosen, frame);
      return { frame, inputs: this.uploaded! };
    } finally {
      this.options = saved;
    }
  }

  get hasMesh(): boolean {
    return this.mesh !== null;
  }

  /** Reads the canvas' 8-bit pixels (bottom row first, as WebGL reads). */
  readCanvas(): Uint8Array {
    const gl = this.gl;
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    const out = new Uint8Array(this.canvas.width * this.canvas.height * 4);
    gl.readPixels(0, 0, this.canvas.width, this.canvas.height, gl.RGBA, gl.UNSIGNED_BYTE, out);
    return out;
  }

  /** Camera-space matrices through the scene's camera, conditioned for float32 (frame.ts). */
  frame(aspect: number): Frame {
    return cameraFrame(this.scene, this.options, this.meshSphere, aspect);
  }

  /** The frame as the view shows it: through the scene's camera, or from the observer. */
  viewFrame(aspect: number): Frame {
    const frame = this.frame(aspect);
    return this.observer ? observerFrame(frame, this.observer, this.options.fovY, aspect) : frame;
  }

  /**
   * Sets where the view is seen from: null shows the scene's camera image;
   * an observer shows the scene from outside, with the camera's own image as
   * an inset in the lower right corner when `inset` is on.
   */
  setViewpoint(observer: ViewCamera | null, inset = true): void {
    const same = JSON.stringify(observer) === JSON.stringify(this.observer) && inset === this.showInset;
    this.observer = observer ? { eye: [...observer.eye], target: [...observer.target], up: [...observer.up] } : null;
    this.showInset = inset;
    if (!same) this.requestDraw();
  }

  /** The inset's rectangle in canvas pixels (GL: from the lower left), or null when there is none. */
  insetRect(w = this.canvas.width, h = this.canvas.height): { x: number; y: number; width: number; height: number } | null {
    return this.observer && this.showInset ? insetRectangle(w, h) : null;
  }

  /**
   * The specialised program when it is ready (or asked for), else the generic one while the variant
   * warms. The first frame has no earlier picture to keep showing while a program compiles, so it
   * compiles its own variant, which is smaller than the generic program (SwiftShader: about 180 ms
   * against 320 ms); the generic program of its shading and the neighbouring variants are warmed
   * afterwards, when the page is idle.
   */
  private chooseProgram(gbuffer: boolean): Chosen {
    const o = this.options;
    const generic = genericVariant(o, gbuffer);
    if (o.program !== 'generic') {
      const spec = specialisedVariant(this.scene, o, gbuffer);
      const first = this.lastVariant === null;
      // where a compile blocks the page, a frame whose generic program is not warm either compiles
      // its own variant, the smaller program (as the first frame does)
      const genericCold = !this.programs.parallel && !this.warmer.isWarm(generic);
      const ready = o.program === 'specialised' || gbuffer || first || genericCold || this.warmer.isWarm(spec.defines);
      if (ready) {
        const p = meshProgram(this.programs, spec.defines);
        if (this.programs.poll(p)) {
          this.warmer.markWarm(spec.defines);
          this.note(p, spec.defines, false, spec.lights.length);
          if (!gbuffer) {
            // this scene's deferred pass first, then the fallback in both passes, then what a student may ask
            // for next in one pass (the same pixels; its deferred pass warms once it is drawn: a compile each
            // on a software renderer is too much to do for every neighbour)
            for (const d of [spec.defines, generic]) {
              const deferred = deferredVariant(d, o);
              if (deferred) this.warmer.enqueue(deferred);
            }
            this.warmer.enqueue(generic);
            for (const d of neighbourVariants(this.scene, o)) this.warmer.enqueue(d);
          }
          return { program: p, lights: spec.lights, generic: false };
        }
        if (p.error) throw new Error(`shader variant failed: ${p.error}`);
      }
      this.warmer.enqueue(spec.defines);
    }
    const g = meshProgram(this.programs, generic);
    // without parallel compilation the link status query waits for the driver
    if (this.programs.poll(g)) this.warmer.markWarm(generic);
    else if (g.error) throw new Error(`generic program failed: ${g.error}`);
    const lights = viewedLights(this.scene, o);
    this.note(g, generic, true, lights.length);
    return { program: g, lights, generic: true };
  }

  private note(p: Program, defines: Defines, generic: boolean, lightCount: number): void {
    this.programs.inUse = p.key;
    this.lastVariant = { key: p.key, generic, defines, activeUniforms: p.activeUniforms, lightCount, deferred: false };
  }

  private drawMesh(chosen: Chosen, frame: Frame): void {
    const deferred = this.deferredPrograms(chosen);
    if (deferred) {
      this.drawDeferred(chosen, frame, deferred.gbuffer, deferred.lighting);
      return;
    }
    const gl = this.gl;
    gl.useProgram(chosen.program.program);
    this.rasterState();
    this.uploaded = uploadMeshUniforms(gl, chosen.program, this.scene, this.options, chosen.lights, chosen.generic, frame);
    drawGeometry(gl, this.mesh!.forShading(gl, this.options.shading));
  }

  /**
   * The programs of a deferred draw of this frame's mesh, or null where it draws forward: read-backs,
   * other shadings than per-fragment Phong, and with 'auto' fewer than deferredMinLights lights, a
   * target over deferredMaxPixels, or a lighting pass not warm yet (it warms meanwhile; one pass draws
   * the same pixels).
   */
  private deferredPrograms(chosen: Chosen): { gbuffer: Program; lighting: Program } | null {
    const o = this.options;
    if (this.frameTarget === undefined) return null;
    const defines = deferredVariant(chosen.program.defines, o);
    if (!defines) return null;
    const auto = o.lightingPass === 'auto';
    if (auto && (chosen.lights.length < deferredMinLights || this.targetWidth * this.targetHeight > deferredMaxPixels)) return null;
    if (!this.gbuffer.usable(this.gl)) return null;
    if (auto && o.program !== 'specialised' && !this.warmer.isWarm(defines)) {
      this.warmer.enqueue(defines);
      return null;
    }
    const lighting = meshProgram(this.programs, defines);
    const gbuffer = this.programs.get('gbuffer', meshVert, gbufferFrag, { SHADING: 2 });
    if (!this.programs.poll(lighting) || !this.programs.poll(gbuffer)) {
      const error = lighting.error ?? gbuffer.error;
      if (error) throw new Error(`deferred lighting failed: ${error}`);
      return null;
    }
    this.warmer.markWarm(defines);
    return { gbuffer, lighting };
  }

  /** The mesh into the G-buffer, then the lighting once per covered pixel into the frame's target (deferred.ts). */
  private drawDeferred(chosen: Chosen, frame: Frame, gbufferProgram: Program, lighting: Program): void {
    const gl = this.gl;
    // at least the canvas's size, also for a reduced frame: an interaction's reduced frames and its full
    // frame share one G-buffer (sized by the reduced target, which for an odd canvas is a little under a
    // quarter of it, each reduced frame and the full one after it made the G-buffer anew: 2 ms a frame)
    const t = this.gbuffer.ensure(gl, Math.max(this.targetWidth, this.canvas.width), Math.max(this.targetHeight, this.canvas.height));
    if (!t) {
      // the targets could not be made: forward from now on
      this.drawMesh(chosen, frame);
      return;
    }
    // the same viewport as the frame's target: pixel (x, y) of the G-buffer is pixel (x, y) of the target;
    // both passes only where the mesh can be (the lighting pass costs as much on a background pixel)
    const rect = this.meshRect(frame);
    if (!rect) return;
    gl.enable(gl.SCISSOR_TEST);
    gl.scissor(rect.x, rect.y, rect.width, rect.height);
    this.gbuffer.unbindTextures(gl);
    const raster = this.rasterState();
    const covered = this.coveredLater;
    const key = this.gbufferPassKey(frame, rect, raster, covered);
    if (!this.keepGBuffer || !this.gbuffer.holds(key)) {
      this.gbuffer.bindAndClear(gl, t);
      gl.useProgram(gbufferProgram.program);
      uploadMeshUniforms(gl, gbufferProgram, this.scene, this.options, [], false, frame);
      drawGeometry(gl, this.mesh!.forShading(gl, 'phong'));
      this.gbuffer.drew(key, rect, covered);
    }

    gl.bindFramebuffer(gl.FRAMEBUFFER, this.frameTarget ?? null);
    gl.useProgram(lighting.program);
    // the mesh's depth (gl_FragDepth) is needed only by the hedgehog drawn over it; without the test nothing is written
    if (this.options.hedgehog) gl.enable(gl.DEPTH_TEST);
    else gl.disable(gl.DEPTH_TEST);
    this.uploaded = uploadMeshUniforms(gl, lighting, this.scene, this.options, chosen.lights, chosen.generic, frame);
    gl.uniform1i(lighting.uniforms.get('u_gPosition') ?? null, 0);
    gl.uniform1i(lighting.uniforms.get('u_gNormal') ?? null, 1);
    this.gbuffer.bindTextures(gl, t);
    const proxy = this.proxy!;
    // the tile cover comes after the first screen: until then the convex shapes, and a frame once it is there
    if (!tileCoverLoaded()) whenTilesLoad(this.tilesLoaded);
    const shape = proxy.plan(frame.modelView, frame.projection, this.viewportRect, rect, this.keepGBuffer);
    if (shape instanceof ConvexProxy) {
      // its front faces: each pixel of its outline once (the winding turns with a mirroring model, as the mesh's)
      gl.enable(gl.CULL_FACE);
      gl.cullFace(gl.BACK);
      shape.draw(gl);
      this.stats.lightingOutline = shape === proxy.box ? 'box' : 'hull';
    } else {
      gl.uniformMatrix4fv(lighting.uniforms.get('u_modelView') ?? null, false, identity4);
      gl.uniformMatrix4fv(lighting.uniforms.get('u_projection') ?? null, false, identity4);
      gl.disable(gl.CULL_FACE);
      if (shape) proxy.drawTiles(gl, shape);
      else proxy.drawViewport(gl);
      this.stats.lightingOutline = shape ? (shape.clippedBy ? `tiles∩${shape.clippedBy}` : 'tiles') : 'viewport';
    }
    this.gbuffer.unbindTextures(gl);
    this.setScissor(this.scissorRect);
    gl.enable(gl.DEPTH_TEST);
    this.stats.deferredDraws++;
    if (this.lastVariant) this.lastVariant = { ...this.lastVariant, deferred: true };
  }

  /** once the tile cover is there, a frame over it (the schedule drops it after dispose) */
  private readonly tilesLoaded = () => this.requestDraw();

  /** Depth test, culling and winding for the mesh (forward, and the deferred G-buffer pass); returns rasterCode(). */
  private rasterState(): number {
    const gl = this.gl;
    const code = this.rasterCode();
    gl.enable(gl.DEPTH_TEST);
    if (code & 1) gl.enable(gl.CULL_FACE);
    else gl.disable(gl.CULL_FACE);
    gl.cullFace(gl.BACK);
    gl.frontFace(code & 2 ? gl.CW : gl.CCW);
    return code;
  }

  /** The variants' warm-up: the vertex array a frame draws a forward variant's mesh with, the raster state applied. */
  private frameGeometry(defines: Defines): Geometry | null {
    if (!this.mesh || 'DEFERRED' in defines || 'GBUFFER' in defines) return null;
    const geometry = this.mesh.made(shadingOf(defines));
    if (geometry) this.rasterState();
    return geometry;
  }

  /** The mesh's raster state: 1 where back faces are culled, 2 where front faces wind clockwise. */
  private rasterCode(): number {
    const s = this.scene;
    // a closed mesh seen from outside shows no back faces, so culling them changes no pixel, but halves
    // the fragments shaded (rasterisers shade hidden back faces too); outside of the eye of the image
    // being drawn: the inset's is the scene's camera, the view's the observer where there is one
    const eye = (this.drawingInset ? s.camera : this.observer ?? s.camera).eye;
    const outside = this.meshClosed && eyeOutside(s.model, eye, this.meshSphere);
    const cull = this.options.backFaces === 'cull' || outside;
    // a mirroring model (det < 0) turns the triangles' winding around: what faces the eye is then
    // clockwise on screen, and without this its front would be culled or its normal flipped
    return (cull ? 1 : 0) | (mirrors(s.model) ? 2 : 0);
  }

  /**
   * What a G-buffer pass draws depends on: the mesh, the G-buffer program's three matrices, the viewport,
   * the scissor box, the raster state and the targets themselves (the G-buffer forgets its passes when
   * they are made anew). Not the lights, the material or the lighting switches.
   */
  private gbufferPassKey(frame: Frame, rect: Rect, raster: number, covered: Rect | null, v: Rect = this.viewportRect): Float64Array {
    const k = this.passKey;
    k.set(frame.modelView, 0);
    k.set(frame.projection, 16);
    k.set(frame.normalMatrix, 32);
    k[41] = v.x; k[42] = v.y; k[43] = v.width; k[44] = v.height;
    k[45] = rect.x; k[46] = rect.y; k[47] = rect.width; k[48] = rect.height;
    k[49] = raster;
    k[50] = this.meshGeneration;
    k[51] = this.gbuffer.creations;
    k[52] = covered ? covered.x : -1; k[53] = covered ? covered.y : -1;
    k[54] = covered ? covered.width : -1; k[55] = covered ? covered.height : -1;
    return k;
  }

  /**
   * The context is lost, or is being lost: the webglcontextlost event comes a
   * task after loseContext() (or the GPU process' reset), and in between every
   * GL call fails (a link reports failure) without being an error of ours.
   */
  get contextGone(): boolean {
    return this.lost || this.gl.isContextLost();
  }

  // --- lifetime ---------------------------------------------------------------

  /** Rebuilds every GL object after webglcontextrestored. */
  private restore(): void {
    this.lost = false;
    this.programs.clear(false);
    this.programs = this.newProgramCache();
    this.gpuTimer = this.newGpuTimer();
    // objects of the lost context are gone with it
    this.mesh?.forget();
    this.refinement.forget();
    this.insetImage.forget();
    this.gbuffer.forget();
    this.proxy?.forget();
    this.warmer.reset();
    this.warmer.queueGeneric(this.options);
    this.requestDraw();
  }

  /** Number of programs in the cache (for tests). */
  get programCount(): number {
    return this.programs.size;
  }

  dispose(): void {
    this.schedule.dispose();
    this.refinement.cancelFull();
    this.warmer.stop();
    this.refinement.release(this.gl);
    this.gpuTimer.release();
    this.insetImage.release(this.gl);
    this.gbuffer.release(this.gl);
    this.proxy?.release(this.gl);
    this.resizeObserver?.disconnect();
    for (const off of this.listeners) off();
    this.mesh?.release(this.gl);
    this.programs.clear();
  }
}
