/**
 * The app's state: one scene (the lecture's quantities), the render
 * settings, the mesh, and the selected point and light. A tiny typed store
 * notifies subscribers; `subscribe` returns its own unsubscribe.
 */
import { defaultRenderSettings, type RenderSettings } from './render-settings';

export type { RenderSettings } from './render-settings';
import { presets, type PresetName } from '../scene/presets';
import type { RGB, Scene, SceneLight, XYZ } from '../scene/types';
import { t, type Language } from './i18n';
import { trsOfScaleTranslate, type TRS } from '../math/transform';
import { defaultObserver, type ViewCamera } from '../scene/observer';
import type { Mesh } from '../mesh/types';
import { buildMesh, pointOnMesh } from './meshes';

export interface AppLight extends SceneLight {
  name: string;
  enabled: boolean;
}

export type MeshKind = 'uvSphere' | 'icoSphere' | 'torus' | 'cube' | 'plane' | 'teapot' | 'obj';

export interface AppState {
  ambient: RGB;
  material: Scene['material'];
  lights: AppLight[];
  camera: Scene['camera'];
  model: number[];
  options: Scene['options'];
  render: RenderSettings;
  mesh: MeshKind;
  /** tessellation detail, 1 (coarse) to 4 (fine) */
  detail: number;
  /** the point whose equation is shown: object coordinates */
  point: { position: XYZ; normal: XYZ };
  selectedLight: number;
  lang: Language;
  /** the exercise shown: the lecture's or a seed */
  task: 'lecture' | number;
  /** the model matrix as translate/rotate/scale, when it was made that way (null: a matrix from a file) */
  transform: TRS | null;
  /** where the 3D view looks from in observer mode (not the equation's camera: no number depends on it) */
  observer: ViewCamera;
}

/** The name a light added as the i-th gets ("Licht 2", "Light 2"). */
export function lightName(i: number, lang: Language): string {
  return t(lang, 'light.name', { light: i + 1 });
}

const colourNames = ['light.red', 'light.green', 'light.blue'] as const;

/**
 * A light's name in a language: the names the app and its presets give ("Licht 2", the teapot's "Rot")
 * follow the language, in either direction; a name of the user's own (from a scene file) stays as it is.
 */
export function lightNameIn(name: string, lang: Language): string {
  for (const from of ['de', 'en'] as const) {
    const [before, after] = t(from, 'light.name').split('{light}');
    const number = name.startsWith(before) && name.endsWith(after) ? name.slice(before.length, name.length - after.length) : '';
    if (/^[1-9]\d{0,2}$/.test(number)) return t(lang, 'light.name', { light: number });
    for (const key of colourNames) if (name === t(from, key)) return t(lang, key);
  }
  return name;
}

/** The app's own light names in `lang` (lightNameIn): for a scene the app made, and when the language is switched. */
export function localiseLightNames(lights: Array<{ name: string }>, lang: Language): void {
  for (const l of lights) l.name = lightNameIn(l.name, lang);
}

export const presetMeshes: Record<PresetName, MeshKind> = {
  reflection: 'plane',
  sphere: 'uvSphere',
  fiveLights: 'plane',
  shinyThree: 'teapot',
  scaled: 'uvSphere',
};

/** The mesh detail a new state starts with (1 to 4). */
export const defaultDetail = 3;

export function stateFromScene(scene: Scene, base: AppState | null, lang: Language, mesh?: MeshKind): AppState {
  const render: RenderSettings = base?.render ?? defaultRenderSettings();
  const copy3 = (v: readonly number[]) => [v[0], v[1], v[2]] as [number, number, number];
  return {
    ambient: copy3(scene.ambient),
    material: { ka: copy3(scene.material.ka), kd: copy3(scene.material.kd), ks: copy3(scene.material.ks), n: scene.material.n },
    lights: scene.lights.map((l, i) => ({
      name: l.name ?? lightName(i, lang),
      enabled: true,
      position: copy3(l.position),
      Id: copy3(l.Id),
      Is: copy3(l.Is),
      attenuation: copy3(l.attenuation),
    })),
    camera: { eye: copy3(scene.camera.eye), target: copy3(scene.camera.target), up: copy3(scene.camera.up) },
    model: [...scene.model],
    options: { ...scene.options },
    render,
    mesh: mesh ?? base?.mesh ?? 'uvSphere',
    detail: base?.detail ?? defaultDetail,
    point: { position: copy3(scene.points[0].position), normal: copy3(scene.points[0].normal) },
    selectedLight: 0,
    lang,
    transform: trsOfScaleTranslate(scene.model),
    task: base?.task ?? 'lecture',
    observer: defaultObserver(scene, scene.points[0]),
  };
}

