/**
 * Every parameter of the lab, declared once: its symbol in the lecture's
 * notation, its labels, range and step, where it lives in the state. The
 * controls, the URL encoding and the equation's live values are all built
 * from this list; the renderer's uniforms come from the same state fields.
 */
import { composeTRS, identityTRS, type TRS } from '../math/transform';
import type { AppState } from './state';
import { limits } from '../scene/types';
import { renderSettings, type RenderSettingKey, type RenderSettingTable } from './render-settings';
import { symbolText, symbols, type SymbolName } from './symbols';

import type { Text } from '../lesson/text';

interface Base {
  id: string;
  /** TeX for the equation and labels */
  tex: string;
  /** plain-text symbol for buttons and screen readers */
  symbol: string;
  label: Text;
  /** the symbol group whose colour the control's row takes (symbols.ts) */
  colour?: SymbolName;
}

export interface NumberParam extends Base {
  kind: 'number';
  min: number;
  max: number;
  step: number;
  /** logarithmic slider (the exact value is typed in the number field) */
  log?: boolean;
  /** values strictly between 0 and this are refused (n: 0 or at least 1, see limits.minPositiveExponent) */
  gapBelow?: number;
  get: (s: AppState, light: number) => number;
  set: (s: AppState, v: number, light: number) => void;
}

export interface RGBParam extends Base {
  kind: 'rgb';
  min: number;
  max: number;
  step: number;
  get: (s: AppState, light: number) => [number, number, number];
  set: (s: AppState, v: [number, number, number], light: number) => void;
}

export interface ChoiceParam extends Base {
  kind: 'choice';
  choices: ReadonlyArray<{ value: string; label: Text }>;
  get: (s: AppState) => string;
  set: (s: AppState, v: string) => void;
}

export interface BoolParam extends Base {
  kind: 'bool';
  get: (s: AppState, light: number) => boolean;
  set: (s: AppState, v: boolean, light: number) => void;
}

export type Param = NumberParam | RGBParam | ChoiceParam | BoolParam;

const L = (s: AppState, i: number) => s.lights[i];
/** A parameter's symbol as the lecture writes it: TeX and plain text from symbols.ts. */
const lectureSymbol = (name: SymbolName) => ({ tex: symbols[name].tex, symbol: symbolText(name) });

/** Scene-wide and material parameters. */
export const sceneParams: readonly Param[] = [
  { id: 'Ia', kind: 'rgb', ...lectureSymbol('Ia'), colour: 'ambient', label: { de: 'Ambiente Intensität', en: 'Ambient intensity' }, min: 0, max: 2, step: 0.01, get: (s) => s.ambient, set: (s, v) => { s.ambient = v; } },
  { id: 'ka', kind: 'rgb', ...lectureSymbol('ka'), colour: 'ambient', label: { de: 'Ambienter Reflexionskoeffizient', en: 'Ambient reflection coefficient' }, min: 0, max: 1, step: 0.01, get: (s) => s.material.ka, set: (s, v) => { s.material.ka = v; } },
  { id: 'kd', kind: 'rgb', ...lectureSymbol('kd'), colour: 'diffuse', label: { de: 'Diffuser Reflexionskoeffizient', en: 'Diffuse reflection coefficient' }, min: 0, max: 1, step: 0.01, get: (s) => s.material.kd, set: (s, v) => { s.material.kd = v; } },
  { id: 'ks', kind: 'rgb', ...lectureSymbol('ks'), colour: 'specular', label: { de: 'Spekularer Reflexionskoeffizient', en: 'Specular reflection coefficient' }, min: 0, max: 1, step: 0.01, get: (s) => s.material.ks, set: (s, v) => { s.material.ks = v; } },
  { id: 'n', kind: 'number', ...lectureSymbol('n'), colour: 'specular', label: { de: 'Spekularer Exponent', en: 'Specular exponent' }, min: 0, max: 10000, step: 1, log: true, gapBelow: limits.minPositiveExponent, get: (s) => s.material.n, set: (s, v) => { s.material.n = v; } },
];

