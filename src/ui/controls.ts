/**
 * The control panel, built from the parameter declarations in params.ts.
 * Sliders and number fields stay in sync; a field with an unusable entry is
 * marked and explained, and the state keeps its last good value.
 */
import { t, type Language, type MessageKey, type MessageText } from './i18n';
import { lightParams, modeParams, pointParams, sceneParams, type Param } from './params';

export interface ControlGroup { title: MessageKey; params: readonly Param[] }
import { lightName, type AppState, type Store } from './state';
import { boolControl, channelsControl, choiceControl, numberControl, type Built, type ControlContext } from './control-kinds';


export const maxUiLights = 8;

let uid = 0;


export class Controls {
  private root: HTMLElement;
  private syncers: Array<(s: AppState) => void> = [];
  private lightSyncers: Array<(s: AppState) => void> = [];
  private sink: Array<(s: AppState) => void> = this.syncers;
  private lightList: HTMLElement;
  private lightBody: HTMLElement;
  private lastLightKey = '';
  private lastLang: Language | null = null;

  /** `groups`: build only these groups (e.g. the model transform in its own panel); default: the main panel */
  constructor(container: HTMLElement, private store: Store, private onMessage: (text: MessageText, kind: 'error' | 'info') => void, private groups?: ControlGroup[]) {
    this.root = container;
    this.lightList = document.createElement('div');
    this.lightBody = document.createElement('div');
    this.build(store.state);
    store.subscribe((s) => this.sync(s));
  }

  private build(s: AppState): void {
    const lang = s.lang;
    this.lastLang = lang;
    this.syncers = [];
    this.sink = this.syncers;
    this.root.replaceChildren();
    const section = (key: MessageKey, cls: string) => {
      const f = document.createElement('fieldset');
      f.className = `control-group ${cls}`;
      const legend = document.createElement('legend');
      legend.textContent = t(lang, key);
      f.append(legend);
      this.root.append(f);
      return f;
    };
    if (this.groups) {
      for (const g of this.groups) {
        const f = section(g.title, 'group');
        for (const p of g.params) f.append(this.control(p, lang, () => 0));
      }
      for (const f of this.syncers) f(s);
      return;
    }
    const material = section('controls.material', 'material');
    for (const p of sceneParams) material.append(this.control(p, lang, () => 0));
    const lights = section('controls.lights', 'lights');
    this.lightList.className = 'light-list';
    this.lightBody.className = 'light-body';
    lights.append(this.lightList, this.lightBody);
    this.buildLights(s);
    this.sink = this.syncers;
    const point = section('controls.point', 'point');
    for (const p of pointParams) point.append(this.control(p, lang, () => 0));
    const modes = section('controls.modes', 'modes');
    for (const p of modeParams) modes.append(this.control(p, lang, () => 0));
    this.sync(s);
  }

  private buildLights(s: AppState): void {
    const lang = s.lang;
    this.lastLightKey = `${s.lights.length}|${s.selectedLight}|${lang}|${s.lights.map((l) => l.name).join()}`;
    this.lightList.replaceChildren();
    s.lights.forEach((l, i) => {
      const b = document.createElement('button');
      b.type = 'button';
      b.className = 'light-chip';
      b.dataset.light = String(i);
      b.setAttribute('aria-pressed', String(i === s.selectedLight));
      const swatch = document.createElement('span');
      swatch.className = 'swatch';
      swatch.style.background = `rgb(${l.Id.map((c) => Math.round(255 * Math.min(1, c))).join(',')})`;
      const label = document.createElement('span');
      label.textContent = `${i + 1}: ${l.name}`;
      b.append(swatch, label);
      b.addEventListener('click', () => this.store.update((d) => { d.selectedLight = i; }));
      this.lightList.append(b);
    });
    const actions = document.createElement('div');
    actions.className = 'light-actions';
    const action = (key: MessageKey, fn: () => void, disabled = false) => {
      const b = document.createElement('button');
      b.type = 'button';
      b.textContent = t(lang, key);
      b.disabled = disabled;
      b.addEventListener('click', fn);
      actions.append(b);
    };
    action('controls.add', () => this.addLight(false), s.lights.length >= maxUiLights);
    action('controls.duplicate', () => this.addLight(true), s.lights.length >= maxUiLights || s.lights.length === 0);
    action('controls.remove', () => this.store.update((d) => {
      d.lights.splice(d.selectedLight, 1);
      d.selectedLight = Math.max(0, Math.min(d.selectedLight, d.lights.length - 1));
    }), s.lights.length === 0);
    this.lightList.append(actions);
    this.lightBody.replaceChildren();
    this.lightSyncers = [];
    if (s.lights.length === 0) return;
    const previous = this.sink;
    this.sink = this.lightSyncers;
    for (const p of lightParams) this.lightBody.append(this.control(p, lang, () => this.store.state.selectedLight));
    this.sink = previous;
  }

