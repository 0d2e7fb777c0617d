// The benchmark page: frame times of our renderer's methods, a bare unlit
// fill of the same mesh, and three.js MeshPhongMaterial, all on one canvas
// size in one run; errors from the G-buffer against the float64 reference.
import * as THREE from 'three';
import { Renderer, type RenderOptions, type RenderScene } from '../src/gl/renderer';
import { loadTileCover } from '../src/gl/deferred';
import { compareWithReference } from '../src/gl/accuracy';
import { uvSphere } from '../src/mesh/sphere';
import { torus } from '../src/mesh/shapes';
import { teapot } from '../src/mesh/teapot';
import { fitToUnitSphere } from '../src/mesh/obj';
import { triangleCount, type Mesh } from '../src/mesh/types';

export interface BenchCase {
  mesh: 'sphere' | 'torus' | 'teapot';
  triangles: number;
  lights: number;
  method: 'fill' | 'flat' | 'gouraud' | 'phong' | 'blinn' | 'three-phong' | 'phong-naive' | 'phong-cull' | 'phong-forward';
  program: 'specialised' | 'generic';
  /** scene variations for the "skip what is not needed" measurements */
  variation?: 'none' | 'blackLight' | 'noSpecular' | 'noAmbient';
  frames: number;
  warmup: number;
  width: number;
  height: number;
}

/** A ratio over the rounds of an interleaved run: the median of the per-round ratios and its 95 % bootstrap interval. */
export interface RatioInterval {
  median: number;
  lo: number;
  hi: number;
}

export interface BenchResult extends BenchCase {
  actualTriangles: number;
  /** wall time per frame: the median over the rounds of each round's median (runCase: over the frames) */
  medianMs: number;
  p10Ms: number;
  p90Ms: number;
  maxError255: number | null;
  meanError255: number | null;
  /** interleaved runs (bench/run.ts): each round's median wall time, in round order */
  roundsMs?: number[];
  /** GPU time per frame from EXT_disjoint_timer_query_webgl2: median over rounds (null where the timer is missing or disjoint) */
  gpuMs?: number | null;
  /** this method against the fill and against three.js in the same rounds, wall and GPU time */
  fill?: RatioInterval;
  three?: RatioInterval;
  gpuFill?: RatioInterval | null;
}

/** One round of one method: its frames' median wall time and GPU time. */
export interface RoundSample {
  wallMs: number;
  gpuMs: number | null;
}

const meshCache = new Map<string, Mesh>();

function meshFor(kind: BenchCase['mesh'], triangles: number): Mesh {
  const key = `${kind}:${triangles}`;
  let m = meshCache.get(key);
  if (!m) {
    if (kind === 'sphere') {
      const seg = Math.round(Math.sqrt(triangles));
      m = uvSphere(seg, Math.max(2, Math.round(seg / 2)));
    } else if (kind === 'torus') {
      const seg = Math.round(Math.sqrt(triangles));
      m = torus(0.7, 0.3, seg, Math.max(3, Math.round(seg / 2)));
    } else {
      m = fitToUnitSphere(teapot(Math.max(1, Math.round(Math.sqrt(triangles / 64)))));
    }
    meshCache.set(key, m);
  }
  return m;
}

export function benchScene(lights: number, variation: BenchCase['variation'] = 'none'): RenderScene {
  const ls = Array.from({ length: lights }, (_, i) => {
    const a = (i / Math.max(1, lights)) * 2 * Math.PI + 0.4;
    const c = 1 / Math.sqrt(lights);
    return {
      position: [3 * Math.cos(a), 2 + Math.sin(3 * a), 3 * Math.sin(a) + 2] as [number, number, number],
      Id: [0.9 * c, 0.7 * c, 0.5 * c] as [number, number, number],
      Is: [0.8 * c, 0.8 * c, 0.8 * c] as [number, number, number],
      attenuation: [1, 0.05, 0.01] as [number, number, number],
    };
  });
  if (variation === 'blackLight' && ls.length > 1) {
    ls[0].Id = [0, 0, 0];
    ls[0].Is = [0, 0, 0];
  }
  return {
    ambient: variation === 'noAmbient' ? [0, 0, 0] : [0.15, 0.15, 0.15],
    material: { ka: [0.6, 0.3, 0.3], kd: [0.8, 0.4, 0.3], ks: variation === 'noSpecular' ? [0, 0, 0] : [0.7, 0.7, 0.7], n: 48 },
    lights: ls,
    camera: { eye: [0, 0.4, 3.2], target: [0, 0, 0], up: [0, 1, 0] },
    model: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
    options: { specular: 'lecture', reflect: 'lecture' },
  };
}

