/**
 * One builder per kind of parameter: a menu, a check box, a slider with a
 * number field (logarithmic for n), three channels with a swatch. Each writes
 * to the store and registers how it follows the state; fields with an
 * unusable entry are marked and explained, and the state keeps its last
 * good value.
 */
import { lookAtProblem } from '../math/mat4';
import { formatNumber, t, type Language, type MessageText } from './i18n';
import { lightParams, logToValue, valueToLog, type BoolParam, type ChoiceParam, type NumberParam, type RGBParam } from './params';
import type { AppState, Store } from './state';

const channelNames = { de: ['R', 'G', 'B'], en: ['R', 'G', 'B'] };
const channelLong = { de: ['Rot', 'Grün', 'Blau'], en: ['red', 'green', 'blue'] };

/** What every kind of control starts from: its row and label, the input's id, and for whom it is. */
export interface Built {
  row: HTMLElement;
  label: HTMLLabelElement;
  id: string;
  lang: Language;
  /** the light a per-light control edits (the selected one) */
  light: () => number;
  /** " (Licht n)" for a per-light control, for accessible names and messages */
  owner: () => string;
}

/** Where a control writes, says what is wrong, and registers how it follows the state. */
export interface ControlContext {
  store: Store;
  onMessage: (text: MessageText, kind: 'error' | 'info') => void;
  sync: (fn: (s: AppState) => void) => void;
}

function invalid(ctx: ControlContext, input: HTMLInputElement, field: string, min: number, max: number): void {
  input.setAttribute('aria-invalid', 'true');
  const value = input.value.slice(0, 40);
  ctx.onMessage((l) => t(l, 'controls.invalid', { field, min: formatNumber(min, l, 3).replace(/[,.]?0+$/, ''), max: formatNumber(max, l, 3).replace(/[,.]?0+$/, ''), value }), 'error');
}

/** Parses a number field in either decimal notation (0,5 or 0.5). */
export function parseNumber(text: string): number {
  const v = text.trim().replace(',', '.');
  return /^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(v) ? Number(v) : NaN;
}

/** A menu of choices. */
export function choiceControl(ctx: ControlContext, p: ChoiceParam, { row, label, id, lang }: Built): HTMLElement {
  const select = document.createElement('select');
  select.id = id;
  select.dataset.param = p.id;
  for (const c of p.choices) {
    const o = document.createElement('option');
    o.value = c.value;
    o.textContent = c.label[lang];
    select.append(o);
  }
  select.addEventListener('change', () => ctx.store.update((d) => p.set(d, select.value)));
  ctx.sync((s) => { if (select.value !== p.get(s)) select.value = p.get(s); });
  row.append(label, select);
  return row;
}

/** A check box inside its label. */
export function boolControl(ctx: ControlContext, p: BoolParam, { row, label, id, light }: Built): HTMLElement {
  const box = document.createElement('input');
  box.type = 'checkbox';
  box.id = id;
  box.dataset.param = p.id;
  box.addEventListener('change', () => ctx.store.update((d) => { if (d.lights[light()] || !lightParams.includes(p)) p.set(d, box.checked, light()); }));
  ctx.sync((s) => {
    if (lightParams.includes(p) && !s.lights[light()]) return;
    box.checked = p.get(s, light());
  });
  row.classList.add('check');
  label.prepend(box);
  row.append(label);
  return row;
}

