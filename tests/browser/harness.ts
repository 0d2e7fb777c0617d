// Test harness page: exposes the renderer and the float64 reference to Playwright.
import { Renderer, defaultRenderOptions, specialisedVariant } from '../../src/gl/renderer';
import { loadTileCover } from '../../src/gl/deferred';
import { compareEndToEnd, compareWithReference, highlightFieldOfView, highlightPeak } from '../../src/gl/accuracy';
import { uvSphere, icoSphere } from '../../src/mesh/sphere';
import { cube, plane, torus } from '../../src/mesh/shapes';
import { teapot } from '../../src/mesh/teapot';
import { fitToUnitSphere } from '../../src/mesh/obj';
import { presets } from '../../src/scene/presets';
import { createPointShading, shade } from '../../src/math/lighting';

const api = { Renderer, defaultRenderOptions, specialisedVariant, compareWithReference, meshes: { uvSphere, icoSphere, cube, plane, torus, teapot: (detail: number) => fitToUnitSphere(teapot(detail)) }, presets, createPointShading, shade };
(window as unknown as { harness: typeof api }).harness = api;
// ready once the tile cover, which the app loads after its first screen, is there: every test's frames then use it
void loadTileCover().then(() => {
  document.title = 'harness ready';
});

export interface MeasureConfig {
  lights?: number;
  n?: number;
  ks?: number;
  Is?: number;
  specular?: 'lecture' | 'gated';
  reflect?: 'lecture' | 'glsl';
  reflectionModel?: 'phong' | 'blinn';
  shading?: 'flat' | 'gouraud' | 'phong';
  specularPower?: 'stable' | 'naive';
  terms?: 'full' | 'ambient' | 'diffuse' | 'specular' | 'light';
  program?: 'specialised' | 'generic';
  scale?: number;
  attenuated?: boolean;
  size?: number;
  mesh?: 'sphere' | 'torus' | 'cube' | 'plane';
  /** adds an unattenuated light this far away (times scale), up and to the right of the camera */
  farLight?: number;
  /** its direction from the sphere's centre (default up and to the right of the camera) */
  farDirection?: [number, number, number];
  /**
   * 'highlight': the camera looks at the first light's highlight peak on the sphere, with a field of
   * view that just holds the region where the factor is at least 0.01, so that most pixels sample
   * the highlight (dense sampling, #17)
   */
  aim?: 'highlight';
}

/** A sphere scene with `lights` lights spread over the front, scaled by `scale` throughout. */
export function makeScene(cfg: MeasureConfig) {
  const k = cfg.scale ?? 1;
  const count = cfg.lights ?? 1;
  const lights = Array.from({ length: count }, (_, i) => {
    // points on a spiral over the hemisphere facing the camera
    const t = count === 1 ? 0.35 : i / (count - 1);
    const z = 0.2 + 0.8 * (1 - t);
    const r = Math.sqrt(1 - z * z), phi = i * 2.399963 + 0.7;
    const Is = cfg.Is ?? 1;
    return {
      position: [4 * k * r * Math.cos(phi), 4 * k * r * Math.sin(phi) + 0.5 * k, 4 * k * z] as [number, number, number],
      Id: [0.9 / Math.sqrt(count), 0.7 / Math.sqrt(count), (0.4 + 0.5 * t) / Math.sqrt(count)] as [number, number, number],
      Is: [Is, Is, Is] as [number, number, number],
      attenuation: (cfg.attenuated ? [0.5, 0.1 / k, 0.05 / (k * k)] : [1, 0, 0]) as [number, number, number],
    };
  });
  if (cfg.farLight) {
    const d = cfg.farDirection ?? [0.3, 0.5, 0.8], len = Math.hypot(...d);
    lights.push({
      position: d.map((x) => (x / len) * cfg.farLight! * k) as [number, number, number],
      Id: [0.5, 0.6, 0.7], Is: [1, 1, 1], attenuation: [1, 0, 0],
    });
  }
  const ks = cfg.ks ?? 0.8;
  return {
    ambient: [0.2, 0.2, 0.2] as [number, number, number],
    material: { ka: [0.3, 0.2, 0.2] as [number, number, number], kd: [0.8, 0.4, 0.3] as [number, number, number], ks: [ks, ks, ks] as [number, number, number], n: cfg.n ?? 32 },
    lights,
    camera: { eye: [0, 0, 3.2 * k] as [number, number, number], target: [0, 0, 0] as [number, number, number], up: [0, 1, 0] as [number, number, number] },
    model: [k, 0, 0, 0, 0, k, 0, 0, 0, 0, k, 0, 0, 0, 0, 1],
    options: { specular: cfg.specular ?? 'lecture', reflect: cfg.reflect ?? 'lecture' },
  };
}

