import katex from 'katex';
import type { SolvedPoint } from '../scene/solve';
import { argumentSeparator, formatNumber, t, type Language } from './i18n';
import type { AppState } from './state';
import { symbolTeX } from './symbols';
import { setTextContent } from './patch';

/** The equation's symbols (symbols.ts), each marked so that every view can highlight the same symbol. */
const S = {
  Ia: symbolTeX('Ia'), ka: symbolTeX('ka'), kd: symbolTeX('kd'), ks: symbolTeX('ks'), n: symbolTeX('n'),
  Id: (i: string) => symbolTeX('Id', i), Is: (i: string) => symbolTeX('Is', i),
  fatt: (i: string) => symbolTeX('fatt', i),
  N: symbolTeX('N'), L: (i: string) => symbolTeX('L', i), R: (i: string) => symbolTeX('R', i), V: symbolTeX('V'),
  H: (i: string) => symbolTeX('H', i),
};

/** The lecture's equation in TeX, with the three parts labelled in the chosen language. */
export function lectureEquationTeX(lang: Language, narrow = false): string {
  const label = (key: 'equation.ambient' | 'equation.diffuse' | 'equation.specular') => `\\text{${t(lang, key)}}`;
  return (
    `\\begin{aligned}I = {}& \\underbrace{${S.Ia} \\cdot ${S.ka}}_{${label('equation.ambient')}}${narrow ? ' \\\\ &' : ''}` +
    ` + \\sum_{i=1}^{m} ${S.fatt('i')} \\cdot \\Big(` +
    `\\underbrace{${S.Id('i')} \\cdot ${S.kd} \\cdot \\max(0,\\, ${S.N} \\cdot ${S.L('i')})}_{${label('equation.diffuse')}}\\\\` +
    ` &+ \\underbrace{${S.Is('i')} \\cdot ${S.ks} \\cdot \\max(0,\\, ${S.R('i')} \\cdot ${S.V})^{${S.n}}}_{${label('equation.specular')}}\\Big)\\end{aligned}`
  );
}

const katexOptions = {
  throwOnError: true,
  output: 'htmlAndMathml' as const,
  trust: (context: { command: string }) => context.command === '\\htmlClass',
  strict: false as const,
};

let narrowQuery: MediaQueryList | null = null;

/** What each equation element shows: its TeX, language, and width as the last layout made it (0: not laid out or hidden). */
const equations = new WeakMap<HTMLElement, { tex: string; lang: Language; width: number }>();
let equationWidths: ResizeObserver | null = null;

/**
 * Renders the equation; on narrow screens in three lines instead of two. KaTeX runs only when the
 * TeX changes (presenter mode and the language call this on every change of theirs). The column's
 * width comes from a ResizeObserver, after a layout: reading clientWidth here made the browser lay
 * out the whole page while it was being built (twice per load, about 0.2 s each on a slow machine).
 * So the first render waits for the first layout, and comes one frame after it; a hidden equation
 * (presenter mode shows it in parts) is typeset when it is shown again, and a window that crosses the
 * phone width changes the column's width, which brings the other form.
 */
export function renderEquation(el: HTMLElement, lang: Language): void {
  // one MediaQueryList for the page: Chromium keeps every one matchMedia() returns
  if (!narrowQuery && typeof matchMedia === 'function') narrowQuery = matchMedia('(max-width: 700px)');
  let shown = equations.get(el);
  if (!shown) {
    shown = { tex: '', lang, width: typeof ResizeObserver === 'function' ? 0 : el.clientWidth };
    equations.set(el, shown);
    if (typeof ResizeObserver === 'function') {
      equationWidths ??= new ResizeObserver((entries) => {
        for (const entry of entries) {
          const target = entry.target as HTMLElement;
          const e = equations.get(target);
          // the layout is fresh here: clientWidth costs nothing
          if (!e || e.width === target.clientWidth) continue;
          e.width = target.clientWidth;
          // typeset in the next frame: typesetting here changes the element's size while the observer
          // reports, which the browser counts as a loop ("ResizeObserver loop completed with
          // undelivered notifications", an error event on the window)
          requestAnimationFrame(() => renderEquation(target, e.lang));
        }
      });
      equationWidths.observe(el);
    }
  }
  shown.lang = lang;
  // not laid out yet, or hidden: typeset when the observer reports a width (a hidden equation's old width would pick the wrong form)
  if (equationWidths && shown.width === 0) return;
  // three lines where two do not fit: a phone, presenter mode, or a narrow column
  const narrow = !!narrowQuery?.matches || document.body.classList.contains('presenter') || (shown.width > 0 && shown.width < 470);
  const tex = lectureEquationTeX(lang, narrow);
  if (shown.tex === tex) return;
  katex.render(tex, el, { ...katexOptions, displayMode: true });
  shown.tex = tex;
}

