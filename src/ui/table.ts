/** The per-light table at the selected point; every cell carries its full float64 value. */
import type { SolvedPoint } from '../scene/solve';
import { formatSmart, formatVector, t, type Language, type MessageKey } from './i18n';
import type { AppState } from './state';
import { patchChildren } from './patch';
import { argumentSeparator } from './equation';

function cell(tag: 'td' | 'th', value: number | readonly number[] | string, lang: Language, cls?: string): HTMLTableCellElement {
  const el = document.createElement(tag) as HTMLTableCellElement;
  if (cls) el.className = cls;
  if (typeof value === 'string') el.textContent = value;
  else if (typeof value === 'number') {
    el.textContent = formatSmart(value, lang, 4);
    el.dataset.value = String(value);
  } else {
    el.textContent = formatVector(value, lang);
    el.dataset.value = JSON.stringify(value);
  }
  return el;
}

/** The table's columns; with Blinn-Phong the highlight is read from N·H instead of R·V. */
function columnsFor(blinn: boolean, lang: Language): Array<[string, string]> {
  const sep = argumentSeparator(lang);
  return [
    ['d', 'd'], ['fatt', 'f_att'], ['NdotL', 'N·L'], ['diffuseFactor', `max(0${sep} N·L)`],
    blinn ? ['NdotH', 'N·H'] : ['RdotV', 'R·V'], ['specularFactor', blinn ? `max(0${sep} N·H)ⁿ` : `max(0${sep} R·V)ⁿ`],
    ['diffuse', 'diffuse'], ['specular', 'specular'],
  ];
}

export function renderTable(el: HTMLElement, state: AppState, p: SolvedPoint): void {
  const lang = state.lang;
  const columns = columnsFor(state.render.reflectionModel === 'blinn', lang);
  const table = document.createElement('table');
  table.className = 'values';
  // named by the panel's heading (a caption would show the same words a second time)
  table.setAttribute('aria-labelledby', 'table-heading');
  const head = document.createElement('tr');
  head.append(cell('th', t(lang, 'table.light'), lang));
  for (const [key, label] of columns) {
    const th = cell('th', key === 'diffuse' ? t(lang, 'equation.diffuse') : key === 'specular' ? t(lang, 'equation.specular') : label, lang);
    th.scope = 'col';
    head.append(th);
  }
  head.append(cell('th', '', lang));
  const thead = document.createElement('thead');
  thead.append(head);
  const body = document.createElement('tbody');
  const enabled = state.lights.map((l, i) => ({ l, i })).filter(({ l }) => l.enabled);
  p.lights.forEach((term, k) => {
    const { l, i } = enabled[k];
    const tr = document.createElement('tr');
    tr.dataset.light = String(i);
    if (i === state.selectedLight) tr.classList.add('selected');
    const name = cell('th', `${i + 1} ${l.name}`, lang);
    name.scope = 'row';
    tr.append(name);
    for (const [key] of columns) tr.append(cell('td', term[key as keyof typeof term] as number | number[], lang, `col-${key}`));
    tr.append(cell('td', term.flags.map((f) => t(lang, `flag.${f}` as MessageKey)).join(', '), lang, 'flags'));
    body.append(tr);
  });
  const sum = document.createElement('tr');
  sum.className = 'sum';
  const sumName = cell('th', t(lang, 'table.sum'), lang);
  sumName.scope = 'row';
  sum.append(sumName);
  const ambient = cell('td', `I_a·k_a = ${formatVector(p.ambient, lang)}`, lang, 'col-ambient');
  ambient.colSpan = 6;
  ambient.dataset.value = JSON.stringify(p.ambient);
  const I = cell('td', p.I, lang, 'col-I');
  I.colSpan = 2;
  sum.append(ambient, I, cell('td', p.flags.map((f) => t(lang, `flag.${f}` as MessageKey)).join(', '), lang, 'flags'));
  body.append(sum);
  table.append(thead, body);
  const vectors = document.createElement('p');
  vectors.className = 'vectors';
  const fmt = (v: readonly number[]) => formatVector(v, lang);
  vectors.textContent = `${t(lang, 'table.point')} = ${fmt(p.position)}, N = ${fmt(p.N)}, V = ${fmt(p.V)}`;
  vectors.dataset.position = JSON.stringify(p.position);
  vectors.dataset.n = JSON.stringify(p.N);
  vectors.dataset.v = JSON.stringify(p.V);
  const wrap = document.createElement('div');
  wrap.className = 'table-wrap';
  // it scrolls sideways on a phone: focusable, so the keyboard can scroll it too
  wrap.tabIndex = 0;
  wrap.setAttribute('role', 'region');
  wrap.setAttribute('aria-labelledby', 'table-heading');
  wrap.append(table);
  // in place while the lights stay the same: one table for the page, not one per frame
  patchChildren(el, [vectors, wrap]);
}
