/**
 * The 3D view's engine: draws a mesh lit by the lecture's equation.
 *
 * Everything the shader needs in camera coordinates (light positions × View,
 * Model·View, the normal matrix) is computed on the CPU in float64 and
 * uploaded when it changes. Programs are specialised per scene (light count,
 * which terms are non-zero, modes); while a new variant compiles and warms,
 * a generic program that reads the same switches from uniforms draws
 * identical pixels. Nothing is drawn unless something changed.
 */
import { mat4 as glMat4 } from 'gl-matrix';
import { mat3Determinant, mat3FromMat4, mat4Identity, mat4Invert, mat4Multiply, transformPoint, type Mat3, type Mat4 } from '../math/mat4';
import { lightToCamera, modelViewMatrix, normalTransform, viewMatrix } from '../scene/camera-space';
import type { Mesh } from '../mesh/types';
import { bounds, isClosed } from '../mesh/types';
import type { Scene, SceneLight } from '../scene/types';
import type { ViewCamera } from '../scene/observer';
import { deleteGeometry, drawGeometry, flatGeometry, hedgehogGeometry, smoothGeometry, type Geometry } from './geometry';
import { ProgramCache, type Program } from './program';
import { cameraScale, clampFloat32, fitsFloat32, gpuLight, type GpuLight } from './conditioning';
import type { Defines } from './shader-source';
import meshVert from '../../shaders/mesh.vert.glsl?raw';
import meshFrag from '../../shaders/mesh.frag.glsl?raw';
import hedgehogVert from '../../shaders/hedgehog.vert.glsl?raw';
import gizmoVert from '../../shaders/gizmo.vert.glsl?raw';
import solidFrag from '../../shaders/solid.frag.glsl?raw';

import type { RenderOptions, ShadingMethod } from './render-options';
import { defaultRenderOptions } from './render-options';
import { createTarget, deleteTarget, type Target } from './target';
export { defaultRenderOptions, type RenderOptions, type ShadingMethod, type TermView, type ReflectionModel } from './render-options';

/** What the renderer needs of a scene (points are for the solver only). */
export type RenderScene = Omit<Scene, 'points'>;

export interface RenderStats {
  /** time from the last draw() to the next animation frame, ms (how long a frame really took) */
  lastFrameMs: number;
  /** frames drawn to the canvas */
  frames: number;
  /** frames drawn with the generic program */
  genericFrames: number;
  /** off-screen warm-up draws of upcoming variants */
  warmups: number;
  /** frames drawn at reduced resolution during an interaction (progressive refinement) */
  reducedFrames: number;
  /** lastFrameMs of the last full-quality frame: what decides whether the next interaction frame is reduced */
  fullFrameMs: number;
}

export interface VariantInfo {
  key: string;
  generic: boolean;
  defines: Defines;
  activeUniforms: string[];
  /** lights actually uploaded */
  lightCount: number;
}

export interface GBuffer {
  width: number;
  height: number;
  /** RGBA float: I in rgb */
  color: Float32Array;
  /**
   * the fragment's position as the shader had it in rgb, 1 in alpha where the mesh covers the pixel:
   * camera coordinates are (position + origin) · positionScale
   */
  position: Float32Array;
  /** the power of two the positions are to be multiplied by (conditioning.ts) */
  positionScale: number;
  /** the point positions are relative to, in scaled camera coordinates (Frame.origin) */
  origin: [number, number, number];
  /** unit normal used for lighting, camera coordinates */
  normal: Float32Array;
  /** the uniforms the lighting received, as the float32 values uploaded (positions divided by `positionScale`) */
  inputs: GpuInputs;
}

/** What the shader's lighting was given, rounded to float32 as uploaded: the reference of compareWithReference. */
export interface GpuInputs {
  /** the eye relative to the frame's origin (−origin): V = normalize(eye − P) */
  eye: XYZ;
  Ia: XYZ;
  ka: XYZ;
  kd: XYZ;
  ks: XYZ;
  n: number;
  /** camera coordinates divided by the frame's scale, relative to its origin, with c1–c3 for those distances (conditioning.ts) */
  lights: Array<{ position: XYZ; Id: XYZ; Is: XYZ; attenuation: XYZ }>;
}

type XYZ = [number, number, number];
const float32 = (v: readonly number[]): XYZ => [Math.fround(v[0]), Math.fround(v[1]), Math.fround(v[2])];

const identity4 = new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);

const shadingIndex: Record<ShadingMethod, number> = { flat: 0, gouraud: 1, phong: 2 };

function nonZero(v: readonly number[]): boolean {
  return v[0] !== 0 || v[1] !== 0 || v[2] !== 0;
}

function product(a: readonly number[], b: readonly number[]): boolean {
  return a[0] * b[0] !== 0 || a[1] * b[1] !== 0 || a[2] * b[2] !== 0;
}

/** The lights the chosen term view shows (all, or the solo light). */
export function viewedLights(scene: RenderScene, options: RenderOptions): SceneLight[] {
  if (options.terms !== 'light') return scene.lights.slice(0, 16);
  const l = scene.lights[options.soloLight];
  return l ? [l] : [];
}

function termSwitches(options: RenderOptions): [number, number, number] {
  switch (options.terms) {
    case 'ambient': return [1, 0, 0];
    case 'diffuse': return [0, 1, 0];
    case 'specular': return [0, 0, 1];
    case 'light': return [0, 1, 1];
    default: return [1, 1, 1];
  }
}

/**
 * The define set of the specialised program for a scene: only the lights
 * that contribute, only the terms that are non-zero.
 */
export function specialisedVariant(scene: RenderScene, options: RenderOptions, gbuffer = false): { defines: Defines; lights: SceneLight[] } {
  const [ta, td, ts] = termSwitches(options);
  const m = scene.material;
  const candidates = viewedLights(scene, options);
  const diffuseOn = td === 1 && nonZero(m.kd);
  const specularOn = ts === 1 && nonZero(m.ks);
  const lights = candidates.filter((l) => (diffuseOn && product(l.Id, m.kd)) || (specularOn && product(l.Is, m.ks)));
  const defines: Record<string, string | number | boolean> = {
    SHADING: shadingIndex[options.shading],
    NUM_LIGHTS: lights.length,
    HAS_AMBIENT: ta === 1 && product(scene.ambient, m.ka) ? 1 : 0,
    HAS_DIFFUSE: diffuseOn && lights.some((l) => product(l.Id, m.kd)) ? 1 : 0,
    HAS_SPECULAR: specularOn && lights.some((l) => product(l.Is, m.ks)) ? 1 : 0,
    USE_BLINN: options.reflectionModel === 'blinn',
    USE_GATED: scene.options.specular === 'gated',
    USE_REFLECT_GLSL: scene.options.reflect === 'glsl',
    USE_NAIVE_POW: options.specularPower === 'naive',
  };
  if (gbuffer) defines.GBUFFER = 1;
  return { defines, lights };
}

