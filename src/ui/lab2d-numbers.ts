/**
 * The 2D lab's numbers beside its drawing: the readouts of the selected
 * light's terms, the plots of the specular factor over α and of f_att over
 * d, and both ways to R step by step with the current numbers.
 */
import { attenuation } from '../math/attenuation';
import { reflectGLSL, reflectLecture } from '../math/reflect';
import { specularFactor } from '../math/specular';
import { dot, negate, scale, subtract, type Vec3 } from '../math/vec3';
import type { SolvedPoint } from '../scene/solve';
import { argumentSeparator } from './equation';
import { formatNumber, formatSmart, formatVector, t, type Language } from './i18n';
import type { AppState } from './state';
import { el, SVG } from './svg';

type Term = SolvedPoint['lights'][number];

/** The angle in degrees between a and a unit vector, from a·(unit) and |a|: 90° for a zero a. */
export function angleDegrees(product: number, length: number): number {
  const c = length > 0 ? product / length : 0;
  return (Math.acos(Math.max(-1, Math.min(1, c))) * 180) / Math.PI;
}

/** The readouts as dt/dd pairs: N·L and the diffuse factor, R·V (or N·H) and the specular factor, θ, α, d, f_att. */
export function readoutNodes(s: AppState, p: SolvedPoint, term: Term | undefined): Node[] {
  const lang = s.lang;
  const items: Array<[string, string, string, number]> = [];
  const sep = argumentSeparator(lang);
  const power = `^${formatNumber(s.material.n, lang, 0)}`;
  if (term) {
    items.push(['sym-N', 'N·L', 'NdotL', term.NdotL], ['sym-L', `max(0${sep} N·L)`, 'diffuseFactor', term.diffuseFactor]);
    if (term.NdotH !== undefined) items.push(['sym-H', 'N·H', 'NdotH', term.NdotH], ['sym-H', `max(0${sep} N·H)${power}`, 'specularFactor', term.specularFactor]);
    else items.push(['sym-R', 'R·V', 'RdotV', term.RdotV], ['sym-R', `max(0${sep} R·V)${power}`, 'specularFactor', term.specularFactor]);
    items.push(
      ['sym-L', 'θ', 'theta', angleDegrees(term.NdotL, Math.hypot(...p.N))],
      ['sym-V', 'α', 'alpha', angleDegrees(term.RdotV, Math.hypot(...term.R))],
      ['sym-fatt', 'd', 'd', term.d], ['sym-fatt', 'f_att', 'fatt', term.fatt],
    );
    // not re-normalised: N·L and R·V are no cosines, and the length that makes them so is shown
    const length = Math.hypot(...p.N);
    if (Math.abs(length - 1) > 1e-9) items.splice(0, 0, ['sym-N', '|N|', 'Nlength', length]);
  }
  const nodes: Node[] = [];
  for (const [cls, label, key, value] of items) {
    const dt = document.createElement('dt');
    dt.className = `sym ${cls}`;
    dt.textContent = label;
    const dd = document.createElement('dd');
    dd.dataset.readout = key;
    dd.dataset.value = String(value);
    dd.textContent = key === 'theta' || key === 'alpha' ? `${formatNumber(value, lang, 1)}°` : formatSmart(value, lang, 4);
    nodes.push(dt, dd);
  }
  return nodes;
}