const canvas = document.getElementById('bench') as HTMLCanvasElement;
let renderer: Renderer | null = null;

function sync(gl: WebGL2RenderingContext): void {
  const px = new Uint8Array(4);
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
}

/**
 * Times `frames` frames after `warmup` untimed ones: the wall time of each
 * draw synchronised by a 1-pixel readPixels, and its GPU time from
 * EXT_disjoint_timer_query_webgl2 where the context has it (query results
 * arrive only after control returns to the event loop, so this awaits them).
 */
async function timeFrames(gl: WebGL2RenderingContext, draw: () => void, frames: number, warmup: number): Promise<{ wall: number[]; gpu: number[] | null }> {
  const ext = gl.getExtension('EXT_disjoint_timer_query_webgl2') as { TIME_ELAPSED_EXT: number; GPU_DISJOINT_EXT: number } | null;
  const wall: number[] = [];
  const queries: WebGLQuery[] = [];
  if (ext) gl.getParameter(ext.GPU_DISJOINT_EXT); // clears the flag
  for (let i = 0; i < warmup + frames; i++) {
    const q = ext && i >= warmup ? gl.createQuery() : null;
    const t0 = performance.now();
    if (q && ext) gl.beginQuery(ext.TIME_ELAPSED_EXT, q);
    draw();
    if (q && ext) gl.endQuery(ext.TIME_ELAPSED_EXT);
    sync(gl);
    if (i >= warmup) wall.push(performance.now() - t0);
    if (q) queries.push(q);
  }
  if (!ext || queries.length === 0) return { wall, gpu: null };
  for (let tries = 0; tries < 200 && !gl.getQueryParameter(queries[queries.length - 1], gl.QUERY_RESULT_AVAILABLE); tries++) {
    await new Promise((r) => setTimeout(r, 5));
  }
  const disjoint = gl.getParameter(ext.GPU_DISJOINT_EXT) as boolean;
  const ready = queries.every((q) => gl.getQueryParameter(q, gl.QUERY_RESULT_AVAILABLE));
  const gpu = ready && !disjoint ? queries.map((q) => (gl.getQueryParameter(q, gl.QUERY_RESULT) as number) / 1e6) : null;
  for (const q of queries) gl.deleteQuery(q);
  return { wall, gpu };
}

function stats(times: number[]) {
  const s = [...times].sort((a, b) => a - b);
  const q = (p: number) => s[Math.min(s.length - 1, Math.floor(p * (s.length - 1)))];
  return { medianMs: q(0.5), p10Ms: q(0.1), p90Ms: q(0.9) };
}

