/**
 * The preset menu: it names the preset the scene is, or "own scene" once
 * anything differs from every preset (light names apart: they follow the
 * language); choosing one replaces the whole scene.
 */
import { presets, type PresetName } from '../scene/presets';
import { t, type Language, type MessageKey } from './i18n';
import { presetState, sceneOf, type AppState, type Store } from './state';

const presetNames = Object.keys(presets) as PresetName[];

function presetKey(st: AppState): string {
  const scene = sceneOf(st);
  return JSON.stringify([{ ...scene, lights: scene.lights.map(({ name: _name, ...l }) => l) }, st.mesh]);
}

export class PresetMenu {
  private readonly keys = new Map(presetNames.map((name) => [presetKey(presetState(name, null, 'de')), name] as const));

  constructor(private readonly select: HTMLSelectElement, private readonly store: Store) {
    select.addEventListener('change', () => store.replace(presetState(select.value as PresetName, store.state, store.state.lang)));
  }

  private matching(st: AppState): string {
    return this.keys.get(presetKey(st)) ?? 'own';
  }

  /** The options in a language, with the current scene's preset selected. */
  fill(l: Language): void {
    const doc = this.select.ownerDocument;
    this.select.replaceChildren(...[...presetNames, 'own'].map((name) => {
      const o = doc.createElement('option');
      o.value = name;
      o.textContent = t(l, `preset.${name}` as MessageKey);
      if (name === 'own') o.disabled = true;
      return o;
    }));
    this.select.value = this.matching(this.store.state);
  }

  /** After a change of the state: the preset it now is. */
  follow(st: AppState): void {
    const preset = this.matching(st);
    if (this.select.value !== preset) this.select.value = preset;
  }
}
