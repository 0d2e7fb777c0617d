/**
 * The control panel, built from the parameter declarations in params.ts.
 * Sliders and number fields stay in sync; a field with an unusable entry is
 * marked and explained, and the state keeps its last good value.
 */
import { lookAtProblem } from '../math/mat4';
import { formatNumber, t, type Language, type MessageKey, type MessageText } from './i18n';
import { lightParams, logToValue, modeParams, pointParams, sceneParams, valueToLog, type BoolParam, type ChoiceParam, type NumberParam, type Param, type RGBParam } from './params';

export interface ControlGroup { title: MessageKey; params: readonly Param[] }
import { lightName, type AppState, type Store } from './state';

const channelNames = { de: ['R', 'G', 'B'], en: ['R', 'G', 'B'] };
const channelLong = { de: ['Rot', 'Grün', 'Blau'], en: ['red', 'green', 'blue'] };

export const maxUiLights = 8;

let uid = 0;

/** What every kind of control starts from: its row and label, the input's id, and for whom it is. */
interface Built {
  row: HTMLElement;
  label: HTMLLabelElement;
  id: string;
  lang: Language;
  /** the light a per-light control edits (the selected one) */
  light: () => number;
  /** " (Licht n)" for a per-light control, for accessible names and messages */
  owner: () => string;
}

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

  private invalid(input: HTMLInputElement, field: string, min: number, max: number): void {
    input.setAttribute('aria-invalid', 'true');
    const value = input.value.slice(0, 40);
    this.onMessage((l) => t(l, 'controls.invalid', { field, min: formatNumber(min, l, 3).replace(/[,.]?0+$/, ''), max: formatNumber(max, l, 3).replace(/[,.]?0+$/, ''), value }), 'error');
  }

  /** Parses a number field in either decimal notation (0,5 or 0.5). */
  private parse(text: string): number {
    const v = text.trim().replace(',', '.');
    return /^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(v) ? Number(v) : NaN;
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
    switch (p.kind) {
      case 'choice': return this.choiceControl(p, built);
      case 'bool': return this.boolControl(p, built);
      case 'number': return this.numberControl(p, built);
      default: return this.channelsControl(p, built);
    }
  }

  /** A menu of choices. */
  private choiceControl(p: ChoiceParam, { row, label, id, lang }: Built): HTMLElement {
    const select = document.createElement('select');
    select.id = id;
    select.dataset.param = p.id;
    for (const c of p.choices) {
      const o = document.createElement('option');
      o.value = c.value;
      o.textContent = c.label[lang];
      select.append(o);
    }
    select.addEventListener('change', () => this.store.update((d) => p.set(d, select.value)));
    this.sink.push((s) => { if (select.value !== p.get(s)) select.value = p.get(s); });
    row.append(label, select);
    return row;
  }

  /** A check box inside its label. */
  private boolControl(p: BoolParam, { row, label, id, light }: Built): HTMLElement {
    const box = document.createElement('input');
    box.type = 'checkbox';
    box.id = id;
    box.dataset.param = p.id;
    box.addEventListener('change', () => this.store.update((d) => { if (d.lights[light()] || !lightParams.includes(p)) p.set(d, box.checked, light()); }));
    this.sink.push((s) => {
      if (lightParams.includes(p) && !s.lights[light()]) return;
      box.checked = p.get(s, light());
    });
    row.classList.add('check');
    label.prepend(box);
    row.append(label);
    return row;
  }

  /** A slider (logarithmic for n) and a number field. */
  private numberControl(p: NumberParam, { row, label, id, lang, light, owner }: Built): HTMLElement {
    const range = document.createElement('input');
    range.type = 'range';
    range.id = id;
    range.dataset.param = p.id;
    range.min = '0';
    range.max = p.log ? '1000' : String(p.max);
    range.step = p.log ? '1' : String(p.step);
    if (!p.log) range.min = String(p.min);
    const num = document.createElement('input');
    num.type = 'text';
    num.inputMode = 'decimal';
    num.className = 'num';
    num.dataset.param = `${p.id}-value`;
    num.setAttribute('aria-label', `${p.symbol}${owner()}`);
    const apply = (v: number) => {
      if (lightParams.includes(p) && !this.store.state.lights[light()]) return;
      this.store.update((d) => p.set(d, v, light()));
    };
    // slider events are coalesced to one update per frame (Store.updateSoon)
    range.addEventListener('input', () => {
      const v = p.log ? logToValue(Number(range.value) / 1000, p.max) : Number(range.value);
      const li = light();
      this.store.updateSoon(`${p.id}:${li}`, (d) => {
        if (!lightParams.includes(p) || d.lights[li]) p.set(d, v, li);
      });
    });
    num.addEventListener('change', () => {
      const v = this.parse(num.value);
      if (!Number.isFinite(v) || v < p.min || v > p.max) {
        this.invalid(num, `${p.symbol}${owner()}`, p.min, p.max);
        return;
      }
      if (p.gapBelow !== undefined && v > 0 && v < p.gapBelow) {
        num.setAttribute('aria-invalid', 'true');
        const field = `${p.symbol}${owner()}`, value = num.value.slice(0, 40), below = p.gapBelow;
        this.onMessage((l) => t(l, 'controls.gap', { field, below: formatNumber(below, l, 0), value }), 'error');
        return;
      }
      num.removeAttribute('aria-invalid');
      apply(v);
    });
    this.sink.push((s) => {
      if (lightParams.includes(p) && !s.lights[light()]) return;
      const v = p.get(s, light());
      const pos = p.log ? String(Math.round(valueToLog(v, p.max) * 1000)) : String(v);
      if (range.value !== pos) range.value = pos;
      if (document.activeElement !== num) {
        num.value = formatNumber(v, lang, p.step >= 1 ? 0 : p.step >= 0.01 ? 2 : 3);
        num.removeAttribute('aria-invalid');
      }
    });
    row.append(label, range, num);
    return row;
  }

  /** One channel of a vector control: a slider and a field, coalesced per frame, the eye checked against the camera. */
  private channel(p: RGBParam, { light, owner }: Built, c: number, name: string, long: string, group: HTMLElement): { range: HTMLInputElement; num: HTMLInputElement } {
    const range = document.createElement('input');
    range.type = 'range';
    range.min = String(p.min);
    range.max = String(p.max);
    range.step = String(p.step);
    range.dataset.param = `${p.id}-${c}`;
    range.setAttribute('aria-label', `${p.symbol}${owner()} ${long}`);
    const num = document.createElement('input');
    num.type = 'text';
    num.inputMode = 'decimal';
    num.className = 'num';
    num.dataset.param = `${p.id}-${c}-value`;
    num.setAttribute('aria-label', `${p.symbol}${owner()} ${long}`);
    const apply = (v: number) => {
      if (lightParams.includes(p) && !this.store.state.lights[light()]) return;
      const cur = [...p.get(this.store.state, light())] as [number, number, number];
      cur[c] = v;
      if (p.id === 'eye') {
        const cam = this.store.state.camera;
        if (lookAtProblem(cur, cam.target, cam.up)) {
          num.setAttribute('aria-invalid', 'true');
          this.onMessage((l) => t(l, 'controls.badCamera'), 'error');
          return;
        }
      }
      this.store.update((d) => p.set(d, cur, light()));
    };
    range.addEventListener('input', () => {
      const v = Number(range.value);
      // the eye is checked against the target and up vector at once; other sliders are coalesced per frame
      if (p.id === 'eye') return apply(v);
      const li = light();
      this.store.updateSoon(`${p.id}:${li}:${c}`, (d) => {
        if (lightParams.includes(p) && !d.lights[li]) return;
        const cur = [...p.get(d, li)] as [number, number, number];
        cur[c] = v;
        p.set(d, cur, li);
      });
    });
    num.addEventListener('change', () => {
      const v = this.parse(num.value);
      if (!Number.isFinite(v) || v < p.min || v > p.max) {
        this.invalid(num, `${p.symbol}${owner()} ${long}`, p.min, p.max);
        return;
      }
      num.removeAttribute('aria-invalid');
      apply(v);
    });
    const tag = document.createElement('span');
    tag.className = 'channel-name';
    tag.textContent = name;
    tag.setAttribute('aria-hidden', 'true');
    group.append(tag, range, num);
    return { range, num };
  }

  /** rgb (and positions): three channels, each a slider and a field, with a swatch of the colour. */
  private channelsControl(p: RGBParam, built: Built): HTMLElement {
    const { row, label, id, lang, light } = built;
    const group = document.createElement('div');
    group.className = 'channels';
    group.setAttribute('role', 'group');
    label.removeAttribute('for');
    label.id = `${id}-label`;
    group.setAttribute('aria-labelledby', label.id);
    const isPosition = ['pos', 'normal', 'eye', 'translate', 'rotate', 'scale'].includes(p.id);
    const names = isPosition ? ['x', 'y', 'z'] : channelNames[lang];
    const long = isPosition ? ['x', 'y', 'z'] : channelLong[lang];
    const inputs = [0, 1, 2].map((c) => this.channel(p, built, c, names[c], long[c], group));
    const swatch = document.createElement('span');
    swatch.className = 'swatch';
    swatch.setAttribute('aria-hidden', 'true');
    this.sink.push((s) => {
      if (lightParams.includes(p) && !s.lights[light()]) return;
      const v = p.get(s, light());
      inputs.forEach(({ range, num }, c) => {
        if (range.value !== String(v[c])) range.value = String(v[c]);
        if (document.activeElement !== num) {
          num.value = formatNumber(v[c], lang, 2);
          num.removeAttribute('aria-invalid');
        }
      });
      if (!isPosition) swatch.style.background = `rgb(${v.map((x) => Math.round(255 * Math.min(1, x))).join(',')})`;
    });
    if (!isPosition) label.append(' ', swatch);
    row.append(label, group);
    return row;
  }
}