// --- the floor: an unlit fill of the same mesh ---------------------------------
let fill: { gl: WebGL2RenderingContext; program: WebGLProgram; vao: WebGLVertexArrayObject; count: number; key: string } | null = null;
function drawFill(gl: WebGL2RenderingContext, mesh: Mesh, key: string, mvp: Float32Array): void {
  if (!fill || fill.key !== key || fill.gl !== gl) {
    const vs = `#version 300 es
in vec3 a_position; uniform mat4 u_mvp; void main() { gl_Position = u_mvp * vec4(a_position, 1.0); }`;
    const fs = `#version 300 es
precision highp float; out vec4 o; void main() { o = vec4(0.8, 0.4, 0.3, 1.0); }`;
    const p = gl.createProgram()!;
    for (const [type, src] of [[gl.VERTEX_SHADER, vs], [gl.FRAGMENT_SHADER, fs]] as const) {
      const sh = gl.createShader(type)!;
      gl.shaderSource(sh, src);
      gl.compileShader(sh);
      gl.attachShader(p, sh);
    }
    gl.bindAttribLocation(p, 0, 'a_position');
    gl.linkProgram(p);
    const vao = gl.createVertexArray()!;
    gl.bindVertexArray(vao);
    const b = gl.createBuffer()!;
    gl.bindBuffer(gl.ARRAY_BUFFER, b);
    gl.bufferData(gl.ARRAY_BUFFER, mesh.positions, gl.STATIC_DRAW);
    gl.enableVertexAttribArray(0);
    gl.vertexAttribPointer(0, 3, gl.FLOAT, false, 0, 0);
    const ib = gl.createBuffer()!;
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, ib);
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, mesh.indices, gl.STATIC_DRAW);
    gl.bindVertexArray(null);
    fill = { gl, program: p, vao, count: mesh.indices.length, key };
  }
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.viewport(0, 0, canvas.width, canvas.height);
  gl.clearColor(0.12, 0.13, 0.16, 1);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
  gl.enable(gl.DEPTH_TEST);
  gl.useProgram(fill.program);
  gl.uniformMatrix4fv(gl.getUniformLocation(fill.program, 'u_mvp'), false, mvp);
  gl.bindVertexArray(fill.vao);
  gl.drawElements(gl.TRIANGLES, fill.count, gl.UNSIGNED_INT, 0);
  gl.bindVertexArray(null);
}

// --- three.js on its own canvas of the same size ----------------------------------
let three: { renderer: THREE.WebGLRenderer; canvas: HTMLCanvasElement } | null = null;
let threeScene: { key: string; scene: THREE.Scene; camera: THREE.PerspectiveCamera; dispose(): void } | null = null;
/** three.js MeshPhongMaterial of the same mesh, lights and camera, on its own canvas of the same size. */
function threeFor(c: BenchCase, mesh: Mesh, scene: RenderScene): { gl: WebGL2RenderingContext; draw: () => void } {
  if (!three) {
    const cv = document.createElement('canvas');
    cv.width = c.width;
    cv.height = c.height;
    document.body.append(cv);
    three = { renderer: new THREE.WebGLRenderer({ canvas: cv, antialias: false, preserveDrawingBuffer: true }), canvas: cv };
    three.renderer.setPixelRatio(1);
    three.renderer.setSize(c.width, c.height, false);
  }
  const key = `${c.mesh}:${c.triangles}:${c.lights}:${c.variation ?? 'none'}`;
  if (threeScene?.key !== key) {
    threeScene?.dispose();
    const geo = new THREE.BufferGeometry();
    geo.setAttribute('position', new THREE.BufferAttribute(mesh.positions, 3));
    geo.setAttribute('normal', new THREE.BufferAttribute(mesh.normals, 3));
    geo.setIndex(new THREE.BufferAttribute(mesh.indices, 1));
    const mat = new THREE.MeshPhongMaterial({ color: 0xcc6644, specular: 0xaaaaaa, shininess: scene.material.n });
    const s = new THREE.Scene();
    s.add(new THREE.Mesh(geo, mat));
    s.add(new THREE.AmbientLight(0x262626));
    for (const l of scene.lights) {
      const pl = new THREE.PointLight(0xffffff, 1, 0, 0);
      pl.position.set(...l.position);
      s.add(pl);
    }
    const cam = new THREE.PerspectiveCamera(45, c.width / c.height, 0.1, 50);
    cam.position.set(...scene.camera.eye);
    cam.lookAt(0, 0, 0);
    threeScene = { key, scene: s, camera: cam, dispose: () => { geo.dispose(); mat.dispose(); } };
  }
  const t = three, ts = threeScene;
  return { gl: t.renderer.getContext() as WebGL2RenderingContext, draw: () => t.renderer.render(ts.scene, ts.camera) };
}

