/**
 * The 3D view's settings, declared once: each one's values (with their
 * labels) or on/off, its default, and whether links made before it existed
 * may leave it out. The state's type and defaults, the permalink's check and
 * the controls (params.ts) are all read from this table; a setting added here
 * is known everywhere. Where a setting is also the renderer's
 * (RenderOptions), its default is the renderer's, and renderOptionsOf
 * (view3d.ts) checks at compile time that the values agree.
 */
import { defaultRenderOptions } from '../gl/render-options';
import type { Text } from '../lesson/text';

interface ChoiceSetting {
  readonly choices: ReadonlyArray<{ readonly value: string; readonly label: Text }>;
  readonly default: string;
  /** links made before the setting existed leave it out and get the default */
  readonly addedLater?: boolean;
}

interface SwitchSetting {
  readonly default: boolean;
  readonly addedLater?: boolean;
}

export type RenderSettingDeclaration = ChoiceSetting | SwitchSetting;

const o = defaultRenderOptions;

export const renderSettings = {
  viewpoint: {
    choices: [
      { value: 'observer', label: { de: 'Beobachter: Kamera, Punkt und Lichter von außen', en: 'observer: camera, point and lights from outside' } },
      { value: 'camera', label: { de: 'der Kamera (das Bild, das die Gleichung beschreibt)', en: 'the camera (the image the equation describes)' } },
    ],
    default: 'observer', addedLater: true,
  },
  shading: {
    // 'auto': the cheapest method within the error budget, from the benchmark's table
    choices: [
      { value: 'auto', label: { de: 'automatisch: am schnellsten mit Fehler ≤ 1/255', en: 'auto: fastest with error ≤ 1/255' } },
      { value: 'phong', label: { de: 'Phong (pro Fragment)', en: 'Phong (per fragment)' } },
      { value: 'gouraud', label: { de: 'Gouraud (pro Vertex)', en: 'Gouraud (per vertex)' } },
      { value: 'flat', label: { de: 'Flach (pro Dreieck)', en: 'Flat (per triangle)' } },
    ],
    default: o.shading,
  },
  reflectionModel: {
    choices: [{ value: 'phong', label: { de: 'Phong: R·V', en: 'Phong: R·V' } }, { value: 'blinn', label: { de: 'Blinn-Phong: N·H', en: 'Blinn-Phong: N·H' } }],
    default: o.reflectionModel,
  },
  terms: {
    choices: [
      { value: 'full', label: { de: 'alle (I)', en: 'all (I)' } }, { value: 'ambient', label: { de: 'nur ambient', en: 'ambient only' } },
      { value: 'diffuse', label: { de: 'nur diffus', en: 'diffuse only' } }, { value: 'specular', label: { de: 'nur spekular', en: 'specular only' } },
      { value: 'light', label: { de: 'nur gewähltes Licht', en: 'selected light only' } },
    ],
    default: o.terms,
  },
  compare: {
    // side by side: the chosen shading on the left, Gouraud or Blinn-Phong on the right
    choices: [
      { value: 'none', label: { de: 'aus', en: 'off' } },
      { value: 'gouraud', label: { de: 'links gewählt, rechts Gouraud', en: 'left as chosen, right Gouraud' } },
      { value: 'blinn', label: { de: 'links gewählt, rechts Blinn-Phong', en: 'left as chosen, right Blinn-Phong' } },
    ],
    default: o.compare, addedLater: true,
  },
  backFaces: {
    choices: [{ value: 'flip', label: { de: 'mit umgedrehter Normale', en: 'lit with flipped normal' } }, { value: 'cull', label: { de: 'weglassen', en: 'culled' } }],
    default: o.backFaces,
  },
  specularPower: {
    choices: [{ value: 'stable', label: { de: 'stabil (|R−V|²/2)', en: 'stable (|R−V|²/2)' } }, { value: 'naive', label: { de: 'naiv: pow(R·V, n)', en: 'naive: pow(R·V, n)' } }],
    default: o.specularPower,
  },
  overexposure: { default: o.overexposure },
  hedgehog: { default: o.hedgehog },
  gizmos: { default: o.gizmos },
  normalMatrix: {
    choices: [{ value: 'inverseTranspose', label: { de: '(Mᵀ)⁻¹ – richtig', en: '(Mᵀ)⁻¹ – right' } }, { value: 'model', label: { de: 'M – falsch', en: 'M – wrong' } }],
    default: o.normalMatrix,
  },
  renormalize: { default: o.renormalize },
  splitNormals: { default: o.splitNormals },
  /** coordinate axes drawn in the 3D view */
  axes: {
    choices: [
      { value: 'none', label: { de: 'keine', en: 'none' } }, { value: 'object', label: { de: 'Objektkoordinaten', en: 'object coordinates' } },
      { value: 'world', label: { de: 'Weltkoordinaten', en: 'world coordinates' } }, { value: 'camera', label: { de: 'Kamerakoordinaten', en: 'camera coordinates' } },
    ],
    default: 'none',
  },
} as const satisfies Record<string, RenderSettingDeclaration>;

type Declared = typeof renderSettings;
export type RenderSettingKey = keyof Declared;
type ValueOf<D> = D extends { readonly choices: ReadonlyArray<{ readonly value: infer V }> } ? V : boolean;

/** The 3D view's settings as the state holds them (from the declaration above). */
export type RenderSettings = { -readonly [K in RenderSettingKey]: ValueOf<Declared[K]> };

/** A table of settings like renderSettings (the default); tests pass a copy with a setting added. */
export type RenderSettingTable = Readonly<Record<string, RenderSettingDeclaration>>;

/** The values a setting may take: its choices, or true and false. */
export function allowedValues(key: string, table: RenderSettingTable = renderSettings): ReadonlyArray<string | boolean> {
  const d = table[key];
  return 'choices' in d ? d.choices.map((c) => c.value) : [true, false];
}

/** A fresh copy of the defaults. */
export function defaultRenderSettings(table: RenderSettingTable = renderSettings): RenderSettings {
  const out: Record<string, string | boolean> = {};
  for (const k of Object.keys(table)) out[k] = table[k].default;
  return out as RenderSettings;
}

/** Settings that links made before they existed may leave out, with the default they then get. */
export function laterDefaults(table: RenderSettingTable = renderSettings): Record<string, string | boolean> {
  return Object.fromEntries(Object.entries(table).filter(([, d]) => d.addedLater).map(([k, d]) => [k, d.default]));
}
