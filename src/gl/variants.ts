/**
 * Which program draws a scene, and the warm-up of the ones asked for next.
 *
 * A specialised variant has only the lights that contribute and only the
 * terms that are non-zero, fixed by `#define`; the generic program reads the
 * same switches from uniforms and draws identical pixels while a new variant
 * compiles. Variants are named by one key, `definesKey`, in the program
 * cache and in the warm-up alike.
 */
import type { Scene, SceneLight } from '../scene/types';
import type { Program, ProgramCache } from './program';
import type { RenderOptions, ShadingMethod } from './render-options';
import { definesKey, type Defines } from './shader-source';
import { deferredMinLights } from './deferred';
import { drawGeometry, type Geometry } from './geometry';
import { createTarget, type Target } from './target';
import meshVert from '../../shaders/mesh.vert.glsl?raw';
import meshFrag from '../../shaders/mesh.frag.glsl?raw';
import proxyVert from '../../shaders/proxy.vert.glsl?raw';

/** What the renderer needs of a scene (points are for the solver only). */
export type RenderScene = Omit<Scene, 'points'>;

const shadingIndex: Record<ShadingMethod, number> = { flat: 0, gouraud: 1, phong: 2 };

export function nonZero(v: readonly number[]): boolean {
  return v[0] !== 0 || v[1] !== 0 || v[2] !== 0;
}

/** Whether a componentwise product I·k has a non-zero component. */
function product(a: readonly number[], b: readonly number[]): boolean {
  return a[0] * b[0] !== 0 || a[1] * b[1] !== 0 || a[2] * b[2] !== 0;
}

/** The lights the chosen term view shows (all, or the solo light). */
export function viewedLights(scene: RenderScene, options: RenderOptions): SceneLight[] {
  if (options.terms !== 'light') return scene.lights.slice(0, 16);
  const l = scene.lights[options.soloLight];
  return l ? [l] : [];
}

/** The term view as switches for the ambient, diffuse and specular terms. */
export function termSwitches(options: RenderOptions): [number, number, number] {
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
    // outside the light loop: constants here, uniforms in the generic program
    FLIP_BACK_FACES: options.backFaces === 'flip',
    RENORMALIZE: options.renormalize,
    OVEREXPOSURE: options.overexposure,
  };
  if (gbuffer) defines.GBUFFER = 1;
  return { defines, lights };
}

export function genericVariant(options: RenderOptions, gbuffer = false): Defines {
  const d: Record<string, string | number | boolean> = { GENERIC: 1, SHADING: shadingIndex[options.shading] };
  if (gbuffer) d.GBUFFER = 1;
  return d;
}

/**
 * The deferred lighting pass (deferred.ts) of a variant, where the options would draw it so: per-fragment
 * Phong, not the accuracy read-back's G-buffer variant, and with 'auto' from deferredMinLights lights on
 * (the generic program's light count is a uniform: it has its deferred pass for every scene). Null: one pass.
 */
export function deferredVariant(defines: Defines, options: Pick<RenderOptions, 'lightingPass'>): Defines | null {
  if (options.lightingPass === 'forward' || defines.SHADING !== 2 || 'GBUFFER' in defines || 'DEFERRED' in defines) return null;
  if (!('GENERIC' in defines) && options.lightingPass === 'auto' && Number(defines.NUM_LIGHTS) < deferredMinLights) return null;
  return { ...defines, DEFERRED: 1 };
}

/** The mesh program of a define set: a deferred lighting pass (DEFERRED) runs over a polyhedron around the mesh (deferred.ts), the others over the mesh. */
export function meshProgram(programs: ProgramCache, defines: Defines): Program {
  return programs.get('mesh', 'DEFERRED' in defines ? proxyVert : meshVert, meshFrag, defines);
}

/** The variant a frame was drawn with (tests and the developer panel read it). */
export interface VariantInfo {
  key: string;
  generic: boolean;
  defines: Defines;
  activeUniforms: string[];
  /** lights actually uploaded */
  lightCount: number;
  /** shaded by the deferred lighting pass (deferred.ts) */
  deferred: boolean;
}

/** The variants a student is likely to ask for next: one light more or fewer, a term switched. */
export function neighbourVariants(s: RenderScene, o: RenderOptions): Defines[] {
  const neighbours: RenderScene[] = [];
  if (s.lights.length > 0) neighbours.push({ ...s, lights: s.lights.slice(0, -1) });
  if (s.lights.length > 0 && s.lights.length < 16) neighbours.push({ ...s, lights: [...s.lights, s.lights[s.lights.length - 1]] });
  const m = s.material;
  neighbours.push({ ...s, material: { ...m, ks: nonZero(m.ks) ? [0, 0, 0] : [0.5, 0.5, 0.5] } });
  neighbours.push({ ...s, material: { ...m, kd: nonZero(m.kd) ? [0, 0, 0] : [0.5, 0.5, 0.5] } });
  return neighbours.map((n) => specialisedVariant(n, o).defines);
}

export interface WarmHost {
  gl: WebGL2RenderingContext;
  programs: ProgramCache;
  /** the context is lost or being lost: nothing is compiled or drawn */
  readonly contextGone: boolean;
  /** a variant finished warming; `wasNeeded` when it was not warm before */
  warmed(wasNeeded: boolean, defines: Defines): void;
  /**
   * The vertex array that frames draw this variant's mesh with, where it is made already, with the
   * frames' raster state applied; null where there is none (a deferred lighting pass, a G-buffer
   * pass, no mesh yet).
   */
  frameGeometry(defines: Defines): Geometry | null;
}