/** Sets the renderer (or the fill, or three.js) up for a case; returns its context and one frame's draw call. */
function prepare(c: BenchCase): { gl: WebGL2RenderingContext; draw: () => void; scene: RenderScene } {
  canvas.width = c.width;
  canvas.height = c.height;
  const mesh = meshFor(c.mesh, c.triangles);
  const scene = benchScene(c.lights, c.variation);
  const method = c.method;
  const options: Partial<RenderOptions> = {
    shading: method === 'flat' ? 'flat' : method === 'gouraud' ? 'gouraud' : 'phong',
    reflectionModel: method === 'blinn' ? 'blinn' : 'phong',
    program: c.program, gizmos: false,
    specularPower: method === 'phong-naive' ? 'naive' : 'stable',
    backFaces: method === 'phong-cull' ? 'cull' : 'flip',
    // 'phong' is the app's choice (deferred from two lights on); 'phong-forward' the one-pass shading beside it
    lightingPass: method === 'phong-forward' ? 'forward' : 'auto',
  };
  if (!renderer) renderer = new Renderer(canvas, scene, options);
  // every timed frame draws the mesh and works out the lighting pass's tiles: what a frame costs while the
  // view moves (with the view at rest the G-buffer and the tiles would be kept, and the table would time the
  // lighting pass alone)
  renderer.keepGBuffer = false;
  renderer.setScene(scene);
  renderer.setOptions(options);
  renderer.setMesh(mesh);
  const r = renderer;
  if (method === 'three-phong') return { ...threeFor(c, mesh, scene), scene };
  if (method === 'fill') {
    const f = r.frame(c.width / c.height);
    const mvp = new Float32Array(16);
    // projection · modelView, column-major
    for (let col = 0; col < 4; col++) for (let row = 0; row < 4; row++) {
      let sum = 0;
      for (let k = 0; k < 4; k++) sum += f.projection[k * 4 + row] * f.modelView[col * 4 + k];
      mvp[col * 4 + row] = sum;
    }
    return { gl: r.gl, draw: () => drawFill(r.gl, mesh, `${c.mesh}:${c.triangles}`, mvp), scene };
  }
  return { gl: r.gl, draw: () => r.draw(), scene };
}

/** One round of a case in an interleaved run: `frames` timed frames after `warmup`, their median wall and GPU time. */
export async function sampleCase(c: BenchCase): Promise<RoundSample> {
  const p = prepare(c);
  const t = await timeFrames(p.gl, p.draw, c.frames, c.warmup);
  return { wallMs: stats(t.wall).medianMs, gpuMs: t.gpu ? stats(t.gpu).medianMs : null };
}

/** The case's error against the float64 reference (not timed), or null for the fill and three.js. */
export function errorOfCase(c: BenchCase): { max: number; mean: number } | null {
  if (c.method === 'fill' || c.method === 'three-phong') return null;
  const p = prepare(c);
  const r = renderer!;
  const g = r.renderGBuffer(320, 180, c.program);
  const rep = compareWithReference(g, p.scene, r.options);
  return { max: rep.max255, mean: rep.mean255 };
}

/** A case measured on its own: its frames one after another (for a first look; bench/run.ts interleaves rounds). */
export async function runCase(c: BenchCase): Promise<BenchResult> {
  const p = prepare(c);
  const t = await timeFrames(p.gl, p.draw, c.frames, c.warmup);
  const error = errorOfCase(c);
  return { ...c, actualTriangles: triangleCount(meshFor(c.mesh, c.triangles)), ...stats(t.wall), gpuMs: t.gpu ? stats(t.gpu).medianMs : null, maxError255: error?.max ?? null, meanError255: error?.mean ?? null };
}