let renderer: Renderer | null = null;

/** A model matrix, a camera eye, the normal matrix and the pixel stride for the end-to-end comparison. */
export interface EndToEndConfig extends MeasureConfig {
  model?: number[];
  eye?: [number, number, number];
  normalMatrix?: 'inverseTranspose' | 'model';
  stride?: number;
}

/** The scene of `cfg` on a size² canvas, with its mesh and options set; the renderer is made once. */
function prepare(cfg: EndToEndConfig, defaultSize: number) {
  const size = cfg.size ?? defaultSize;
  const canvas = document.getElementById('view') as HTMLCanvasElement;
  canvas.width = size;
  canvas.height = size;
  const scene = makeScene(cfg);
  if (cfg.model) scene.model = cfg.model;
  if (cfg.eye) scene.camera.eye = cfg.eye;
  let fovY = (45 * Math.PI) / 180;
  if (cfg.aim === 'highlight') {
    const radius = cfg.scale ?? 1;
    const peak = highlightPeak(scene.lights[0].position, scene.camera.eye, radius);
    scene.camera.target = peak;
    const distance = Math.hypot(...scene.camera.eye.map((x, j) => x - peak[j]));
    fovY = highlightFieldOfView(scene.material.n, distance, radius, cfg.reflectionModel === 'blinn');
  }
  const options = {
    fovY,
    shading: cfg.shading ?? 'phong', reflectionModel: cfg.reflectionModel ?? 'phong', terms: cfg.terms ?? 'full',
    specularPower: cfg.specularPower ?? 'stable', program: cfg.program ?? 'specialised', gizmos: false,
    normalMatrix: cfg.normalMatrix ?? 'inverseTranspose',
  } as const;
  const r = (renderer ??= new Renderer(canvas, scene, options));
  r.setScene(scene);
  r.setOptions(options);
  const meshes = { sphere: () => uvSphere(64, 32), torus: () => torus(0.7, 0.3, 64, 32), cube: () => cube(0.7), plane: () => plane(1, 8) };
  const mesh = meshes[cfg.mesh ?? 'sphere']();
  r.setMesh(mesh);
  return { r, size, scene, mesh, program: options.program };
}

export function measure(cfg: MeasureConfig) {
  const { r, size, scene, program } = prepare(cfg, 128);
  const g = r.renderGBuffer(size, size, program);
  r.draw();
  const canvas8 = r.readCanvas();
  const report = compareWithReference(g, scene, r.options, canvas8);
  return { ...report, variant: r.lastVariant };
}

/** The G-buffer and colour against P, N and I computed in float64 from the mesh's vertices (compareEndToEnd). */
export function measureEndToEnd(cfg: EndToEndConfig) {
  const { r, size, scene, mesh, program } = prepare(cfg, 160);
  const g = r.renderGBuffer(size, size, program);
  return compareEndToEnd(g, mesh, scene, r.options, r.frame(1).clipFromCamera, cfg.stride ?? 3);
}

(window as unknown as { measure: typeof measure; makeScene: typeof makeScene }).measure = measure;
(window as unknown as { measureEndToEnd: typeof measureEndToEnd }).measureEndToEnd = measureEndToEnd;
(window as unknown as { makeScene: typeof makeScene }).makeScene = makeScene;