export { argumentSeparator } from './i18n';

function v3(v: readonly number[], lang: Language, digits = 3): string {
  return `\\left(${v.map((x) => num(x, lang, digits)).join(`${argumentSeparator(lang)}\\, `)}\\right)`;
}

/**
 * A live number. It is typeset as text inside a marked box, so that a later
 * frame with the same formula and other numbers can patch the digits in place
 * instead of typesetting the whole line again (see renderLive).
 */
export function num(x: number, lang: Language, digits = 3): string {
  return `\\htmlClass{lv}{\\text{${formatNumber(x, lang, digits).replace('-', '\u2212')}}}`;
}

/** A light's number as a live number (see num), for the subscripts of the live lines. */
function liveIndex(lightNumber: number): string {
  return `\\htmlClass{lv}{\\text{${lightNumber}}}`;
}

/**
 * The equation with the current numbers for one light (index k among the
 * enabled lights) and the sum over all, as TeX lines. "@@" marks where a
 * long line may break.
 */
export function liveEquationTeX(state: AppState, p: SolvedPoint, k: number, lightNumber: number): string[] {
  const lang = state.lang;
  const m = state.material;
  const sep = `${argumentSeparator(lang)}\\,`;
  const blinn = state.render.reflectionModel === 'blinn';
  const lines = [`${S.Ia} \\cdot ${S.ka} = ${v3(state.ambient, lang)} @@ \\cdot ${v3(m.ka, lang)} = ${v3(p.ambient, lang)}`];
  const term = p.lights[k];
  const light = state.lights.filter((l) => l.enabled)[k];
  if (term && light) {
    // the light's number is live too: selecting another light (the first frame of a drag) patches digits, typesets nothing
    const i = liveIndex(lightNumber);
    const [c1, c2, c3] = light.attenuation;
    lines.push(
      `${S.fatt(i)} = \\min\\!\\Big(1${sep} \\frac{1}{${num(c1, lang)} + ${num(c2, lang)} \\cdot ${num(term.d, lang)} + ${num(c3, lang)} \\cdot ${num(term.d, lang)}^2}\\Big) = ${num(term.fatt, lang)}`,
      `${S.fatt(i)} \\cdot ${S.Id(i)} \\cdot ${S.kd} \\cdot \\max(0${sep} ${S.N} \\cdot ${S.L(i)}) = ${num(term.fatt, lang)} @@ \\cdot ${v3(light.Id, lang)} @@ \\cdot ${v3(m.kd, lang)} @@ \\cdot \\max(0${sep} ${num(term.NdotL, lang)}) = ${v3(term.diffuse, lang)}`,
      // Blinn-Phong reads the highlight from N·H, H = (L + V)/|L + V|, instead of R·V
      blinn
        ? `${S.fatt(i)} \\cdot ${S.Is(i)} \\cdot ${S.ks} \\cdot \\max(0${sep} ${S.N} \\cdot ${S.H(i)})^{${S.n}} = ${num(term.fatt, lang)} @@ \\cdot ${v3(light.Is, lang)} @@ \\cdot ${v3(m.ks, lang)} @@ \\cdot \\max(0${sep} ${num(term.NdotH ?? 0, lang)})^{${num(m.n, lang, m.n % 1 === 0 ? 0 : 2)}} = ${v3(term.specular, lang)}`
        : `${S.fatt(i)} \\cdot ${S.Is(i)} \\cdot ${S.ks} \\cdot \\max(0${sep} ${S.R(i)} \\cdot ${S.V})^{${S.n}} = ${num(term.fatt, lang)} @@ \\cdot ${v3(light.Is, lang)} @@ \\cdot ${v3(m.ks, lang)} @@ \\cdot \\max(0${sep} ${num(term.RdotV, lang)})^{${num(m.n, lang, m.n % 1 === 0 ? 0 : 2)}} = ${v3(term.specular, lang)}`,
    );
  }
  lines.push(`I = ${S.Ia} \\cdot ${S.ka} + \\textstyle\\sum_i (\\mathrm{${t(lang, 'equation.diffuse')}}_i + \\mathrm{${t(lang, 'equation.specular')}}_i) = ${v3(p.I, lang)}`);
  return lines;
}

const liveNumber = /\\htmlClass\{lv\}\{\\text\{([^}]*)\}\}/g;

/** The formula of a live line without its numbers: equal shapes typeset alike. */
function shapeOf(tex: string): string {
  return tex.replace(liveNumber, '#');
}