export function genericVariant(options: RenderOptions, gbuffer = false): Defines {
  const d: Record<string, string | number | boolean> = { GENERIC: 1, SHADING: shadingIndex[options.shading] };
  if (gbuffer) d.GBUFFER = 1;
  return d;
}

interface Frame {
  view: Mat4;
  /**
   * Model·View with camera space divided by `scale` (see conditioning.ts), then
   * moved by −origin: the GPU's positions are relative to the mesh's centre
   */
  modelView: Float32Array;
  normalMatrix: Float32Array;
  /** from those positions to clip space: the projection · T(origin) */
  projection: Float32Array;
  /**
   * The point the GPU's positions are taken relative to, in scaled camera
   * coordinates and exactly representable in float32: the mesh's centre.
   * Camera coordinates put the origin at the eye, and float32 rounds a P
   * 10⁴ away by 6·10⁻⁴, which turns L by 10⁻⁴ rad (6/255 at n = 10⁴);
   * relative to the mesh, P, L and the lights stay small, and V comes from
   * the eye's offset −origin, whose rounding turns V by 6·10⁻⁸ rad at most.
   * The axes are the camera's: N, L, V and R are the same vectors.
   */
  origin: [number, number, number];
  /** the same map from scaled camera coordinates to clip space, in float64 (gizmos are placed with it on the CPU) */
  clipFromCamera: number[];
  /** the power of two camera space is divided by for the GPU */
  scale: number;
  /** the mesh's bounding-sphere centre, float64 camera coordinates, and its camera-space extent |centre| + radius */
  center: number[];
  extent: number;
  /** the mesh's bounding radius in camera coordinates */
  radius: number;
  /** near and far planes, in scaled camera coordinates */
  near: number;
  far: number;
}

export class Renderer {
  readonly canvas: HTMLCanvasElement;
  gl: WebGL2RenderingContext;
  scene: RenderScene;
  options: RenderOptions;
  stats: RenderStats = { frames: 0, genericFrames: 0, warmups: 0, lastFrameMs: 0, reducedFrames: 0, fullFrameMs: 0 };
  /** called with each measured frame time */
  onFrameTime: ((ms: number) => void) | null = null;
  /** the variant used by the last frame */
  lastVariant: VariantInfo | null = null;
  lost = false;
  /** the scene's numbers do not fit the GPU's float32 (coordinates beyond about 3e38): nothing but the background is drawn */
  outOfRange = false;

  private programs: ProgramCache;
  private mesh: Mesh | null = null;
  private meshGeneration = 0;
  private meshRadius = 1;
  private meshClosed = false;
  private meshCenter: [number, number, number] = [0, 0, 0];
  private smooth: Geometry | null = null;
  private flat: Geometry | null = null;
  private hedgehog: Geometry | null = null;
  private frameRequest = 0;
  private warmed = new Set<string>();
  private warmQueue: Array<{ defines: Defines }> = [];
  /** cancels the scheduled warm-up step (an idle callback, or a timeout where there is none) */
  private cancelWarm: (() => void) | null = null;
  private warmTarget: { fbo: WebGLFramebuffer; rb: WebGLRenderbuffer } | null = null;
  private resizeObserver: ResizeObserver | null = null;
  private listeners: Array<() => void> = [];
  private observer: ViewCamera | null = null;
  private showInset = true;
  /** the lighting uniforms of the last mesh drawn (GBuffer.inputs) */
  private uploaded: GpuInputs | null = null;
  /** called after each frame (views that overlay the canvas follow it) */
  onFrame: (() => void) | null = null;

  constructor(canvas: HTMLCanvasElement, scene: RenderScene, options: Partial<RenderOptions> = {}) {
    this.canvas = canvas;
    const gl = canvas.getContext('webgl2', { antialias: false, preserveDrawingBuffer: true, premultipliedAlpha: false, alpha: false });
    if (!gl) throw new Error('WebGL2 is not available');
    this.gl = gl;
    this.scene = scene;
    this.options = { ...defaultRenderOptions, ...options };
    this.programs = new ProgramCache(gl);
    const lostHandler = (e: Event) => {
      e.preventDefault();
      this.lost = true;
      cancelAnimationFrame(this.frameRequest);
      this.frameRequest = 0;
      this.stopWarm();
    };
    const restoredHandler = () => this.restore();
    canvas.addEventListener('webglcontextlost', lostHandler);
    canvas.addEventListener('webglcontextrestored', restoredHandler);
    this.listeners.push(() => canvas.removeEventListener('webglcontextlost', lostHandler));
    this.listeners.push(() => canvas.removeEventListener('webglcontextrestored', restoredHandler));
    this.warmGeneric();
  }

