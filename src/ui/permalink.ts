/**
 * The whole state in the URL fragment, versioned: `#v1.<base64url JSON>`.
 * Decoding validates everything (the scene with the scene-file validator);
 * a malformed link gives a message and the caller keeps the default scene.
 * Nothing from the URL is ever inserted as HTML.
 */
import { composeTRS, type TRS } from '../math/transform';
import type { Scene, XYZ } from '../scene/types';
import type { ViewCamera } from '../scene/observer';
import { lookAtProblem } from '../math/mat4';
import { validateScene, formatProblem, quoteText } from '../scene/validate';
import type { TaskId } from '../scene/lecture-task';
import { stateFromScene, type AppState, type MeshKind, type RenderSettings } from './state';
import { t, type MessageKey } from './i18n';
import { allowedValues, laterDefaults, renderSettings, type RenderSettingTable } from './render-settings';

export const permalinkVersion = 1;
export const maxPermalinkLength = 100_000;

interface Encoded {
  v: number;
  scene: Scene;
  enabled: boolean[];
  render: RenderSettings;
  mesh: MeshKind;
  detail: number;
  selectedLight: number;
  lang: 'de' | 'en';
  task: TaskId;
  transform: TRS | null;
  /** the 3D view's observer (optional: older links lack it, and then get the default for their scene) */
  observer?: ViewCamera;
}