/** The shading a variant's SHADING define selects. */
export function shadingOf(defines: Defines): ShadingMethod {
  return (Object.keys(shadingIndex) as ShadingMethod[]).find((k) => shadingIndex[k] === Number(defines.SHADING)) ?? 'phong';
}

/**
 * Compiles variants when the page is idle and draws each once into a 1×1
 * target, so that the driver builds its pipeline before a frame needs it.
 * The draw is one triangle of the frames' own vertex array in their raster
 * state, into a target of the canvas's formats: SwiftShader builds its
 * rasteriser for each program, vertex layout, raster state and target format
 * at the first draw that uses them, and a warm-up in another state left that
 * build (40–140 ms for the 200k-triangle sphere) to the first frame, after a
 * change of the light count for instance (bench/bench.ts lightChange).
 */
export class VariantWarmer {
  /** keys of the variants that are compiled and were drawn once */
  private readonly warmed = new Set<string>();
  private queue: Defines[] = [];
  /** cancels the scheduled warm-up step (an idle callback, or a timeout where there is none) */
  private cancel: (() => void) | null = null;
  private target: Target | null = null;

  constructor(private readonly host: WarmHost) {}

  get pending(): boolean {
    return this.queue.length > 0;
  }

  /** Whether the variant was drawn once and its program is still cached. */
  isWarm(defines: Defines): boolean {
    return this.warmed.has(definesKey(defines));
  }

  /**
   * The cache deleted this program. It drops the least recently used programs,
   * and a context restore drops them all: the variant is warmed again when it is next needed,
   * instead of leaving every later frame of its scene to the slower generic program.
   */
  forget(p: Program): void {
    if (p.name === 'mesh') this.warmed.delete(definesKey(p.defines));
  }

  /** A variant that a frame compiled and drew itself needs no warm-up. */
  markWarm(defines: Defines): void {
    this.warmed.add(definesKey(defines));
  }

  /**
   * The generic programs, the fallback of frames whose variant is not warm yet. Where programs compile
   * in parallel, all three shadings (it costs the page nothing); where a compile blocks the page (a
   * software renderer: about 320 ms each), only the current shading's: the others are warmed after
   * the first frame that uses them, and a frame whose generic program is cold compiles its own variant.
   */
  queueGeneric(options: RenderOptions): void {
    const shadings = this.host.programs.parallel ? (['phong', 'gouraud', 'flat'] as const) : [options.shading];
    for (const shading of shadings) {
      const generic = genericVariant({ ...options, shading });
      this.enqueue(generic);
      const deferred = deferredVariant(generic, options);
      if (deferred) this.enqueue(deferred);
    }
  }

  enqueue(defines: Defines): void {
    const key = definesKey(defines);
    if (this.isWarm(defines) || this.queue.some((d) => definesKey(d) === key)) return;
    this.queue.push(defines);
    this.schedule();
  }

  private schedule(): void {
    if (this.cancel || this.host.contextGone || this.queue.length === 0) return;
    const run = () => {
      this.cancel = null;
      this.warmOne();
      if (this.queue.length) this.schedule();
    };
    // after the current frame, when the page is idle
    const w = window as Window & { requestIdleCallback?: (cb: () => void, o?: { timeout: number }) => number };
    // idle-callback ids and timeout ids are separate counters: each is cancelled by its own
    // function (clearTimeout with an idle id cancels an unrelated timeout that has the same number)
    if (w.requestIdleCallback && window.cancelIdleCallback) {
      const id = w.requestIdleCallback(run, { timeout: 200 });
      this.cancel = () => window.cancelIdleCallback(id);
    } else {
      const id = window.setTimeout(run, 16);
      this.cancel = () => window.clearTimeout(id);
    }
  }

  stop(): void {
    this.cancel?.();
    this.cancel = null;
  }

  /** After a context restore: the lost context's objects and programs are gone with it. */
  reset(): void {
    this.stop();
    this.target = null;
    this.warmed.clear();
    this.queue = [];
  }

  /** Compiles a variant and draws it once into a 1×1 target. */
  private warmOne(): void {
    const defines = this.queue.shift();
    const { gl, programs } = this.host;
    if (!defines || this.host.contextGone) return;
    const p = meshProgram(programs, defines);
    if (!programs.poll(p)) {
      if (!p.error) this.queue.push(defines); // still compiling in parallel: look again later
      return;
    }
    this.target ??= createTarget(gl, 1, 1, 'canvas');
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.target.fbo);
    gl.viewport(0, 0, 1, 1);
    gl.enable(gl.SCISSOR_TEST); // a frame's scissor box may lie outside the 1×1 target
    gl.scissor(0, 0, 1, 1);
    gl.useProgram(p.program);
    const geometry = this.host.frameGeometry(defines);
    if (geometry) {
      // the uniforms are whatever the program holds: what is drawn does not matter, only the state
      drawGeometry(gl, geometry, Math.min(3, geometry.count));
    } else {
      const vao = gl.createVertexArray();
      gl.bindVertexArray(vao);
      gl.disableVertexAttribArray(0);
      gl.drawArrays(gl.TRIANGLES, 0, 3);
      gl.bindVertexArray(null);
      gl.deleteVertexArray(vao);
    }
    gl.disable(gl.SCISSOR_TEST); // as between frames
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    const key = definesKey(defines);
    const wasNeeded = !this.warmed.has(key);
    this.warmed.add(key);
    this.host.warmed(wasNeeded, defines);
  }
}