  /** Follows the element's size (device pixel ratio capped at 2). */
  observeSize(): void {
    if (typeof ResizeObserver === 'undefined') return;
    this.resizeObserver = new ResizeObserver(() => this.fitCanvas());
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
    this.mesh = mesh;
    this.meshGeneration++;
    const b = bounds(mesh);
    this.meshCenter = [0, 1, 2].map((k) => (b.min[k] + b.max[k]) / 2) as [number, number, number];
    this.meshRadius = Math.max(1e-30, Math.hypot(b.max[0] - b.min[0], b.max[1] - b.min[1], b.max[2] - b.min[2]) / 2);
    this.meshClosed = mesh.closed ?? isClosed(mesh);
    this.releaseGeometry();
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

  /**
   * Whether the canvas is on screen (the view sets it). Off screen, a change
   * is drawn once the changes pause (`hiddenDelayMs` after the last), not in
   * every frame of a drag elsewhere on the page.
   */
  visible = true;
  hiddenDelayMs = 150;
  /**
   * Set by the app: calls its argument once the student's interaction is
   * over (a pointer still held counts as going on). Off screen, a frame waits
   * for it, so a drag elsewhere on the page draws nothing here until it ends.
   */
  whenQuiet: ((fn: () => void) => void) | null = null;
  private hiddenTimer: ReturnType<typeof setTimeout> | null = null;
  private hiddenWaiting = false;

  /** Schedules one frame; several requests before it collapse into one. */
  requestDraw(): void {
    if (this.lost) return;
    if (!this.visible) {
      if (this.hiddenTimer !== null) clearTimeout(this.hiddenTimer);
      this.hiddenWaiting = true;
      this.hiddenTimer = setTimeout(() => {
        this.hiddenTimer = null;
        const go = () => {
          if (!this.hiddenWaiting) return;
          this.hiddenWaiting = false;
          this.requestNow();
        };
        if (this.whenQuiet) this.whenQuiet(go);
        else go();
      }, this.hiddenDelayMs);
      return;
    }
    this.requestNow();
  }

  private requestNow(): void {
    if (this.frameRequest || this.lost) return;
    this.frameRequest = requestAnimationFrame(() => {
      this.frameRequest = 0;
      this.draw();
    });
  }

  /** The canvas came on screen or left it. */
  setVisible(visible: boolean): void {
    this.visible = visible;
    if (visible && this.hiddenWaiting) {
      if (this.hiddenTimer !== null) clearTimeout(this.hiddenTimer);
      this.hiddenTimer = null;
      this.hiddenWaiting = false;
      this.requestNow();
    }
  }

  /** Whether a frame is scheduled (for tests: the app is idle when false). */
  get pending(): boolean {
    return this.frameRequest !== 0 || this.hiddenWaiting || this.refineTimer !== null || this.warmQueue.length > 0;
  }

  /**
   * Progressive refinement. Set by the app: whether the student is dragging
   * or typing right now. While so, and while the last full-quality frame took
   * longer than `frameBudgetMs`, frames are drawn at 1/`reduction` of the
   * resolution and scaled up; `refineDelayMs` after the last such frame comes
   * one full-quality frame, the same pixels as a frame drawn without any
   * interaction. Idle, nothing is drawn at all.
   */
  interacting: (() => boolean) | null = null;
  frameBudgetMs = 34;
  reduction = 2;
  refineDelayMs = 120;
  private refineTimer: ReturnType<typeof setTimeout> | null = null;
  private lowRes: Target | null = null;
  /** the size of what this frame draws into: the canvas, or the reduced target */
  private reducedNow = false;
  private targetWidth = 1;
  private targetHeight = 1;

  /**
   * Whether reduced frames are worth it here, measured: where a frame's cost
   * is not in its pixels (SwiftShader: per draw and per vertex), a reduced
   * frame plus its upscale costs as much as a full one, and reducing stops.
   * Decided anew when the canvas size or the mesh changes. Tests switch the
   * measuring off to force reduced frames.
   */
  adaptiveReduction = true;
  private reducedCost = { sum: 0, count: 0, key: '' };

  private shouldReduce(): boolean {
    if (!(this.reduction > 1 && !!this.interacting?.() && this.stats.fullFrameMs > this.frameBudgetMs && this.canvas.width >= 2 * this.reduction)) return false;
    if (!this.adaptiveReduction) return true;
    const key = `${this.canvas.width}x${this.canvas.height}|${this.meshGeneration}`;
    if (this.reducedCost.key !== key) this.reducedCost = { sum: 0, count: 0, key };
    // after three reduced frames: keep reducing only if they took clearly less than a full one
    return this.reducedCost.count < 3 || this.reducedCost.sum / this.reducedCost.count < 0.8 * this.stats.fullFrameMs;
  }

  /**
   * The inset (the scene camera's image) does not change when only the
   * observer moves (an orbit drag): it is kept in a texture and copied back
   * instead of drawing the mesh a second time. Anything else that changes
   * (scene, options, mesh, size, program) draws it anew.
   */
  private insetCache: (Target & { key: string }) | null = null;
  /** frames whose inset came from the cache (tests) */
  insetReuses = 0;

  private insetKey(program: Program, inset: { width: number; height: number }): string {
    return `${inset.width}x${inset.height}|${this.meshGeneration}|${program.key}|${JSON.stringify(this.scene)}|${JSON.stringify(this.options)}`;
  }

  private releaseInsetCache(): void {
    if (!this.insetCache) return;
    deleteTarget(this.gl, this.insetCache);
    this.insetCache = null;
  }

  /** The reduced-resolution target for this canvas size (made on first use, remade when the canvas changes size). */
  private lowResTarget(width: number, height: number): WebGLFramebuffer {
    const gl = this.gl;
    if (this.lowRes && (this.lowRes.width !== width || this.lowRes.height !== height)) this.releaseLowRes();
    if (!this.lowRes) this.lowRes = createTarget(gl, width, height, true);
    return this.lowRes.fbo;
  }

  private releaseLowRes(): void {
    if (!this.lowRes) return;
    deleteTarget(this.gl, this.lowRes);
    this.lowRes = null;
  }

  /** Draws one frame now: at full quality, or reduced during an interaction whose frames are too slow. */
  draw(): void {
    if (this.contextGone || !this.mesh) return;
    const started = performance.now();
    const gl = this.gl;
    const reduced = this.shouldReduce();
    if (this.refineTimer !== null) clearTimeout(this.refineTimer);
    this.refineTimer = null;
    if (reduced) {
      this.targetWidth = Math.max(1, Math.floor(this.canvas.width / this.reduction));
      this.targetHeight = Math.max(1, Math.floor(this.canvas.height / this.reduction));
      gl.bindFramebuffer(gl.FRAMEBUFFER, this.lowResTarget(this.targetWidth, this.targetHeight));
    } else {
      this.targetWidth = this.canvas.width;
      this.targetHeight = this.canvas.height;
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    }
    this.reducedNow = reduced;
    try {
      this.drawScene();
    } finally {
      this.reducedNow = false;
    }
    if (reduced) {
      // scaled up into the canvas; the full-quality frame follows once the input pauses
      gl.bindFramebuffer(gl.READ_FRAMEBUFFER, this.lowRes!.fbo);
      gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, null);
      gl.blitFramebuffer(0, 0, this.targetWidth, this.targetHeight, 0, 0, this.canvas.width, this.canvas.height, gl.COLOR_BUFFER_BIT, gl.LINEAR);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      this.stats.reducedFrames++;
      this.refineTimer = setTimeout(() => {
        this.refineTimer = null;
        // still going on: the next input's frame re-arms this; a pause: one full frame
        if (this.interacting?.()) this.refineTimer = setTimeout(() => this.refine(), this.refineDelayMs);
        else this.refine();
      }, this.refineDelayMs);
      this.targetWidth = this.canvas.width;
      this.targetHeight = this.canvas.height;
    }
    requestAnimationFrame(() => {
      this.stats.lastFrameMs = performance.now() - started;
      if (!reduced) this.stats.fullFrameMs = this.stats.lastFrameMs;
      else {
        this.reducedCost.sum += this.stats.lastFrameMs;
        this.reducedCost.count++;
      }
      this.onFrameTime?.(this.stats.lastFrameMs);
    });
  }