/** Per-light parameters (index = position in state.lights). */
export const lightParams: readonly Param[] = [
  { id: 'on', kind: 'bool', tex: '', symbol: 'on', label: { de: 'Eingeschaltet', en: 'On' }, get: (s, i) => L(s, i).enabled, set: (s, v, i) => { L(s, i).enabled = v; } },
  { id: 'Id', kind: 'rgb', ...lectureSymbol('Id'), colour: 'diffuse', label: { de: 'Diffuse Intensität', en: 'Diffuse intensity' }, min: 0, max: 2, step: 0.01, get: (s, i) => L(s, i).Id, set: (s, v, i) => { L(s, i).Id = v; } },
  { id: 'Is', kind: 'rgb', ...lectureSymbol('Is'), colour: 'specular', label: { de: 'Spekulare Intensität', en: 'Specular intensity' }, min: 0, max: 2, step: 0.01, get: (s, i) => L(s, i).Is, set: (s, v, i) => { L(s, i).Is = v; } },
  { id: 'c1', kind: 'number', ...lectureSymbol('c1'), colour: 'attenuation', label: { de: 'Abschwächung konstant', en: 'Attenuation, constant' }, min: 0, max: 4, step: 0.01, get: (s, i) => L(s, i).attenuation[0], set: (s, v, i) => { L(s, i).attenuation[0] = v; } },
  { id: 'c2', kind: 'number', ...lectureSymbol('c2'), colour: 'attenuation', label: { de: 'Abschwächung linear', en: 'Attenuation, linear' }, min: 0, max: 2, step: 0.005, get: (s, i) => L(s, i).attenuation[1], set: (s, v, i) => { L(s, i).attenuation[1] = v; } },
  { id: 'c3', kind: 'number', ...lectureSymbol('c3'), colour: 'attenuation', label: { de: 'Abschwächung quadratisch', en: 'Attenuation, quadratic' }, min: 0, max: 1, step: 0.001, get: (s, i) => L(s, i).attenuation[2], set: (s, v, i) => { L(s, i).attenuation[2] = v; } },
  { id: 'pos', kind: 'rgb', tex: '\\vec{p}', symbol: 'position', colour: 'light', label: { de: 'Position (Welt)', en: 'Position (world)' }, min: -20, max: 20, step: 0.05, get: (s, i) => L(s, i).position, set: (s, v, i) => { L(s, i).position = v; } },
];

/** The selected point's normal and the camera, "by numbers" (the 3D and 2D views drag them too). */
export const pointParams: readonly Param[] = [
  { id: 'normal', kind: 'rgb', ...lectureSymbol('N'), colour: 'N', label: { de: 'Normale am Punkt (Objektkoordinaten)', en: 'Normal at the point (object coordinates)' }, min: -1, max: 1, step: 0.01, get: (s) => s.point.normal, set: (s, v) => { s.point.normal = v; } },
  { id: 'eye', kind: 'rgb', tex: 'V', symbol: 'eye', colour: 'V', label: { de: 'Kameraposition (Welt), bestimmt V', en: 'Camera position (world), gives V' }, min: -20, max: 20, step: 0.05, get: (s) => s.camera.eye, set: (s, v) => { s.camera.eye = v; } },
];

/**
 * The control of a render setting: its values and labels, or on/off, from
 * the declaration (render-settings.ts); the question it asks is given here.
 */
export function settingParam(key: string, id: string, symbol: string, label: Text, table: RenderSettingTable = renderSettings): ChoiceParam | BoolParam {
  const d = table[key];
  const render = (s: AppState) => s.render as unknown as Record<string, string | boolean>;
  const base = { id, tex: '', symbol, label };
  if ('choices' in d) return { ...base, kind: 'choice', choices: d.choices, get: (s) => String(render(s)[key]), set: (s, v) => { render(s)[key] = v; } };
  return { ...base, kind: 'bool', get: (s) => render(s)[key] === true, set: (s, v) => { render(s)[key] = v; } };
}
/** settingParam for the app's own table: the key is checked against it. */
const setting = (key: RenderSettingKey, id: string, symbol: string, label: Text) => settingParam(key, id, symbol, label);