  private addLight(duplicate: boolean): void {
    this.store.update((d) => {
      if (d.lights.length >= maxUiLights) return;
      const src = d.lights[d.selectedLight];
      const i = d.lights.length;
      const light = duplicate && src
        ? { ...structuredClone(src), name: `${src.name} (2)` }
        : { name: lightName(i, d.lang), enabled: true, position: [2 - i, 3, 3] as [number, number, number], Id: [0.6, 0.6, 0.6] as [number, number, number], Is: [0.6, 0.6, 0.6] as [number, number, number], attenuation: [1, 0, 0] as [number, number, number] };
      d.lights.push(light);
      d.selectedLight = i;
    });
  }

  private sync(s: AppState): void {
    if (s.lang !== this.lastLang) {
      this.build(s);
      return;
    }
    const key = `${s.lights.length}|${s.selectedLight}|${s.lang}|${s.lights.map((l) => l.name).join()}`;
    if (!this.groups && key !== this.lastLightKey) {
      const focused = document.activeElement as HTMLElement | null;
      const focusId = focused?.dataset.param;
      this.buildLights(s);
      if (focusId) (this.root.querySelector(`[data-param="${focusId}"]`) as HTMLElement | null)?.focus();
    }
    for (const f of this.syncers) f(s);
    for (const f of this.lightSyncers) f(s);
    this.lightList.querySelectorAll<HTMLElement>('.light-chip').forEach((b, i) => {
      const l = s.lights[i];
      if (l) (b.querySelector('.swatch') as HTMLElement).style.background = `rgb(${l.Id.map((c) => Math.round(255 * Math.min(1, c))).join(',')})`;
    });
  }

  private control(p: Param, lang: Language, light: () => number): HTMLElement {
    const row = document.createElement('div');
    row.className = `control control-${p.kind}${p.colour ? ` sym-row sym-${p.colour}` : ''}`;
    row.dataset.control = p.id;
    const id = `c-${p.id}-${++uid}`;
    const label = document.createElement('label');
    label.htmlFor = id;
    label.innerHTML = '';
    if (p.symbol && p.kind !== 'choice' && p.kind !== 'bool' && p.tex) {
      const symbol = document.createElement('span');
      symbol.className = `symbol sym sym-${p.id}`;
      symbol.textContent = p.symbol;
      label.append(symbol, ' ');
    }
    label.append(p.label[lang]);
    const owner = () => (p === lightParams.find((q) => q.id === p.id) ? ` ${t(lang, 'controls.ofLight', { light: light() + 1 })}` : '');
    const built: Built = { row, label, id, lang, light, owner };
    const ctx: ControlContext = { store: this.store, onMessage: this.onMessage, sync: (fn) => this.sink.push(fn) };
    switch (p.kind) {
      case 'choice': return choiceControl(ctx, p, built);
      case 'bool': return boolControl(ctx, p, built);
      case 'number': return numberControl(ctx, p, built);
      default: return channelsControl(ctx, p, built);
    }
  }
}