  /** The full-quality frame after reduced ones (the interaction has paused). */
  private refine(): void {
    this.refineTimer = null;
    const saved = this.interacting;
    this.interacting = null;
    try {
      this.draw();
    } finally {
      this.interacting = saved;
    }
  }

  /** Everything of one frame, into the bound framebuffer of targetWidth × targetHeight. */
  private drawScene(): void {
    const gl = this.gl;
    const program = this.chooseProgram(false);
    gl.viewport(0, 0, this.targetWidth, this.targetHeight);
    const bg = this.options.background;
    gl.clearColor(bg[0], bg[1], bg[2], 1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    const frame = this.viewFrame(this.targetWidth / this.targetHeight);
    // what conditioning cannot bring into float32 would make every pixel NaN: draw nothing rather than garbage
    this.outOfRange = !fitsFloat32([...frame.modelView, ...frame.projection, ...frame.normalMatrix]);
    if (this.outOfRange) {
      this.stats.frames++;
      this.onFrame?.();
      return;
    }
    if (this.options.compare !== 'none' && !this.options.splitNormals) {
      // side by side: the left half as chosen, the right half with the other shading or highlight
      const w = this.targetWidth, h = this.targetHeight, half = Math.floor(w / 2);
      gl.enable(gl.SCISSOR_TEST);
      gl.scissor(0, 0, half, h);
      this.drawMesh(program.program, program.lights, program.generic, frame);
      const saved = this.options;
      this.options = this.comparedOptions();
      const other = this.chooseProgram(false);
      gl.scissor(half + 2, 0, w - half - 2, h);
      this.drawMesh(other.program, other.lights, other.generic, this.viewFrame(w / h));
      this.options = saved;
      gl.disable(gl.SCISSOR_TEST);
    } else if (this.options.splitNormals) {
      // side by side: the left half with normals × M (wrong), the right half with (M^T)^-1
      const w = this.targetWidth, h = this.targetHeight, half = Math.floor(w / 2);
      const saved = this.options.normalMatrix;
      gl.enable(gl.SCISSOR_TEST);
      this.options.normalMatrix = 'model';
      gl.scissor(0, 0, half, h);
      this.drawMesh(program.program, program.lights, program.generic, this.viewFrame(w / h));
      this.options.normalMatrix = 'inverseTranspose';
      gl.scissor(half + 2, 0, w - half - 2, h);
      this.drawMesh(program.program, program.lights, program.generic, this.viewFrame(w / h));
      this.options.normalMatrix = saved;
      gl.disable(gl.SCISSOR_TEST);
    } else {
      this.drawMesh(program.program, program.lights, program.generic, frame);
    }
    if (this.options.hedgehog) this.drawHedgehog(frame);
    if (this.options.gizmos) this.drawGizmos(frame);
    const inset = this.insetRect(this.targetWidth, this.targetHeight);
    if (inset) {
      // the image as the scene's camera sees it: the numbers' own viewpoint, always on screen
      const key = this.reducedNow ? '' : this.insetKey(program.program, inset);
      const cache = this.insetCache;
      const target = this.reducedNow ? this.lowRes!.fbo : null;
      if (key && cache && cache.key === key) {
        gl.bindFramebuffer(gl.READ_FRAMEBUFFER, cache.fbo);
        gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, target);
        gl.blitFramebuffer(0, 0, inset.width, inset.height, inset.x, inset.y, inset.x + inset.width, inset.y + inset.height, gl.COLOR_BUFFER_BIT, gl.NEAREST);
        gl.bindFramebuffer(gl.FRAMEBUFFER, target);
        this.insetReuses++;
      } else {
        gl.enable(gl.SCISSOR_TEST);
        gl.scissor(inset.x, inset.y, inset.width, inset.height);
        gl.viewport(inset.x, inset.y, inset.width, inset.height);
        gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
        this.drawMesh(program.program, program.lights, program.generic, this.frame(inset.width / inset.height));
        gl.disable(gl.SCISSOR_TEST);
        gl.viewport(0, 0, this.targetWidth, this.targetHeight);
        if (key) {
          // kept for the next frame that only moves the observer
          if (cache && (cache.width !== inset.width || cache.height !== inset.height)) this.releaseInsetCache();
          this.insetCache ??= { ...createTarget(gl, inset.width, inset.height, false), key: '' };
          gl.bindFramebuffer(gl.READ_FRAMEBUFFER, null);
          gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, this.insetCache.fbo);
          gl.blitFramebuffer(inset.x, inset.y, inset.x + inset.width, inset.y + inset.height, 0, 0, inset.width, inset.height, gl.COLOR_BUFFER_BIT, gl.NEAREST);
          gl.bindFramebuffer(gl.FRAMEBUFFER, null);
          this.insetCache.key = key;
        }
      }
    }
    this.stats.frames++;
    if (program.generic) this.stats.genericFrames++;
    this.onFrame?.();
  }

  /**
   * Renders the current view into float targets: I, camera-space position
   * and the normal used, for comparison with the float64 reference.
   * Needs EXT_color_buffer_float.
   */
  renderGBuffer(width: number, height: number, which: 'auto' | 'specialised' | 'generic' = 'specialised'): GBuffer {
    const gl = this.gl;
    if (!gl.getExtension('EXT_color_buffer_float')) throw new Error('EXT_color_buffer_float is not available');
    if (!this.mesh) throw new Error('no mesh');
    const saved = this.options.program;
    this.options.program = which;
    const chosen = this.chooseProgram(true);
    this.options.program = saved;
    const fbo = gl.createFramebuffer()!;
    gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
    const textures: WebGLTexture[] = [];
    for (let i = 0; i < 3; i++) {
      const t = gl.createTexture()!;
      gl.bindTexture(gl.TEXTURE_2D, t);
      gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, width, height);
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + i, gl.TEXTURE_2D, t, 0);
      textures.push(t);
    }
    const depth = gl.createRenderbuffer()!;
    gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT24, width, height);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
    gl.drawBuffers([gl.COLOR_ATTACHMENT0, gl.COLOR_ATTACHMENT1, gl.COLOR_ATTACHMENT2]);
    const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
    if (status !== gl.FRAMEBUFFER_COMPLETE) throw new Error(`G-buffer incomplete: 0x${status.toString(16)}`);
    gl.viewport(0, 0, width, height);
    gl.clearBufferfv(gl.COLOR, 0, [0, 0, 0, 0]);
    gl.clearBufferfv(gl.COLOR, 1, [0, 0, 0, 0]);
    gl.clearBufferfv(gl.COLOR, 2, [0, 0, 0, 0]);
    gl.clearBufferfi(gl.DEPTH_STENCIL, 0, 1, 0);
    const frame = this.frame(width / height);
    this.drawMesh(chosen.program, chosen.lights, chosen.generic, frame);
    const read = (i: number) => {
      const out = new Float32Array(width * height * 4);
      gl.readBuffer(gl.COLOR_ATTACHMENT0 + i);
      gl.readPixels(0, 0, width, height, gl.RGBA, gl.FLOAT, out);
      return out;
    };
    const result = { width, height, color: read(0), position: read(1), normal: read(2), positionScale: frame.scale, origin: frame.origin, inputs: this.uploaded! };
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    for (const t of textures) gl.deleteTexture(t);
    gl.deleteRenderbuffer(depth);
    gl.deleteFramebuffer(fbo);
    return result;
  }

  /** The options of the comparison's right half. */
  private comparedOptions(o: RenderOptions = this.options): RenderOptions {
    return o.compare === 'gouraud' ? { ...o, shading: 'gouraud', compare: 'none' } : o.compare === 'blinn' ? { ...o, reflectionModel: 'blinn', compare: 'none' } : o;
  }

  /**
   * The largest difference between the two halves' methods over the whole
   * camera image, in 1/255 of the displayed 8-bit colour: both methods drawn
   * into one 8-bit target at the canvas' size (2 MB read back, not float
   * G-buffers); null when it cannot be measured.
   */
  compareDifference(width = this.canvas.width, height = this.canvas.height): number | null {
    if (this.options.compare === 'none' || !this.mesh || this.contextGone) return null;
    const gl = this.gl;
    const saved = this.options;
    const target = createTarget(gl, width, height, true);
    try {
      if (gl.checkFramebufferStatus(gl.FRAMEBUFFER) !== gl.FRAMEBUFFER_COMPLETE) return null;
      const images = [{ ...saved, compare: 'none' as const }, this.comparedOptions(saved)].map((o) => {
        this.options = o;
        const chosen = this.chooseProgram(false);
        gl.viewport(0, 0, width, height);
        const bg = o.background;
        gl.clearColor(bg[0], bg[1], bg[2], 1);
        gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
        this.drawMesh(chosen.program, chosen.lights, chosen.generic, this.frame(width / height));
        const px = new Uint8Array(width * height * 4);
        gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, px);
        return px;
      });
      let worst = 0;
      for (let i = 0; i < images[0].length; i++) if ((i & 3) !== 3) worst = Math.max(worst, Math.abs(images[0][i] - images[1][i]));
      return worst;
    } catch {
      return null;
    } finally {
      this.options = saved;
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      deleteTarget(gl, target);
      gl.viewport(0, 0, this.canvas.width, this.canvas.height);
    }
  }

  /** Reads the canvas' 8-bit pixels (bottom row first, as WebGL reads). */
  readCanvas(): Uint8Array {
    const gl = this.gl;
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    const out = new Uint8Array(this.canvas.width * this.canvas.height * 4);
    gl.readPixels(0, 0, this.canvas.width, this.canvas.height, gl.RGBA, gl.UNSIGNED_BYTE, out);
    return out;
  }

  /** Camera-space matrices, in float64 until the upload, conditioned for float32 (conditioning.ts). */
  frame(aspect: number): Frame {
    const s = this.scene;
    const view = viewMatrix(mat4Identity(), s.camera);
    const mv = modelViewMatrix(mat4Identity(), view, s.model);
    const nm: Mat3 = new Array<number>(9).fill(0);
    // the pitfall of normals × M: transformed like positions (the direction is what is shown);
    // without re-normalisation the length matters: the exact (T^T)^-1
    normalTransform(nm, mv, this.options.normalMatrix === 'model' ? 'model' : this.options.renormalize ? 'inverseTranspose' : 'withLength');
    // the mesh's bounding sphere in camera coordinates decides the scale and the near and far planes
    const center = transformPoint([0, 0, 0], mv, this.meshCenter) as number[];
    const size = Math.max(Math.hypot(mv[0], mv[1], mv[2]), Math.hypot(mv[4], mv[5], mv[6]), Math.hypot(mv[8], mv[9], mv[10]));
    const r = this.meshRadius * size;
    const extent = Math.hypot(center[0], center[1], center[2]) + r;
    const scale = cameraScale(extent);
    if (scale !== 1) {
      // the normal matrix is not scaled: its length is part of what it shows when normals are not re-normalised
      for (let i = 0; i < 15; i++) if (i % 4 !== 3) mv[i] /= scale;
    }
    // near and far from the mesh alone: light gizmos are drawn along their eye ray inside (gizmoPosition)
    const dist = -center[2] / scale, rs = r / scale;
    const far = (dist + rs) * 1.05 + rs * 0.01;
    const near = Math.max(far * 1e-4, (dist - rs) * 0.95);
    const clip = glMat4.perspective(new Array<number>(16) as unknown as glMat4, this.options.fovY, aspect, near, far) as unknown as number[];
    const origin = center.map((x) => Math.fround(clampFloat32(x / scale))) as [number, number, number];
    for (let c = 0; c < 3; c++) mv[12 + c] -= origin[c];
    return { view, modelView: Float32Array.from(mv), normalMatrix: Float32Array.from(nm), projection: Float32Array.from(translated(clip, origin)), clipFromCamera: clip, origin, scale, center, extent, radius: r, near, far };
  }

  /**
   * The frame as the view shows it: through the scene's camera, or from the
   * observer. Lighting stays in the scene camera's coordinates either way; only
   * the map to clip space changes: Projection_obs · View_obs · View⁻¹ · scale.
   */
  viewFrame(aspect: number): Frame {
    const frame = this.frame(aspect);
    const o = this.observer;
    if (!o) return frame;
    const viewInverse = mat4Invert(mat4Identity(), frame.view);
    if (!viewInverse) return frame;
    const observerFromCamera = mat4Multiply(mat4Identity(), viewMatrix(mat4Identity(), o), viewInverse);
    const c = transformPoint([0, 0, 0], observerFromCamera, frame.center as unknown as [number, number, number]);
    const dist = -c[2], r = frame.radius;
    const far = Math.max((dist + r) * 1.05 + r * 0.01, r * 1e-3);
    const near = Math.max(far * 1e-4, (dist - r) * 0.95);
    const proj = glMat4.perspective(new Array<number>(16) as unknown as glMat4, this.options.fovY, aspect, near, far) as unknown as number[];
    const m = mat4Multiply(mat4Identity(), proj, observerFromCamera);
    for (let i = 0; i < 12; i++) m[i] *= frame.scale;
    // clip coordinates are homogeneous: one power of two for the whole matrix keeps it inside float32
    let big = 0;
    for (const x of m) big = Math.max(big, Math.abs(x));
    const k = big > 0 && Number.isFinite(big) ? 2 ** -Math.round(Math.log2(big)) : 1;
    for (let i = 0; i < 16; i++) m[i] *= k;
    // the GPU's positions are relative to the frame's origin; the gizmos are placed from scaled camera coordinates
    return { ...frame, projection: Float32Array.from(translated(m, frame.origin)), clipFromCamera: Array.from(m), near, far };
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
    if (!this.observer || !this.showInset) return null;
    const width = Math.max(2, Math.round(w * 0.3)), height = Math.max(2, Math.round((width * h) / w));
    const margin = Math.round(Math.min(w, h) * 0.02);
    return { x: w - width - margin, y: margin, width, height };
  }

  /** Lights as the GPU gets them: scaled camera coordinates, attenuation for scaled distances, far lights brought closer. */
  /** The lights for the GPU: conditioned (conditioning.ts), relative to the frame's origin. */
  gpuLights(frame: Frame, lights: readonly SceneLight[]): GpuLight[] {
    return lights.map((l) => {
      const p = lightToCamera([0, 0, 0], frame.view, l.position) as number[];
      const g = gpuLight({ position: [0, 0, 0], attenuation: [0, 0, 0], moved: false }, p, l.attenuation, frame.center, frame.extent, frame.scale);
      for (let c = 0; c < 3; c++) g.position[c] = clampFloat32(g.position[c] - frame.origin[c]);
      return g;
    });
  }

  /**
   * A light's gizmo in normalised device coordinates, placed in float64 on the
   * CPU: at the light's place on screen however far it is (no near or far
   * plane clips it), or null behind the viewer.
   */
  private gizmoPosition(frame: Frame, light: SceneLight): number[] | null {
    const p = (lightToCamera([0, 0, 0], frame.view, light.position) as number[]).map((x) => x / frame.scale);
    const m = frame.clipFromCamera;
    const clip = [0, 1, 3].map((r) => m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r]);
    if (!(clip[2] > 0) || !Number.isFinite(clip[0] / clip[2]) || !Number.isFinite(clip[1] / clip[2])) return null;
    return [clip[0] / clip[2], clip[1] / clip[2], 0];
  }

  private chooseProgram(gbuffer: boolean): { program: Program; lights: SceneLight[]; generic: boolean } {
    const o = this.options;
    const spec = specialisedVariant(this.scene, o, gbuffer);
    const useGeneric = o.program === 'generic';
    if (!useGeneric) {
      const key = this.variantKey(spec.defines);
      const ready = o.program === 'specialised' || gbuffer || (this.warmed.has(key) && this.programs.has('mesh', spec.defines));
      if (ready) {
        const p = this.programs.get('mesh', meshVert, meshFrag, spec.defines);
        if (this.programs.poll(p)) {
          this.warmed.add(key);
          this.note(p, spec.defines, false, spec.lights.length);
          if (!gbuffer) this.scheduleNeighbours();
          return { program: p, lights: spec.lights, generic: false };
        }
        if (p.error) throw new Error(`shader variant failed: ${p.error}`);
      }
      this.queueWarm(spec.defines);
    }
    const defines = genericVariant(o, gbuffer);
    const g = this.programs.get('mesh', meshVert, meshFrag, defines);
    if (!this.programs.poll(g)) {
      // without parallel compilation the link status query waits for the driver
      if (g.error) throw new Error(`generic program failed: ${g.error}`);
    }
    const lights = viewedLights(this.scene, o);
    this.note(g, defines, true, lights.length);
    return { program: g, lights, generic: true };
  }

  private note(p: Program, defines: Defines, generic: boolean, lightCount: number): void {
    this.lastVariant = { key: p.key, generic, defines, activeUniforms: p.activeUniforms, lightCount };
  }

  private variantKey(defines: Defines): string {
    return JSON.stringify(Object.entries(defines).sort());
  }

  private geometry(): Geometry {
    const gl = this.gl;
    if (this.options.shading === 'flat') return (this.flat ??= flatGeometry(gl, this.mesh!));
    return (this.smooth ??= smoothGeometry(gl, this.mesh!));
  }

  private drawMesh(p: Program, lights: readonly SceneLight[], generic: boolean, frame: Frame): void {
    const gl = this.gl;
    const s = this.scene;
    const o = this.options;
    gl.useProgram(p.program);
    gl.enable(gl.DEPTH_TEST);
    // a closed mesh seen from outside shows no back faces, so culling them changes no
    // pixel, but halves the fragments shaded (rasterisers shade hidden back faces too)
    if (o.backFaces === 'cull' || (this.meshClosed && this.eyeOutsideMesh())) gl.enable(gl.CULL_FACE);
    else gl.disable(gl.CULL_FACE);
    gl.cullFace(gl.BACK);
    // a mirroring model (det < 0) turns the triangles' winding around: what faces the eye is then
    // clockwise on screen, and without this its front would be culled or its normal flipped
    gl.frontFace(mirrors(s.model) ? gl.CW : gl.CCW);
    const u = p.uniforms;
    const set3 = (name: string, v: readonly number[]) => {
      const loc = u.get(name);
      if (loc) gl.uniform3f(loc, v[0], v[1], v[2]);
    };
    const setArray = (name: string, values: readonly (readonly number[])[]) => {
      const loc = u.get(name);
      if (loc && values.length) gl.uniform3fv(loc, Float32Array.from(values.flat()));
    };
    gl.uniformMatrix4fv(u.get('u_modelView') ?? null, false, frame.modelView);
    gl.uniformMatrix4fv(u.get('u_projection') ?? null, false, frame.projection);
    gl.uniformMatrix3fv(u.get('u_normalMatrix') ?? null, false, frame.normalMatrix);
    set3('u_Ia', s.ambient);
    set3('u_ka', s.material.ka);
    set3('u_kd', s.material.kd);
    set3('u_ks', s.material.ks);
    const n = u.get('u_n');
    if (n) gl.uniform1f(n, s.material.n);
    const gpu = this.gpuLights(frame, lights);
    const eye = [-frame.origin[0], -frame.origin[1], -frame.origin[2]];
    this.uploaded = {
      eye: float32(eye),
      Ia: float32(s.ambient), ka: float32(s.material.ka), kd: float32(s.material.kd), ks: float32(s.material.ks), n: Math.fround(s.material.n),
      lights: lights.map((l, i) => ({ position: float32(gpu[i].position), Id: float32(l.Id), Is: float32(l.Is), attenuation: float32(gpu[i].attenuation) })),
    };
    set3('u_eye', eye);
    setArray('u_lightPosition', gpu.map((l) => l.position));
    setArray('u_Id', lights.map((l) => l.Id));
    setArray('u_Is', lights.map((l) => l.Is));
    setArray('u_attenuation', gpu.map((l) => l.attenuation));
    const flip = u.get('u_flipBackFaces');
    if (flip) gl.uniform1i(flip, o.backFaces === 'flip' ? 1 : 0);
    const renorm = u.get('u_renormalize');
    if (renorm) gl.uniform1i(renorm, o.renormalize ? 1 : 0);
    const over = u.get('u_overexposure');
    if (over) gl.uniform1i(over, o.overexposure ? 1 : 0);
    if (generic) {
      gl.uniform1i(u.get('u_lightCount') ?? null, lights.length);
      const t = termSwitches(o);
      gl.uniform3f(u.get('u_terms') ?? null, t[0], t[1], t[2]);
      gl.uniform4i(
        u.get('u_modes') ?? null,
        o.reflectionModel === 'blinn' ? 1 : 0,
        s.options.specular === 'gated' ? 1 : 0,
        s.options.reflect === 'glsl' ? 1 : 0,
        o.specularPower === 'naive' ? 1 : 0,
      );
    }
    drawGeometry(gl, this.geometry());
  }

  /** Whether the eye lies outside the mesh's bounding sphere (then no back face of a closed mesh can show). */
  private eyeOutsideMesh(): boolean {
    const s = this.scene;
    const inv = mat4Invert(mat4Identity(), s.model);
    if (!inv) return false;
    const e = transformPoint([0, 0, 0], inv, (this.observer ?? s.camera).eye);
    const c = this.meshCenter;
    return Math.hypot(e[0] - c[0], e[1] - c[1], e[2] - c[2]) > this.meshRadius * 1.0001;
  }

  private drawHedgehog(frame: Frame): void {
    const gl = this.gl;
    const p = this.programs.get('hedgehog', hedgehogVert, solidFrag, {});
    if (!this.programs.poll(p)) return;
    gl.useProgram(p.program);
    gl.uniformMatrix4fv(p.uniforms.get('u_modelView') ?? null, false, frame.modelView);
    gl.uniformMatrix4fv(p.uniforms.get('u_projection') ?? null, false, frame.projection);
    gl.uniformMatrix3fv(p.uniforms.get('u_normalMatrix') ?? null, false, frame.normalMatrix);
    const scale = Math.hypot(frame.modelView[0], frame.modelView[1], frame.modelView[2]);
    gl.uniform1f(p.uniforms.get('u_length') ?? null, this.meshRadius * scale * 0.12);
    gl.uniform3f(p.uniforms.get('u_color') ?? null, 0.1, 0.9, 1.0);
    gl.uniform1i(p.uniforms.get('u_round') ?? null, 0);
    drawGeometry(gl, (this.hedgehog ??= hedgehogGeometry(gl, this.mesh!)));
  }

  private drawGizmos(frame: Frame): void {
    const gl = this.gl;
    const p = this.programs.get('gizmo', gizmoVert, solidFrag, {});
    if (!this.programs.poll(p)) return;
    gl.useProgram(p.program);
    gl.uniformMatrix4fv(p.uniforms.get('u_projection') ?? null, false, identity4);
    // in pixels of the target: a reduced frame draws them smaller, so they are scaled up to the same size
    gl.uniform1f(p.uniforms.get('u_size') ?? null, 14 * Math.min(2, window.devicePixelRatio || 1) * (this.reducedNow ? this.targetWidth / this.canvas.width : 1));
    gl.uniform1i(p.uniforms.get('u_round') ?? null, 1);
    gl.disable(gl.DEPTH_TEST);
    this.scene.lights.forEach((l) => {
      const pos = this.gizmoPosition(frame, l);
      if (!pos) return;
      gl.uniform3f(p.uniforms.get('u_lightPosition') ?? null, pos[0], pos[1], pos[2]);
      const m = Math.max(l.Id[0], l.Id[1], l.Id[2], 1e-6);
      gl.uniform3f(p.uniforms.get('u_color') ?? null, Math.min(1, l.Id[0] / m), Math.min(1, l.Id[1] / m), Math.min(1, l.Id[2] / m));
      gl.drawArrays(gl.POINTS, 0, 1);
    });
    gl.enable(gl.DEPTH_TEST);
  }

  // --- variant warm-up ------------------------------------------------------

  private warmGeneric(): void {
    for (const shading of ['phong', 'gouraud', 'flat'] as const) {
      this.queueWarm(genericVariant({ ...this.options, shading }));
    }
  }

  /** The variants a student is likely to ask for next: one light more or fewer, a term switched. */
  private scheduleNeighbours(): void {
    const s = this.scene;
    const o = this.options;
    const neighbours: RenderScene[] = [];
    if (s.lights.length > 0) neighbours.push({ ...s, lights: s.lights.slice(0, -1) });
    if (s.lights.length > 0 && s.lights.length < 16) neighbours.push({ ...s, lights: [...s.lights, s.lights[s.lights.length - 1]] });
    const m = s.material;
    neighbours.push({ ...s, material: { ...m, ks: nonZero(m.ks) ? [0, 0, 0] : [0.5, 0.5, 0.5] } });
    neighbours.push({ ...s, material: { ...m, kd: nonZero(m.kd) ? [0, 0, 0] : [0.5, 0.5, 0.5] } });
    for (const n of neighbours) this.queueWarm(specialisedVariant(n, o).defines);
  }

  private queueWarm(defines: Defines): void {
    const key = this.variantKey(defines);
    if (this.warmed.has(key) || this.warmQueue.some((w) => this.variantKey(w.defines) === key)) return;
    this.warmQueue.push({ defines });
    this.scheduleWarm();
  }

  private scheduleWarm(): void {
    if (this.cancelWarm || this.lost || this.warmQueue.length === 0) return;
    const run = () => {
      this.cancelWarm = null;
      this.warmOne();
      if (this.warmQueue.length) this.scheduleWarm();
    };
    // after the current frame, when the page is idle
    const w = window as Window & { requestIdleCallback?: (cb: () => void, o?: { timeout: number }) => number };
    // idle-callback ids and timeout ids are separate counters: each is cancelled by its own
    // function (clearTimeout with an idle id cancels an unrelated timeout that has the same number)
    if (w.requestIdleCallback && window.cancelIdleCallback) {
      const id = w.requestIdleCallback(run, { timeout: 200 });
      this.cancelWarm = () => window.cancelIdleCallback(id);
    } else {
      const id = window.setTimeout(run, 16);
      this.cancelWarm = () => window.clearTimeout(id);
    }
  }

  /**
   * The context is lost, or is being lost: the webglcontextlost event comes a
   * task after loseContext() (or the GPU process' reset), and in between every
   * GL call fails (a link reports failure) without being an error of ours.
   */
  private get contextGone(): boolean {
    return this.lost || this.gl.isContextLost();
  }

  private stopWarm(): void {
    this.cancelWarm?.();
    this.cancelWarm = null;
  }

  /** Compiles a variant and draws it once into a 1×1 target, so the driver builds its pipeline now. */
  private warmOne(): void {
    const item = this.warmQueue.shift();
    if (!item || this.contextGone) return;
    const gl = this.gl;
    const p = this.programs.get('mesh', meshVert, meshFrag, item.defines);
    if (!this.programs.poll(p)) {
      if (!p.error) this.warmQueue.push(item); // still compiling in parallel: look again later
      return;
    }
    if (!this.warmTarget) {
      const fbo = gl.createFramebuffer()!;
      const rb = gl.createRenderbuffer()!;
      gl.bindRenderbuffer(gl.RENDERBUFFER, rb);
      gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA8, 1, 1);
      gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
      gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, rb);
      this.warmTarget = { fbo, rb };
    }
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.warmTarget.fbo);
    gl.viewport(0, 0, 1, 1);
    gl.useProgram(p.program);
    const vao = gl.createVertexArray();
    gl.bindVertexArray(vao);
    gl.disableVertexAttribArray(0);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    gl.bindVertexArray(null);
    gl.deleteVertexArray(vao);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    this.stats.warmups++;
    const key = this.variantKey(item.defines);
    const wasNeeded = !this.warmed.has(key);
    this.warmed.add(key);
    // the frame drawn with the generic program can now use the specialised one
    if (wasNeeded && this.lastVariant?.generic && this.options.program === 'auto') this.requestDraw();
  }

  // --- lifetime ---------------------------------------------------------------

  private releaseGeometry(): void {
    const gl = this.gl;
    deleteGeometry(gl, this.smooth);
    deleteGeometry(gl, this.flat);
    deleteGeometry(gl, this.hedgehog);
    this.smooth = this.flat = this.hedgehog = null;
  }

  /** Rebuilds every GL object after webglcontextrestored. */
  private restore(): void {
    this.lost = false;
    this.programs.clear(false);
    this.programs = new ProgramCache(this.gl);
    this.smooth = this.flat = this.hedgehog = null;
    this.warmTarget = null;
    // targets of the lost context are gone with it
    this.lowRes = null;
    this.insetCache = null;
    this.warmed.clear();
    this.warmQueue = [];
    this.warmGeneric();
    this.requestDraw();
  }

  /** Number of programs in the cache (for tests). */
  get programCount(): number {
    return this.programs.size;
  }

  dispose(): void {
    cancelAnimationFrame(this.frameRequest);
    if (this.hiddenTimer !== null) clearTimeout(this.hiddenTimer);
    if (this.refineTimer !== null) clearTimeout(this.refineTimer);
    this.stopWarm();
    this.releaseLowRes();
    this.releaseInsetCache();
    this.resizeObserver?.disconnect();
    for (const off of this.listeners) off();
    this.releaseGeometry();
    this.programs.clear();
  }
}

/** m · T(t) for a column-major 4×4 (a new array): what m does to p + t, for p */
function translated(m: ArrayLike<number>, t: ArrayLike<number>): number[] {
  const out = Array.from(m);
  for (let r = 0; r < 4; r++) out[12 + r] = m[12 + r] + m[r] * t[0] + m[4 + r] * t[1] + m[8 + r] * t[2];
  return out;
}

const modelPart: Mat3 = new Array<number>(9).fill(0);

/** Whether the model's 3×3 has a negative determinant (a mirror; View is rigid and keeps the sign). */
export function mirrors(model: readonly number[]): boolean {
  return mat3Determinant(mat3FromMat4(modelPart, model)) < 0;
}