/** A small plot of ys over xs with the current value (x0, y0) marked. */
function plot(lang: Language, title: string, xs: number[], ys: number[], x0: number, y0: number, xLabel: string, cls: string): SVGSVGElement {
  const w = 200, h = 110, pad = 22;
  const svg = document.createElementNS(SVG, 'svg');
  svg.setAttribute('viewBox', `0 0 ${w} ${h}`);
  svg.setAttribute('role', 'img');
  svg.setAttribute('aria-label', `${title}: ${formatNumber(y0, lang, 4)}`);
  svg.classList.add('plot');
  const xmin = xs[0], xmax = xs[xs.length - 1];
  const X = (x: number) => pad + ((x - xmin) / (xmax - xmin)) * (w - pad - 6);
  const Y = (y: number) => h - pad - y * (h - pad - 14);
  el('line', { x1: pad, y1: Y(0), x2: w - 4, y2: Y(0), class: 'axis' }, svg);
  el('line', { x1: pad, y1: Y(0), x2: pad, y2: 8, class: 'axis' }, svg);
  el('polyline', { points: xs.map((x, i) => `${X(x)},${Y(ys[i])}`).join(' '), class: `curve ${cls}`, fill: 'none' }, svg);
  el('line', { x1: X(x0), y1: Y(0), x2: X(x0), y2: Y(y0), class: `marker ${cls}`, 'stroke-dasharray': '3 2' }, svg);
  el('circle', { cx: X(x0), cy: Y(y0), r: 4, class: `marker-dot ${cls}` }, svg);
  el('text', { x: pad + 4, y: 11, class: 'plot-title' }, svg).textContent = title;
  el('text', { x: w - 6, y: h - 6, 'text-anchor': 'end', class: 'plot-axis' }, svg).textContent = xLabel;
  el('text', { x: pad - 4, y: Y(1) + 4, 'text-anchor': 'end', class: 'plot-axis' }, svg).textContent = '1';
  return svg;
}

/** The specular factor over α from −90° to 90°, and f_att over d up to twice the light's distance. */
export function plotNodes(s: AppState, term: Term): Node[] {
  const lang = s.lang;
  const n = s.material.n;
  const alphas = Array.from({ length: 181 }, (_, i) => -90 + i);
  const spec = plot(lang, t(lang, 'lab.specPlot'), alphas, alphas.map((a) => specularFactor(Math.cos((a * Math.PI) / 180), n)),
    angleDegrees(term.RdotV, Math.hypot(...term.R)), Math.min(1, term.specularFactor), 'α [°]', 'sym-R');
  const c = s.lights[s.selectedLight].attenuation;
  const dmax = Math.max(1, term.d * 2);
  const ds = Array.from({ length: 101 }, (_, i) => (i / 100) * dmax);
  const att = plot(lang, t(lang, 'lab.attPlot'), ds, ds.map((d) => attenuation(c[0], c[1], c[2], d)), term.d, term.fatt, 'd', 'sym-fatt');
  return [spec, att];
}

function formulaBlock(title: string, lines: string[], id: string): HTMLElement {
  const div = document.createElement('div');
  div.className = 'r-formula';
  div.dataset.formula = id;
  const h = document.createElement('h4');
  h.textContent = title;
  const ol = document.createElement('ol');
  for (const line of lines) {
    const li = document.createElement('li');
    li.textContent = line;
    ol.append(li);
  }
  div.append(h, ol);
  return div;
}

/** Both ways to R, step by step with the current numbers (world coordinates, as drawn). */
export function reflectionSteps(lang: Language, N: Vec3, L: Vec3): Node[] {
  const f = (v: ArrayLike<number>) => formatVector(v, lang);
  const cos = dot(L, N);
  const nc = scale([0, 0, 0], N, cos);
  const S = subtract([0, 0, 0], nc, L);
  const R1 = reflectLecture([0, 0, 0], N, L);
  const I = negate([0, 0, 0], L);
  const NI = dot(N, I);
  const R2 = reflectGLSL([0, 0, 0], I, N);
  const length = Math.hypot(N[0], N[1], N[2]);
  return [
    formulaBlock(t(lang, 'lab.rLecture'), [
      ...(Math.abs(length - 1) > 1e-9
        ? [`L·N = ${formatNumber(cos, lang, 4)}`, t(lang, 'lab.notCosine', { length: formatNumber(length, lang, 4) })]
        : [`cos θ = L·N = ${formatNumber(cos, lang, 4)}`]),
      `N·cos θ = ${f(nc)}`,
      `S = N·cos θ − L = ${f(S)}`,
      `R = N·cos θ + S = 2·N·(L·N) − L = ${f(R1)}`,
    ], 'lecture'),
    formulaBlock(t(lang, 'lab.rGlsl'), [
      `I = −L = ${f(I)}`,
      `N·I = ${formatNumber(NI, lang, 4)}`,
      `R = reflect(I, N) = I − 2·(N·I)·N = ${f(R2)}`,
    ], 'glsl'),
  ];
}