/** How the equation is read and drawn. */
export const modeParams: readonly Param[] = [
  setting('viewpoint', 'viewpoint', 'view', { de: '3D-Ansicht von', en: '3D view from' }),
  { id: 'specular', kind: 'choice', tex: '', symbol: 'specular mode', label: { de: 'Glanz hinter der Fläche', en: 'Specular behind the surface' },
    choices: [{ value: 'lecture', label: { de: 'wie in der Gleichung (zählt mit)', en: 'as in the equation (counts)' } }, { value: 'gated', label: { de: 'abgeschaltet, wenn N·L ≤ 0', en: 'off where N·L ≤ 0' } }],
    get: (s) => s.options.specular, set: (s, v) => { s.options.specular = v as AppState['options']['specular']; } },
  { id: 'reflect', kind: 'choice', tex: 'R', symbol: 'R', colour: 'R', label: { de: 'Berechnung von R', en: 'Computing R' },
    choices: [{ value: 'lecture', label: { de: 'R = 2N(N·L) − L (Vorlesung)', en: 'R = 2N(N·L) − L (lecture)' } }, { value: 'glsl', label: { de: 'R = reflect(−L, N) (GLSL)', en: 'R = reflect(−L, N) (GLSL)' } }],
    get: (s) => s.options.reflect, set: (s, v) => { s.options.reflect = v as AppState['options']['reflect']; } },
  setting('shading', 'shading', 'shading', { de: 'Schattierung', en: 'Shading' }),
  setting('reflectionModel', 'model', 'highlight', { de: 'Glanzmodell', en: 'Highlight model' }),
  setting('terms', 'terms', 'terms', { de: 'Angezeigte Terme', en: 'Terms shown' }),
  { id: 'mesh', kind: 'choice', tex: '', symbol: 'mesh', label: { de: 'Objekt', en: 'Object' },
    choices: [
      { value: 'uvSphere', label: { de: 'Kugel (UV)', en: 'Sphere (UV)' } }, { value: 'icoSphere', label: { de: 'Ikosaederkugel', en: 'Icosphere' } },
      { value: 'torus', label: { de: 'Torus', en: 'Torus' } }, { value: 'cube', label: { de: 'Würfel', en: 'Cube' } },
      { value: 'plane', label: { de: 'Ebene', en: 'Plane' } }, { value: 'teapot', label: { de: 'Utah-Teekanne', en: 'Utah teapot' } },
      { value: 'obj', label: { de: 'Eigene OBJ-Datei', en: 'Own OBJ file' } },
    ],
    get: (s) => s.mesh, set: (s, v) => { s.mesh = v as AppState['mesh']; } },
  { id: 'detail', kind: 'number', tex: '', symbol: 'detail', label: { de: 'Feinheit des Netzes', en: 'Mesh detail' }, min: 1, max: 4, step: 1, get: (s) => s.detail, set: (s, v) => { s.detail = v; } },
  setting('compare', 'compare', 'compare', { de: 'Vergleich nebeneinander', en: 'Side-by-side comparison' }),
  setting('backFaces', 'backFaces', 'back faces', { de: 'Rückseiten', en: 'Back faces' }),
  setting('specularPower', 'power', 'power', { de: 'Potenz auf der GPU', en: 'Power on the GPU' }),
  setting('overexposure', 'overexposure', 'overexposure', { de: 'Überbelichtung schraffieren (I > 1)', en: 'Hatch overexposure (I > 1)' }),
  setting('hedgehog', 'hedgehog', 'normals', { de: 'Normalen zeigen', en: 'Show normals' }),
  setting('gizmos', 'gizmos', 'lights', { de: 'Lichtquellen zeigen', en: 'Show lights' }),
];

/** Slider position (0..1) ↔ value for logarithmic parameters: 0 maps to 0, then log-spaced. */
export function logToValue(t: number, max: number): number {
  if (t <= 0) return 0;
  return Math.round(Math.pow(max + 1, t) - 1);
}

export function valueToLog(v: number, max: number): number {
  if (v <= 0) return 0;
  return Math.log(v + 1) / Math.log(max + 1);
}

/** The model transform M = T·Rz·Ry·Rx·S; setting any part rebuilds the model matrix. */
function setTRS(s: AppState, part: keyof TRS, v: [number, number, number]): void {
  const trs: TRS = s.transform ? structuredClone(s.transform) : structuredClone(identityTRS) as TRS;
  trs[part] = v;
  s.transform = trs;
  s.model = composeTRS(new Array<number>(16), trs) as number[];
}
const trsOf = (s: AppState): TRS => s.transform ?? (identityTRS as TRS);

export const modelParams: readonly Param[] = [
  { id: 'translate', kind: 'rgb', tex: '', symbol: 'translate', label: { de: 'Verschiebung', en: 'Translation' }, min: -3, max: 3, step: 0.05, get: (s) => trsOf(s).translate, set: (s, v) => setTRS(s, 'translate', v) },
  { id: 'rotate', kind: 'rgb', tex: '', symbol: 'rotate', label: { de: 'Drehung (Grad um x, y, z)', en: 'Rotation (degrees about x, y, z)' }, min: -180, max: 180, step: 1, get: (s) => trsOf(s).rotate, set: (s, v) => setTRS(s, 'rotate', v) },
  { id: 'scale', kind: 'rgb', tex: '', symbol: 'scale', label: { de: 'Skalierung (negativ spiegelt, 0 ist singulär)', en: 'Scale (negative mirrors, 0 is singular)' }, min: -3, max: 3, step: 0.05, get: (s) => trsOf(s).scale, set: (s, v) => setTRS(s, 'scale', v) },
];

export const normalModeParams: readonly Param[] = [
  setting('normalMatrix', 'normalMatrix', 'normal matrix', { de: 'Normalen transformieren mit', en: 'Transform normals by' }),
  setting('splitNormals', 'splitNormals', 'side by side', { de: 'Nebeneinander: links × M, rechts × (Mᵀ)⁻¹', en: 'Side by side: left × M, right × (Mᵀ)⁻¹' }),
  setting('renormalize', 'renormalize', 'renormalize', { de: 'Normalen nach der Transformation normieren', en: 'Normalise normals after the transformation' }),
  setting('hedgehog', 'hedgehog2', 'normals', { de: 'Normalen zeigen', en: 'Show normals' }),
];