/** The layout of a live line: one row per "=", and a break at every "@@" when the panel is narrow. */
function alignedTeX(tex: string, breakLong: boolean): string {
  const parts = splitTopLevel(tex);
  const aligned = parts.length > 1 ? `\\begin{aligned}${parts[0]} &= ${parts.slice(1).join(' \\\\ &= ')}\\end{aligned}` : tex;
  return aligned.replace(/@@/g, breakLong ? ' \\\\ &\\quad ' : ' ');
}

/**
 * Shows the live lines. A line whose formula is unchanged keeps its typeset
 * boxes and only gets its digits replaced (in the visible HTML and in the
 * MathML for screen readers): a drag costs text updates, not a KaTeX run.
 */
export function renderLive(el: HTMLElement, state: AppState, p: SolvedPoint, k: number, lightNumber: number, breakLong = true): void {
  const lines = liveEquationTeX(state, p, k, lightNumber);
  const old = [...el.children].filter((c): c is HTMLElement => c instanceof HTMLElement && c.classList.contains('live-line'));
  const keep = old.length === lines.length && !el.querySelector(':scope > :not(.live-line)');
  // which term a line shows (presenter mode shows them in parts): with a light ambient, f_att, diffuse, specular, sum
  const terms = lines.length === 5 ? ['ambient', 'fatt', 'diffuse', 'specular', 'sum'] : ['ambient', 'sum'];
  const divs = lines.map((tex, i) => {
    const div = keep ? old[i] : document.createElement('div');
    if (div.className !== 'live-line') div.className = 'live-line';
    if (div.dataset.term !== terms[i]) div.dataset.term = terms[i];
    typesetLive(div, alignedTeX(tex, breakLong));
    return div;
  });
  if (!keep) el.replaceChildren(...divs);
}

const shown = new WeakMap<HTMLElement, { shape: string; values: string[] }>();

/**
 * Typesets TeX whose numbers are live (see num) into `div`: when the div
 * already shows the same formula with other numbers, only the digits are
 * replaced, in the visible HTML and in the MathML for screen readers.
 */
export function typesetLive(div: HTMLElement, tex: string, options: { throwOnError?: boolean } = {}): void {
  const shape = shapeOf(tex);
  const values = [...tex.matchAll(liveNumber)].map((m) => m[1]);
  const before = shown.get(div);
  if (before && before.shape === shape && patchNumbers(div, before.values, values)) {
    const source = div.querySelector('.katex-mathml annotation');
    if (source) setTextContent(source, tex);
    before.values = values;
    return;
  }
  // each number's box told by its place in the TeX: KaTeX lays out a matrix (and every aligned block)
  // column by column, so the boxes' order in the HTML is not the TeX's
  let k = 0;
  const indexed = tex.replace(liveNumber, (_m, v: string) => `\\htmlClass{lv lv${k++}}{\\text{${v}}}`);
  katex.render(indexed, div, { ...katexOptions, throwOnError: options.throwOnError ?? katexOptions.throwOnError, displayMode: false });
  const source = div.querySelector('.katex-mathml annotation');
  if (source) setTextContent(source, tex);
  shown.set(div, { shape, values });
}

/** Replaces the digits of a typeset line; false when its boxes do not match (then it is typeset anew). */
function patchNumbers(div: HTMLElement, old: string[], values: string[]): boolean {
  // in the TeX's order (class lv<k>), not the HTML's
  const boxes: Element[] = [];
  let found = 0;
  for (const box of div.querySelectorAll('.katex-html .lv > .text > .mord')) {
    const k = Number(/(?:^|\s)lv(\d+)(?:\s|$)/.exec(box.closest('.lv')!.className)?.[1]);
    if (!(k < values.length) || boxes[k]) return false;
    boxes[k] = box;
    found++;
  }
  if (found !== values.length) return false;
  // the MathML's number texts, told from other \text by their old values, in order
  const mtext: Element[] = [];
  for (const m of div.querySelectorAll('.katex-mathml mtext')) if (mtext.length < old.length && m.textContent === old[mtext.length]) mtext.push(m);
  if (mtext.length !== values.length) return false;
  values.forEach((v, i) => {
    setTextContent(boxes[i], v);
    setTextContent(mtext[i], v);
  });
  return true;
}

/** Splits TeX at "=" signs outside braces. */
function splitTopLevel(tex: string): string[] {
  const parts: string[] = [];
  let depth = 0, start = 0;
  for (let i = 0; i < tex.length; i++) {
    const c = tex[i];
    if (c === '{') depth++;
    else if (c === '}') depth--;
    else if (c === '=' && depth === 0) {
      parts.push(tex.slice(start, i).trim());
      start = i + 1;
    }
  }
  parts.push(tex.slice(start).trim());
  return parts;
}