function toBase64Url(text: string): string {
  const bytes = new TextEncoder().encode(text);
  let bin = '';
  for (const b of bytes) bin += String.fromCharCode(b);
  return btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

function fromBase64Url(s: string): string {
  if (!/^[A-Za-z0-9_-]*$/.test(s)) throw new Error('the link contains characters that base64url does not use');
  const bin = atob(s.replace(/-/g, '+').replace(/_/g, '/') + '='.repeat((4 - (s.length % 4)) % 4));
  const bytes = Uint8Array.from(bin, (c) => c.charCodeAt(0));
  return new TextDecoder('utf-8', { fatal: true }).decode(bytes);
}

export function encodeState(s: AppState, task: TaskId = s.task): string {
  const scene: Scene = {
    ambient: s.ambient, material: s.material,
    lights: s.lights.map(({ name, position, Id, Is, attenuation }) => ({ name, position, Id, Is, attenuation })),
    camera: s.camera, model: s.model, points: [s.point], options: s.options,
  };
  const data: Encoded = {
    v: permalinkVersion, scene, enabled: s.lights.map((l) => l.enabled), render: s.render, mesh: s.mesh === 'obj' ? 'uvSphere' : s.mesh,
    detail: s.detail, selectedLight: s.selectedLight, lang: s.lang, task, transform: s.transform, observer: s.observer,
  };
  return `#v${permalinkVersion}.${toBase64Url(JSON.stringify(data))}`;
}

/** `error` in English (tests, logs); `problem` says it in either language */
export type Decoded = { ok: true; state: AppState; task: TaskId } | { ok: false; error: string; problem: LinkProblem };
export interface LinkProblem { key: MessageKey; vars: Record<string, string | number> }

type Fail = Extract<Decoded, { ok: false }>;

function fail(key: MessageKey, vars: Record<string, string | number> = {}): Fail {
  return { ok: false, error: t('en', key, vars), problem: { key, vars } };
}

const meshes: readonly MeshKind[] = ['uvSphere', 'icoSphere', 'torus', 'cube', 'plane', 'teapot'];
/** A part of a link read, or why it could not be. */
type Read<T> = { ok: true; value: T } | Fail;
const read = <T>(value: T): Read<T> => ({ ok: true, value });

/** The link's JSON object, checked for its version and for fields the app does not know; `null` when the fragment holds no state. */
function payload(hash: string): Read<Record<string, unknown>> | null {
  if (!hash || hash === '#') return null;
  if (hash.length > maxPermalinkLength) return fail('link.tooLong', { length: hash.length, max: maxPermalinkLength });
  const m = /^#v(\d+)\.(.*)$/s.exec(hash);
  if (!m) return fail('link.notOurs');
  if (Number(m[1]) !== permalinkVersion) return fail('link.version', { version: m[1].slice(0, 10), ours: permalinkVersion });
  // each way a link can be damaged in the app's words (the browser's own messages are in its language, not the page's)
  if (!/^[A-Za-z0-9_-]*$/.test(m[2]) || m[2].length % 4 === 1) return fail('link.damagedBase64');
  let text: string;
  try {
    text = fromBase64Url(m[2]);
  } catch {
    return fail('link.damagedUtf8');
  }
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch {
    return fail('link.damagedJson');
  }
  if (typeof data !== 'object' || data === null || Array.isArray(data)) return fail('link.noObject');
  const d = data as Record<string, unknown>;
  if (d.v !== permalinkVersion) return fail('link.versionField');
  const known = ['v', 'scene', 'enabled', 'render', 'mesh', 'detail', 'selectedLight', 'lang', 'task', 'transform', 'observer'];
  const unknown = Object.keys(d).filter((k) => !known.includes(k));
  if (unknown.length) return fail('link.unknownFields', { fields: unknown.slice(0, 5).map((k) => quoteText(k, 30)).join(', ') });
  return read(d);
}

/** The 3D view's settings as declared (render-settings.ts): links made before one existed get its default. */
function readRender(given: unknown, settings: RenderSettingTable): Read<RenderSettings> {
  if (typeof given !== 'object' || given === null || Array.isArray(given)) return fail('link.renderMissing');
  const render: Record<string, unknown> = { ...laterDefaults(settings), ...given };
  for (const key of Object.keys(settings)) {
    const allowed = allowedValues(key, settings);
    if (!allowed.includes(render[key] as string | boolean)) return fail('link.renderChoice', { key, allowed: allowed.join(', ') });
  }
  // own keys only: `in` would let constructor, toString or __proto__ through
  if (Object.keys(render).some((k) => !Object.hasOwn(settings, k))) return fail('link.renderUnknown');
  return read({ ...(render as unknown as RenderSettings) });
}

/** The model's translate, rotate and scale, which must compose to the scene's model matrix; null for a model given as a matrix. */
function readTransform(given: unknown, model: readonly number[]): Read<TRS | null> {
  if (given === null) return read(null);
  const t = given as Record<string, unknown>;
  const ok = typeof t === 'object' && t !== null && ['translate', 'rotate', 'scale'].every((k) => Array.isArray(t[k]) && (t[k] as unknown[]).length === 3 && (t[k] as unknown[]).every((x) => typeof x === 'number' && Number.isFinite(x) && Math.abs(x) <= 1e6))
    && Object.keys(t).length === 3;
  if (!ok) return fail('link.transform');
  const transform = { translate: t.translate as TRS['translate'], rotate: t.rotate as TRS['rotate'], scale: t.scale as TRS['scale'] };
  const m = composeTRS(new Array<number>(16), transform);
  if (m.some((x, i) => Math.abs(x - model[i]) > 1e-9 * Math.max(1, Math.abs(x)))) return fail('link.transformMismatch');
  return read(transform);
}

/** The observer (optional in links): eye, target and up that make a view. */
function readObserver(given: unknown): Read<ViewCamera | undefined> {
  if (given === undefined) return read(undefined);
  const o = given as Record<string, unknown> | null;
  const xyz = (x: unknown) => Array.isArray(x) && x.length === 3 && x.every((c) => typeof c === 'number' && Number.isFinite(c));
  if (typeof o !== 'object' || o === null || Object.keys(o).length !== 3 || !xyz(o.eye) || !xyz(o.target) || !xyz(o.up) || lookAtProblem(o.eye as XYZ, o.target as XYZ, o.up as XYZ) !== null) {
    return fail('link.observer');
  }
  return read({ eye: o.eye as XYZ, target: o.target as XYZ, up: o.up as XYZ });
}

/** Decodes a URL fragment; `null` when the fragment holds no state at all. */
export function decodeState(hash: string, base: AppState | null, settings: RenderSettingTable = renderSettings): Decoded | null {
  const p = payload(hash);
  if (!p || !p.ok) return p;
  const d = p.value;
  const v = validateScene(d.scene);
  if (!v.ok) return fail('link.scene', { problems: v.problems.slice(0, 3).map(formatProblem).join('; ') });
  if (v.scene.points.length !== 1) return fail('link.onePoint');
  const scene = v.scene;
  const enabled = d.enabled;
  if (!Array.isArray(enabled) || enabled.length !== scene.lights.length || !enabled.every((x) => typeof x === 'boolean')) {
    return fail('link.enabled');
  }
  const render = readRender(d.render, settings);
  if (!render.ok) return render;
  if (!meshes.includes(d.mesh as MeshKind)) return fail('link.mesh', { meshes: meshes.join(', ') });
  if (!Number.isInteger(d.detail) || (d.detail as number) < 1 || (d.detail as number) > 4) return fail('link.detail');
  if (!Number.isInteger(d.selectedLight) || (d.selectedLight as number) < 0 || (d.selectedLight as number) >= Math.max(1, scene.lights.length)) {
    return fail('link.selectedLight');
  }
  if (d.lang !== 'de' && d.lang !== 'en') return fail('link.lang');
  const task = d.task;
  if (task !== 'lecture' && !(Number.isInteger(task) && (task as number) >= 0 && (task as number) <= 2 ** 31)) return fail('link.task');
  const transform = readTransform(d.transform, scene.model);
  if (!transform.ok) return transform;
  const observer = readObserver(d.observer);
  if (!observer.ok) return observer;
  const state = stateFromScene(scene, base, d.lang as 'de' | 'en', d.mesh as MeshKind);
  state.lights.forEach((l, i) => { l.enabled = enabled[i] as boolean; });
  state.render = render.value;
  state.detail = d.detail as number;
  state.selectedLight = d.selectedLight as number;
  state.transform = transform.value;
  state.task = task as TaskId;
  if (observer.value) state.observer = observer.value;
  return { ok: true, state, task: task as TaskId };
}