/** A slider (logarithmic for n) and a number field. */
export function numberControl(ctx: ControlContext, p: NumberParam, { row, label, id, lang, light, owner }: Built): HTMLElement {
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
    if (lightParams.includes(p) && !ctx.store.state.lights[light()]) return;
    ctx.store.update((d) => p.set(d, v, light()));
  };
  // slider events are coalesced to one update per frame (Store.updateSoon)
  const queue = (v: number) => {
    const li = light();
    ctx.store.updateSoon(`${p.id}:${li}`, (d) => {
      if (!lightParams.includes(p) || d.lights[li]) p.set(d, v, li);
    });
  };
  range.addEventListener('input', () => queue(p.log ? logToValue(Number(range.value) / 1000, p.max) : Number(range.value)));
  if (p.log) {
    // An arrow key moves the logarithmic slider one step of 1000: below n ≈ 50 that changes n by less
    // than 1, which rounds back to the same n, so each key press was lost. Each press is at least ±1.
    range.addEventListener('keydown', (e) => {
      const up = e.key === 'ArrowRight' || e.key === 'ArrowUp', down = e.key === 'ArrowLeft' || e.key === 'ArrowDown';
      if (!up && !down) return;
      e.preventDefault();
      const pos = Number(range.value), v = logToValue(pos / 1000, p.max);
      const next = up ? Math.min(p.max, Math.max(v + 1, logToValue(Math.min(1000, pos + 1) / 1000, p.max))) : Math.max(0, Math.min(v - 1, logToValue(Math.max(0, pos - 1) / 1000, p.max)));
      if (next === v) return;
      range.value = String(Math.round(valueToLog(next, p.max) * 1000));
      queue(next);
    });
  }
  num.addEventListener('change', () => {
    const v = parseNumber(num.value);
    if (!Number.isFinite(v) || v < p.min || v > p.max) {
      invalid(ctx, num, `${p.symbol}${owner()}`, p.min, p.max);
      return;
    }
    if (p.gapBelow !== undefined && v > 0 && v < p.gapBelow) {
      num.setAttribute('aria-invalid', 'true');
      const field = `${p.symbol}${owner()}`, value = num.value.slice(0, 40), below = p.gapBelow;
      ctx.onMessage((l) => t(l, 'controls.gap', { field, below: formatNumber(below, l, 0), value }), 'error');
      return;
    }
    num.removeAttribute('aria-invalid');
    apply(v);
  });
  ctx.sync((s) => {
    if (lightParams.includes(p) && !s.lights[light()]) return;
    const v = p.get(s, light());
    const pos = p.log ? String(Math.round(valueToLog(v, p.max) * 1000)) : String(v);
    // a logarithmic slider between two positions of the same n stays where the pointer put it
    const same = p.log && logToValue(Number(range.value) / 1000, p.max) === v;
    if (range.value !== pos && !same) range.value = pos;
    if (document.activeElement !== num) {
      num.value = formatNumber(v, lang, p.step >= 1 ? 0 : p.step >= 0.01 ? 2 : 3);
      num.removeAttribute('aria-invalid');
    }
  });
  row.append(label, range, num);
  return row;
}

/** One channel of a vector control: a slider and a field, coalesced per frame, the eye checked against the camera. */
function channel(ctx: ControlContext, p: RGBParam, { light, owner }: Built, c: number, name: string, long: string, group: HTMLElement): { range: HTMLInputElement; num: HTMLInputElement } {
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
    if (lightParams.includes(p) && !ctx.store.state.lights[light()]) return;
    const cur = [...p.get(ctx.store.state, light())] as [number, number, number];
    cur[c] = v;
    if (p.id === 'eye') {
      const cam = ctx.store.state.camera;
      if (lookAtProblem(cur, cam.target, cam.up)) {
        num.setAttribute('aria-invalid', 'true');
        ctx.onMessage((l) => t(l, 'controls.badCamera'), 'error');
        return;
      }
    }
    ctx.store.update((d) => p.set(d, cur, light()));
  };
  range.addEventListener('input', () => {
    const v = Number(range.value);
    // the eye is checked against the target and up vector at once; other sliders are coalesced per frame
    if (p.id === 'eye') return apply(v);
    const li = light();
    ctx.store.updateSoon(`${p.id}:${li}:${c}`, (d) => {
      if (lightParams.includes(p) && !d.lights[li]) return;
      const cur = [...p.get(d, li)] as [number, number, number];
      cur[c] = v;
      p.set(d, cur, li);
    });
  });
  num.addEventListener('change', () => {
    const v = parseNumber(num.value);
    if (!Number.isFinite(v) || v < p.min || v > p.max) {
      invalid(ctx, num, `${p.symbol}${owner()} ${long}`, p.min, p.max);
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
export function channelsControl(ctx: ControlContext, p: RGBParam, built: Built): HTMLElement {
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
  const inputs = [0, 1, 2].map((c) => channel(ctx, p, built, c, names[c], long[c], group));
  const swatch = document.createElement('span');
  swatch.className = 'swatch';
  swatch.setAttribute('aria-hidden', 'true');
  ctx.sync((s) => {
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