/** The triangles a case's mesh really has. */
export function trianglesOf(c: BenchCase): number {
  return triangleCount(meshFor(c.mesh, c.triangles));
}

/**
 * A light-count change, as a student adds lights: the scene goes from `c.lights`, warmed while idle,
 * to 1, 2, … 5 more lights. One more is a variant the idle warm-up compiles in advance; the others are
 * not compiled yet, and the generic program covers their compile. Per change,
 * the slowest of the first five frames against the steady frame before or after it, whichever is
 * slower. `worstRatio` is the worst change's, `medianRatio` the typical one's (a frame time varies
 * from frame to frame here, and one change is one sample of it).
 *
 * The slowest of five frames is above their median even where nothing costs extra: before each change
 * the same statistic is taken for a change that keeps the count (the first light moved, one step of a
 * drag), after the same idle wait, in the same stretch of time (`controlRatios`). What a light-count
 * change costs beyond the frame-to-frame noise is the difference between the two.
 */
export async function lightChange(c: Omit<BenchCase, 'method' | 'program'>): Promise<{ steadyMs: number; afterMs: number[]; worstRatio: number; medianRatio: number; ratios: number[]; controlRatios: number[]; controlWorst: number; controlMedian: number }> {
  const idle = (ms: number) => new Promise((r) => setTimeout(r, ms));
  canvas.width = c.width;
  canvas.height = c.height;
  const mesh = meshFor(c.mesh, c.triangles);
  if (!renderer) renderer = new Renderer(canvas, benchScene(c.lights), { program: 'auto', gizmos: false });
  // a light-count change with the view at rest: the G-buffer's pixels are the same before and after, so
  // with them kept the steady frames and the frames after the change would both time the lighting alone
  renderer.keepGBuffer = false;
  renderer.setOptions({ program: 'auto', shading: 'phong', reflectionModel: 'phong', gizmos: false });
  renderer.setMesh(mesh);
  const gl = renderer.gl;
  const frameTimes = (n: number) => {
    const times: number[] = [];
    for (let i = 0; i < n; i++) {
      const t0 = performance.now();
      renderer!.draw();
      sync(gl);
      times.push(performance.now() - t0);
    }
    return times;
  };
  /** the scene at rest and idle, then `next`: the slowest of five frames against the steady frame before or after */
  const change = async (next: RenderScene) => {
    renderer!.setScene(benchScene(c.lights));
    // let the app do what it does between interactions: warm the likely variants while idle
    renderer!.draw();
    await idle(1500);
    const steady = stats(frameTimes(c.warmup + c.frames).slice(c.warmup)).medianMs;
    renderer!.setScene(next);
    const after = frameTimes(5);
    return { steady, after, ratio: Math.max(...after) / Math.max(steady, stats(after.slice(2)).medianMs) };
  };
  const moved = benchScene(c.lights);
  const [x, y, z] = moved.lights[0].position;
  moved.lights[0].position = [x + 0.05, y, z - 0.05];
  const ratios: number[] = [], steadies: number[] = [], controlRatios: number[] = [];
  let worstAfter: number[] = [];
  for (let more = 1; more <= 5; more++) {
    controlRatios.push((await change(moved)).ratio);
    const { steady, after, ratio } = await change(benchScene(c.lights + more));
    if (!ratios.length || ratio > Math.max(...ratios)) worstAfter = after;
    ratios.push(ratio);
    steadies.push(steady);
  }
  return {
    steadyMs: stats(steadies).medianMs, afterMs: worstAfter, worstRatio: Math.max(...ratios), medianRatio: stats(ratios).medianMs, ratios,
    controlRatios, controlWorst: Math.max(...controlRatios), controlMedian: stats(controlRatios).medianMs,
  };
}

(window as unknown as { bench: unknown }).bench = { runCase, sampleCase, errorOfCase, trianglesOf, lightChange };
// the app loads the deferred pass's tile cover after its first screen; every timed frame uses it
void loadTileCover().then(() => {
  document.title = 'bench ready';
});