export function presetState(name: PresetName, base: AppState | null, lang: Language): AppState {
  const scene = presets[name]();
  const state = stateFromScene(scene, base, lang, presetMeshes[name]);
  localiseLightNames(state.lights, lang);
  // the presets' points lie on the unit sphere or the plane; the teapot lies inside that sphere.
  // Always on the default detail's teapot: the preset is then the same at every detail (the preset
  // menu recognises it by its numbers), within the tessellation's difference of the mesh drawn
  if (state.mesh === 'teapot') {
    const p = pointOnMesh(presetTeapot(), state.point.position, state.point.normal);
    if (p) {
      state.point = p;
      state.observer = defaultObserver(scene, p);
    }
  }
  return state;
}

let teapotOfPresets: Mesh | null = null;
/** The default detail's teapot, built once (a preset chosen again picks on the same mesh). */
function presetTeapot(): Mesh {
  return (teapotOfPresets ??= buildMesh('teapot', defaultDetail));
}

/** The scene of the state: enabled lights only, the selected point as the one point. */
export function sceneOf(state: AppState): Scene {
  return {
    ambient: state.ambient,
    material: state.material,
    lights: state.lights.filter((l) => l.enabled).map(({ name, position, Id, Is, attenuation }) => ({ name, position, Id, Is, attenuation })),
    camera: state.camera,
    model: state.model,
    points: [state.point],
    options: state.options,
  };
}

/** Index among the enabled lights of the light at `index` in state.lights, or −1 when it is off. */
export function enabledIndex(state: AppState, index: number): number {
  if (!state.lights[index]?.enabled) return -1;
  let k = 0;
  for (let i = 0; i < index; i++) if (state.lights[i].enabled) k++;
  return k;
}

export type Listener = (state: AppState, previous: AppState) => void;

export class Store {
  private listeners = new Set<Listener>();
  /** changes waiting for the next animation frame, by key (a later change with the same key replaces the earlier) */
  private queued = new Map<string, (draft: AppState) => void>();
  private flushRequest: ReturnType<typeof setTimeout> | number | null = null;
  constructor(public state: AppState) {}

  subscribe(fn: Listener): () => void {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  /** Replaces the state by a changed copy (structuredClone keeps nested arrays apart); queued changes go first. */
  update(change: (draft: AppState) => void): void {
    const queued = this.takeQueued();
    const previous = this.state;
    const draft = structuredClone(previous);
    for (const q of queued) q(draft);
    change(draft);
    this.state = draft;
    for (const fn of this.listeners) fn(draft, previous);
  }

  /**
   * Queues a change for the next animation frame. However many events arrive
   * (a slider flooded with 1000 input events a second), the app then does one
   * update, and so one frame of work, per frame; the last value of each key wins.
   */
  updateSoon(key: string, change: (draft: AppState) => void): void {
    this.queued.delete(key);
    this.queued.set(key, change);
    if (this.flushRequest === null) {
      const raf = globalThis.requestAnimationFrame as ((f: () => void) => number) | undefined;
      this.flushRequest = raf ? raf(() => this.flush()) : setTimeout(() => this.flush(), 16);
    }
  }

  /** Applies queued changes now (nothing happens when none are queued). */
  flush(): void {
    if (this.queued.size) this.update(() => {});
  }

  /** Whether changes are waiting for the next frame. */
  get pending(): boolean {
    return this.queued.size > 0;
  }

  /** how many times a whole new state was chosen (a preset, an imported file, the exercise's scene) */
  replacements = 0;

  replace(next: AppState): void {
    // a whole new state makes earlier queued edits moot
    this.takeQueued();
    this.replacements++;
    const previous = this.state;
    this.state = next;
    for (const fn of this.listeners) fn(next, previous);
  }

  private takeQueued(): Array<(draft: AppState) => void> {
    if (this.flushRequest !== null) {
      if (typeof this.flushRequest === 'number' && globalThis.cancelAnimationFrame) globalThis.cancelAnimationFrame(this.flushRequest);
      else clearTimeout(this.flushRequest as ReturnType<typeof setTimeout>);
      this.flushRequest = null;
    }
    const list = [...this.queued.values()];
    this.queued.clear();
    return list;
  }
}
